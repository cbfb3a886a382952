#include "studies/lever/lever_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/optimal_control/collocation.h"
#include "engine/simulation/gltf_export.h"
#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "studies/common/result_folder.h"
#include "studies/common/solution_verification.h"
#include "studies/common/solve_record.h"
#include "studies/common/time_series_plot.h"
#include "studies/lever/lever_results.h"
#include "studies/lever/lever_scenario.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

/// Largest IK miss that still counts as reaching a target, m.
constexpr double kReachSlack_m = 0.02;

std::vector<double> columnOf(const engine::Trajectory& t, const std::string& name, double scale) {
  const int c = t.findColumn(name);
  std::vector<double> out;
  for (int i = 0; i < t.numRows(); ++i) out.push_back(scale * t.value(i, c));
  return out;
}

void writePlots(ResultFolder& folder, const engine::Trajectory& t,
                const std::vector<std::string>& free_dofs) {
  std::vector<std::string> torso, arm;
  for (const std::string& dof : free_dofs) {
    if (dof.rfind("spine", 0) == 0) torso.push_back(dof);
    if (dof.size() > 2 && dof.substr(dof.size() - 2) == "_r") arm.push_back(dof);
  }
  struct Plot {
    std::string file, title, y_label, kind;
    const std::vector<std::string>* dofs;
    double scale;
  };
  const std::vector<Plot> plots = {
      {"torso_angles.png", "Torso joint angles", "angle (deg)", "q/", &torso, kRadToDeg},
      {"torso_torques.png", "Torso joint torques", "torque (N m)", "tau/", &torso, 1.0},
      {"right_arm_angles.png", "Right arm joint angles", "angle (deg)", "q/", &arm, kRadToDeg},
      {"right_arm_torques.png", "Right arm joint torques", "torque (N m)", "tau/", &arm, 1.0},
  };
  for (const Plot& p : plots) {
    if (p.dofs->empty()) continue;
    std::vector<std::vector<double>> ys;
    for (const std::string& dof : *p.dofs) ys.push_back(columnOf(t, p.kind + dof, p.scale));
    plotTimeSeries(folder.path(p.file), p.title, "time (s)", p.y_label, t.time_s(), ys, *p.dofs);
  }
}

/// The scenario (a file or the built-in) with the command line's --intervals, checked and named
/// by its flag.
LeverScenario scenarioOf(const LeverCommandOptions& o) {
  LeverScenario sc = loadLeverScenario(o.scenario);
  if (o.intervals) {
    if (*o.intervals < 1)
      throw std::invalid_argument("--intervals " + std::to_string(*o.intervals) +
                                  ": must be at least 1");
    sc.intervals = *o.intervals;
  }
  return sc;
}

/// The reference body: --percentile, or the scenario's; 5, 50 or 95.
int percentileOf(const LeverCommandOptions& o, const LeverScenario& sc) {
  const int percentile = o.percentile.value_or(sc.percentile);
  if (percentile != 5 && percentile != 50 && percentile != 95)
    throw std::invalid_argument("--percentile " + std::to_string(percentile) +
                                ": expected 5, 50 or 95");
  return percentile;
}

/// The run's inputs in summary.json: the scenario's name, the body, the mesh and the free DOFs.
void describeRun(nlohmann::json& summary, const LeverScenario& sc, const LeverSetup& setup,
                 int percentile) {
  summary["scenario"] = sc.name;
  summary["percentile"] = percentile;
  summary["intervals"] = sc.intervals;
  summary["transcription"] = sc.transcription;
  summary["free_dofs"] = setup.problem.free_dofs.size();
}

/// Seals a run that ended without a solution: `summary` with `status` (unreachable, failed) and
/// `message` as summary.json, printed on `out`; the status and message on `err`. Returns the exit
/// code 1.
int sealUnsolvedRun(ResultFolder& folder, const nlohmann::json& summary, const std::string& status,
                    const std::string& message, std::ostream& out, std::ostream& err) {
  nlohmann::json j = nlohmann::json::object();
  j.update(summary);
  j["status"] = status;
  j["message"] = message;
  folder.writeJson("summary.json", j);
  folder.commit();
  err << "dhsim lever: " << status << ": " << message << "\n";
  out << j.dump(2) << "\n";
  return 1;
}

