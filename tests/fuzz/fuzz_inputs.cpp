#include "tests/fuzz/fuzz_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/trajectory_io.h"
#include "models/avatar_description.h"
#include "physiology/scenario_reader.h"
#include "studies/command_line.h"
#include "studies/ergonomics_scenario.h"
#include "studies/lever_scenario.h"
#include "studies/simulation_scenario.h"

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

}  // namespace

void avatarFile(const uint8_t* data, size_t size) {
  try {
    models::loadAvatarDescription(asFile(data, size, "avatar.yaml"));
  } catch (const models::AvatarFileError&) {
  }
}

void simulationScenario(const uint8_t* data, size_t size) {
  try {
    studies::loadScenario(asFile(data, size, "simulate.yaml"));
  } catch (const studies::ScenarioError&) {
  }
}

void leverScenario(const uint8_t* data, size_t size) {
  try {
    studies::loadLeverScenario(asFile(data, size, "lever.yaml"));
  } catch (const studies::ScenarioError&) {
  }
}

void ergonomicsScenario(const uint8_t* data, size_t size) {
  try {
    studies::loadErgonomicsScenario(asFile(data, size, "ergonomics.yaml"));
  } catch (const studies::ScenarioError&) {
  }
}

void physiologyScenario(const uint8_t* data, size_t size) {
  try {
    physiology::loadScenario(asFile(data, size, "physiology.yaml"));
  } catch (const std::invalid_argument&) {
  }
}

void stoFile(const uint8_t* data, size_t size) {
  try {
    engine::readSto(asFile(data, size, "motion.sto"), [](const std::string& column) {
      return column.rfind("q/", 0) == 0 || column.rfind("u/", 0) == 0;
    });
  } catch (const engine::TrajectoryFileError&) {
  }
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
      {"ergonomics_scenario", ergonomicsScenario},
      {"physiology_scenario", physiologyScenario},
      {"sto_file", stoFile},
      {"command_line", commandLine},
  };
  return inputs;
}

}  // namespace dhsim::fuzz
