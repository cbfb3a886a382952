#include "studies/gait/gait_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/reproducible_linear_algebra.h"
#include "engine/simulation/gltf_export.h"
#include "engine/simulation/trajectory_io.h"
#include "models/avatar_description.h"
#include "studies/common/body_flags.h"
#include "studies/common/motion_measures.h"
#include "studies/common/result_folder.h"
#include "studies/common/scenario_fields.h"
#include "studies/common/solve_record.h"
#include "studies/gait/gait_analysis.h"
#include "studies/gait/gait_plots.h"
#include "studies/gait/gait_problem.h"
#include "studies/gait/gait_scenario.h"
#include "studies/gait/gait_verification.h"
#include "studies/report/result_report.h"

namespace dhsim::studies {
namespace {

/// The scenario with the command line's overrides, each checked and named by its flag.
GaitScenario scenarioOf(const GaitCommandOptions& o) {
  GaitScenario sc = loadGaitScenario(o.scenario);
  const models::FieldRanges& ranges = gaitScenarioRanges();
  auto flag = [&](const char* name, const char* field, double value) {
    const std::string violation = ranges.violation(field, value);
    if (!violation.empty()) throw std::invalid_argument(std::string(name) + " " + violation);
    if (std::string(field) == "speed" && !(value > 0.0))
      throw std::invalid_argument(std::string(name) + " " + ScenarioReader::format(value) +
                                  ": must be positive");
    return value;
  };
  if (o.speed_m_s) sc.speed_m_s = flag("--speed", "speed", *o.speed_m_s);
  if (o.load_kg) sc.load_kg = flag("--load", "load.mass", *o.load_kg);
  if (o.grade_pct) sc.grade_pct = flag("--grade", "grade", *o.grade_pct);
  if (o.terrain) {
    sc.contact = terrainContact(*o.terrain);  // throws std::invalid_argument naming it
    sc.terrain = *o.terrain;
  }
  if (o.body.any()) {
    sc.avatar.body =
        bodyFromFlags(sc.avatar.body.value_or(models::presetBody(models::Sex::Male, 50)), o.body);
  }
  checkGaitScenario(sc, "");
  return sc;
}

/// The run's inputs in summary.json: the scenario and its overrides, the body, the model and the
/// mesh.
void describeRun(nlohmann::json& summary, const GaitSetup& setup) {
  const GaitScenario& sc = setup.scenario;
  summary["scenario"] = sc.name;
  summary["speed_m_s"] = sc.speed_m_s;
  summary["load_kg"] = sc.load_kg;
  summary["load_placement"] = sc.load_placement;
  summary["grade_pct"] = sc.grade_pct;
  summary["terrain"] = sc.terrain;
  summary["model"] = sc.model;
  summary["body_mass_kg"] = setup.body_mass_kg;
  summary["stature_m"] = setup.avatar->model().body().stature_m;
  summary["free_dofs"] = setup.problem.free_dofs.size();
  summary["intervals"] = sc.intervals;
  summary["half_stride"] = sc.half_stride;
  summary["residual_actuators"] = sc.residual_actuators;
}

/// Solves the gait (after the simpler gait of its guess, when it has one), with the problem's
/// size, each stage and Ipopt's iterations as progress lines on `err` unless `quiet`.
GaitSolve solveWithProgress(GaitSetup& setup, bool quiet, std::ostream& err) {
  const GaitScenario& sc = setup.scenario;
  engine::CollocationOptions options = gaitSolverOptions(sc);
  if (!quiet) {
    err << "dhsim gait: " << setup.problem.free_dofs.size() << " free DOFs, " << sc.intervals
        << " Hermite-Simpson intervals over " << (sc.half_stride ? "half a" : "a whole")
        << " stride, " << sc.speed_m_s << " m/s, " << sc.load_kg << " kg load, grade "
        << sc.grade_pct << "%, terrain " << sc.terrain << "\n";
    options.ipopt.progress = [&err](int iteration, double objective, double infeasibility) {
      char line[128];
      std::snprintf(line, sizeof line,
                    "gait: iteration %4d  objective %12.6g  infeasibility %9.3e\n", iteration,
                    objective, infeasibility);
      err << line << std::flush;
      return true;
    };
  }
  return solveGait(setup, options, [&](const std::string& stage) {
    if (quiet) return;
    if (stage == "sagittal guess")
      err << "dhsim gait: the sagittal model first, for the initial guess\n";
    else if (stage == "arms-held guess")
      err << "dhsim gait: the gait with the arms held first, for the initial guess\n";
    else
      err << "dhsim gait: the gait\n";
  });
}

/// How the guess was made and Ipopt's account of the solve in summary.json; the solves' wall-clock
/// times in timing.json.
void recordSolve(nlohmann::json& summary, nlohmann::json& timing, const GaitSolve& solve) {
  const engine::OcpSolution& solution = solve.solution;
  summary["guess"] = solve.guess;
  if (solve.guess_iterations > 0) {
    summary["guess_solve"] = {{"ipopt_status", solve.guess_status},
                              {"iterations", solve.guess_iterations}};
    timing["guess_solve_time_s"] = solve.guess_s;
  }
  timing["solve_time_s"] = solution.wall_s;
  summary["blas_kernels"] = engine::blasKernels();
  recordIpoptSolve(summary, solution);
  summary["goals"] = solution.goals;
}

/// The whole stride replayed over the scenario's strides in the forward simulator, with the
/// replay's time as progress lines on `err` (each quarter stride) unless `quiet`.
GaitVerification replayStrides(const GaitSetup& setup, const engine::Trajectory& stride, bool quiet,
                               std::ostream& err) {
  const GaitScenario& sc = setup.scenario;
  if (!quiet) err << "dhsim gait: replaying three strides in the forward simulator\n";
  GaitVerificationOptions replay;
  replay.strides = sc.verification_strides;
  replay.feedback_frequency_hz = sc.verification_frequency_hz;
  replay.feedback_damping_ratio = sc.verification_damping_ratio;
  double reported_s = 0.0;
  if (!quiet) {
    replay.progress = [&](double t) {
      if (t < reported_s + 0.25 * stride.duration_s()) return;
      reported_s = t;
      char line[96];
      std::snprintf(line, sizeof line, "gait replay: t = %.3f s of %.3f s\n", t,
                    replay.strides * stride.duration_s());
      err << line << std::flush;
    };
  }
  return verifyGait(setup, stride, replay);
}

/// Writes a solved gait into `folder` and commits it: the whole stride as solution.sto, its
/// ground reactions (grf.sto) and metabolic rate (metabolic.sto), its measures and verification
/// in `summary` (summary.json) and verification.json, motion.glb over the replayed strides and the
/// plots.
void writeSolvedGait(ResultFolder& folder, const GaitSetup& setup,
                     const engine::OcpSolution& solution, bool quiet, nlohmann::json& summary,
                     const nlohmann::json& timing, std::ostream& err) {
  const GaitScenario& sc = setup.scenario;
  const engine::Trajectory stride = wholeStride(setup, solution.trajectory);
  const engine::Trajectory reactions = groundReactions(setup, stride);
  const GaitMeasures measures = measureGait(setup, stride, reactions);
  summary.update(gaitMeasuresJson(measures));
  const auto angular = engine::angularColumns(setup.avatar->model());
  engine::writeSto(stride, folder.path("solution.sto"), angular, "gait solution",
                   {{"speed_m_s", std::to_string(sc.speed_m_s)}});
  engine::writeSto(reactions, folder.path("grf.sto"), angular, "gait ground reactions");
  engine::writeSto(metabolicRate(*setup.avatar, setup.problem, stride),
                   folder.path("metabolic.sto"), angular, "gait metabolic rate");
  const GaitVerification verification = replayStrides(setup, stride, quiet, err);
  summary["verification"] = gaitVerificationJson(verification);

  folder.writeJson("verification.json", gaitVerificationJson(verification));
  engine::exportMotionGlb(*setup.avatar,
                          fullPostures(setup, repeatedStrides(stride, sc.verification_strides)),
                          folder.path("motion.glb"));
  writeGaitPlots(folder, "", setup, stride, reactions);
  folder.commitWithSummary(summary, timing);
}

}  // namespace

int runGaitCommand(const GaitCommandOptions& o, std::ostream& out, std::ostream& err) {
  std::optional<GaitSetup> setup;
  try {
    if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
    setup.emplace(buildGait(scenarioOf(o)));
  } catch (const ScenarioError& e) {
    err << "dhsim gait: error: " << e.what() << "\n";
    return 2;
  } catch (const models::AvatarFileError& e) {
    err << "dhsim gait: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim gait: error: " << e.what() << "\n";
    return 2;
  }
  const GaitScenario& sc = setup->scenario;

  std::optional<ResultFolder> result_folder;
  if (const int code =
          openReportedResultFolder(result_folder, o.out_dir, "dhsim gait", o.report, err))
    return code;
  ResultFolder& folder = *result_folder;
  nlohmann::json summary, timing;
  try {
    folder.copyFile(sc.source, "scenario.yaml");
    describeRun(summary, *setup);
    const GaitSolve solve = solveWithProgress(*setup, o.quiet, err);
    const engine::OcpSolution& solution = solve.solution;
    recordSolve(summary, timing, solve);
    if (!solution.success) {
      summary["status"] = solveStatus(solution);
      summary["message"] = solution.message;
      folder.commitFailure(summary);
      err << "dhsim gait: failed: " << solution.message << "\n";
      out << summary.dump(2) << "\n";
      return 1;
    }
    summary["status"] = "solved";
    writeSolvedGait(folder, *setup, solution, o.quiet, summary, timing, err);
    out << summary.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    return sealFailedRun(folder, summary, e.what(), "dhsim gait", err);
  }
}

const models::FieldRanges& gaitFlagRanges() {
  static const models::FieldRanges ranges("dhsim gait flags", withBodyFlagRanges("gait"));
  return ranges;
}

Subcommand addGaitCommand(CLI::App& dhsim) {
  auto o = std::make_shared<GaitCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "gait",
      "Predictive walking: a periodic gait of the avatar with foot contact, minimum metabolic "
      "cost of transport by direct collocation, verified over three strides in the forward "
      "simulator");
  command->add_option("--scenario", o->scenario,
                      "gait scenario YAML file, or a built-in: walk (50th-percentile male, "
                      "1.34 m/s, level, hard ground; default), loaded-walk (with a 30 kg "
                      "backpack)");
  addBodyFlags(command, o->body, gaitFlagRanges());
  command->add_option("--speed", o->speed_m_s, "average walking or running speed, m/s, (0, 6]");
  command->add_option("--load", o->load_kg, "carried load, kg, [0, 100]");
  command->add_option("--grade", o->grade_pct, "ground grade, %, [-45, 45], uphill positive");
  command->add_option("--terrain", o->terrain, "hard or soft");
  command
      ->add_option("--out", o->out_dir,
                   "results folder: solution.sto, grf.sto, metabolic.sto, motion.glb, "
                   "verification.json, plots, summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runGaitCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