/// Why a hand cannot reach its target at the start or the end of the pull (its IK posture within
/// the joint limits misses the target by more than kReachSlack_m beyond the target's tolerance);
/// none when both hands reach both.
std::optional<std::string> unreachableTarget(const LeverSetup& setup, const LeverScenario& sc) {
  for (const auto& [miss, point, when] :
       {std::tuple{setup.start_miss_m, setup.start_miss_point, 0.0},
        std::tuple{setup.end_miss_m, setup.end_miss_point, sc.duration_s}}) {
    const double slack =
        kReachSlack_m + (point == sc.handle_point ? sc.path_tolerance_m : sc.wheel_tolerance_m);
    if (miss > slack) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "point '%s' cannot reach its target at t = %.3g s: the closest posture "
                    "within the joint limits misses it by %.3f m",
                    point.c_str(), when, miss);
      return std::string(text);
    }
  }
  return std::nullopt;
}

/// Solves the pull by direct collocation from the setup's guess, with the size of the problem and
/// Ipopt's iterations as progress lines on `err` unless --quiet.
engine::OcpSolution solvePull(const LeverCommandOptions& o, const LeverScenario& sc,
                              LeverSetup& setup, int percentile, std::ostream& err) {
  engine::CollocationOptions options = leverSolverOptions(sc);
  if (!o.quiet) {
    err << "dhsim lever: " << setup.problem.free_dofs.size() << " free DOFs, " << sc.intervals
        << " " << sc.transcription << " intervals, percentile " << percentile << "\n";
    options.ipopt.progress = [&err](int iteration, double objective, double infeasibility) {
      char line[128];
      std::snprintf(line, sizeof line,
                    "lever: iteration %4d  objective %12.6g  infeasibility %9.3e\n", iteration,
                    objective, infeasibility);
      err << line << std::flush;
      return true;
    };
  }
  applyLeverGuess(setup);
  return engine::solveCollocation(*setup.avatar, setup.problem, options);
}

/// What a solved pull is checked and reported by besides its own trajectory.
struct PullMeasures {
  LeverPathCheck path;           ///< the hands against their targets
  engine::Trajectory metabolic;  ///< the metabolic rate along the motion, W
  VerificationReport report;     ///< the motion replayed in Simbody's forward simulator
};

/// The solved pull's hand path, metabolic rate and verification, their headline numbers added to
/// `summary`.
PullMeasures measurePull(const LeverSetup& setup, const LeverScenario& sc,
                         const engine::OcpSolution& solution, nlohmann::json& summary) {
  PullMeasures m{checkLeverPath(setup, sc, solution.trajectory),
                 metabolicRate(*setup.avatar, setup.problem, solution.trajectory),
                 verifySolution(*setup.avatar, setup.problem, solution, VerificationOptions{})};
  // The goal's own value (smoothed, the transcription's quadrature) when it is the goal; the
  // trapezoid of the exact rate otherwise.
  const double trapezoid_J = integrateTrapezoid(m.metabolic, "metabolic/total_W");
  summary["metabolic_energy_J"] = sc.metabolic_weight > 0.0 && solution.goals.count("metabolic")
                                      ? solution.goals.at("metabolic") / sc.metabolic_weight
                                      : trapezoid_J;
  summary["metabolic_energy_trapezoid_J"] = trapezoid_J;
  summary["basal_rate_W"] = setup.problem.basal_rate_W;
  summary["goals"] = solution.goals;
  summary["peak_torque_Nm"] = peakTorques(solution.trajectory, setup.problem.free_dofs);
  summary["path"] = {{"max_handle_error_mm", 1000.0 * m.path.max_handle_error_m},
                     {"max_wheel_error_mm", 1000.0 * m.path.max_wheel_error_m},
                     {"tolerance_mm", 1000.0 * sc.path_tolerance_m}};
  summary["verification"] = verificationJson(m.report);
  return m;
}

