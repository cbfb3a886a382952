#include "tests/fuzz/fuzz_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "physiology/scenario_reader.h"
#include "studies/cli/command_line.h"
#include "studies/ergonomics/ergonomics_scenario.h"
#include "studies/fitness_test/fitness_test_scenario.h"
#include "studies/gait/gait_scenario.h"
#include "studies/lever/lever_scenario.h"
#include "studies/march/march_scenario.h"
#include "studies/simulate/simulation_scenario.h"
#include "studies/sweep/sweep_file.h"

namespace dhsim::fuzz {
namespace {

/// The bytes as a file of this process's own folder, named `name`.
std::string asFile(const uint8_t* data, size_t size, const char* name) {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("dhsim_fuzz_" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::filesystem::path file = dir / name;
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file.string();
}

/// Loads the bytes as file `name` with `load`, which may refuse them only by throwing `Error`.
template <class Error, class Load>
void loadOrRefuse(const uint8_t* data, size_t size, const char* name, const Load& load) {
  try {
    load(asFile(data, size, name));
  } catch (const Error&) {
  }
}

}  // namespace

void avatarFile(const uint8_t* data, size_t size) {
  loadOrRefuse<models::AvatarFileError>(data, size, "avatar.yaml", models::loadAvatarDescription);
}

void simulationScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "simulate.yaml", studies::loadScenario);
}

void leverScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "lever.yaml", studies::loadLeverScenario);
}

void gaitScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "gait.yaml", studies::loadGaitScenario);
}

void marchScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "march.yaml", studies::loadMarchScenario);
}

void fitnessTestScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "fitness-test.yaml",
                                       studies::loadFitnessTestScenario);
}

void ergonomicsScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::ScenarioError>(data, size, "ergonomics.yaml",
                                       studies::loadErgonomicsScenario);
}

void physiologyScenario(const uint8_t* data, size_t size) {
  loadOrRefuse<std::invalid_argument>(data, size, "physiology.yaml", physiology::loadScenario);
}

void stoFile(const uint8_t* data, size_t size) {
  loadOrRefuse<engine::TrajectoryFileError>(data, size, "motion.sto", [](const std::string& f) {
    engine::readSto(f, [](const std::string& column) {
      return column.rfind("q/", 0) == 0 || column.rfind("u/", 0) == 0;
    });
  });
}

void sweepFile(const uint8_t* data, size_t size) {
  loadOrRefuse<studies::SweepFileError>(data, size, "sweep.yaml", studies::readSweepFile);
}

void commandLine(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"dhsim"};
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(lines, line) && args.size() < 64;) args.push_back(line);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  studies::CommandLine command_line;
  command_line.parse(static_cast<int>(argv.size()), argv.data(), out, err);
}

const std::vector<FuzzInput>& fuzzInputs() {
  static const std::vector<FuzzInput> inputs = {
      {"avatar_file", avatarFile},
      {"simulation_scenario", simulationScenario},
      {"lever_scenario", leverScenario},
      {"gait_scenario", gaitScenario},
      {"march_scenario", marchScenario},
      {"fitness_test_scenario", fitnessTestScenario},
      {"ergonomics_scenario", ergonomicsScenario},
      {"physiology_scenario", physiologyScenario},
      {"sto_file", stoFile},
      {"sweep_file", sweepFile},
      {"command_line", commandLine},
  };
  return inputs;
}

}  // namespace dhsim::fuzz
