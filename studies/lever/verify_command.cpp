#include "studies/lever/verify_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "studies/common/result_folder.h"
#include "studies/common/solution_verification.h"
#include "studies/lever/lever_results.h"
#include "studies/lever/lever_scenario.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::json readSummary(const std::filesystem::path& path) {
  std::ifstream is(path);
  if (!is) throw BadInput(path.string() + ": cannot open the file (is this a dhsim lever folder?)");
  try {
    return nlohmann::json::parse(is);
  } catch (const nlohmann::json::exception& e) {
    throw BadInput(path.string() + ": not valid JSON: " + e.what());
  }
}

}  // namespace

int runVerifyCommand(const VerifyCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const std::filesystem::path dir(o.solution_dir);
    if (o.solution_dir.empty()) throw BadInput("--solution DIR is required");
    if (!std::filesystem::is_directory(dir)) throw BadInput(dir.string() + ": not a folder");
    const nlohmann::json summary = readSummary(dir / "summary.json");
    if (summary.value("status", std::string()) != "solved") {
      throw BadInput((dir / "summary.json").string() + ": status '" +
                     summary.value("status", std::string("(none)")) +
                     "': the folder holds no solved motion");
    }
    const std::filesystem::path scenario_path = dir / "scenario.yaml";
    if (!std::filesystem::exists(scenario_path))
      throw BadInput(scenario_path.string() + ": missing (written by dhsim lever)");
    LeverScenario sc = loadLeverScenario(scenario_path.string());
    if (!summary.contains("percentile") || !summary["percentile"].is_number_integer())
      throw BadInput((dir / "summary.json").string() + ": percentile: missing or not an integer");
    if (summary.contains("intervals") && summary["intervals"].is_number_integer())
      sc.intervals = summary["intervals"].get<int>();
    LeverSetup setup = buildLever(sc, summary["percentile"].get<int>());

    engine::OcpSolution solution;
    solution.success = true;
    const std::filesystem::path sto = dir / "solution.sto";
    if (!std::filesystem::exists(sto)) throw BadInput(sto.string() + ": missing");
    solution.trajectory =
        engine::readSto(sto.string(), engine::angularColumns(setup.avatar->model()));
    for (const std::string& name : setup.problem.free_dofs) {
      for (const char* kind : {"q/", "u/", "tau/"}) {
        if (solution.trajectory.findColumn(kind + name) < 0)
          throw BadInput(sto.string() + ": no column " + kind + name);
      }
    }

    VerificationOptions options;
    if (o.open_loop) options.feedback_scale = 0.0;
    const VerificationReport report =
        verifySolution(*setup.avatar, setup.problem, solution, options);
    nlohmann::json j = verificationJson(report);
    j["mode"] = o.open_loop ? "open-loop" : "closed-loop";
    j["window_deg"] = options.open_loop_window_deg;
    j["duration_s"] = solution.trajectory.duration_s();
    const LeverPathCheck path = checkLeverPath(setup, sc, solution.trajectory);
    j["solution_max_handle_error_mm"] = 1000.0 * path.max_handle_error_m;
    j["solution_max_wheel_error_mm"] = 1000.0 * path.max_wheel_error_m;

    ResultFolder folder(dir.string(), ResultFolder::Mode::Update);
    if (o.report) writeReportOnCommit(folder, err);
    folder.writeJson(o.open_loop ? "verification_open_loop.json" : "verification.json", j);
    folder.commit();
    out << j.dump(2) << "\n";
    return 0;
  } catch (const BadInput& e) {
    err << "dhsim verify: error: " << e.what() << "\n";
    return 2;
  } catch (const ScenarioError& e) {
    err << "dhsim verify: error: " << e.what() << "\n";
    return 2;
  } catch (const engine::TrajectoryFileError& e) {
    err << "dhsim verify: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim verify: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dhsim verify: failed: " << e.what() << "\n";
    return 1;
  }
}

Subcommand addVerifyCommand(CLI::App& dhsim) {
  auto o = std::make_shared<VerifyCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "verify",
      "Replay a solution folder (dhsim lever) in the forward simulator and report the "
      "tracking error");
  command->add_option("--solution", o->solution_dir, "folder written by dhsim lever")->required();
  command->add_flag("--open-loop", o->open_loop,
                    "feedback gains zero: report how long the replay stays within 5 deg");
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runVerifyCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