/// Writes a solved pull into `folder` and commits it: solution.sto, metabolic.sto, hand_path.sto,
/// verification.json, motion.glb, the plots, timing.json and `summary` (with its measures) as
/// summary.json; prints the summary and the timing on `out`.
void writeSolvedPull(ResultFolder& folder, const LeverSetup& setup, const LeverScenario& sc,
                     const engine::OcpSolution& solution, int percentile, nlohmann::json& summary,
                     std::ostream& out) {
  const nlohmann::json timing = {{"solve_time_s", solution.wall_s}};
  const PullMeasures m = measurePull(setup, sc, solution, summary);
  const auto angular = engine::angularColumns(setup.avatar->model());
  engine::writeSto(solution.trajectory, folder.path("solution.sto"), angular, "lever solution",
                   {{"percentile", std::to_string(percentile)}});
  engine::writeSto(m.metabolic, folder.path("metabolic.sto"), angular, "lever metabolic rate");
  engine::writeSto(m.path.hand_path, folder.path("hand_path.sto"), {}, "lever hand path");
  folder.writeJson("verification.json", verificationJson(m.report));
  engine::exportMotionGlb(*setup.avatar, fullMotion(setup, solution.trajectory),
                          folder.path("motion.glb"));
  writePlots(folder, solution.trajectory, setup.problem.free_dofs);
  folder.commitWithSummary(summary, timing);
  nlohmann::json printed = summary;
  printed.update(timing);
  out << printed.dump(2) << "\n";
}

}  // namespace

int runLeverCommand(const LeverCommandOptions& o, std::ostream& out, std::ostream& err) {
  LeverScenario sc;
  std::optional<LeverSetup> setup;
  int percentile = 50;
  try {
    if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
    sc = scenarioOf(o);
    percentile = percentileOf(o, sc);
    setup.emplace(buildLever(sc, percentile));
  } catch (const ScenarioError& e) {
    err << "dhsim lever: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim lever: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim lever: error: " << e.what() << "\n";
    return 2;
  }

  std::optional<ResultFolder> result_folder;
  if (const int code =
          openReportedResultFolder(result_folder, o.out_dir, "dhsim lever", o.report, err))
    return code;
  ResultFolder& folder = *result_folder;
  nlohmann::json summary;
  try {
    folder.copyFile(sc.source, "scenario.yaml");
    describeRun(summary, sc, *setup, percentile);
    // A target no posture reaches: say so without a long, hopeless solve.
    if (const std::optional<std::string> unreachable = unreachableTarget(*setup, sc))
      return sealUnsolvedRun(folder, summary, "unreachable", *unreachable, out, err);
    const engine::OcpSolution solution = solvePull(o, sc, *setup, percentile, err);
    recordIpoptSolve(summary, solution);
    if (!solution.success)
      return sealUnsolvedRun(folder, summary, solveStatus(solution), solution.message, out, err);
    summary["status"] = "solved";
    writeSolvedPull(folder, *setup, sc, solution, percentile, summary, out);
    return 0;
  } catch (const std::exception& e) {
    return sealFailedRun(folder, summary, e.what(), "dhsim lever", err);
  }
}

const models::FieldRanges& leverFlagRanges() {
  static const models::FieldRanges ranges(
      "dhsim lever flags", {
                               {"lever --percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
                               {"lever --intervals", "1", 1, 500, "collocation intervals"},
                           });
  return ranges;
}

Subcommand addLeverCommand(CLI::App& dhsim) {
  auto o = std::make_shared<LeverCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "lever",
      "The lever pull in a vehicle cab: minimum-metabolic-energy motion by direct collocation, "
      "verified by forward simulation");
  command
      ->add_option("--percentile", o->percentile,
                   "50th-percentile male by default; 5, 50 or 95 (overrides the scenario)")
      ->check(documentedRange(leverFlagRanges(), "lever --percentile"));
  command->add_option("--scenario", o->scenario,
                      "lever scenario YAML file (default: the built-in lever)");
  command
      ->add_option("--out", o->out_dir,
                   "results folder: solution.sto, metabolic.sto, verification.json, motion.glb, "
                   "PNG plots, scenario.yaml, summary.json")
      ->required();
  command
      ->add_option("--intervals", o->intervals,
                   "collocation intervals (overrides the scenario's motion.intervals)")
      ->check(documentedRange(leverFlagRanges(), "lever --intervals"));
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runLeverCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
