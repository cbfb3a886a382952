#include "studies/cli/command_line.h"

#include <CLI/CLI.hpp>

#include <cstdlib>

#include "studies/avatar/avatar_command.h"
#include "studies/timeline/endurance_command.h"
#include "studies/fitness_test/fitness_test_command.h"
#include "studies/gait/gait_command.h"
#include "studies/ergonomics/grasp_command.h"
#include "studies/common/input_ranges.h"
#include "studies/lever/lever_command.h"
#include "studies/march/march_command.h"
#include "studies/timeline/physiology_command.h"
#include "studies/ergonomics/posture_command.h"
#include "studies/ergonomics/reach_command.h"
#include "studies/report/report_command.h"
#include "studies/simulate/simulate_command.h"
#include "studies/sweep/sweep_command.h"
#include "studies/lever/verify_command.h"

namespace dhsim::studies {
namespace {

/// Checks a numeric flag against its documented range (studies/common/input_ranges.h).
CLI::Validator documentedRange(const std::string& name) {
  const models::FieldRange& range = commandLineRanges().of(name);
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size())
          return "'" + text + "' is not a number";
        const std::string violation = models::rangeViolation(range, value);
        const size_t range_at = violation.find("must lie in ");
        if (violation.empty() || range_at == std::string::npos) return violation;
        return text + " is outside " + violation.substr(range_at + 12);
      },
      "in [" + models::numberText(range.min) + ", " + models::numberText(range.max) + "]");
}

/// --no-report on a command that writes a result folder.
void addNoReportFlag(CLI::App* command, bool& report) {
  command->add_flag("!--no-report", report,
                    "do not write report.html, the result as a page for a browser (dhsim report "
                    "DIR writes it later)");
}

}  // namespace

struct CommandLine::Impl {
  Impl();
  std::unique_ptr<CLI::App> app_;
  AvatarCommandOptions avatar;
  SimulateCommandOptions simulate;
  PhysiologyCommandOptions physiology;
  EnduranceCommandOptions endurance;
  SweepCommandOptions sweep;
  LeverCommandOptions lever;
  GaitCommandOptions gait;
  MarchCommandOptions march;
  FitnessTestCommandOptions fitness;
  VerifyCommandOptions verify;
  PostureCommandOptions posture;
  ReachCommandOptions reach;
  GraspCommandOptions grasp;
  ReportCommandOptions report;
  bool ranges_markdown = false;
  CLI::App* avatar_cmd = nullptr;
  CLI::App* simulate_cmd = nullptr;
  CLI::App* physiology_cmd = nullptr;
  CLI::App* endurance_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
  CLI::App* lever_cmd = nullptr;
  CLI::App* gait_cmd = nullptr;
  CLI::App* march_cmd = nullptr;
  CLI::App* fitness_cmd = nullptr;
  CLI::App* verify_cmd = nullptr;
  CLI::App* posture_cmd = nullptr;
  CLI::App* reach_cmd = nullptr;
  CLI::App* grasp_cmd = nullptr;
  CLI::App* ranges_cmd = nullptr;
  CLI::App* report_cmd = nullptr;
};

CommandLine::Impl::Impl() {
  app_.reset(new CLI::App(
      "dhsim: predicts how a particular person performs a physical task and what it costs "
      "them (DH digital human, Simbody, Ipopt, CVODE)"));
  CLI::App& app = *app_;
  app.require_subcommand(1);

  avatar_cmd = app.add_subcommand(
      "avatar",
      "Build a DH avatar scaled to a person; print its DOFs, segments, mass and CoM height");
  avatar_cmd->add_option("--sex", avatar.sex, "male or female (default male)");
  avatar_cmd
      ->add_option("--percentile", avatar.percentile,
                   "reference body: 5, 50 or 95 (default 50; male ISO 3411, female ANSUR II)")
      ->check(documentedRange("avatar --percentile"));
  avatar_cmd->add_option("--stature", avatar.stature_m, "stature, m (1.0-2.3; with --mass)")
      ->check(documentedRange("avatar --stature"));
  avatar_cmd->add_option("--mass", avatar.mass_kg, "body mass, kg (20-250; with --stature)")
      ->check(documentedRange("avatar --mass"));
  avatar_cmd->add_option("--model", avatar.model_path,
                         "avatar description file (YAML; default: built-in 55-DOF model)");
  avatar_cmd->add_flag("--hands", avatar.hands,
                       "use the built-in model with 25-DOF hands (105 DOFs)");
  avatar_cmd->add_option(
      "--out", avatar.out_dir,
      "folder for avatar.yaml (scaled model), avatar.glb (neutral pose), summary.json");
  avatar_cmd->add_flag("--json", avatar.json, "print one JSON object instead of the table");
  avatar_cmd->add_option(
      "--conversion", avatar.conversion,
      "Simbody tree: merged (compound mobilizers, default) or per-dof (reference)");

  simulate_cmd = app.add_subcommand(
      "simulate",
      "Forward-simulate a scenario (avatar, equipment, contact, controller, integrator)");
  simulate_cmd
      ->add_option("--scenario", simulate.scenario,
                   "scenario YAML file, or a built-in scenario: stand (quiet standing, 5 s), drop "
                   "(a passive fall)")
      ->required();
  simulate_cmd
      ->add_option("--out", simulate.out_dir,
                   "results folder: states.sto, forces.sto, motion.glb, summary.json")
      ->required();
  simulate_cmd->add_flag("--quiet", simulate.quiet, "no progress lines on stderr");

  physiology_cmd = app.add_subcommand(
      "physiology",
      "Integrate a physiology timeline (VO2, heart rate, heat balance, hydration, fatigue)");
  physiology_cmd
      ->add_option("--scenario", physiology.scenario,
                   "physiology scenario YAML file, or the built-in hot-march (4 h walk at "
                   "1.34 m/s with 30 kg in 32 C)")
      ->required();
  physiology_cmd
      ->add_option("--out", physiology.out_dir,
                   "results folder: physiology.sto, one PNG plot per quantity, summary.json")
      ->required();
  physiology_cmd->add_flag("--quiet", physiology.quiet, "no progress lines on stderr");

  endurance_cmd = app.add_subcommand(
      "endurance",
      "Predicted endurance time, s, of an isometric hold (three-compartment fatigue model)");
  endurance_cmd
      ->add_option("--joint", endurance.joint,
                   "joint group: ankle, knee, hip, trunk, shoulder, elbow or hand")
      ->required();
  endurance_cmd
      ->add_option("--load", endurance.load, "target load, fraction of maximum strength, (0, 1]")
      ->required()
      ->check(documentedRange("endurance --load"));
  endurance_cmd->add_option(
      "--rest", endurance.rest,
      "WORK_S,REST_S: intermittent task, hold WORK_S seconds then rest REST_S seconds");
  endurance_cmd->add_flag("--json", endurance.json, "print one JSON object");

  lever_cmd = app.add_subcommand(
      "lever",
      "The lever pull in a vehicle cab: minimum-metabolic-energy motion by direct collocation, "
      "verified by forward simulation");
  lever_cmd
      ->add_option("--percentile", lever.percentile,
                   "50th-percentile male by default; 5, 50 or 95 (overrides the scenario)")
      ->check(documentedRange("lever --percentile"));
  lever_cmd->add_option("--scenario", lever.scenario,
                        "lever scenario YAML file (default: the built-in lever)");
  lever_cmd
      ->add_option("--out", lever.out_dir,
                   "results folder: solution.sto, metabolic.sto, verification.json, motion.glb, "
                   "PNG plots, scenario.yaml, summary.json")
      ->required();
  lever_cmd
      ->add_option("--intervals", lever.intervals,
                   "collocation intervals (overrides the scenario's motion.intervals)")
      ->check(documentedRange("lever --intervals"));
  lever_cmd->add_flag("--quiet", lever.quiet, "no progress lines on stderr");

  verify_cmd = app.add_subcommand(
      "verify",
      "Replay a solution folder (dhsim lever) in the forward simulator and report the "
      "tracking error");
  verify_cmd->add_option("--solution", verify.solution_dir, "folder written by dhsim lever")
      ->required();
  verify_cmd->add_flag("--open-loop", verify.open_loop,
                       "feedback gains zero: report how long the replay stays within 5 deg");

  posture_cmd = app.add_subcommand(
      "posture",
      "Predict the posture of an operator touching targets (least discomfort, displacement or "
      "effort); reached or not, residual distance, measures, joints near limits");
  posture_cmd->add_option("--scenario", posture.scenario,
                          "ergonomics scenario YAML file, or the built-in cab (seated "
                          "95th-percentile operator, left hand on the wheel, right index "
                          "fingertip on a panel button)");
  posture_cmd->add_option("--out", posture.out_dir, "results folder: summary.json, posture.glb");
  posture_cmd->add_option("--sex", posture.sex, "male or female (default male)");
  posture_cmd->add_option("--percentile", posture.percentile, "5, 50 or 95 (default 50)")
      ->check(documentedRange("posture --percentile"));
  posture_cmd->add_flag("--seated", posture.seated,
                        "seated in the built-in cab's seat (default: standing)");
  posture_cmd->add_flag("--hands", posture.hands,
                        "the 105-DOF avatar with hands (index_tip_r, thumb_tip_r, ...)");
  posture_cmd->add_option("--target", posture.targets,
                          "POINT=x,y,z: a point of the avatar and its target in ground, m "
                          "(repeatable)");
  posture_cmd->add_option("--measure", posture.measure,
                          "discomfort (default), displacement, effort or potential");
  posture_cmd->add_flag("--json", posture.json, "print one JSON object instead of the table");

  reach_cmd = app.add_subcommand(
      "reach",
      "Zone differentiation: posture, reachability and graded discomfort over a grid of targets");
  reach_cmd
      ->add_option("--scenario", reach.scenario,
                   "ergonomics scenario YAML file with a reach section, or the built-in cab-reach "
                   "(right index fingertip over a box in front of the seated operator)")
      ->required();
  reach_cmd
      ->add_option("--out", reach.out_dir,
                   "results folder: points.csv, zone.vti, one PNG per slice and measure, "
                   "summary.json")
      ->required();
  reach_cmd->add_flag("--quiet", reach.quiet, "no progress lines on stderr");

  grasp_cmd = app.add_subcommand(
      "grasp",
      "Static finger, wrist, elbow and shoulder torques of a grasp (tau = sum J^T (-F)), "
      "against strength");
  grasp_cmd
      ->add_option("--scenario", grasp.scenario,
                   "ergonomics scenario YAML file with a grasp section, or the built-in "
                   "lever-grasp (seated operator pulling a lever handle with 5 N)")
      ->required();
  grasp_cmd->add_option("--out", grasp.out_dir, "results folder: summary.json, posture.glb")
      ->required();

  gait_cmd = app.add_subcommand(
      "gait",
      "Predictive walking: a periodic gait of the avatar with foot contact, minimum metabolic "
      "cost of transport by direct collocation, verified over three strides in the forward "
      "simulator");
  gait_cmd->add_option("--scenario", gait.scenario,
                       "gait scenario YAML file, or a built-in: walk (50th-percentile male, "
                       "1.34 m/s, level, hard ground; default), loaded-walk (with a 30 kg "
                       "backpack)");
  gait_cmd->add_option("--sex", gait.sex, "male or female (with --percentile, or alone)");
  gait_cmd->add_option("--percentile", gait.percentile, "reference body: 5, 50 or 95");
  gait_cmd->add_option("--stature", gait.stature_m, "stature, m (with --mass)");
  gait_cmd->add_option("--mass", gait.mass_kg, "body mass, kg (with --stature)");
  gait_cmd->add_option("--speed", gait.speed_m_s, "average walking or running speed, m/s, (0, 6]");
  gait_cmd->add_option("--load", gait.load_kg, "carried load, kg, [0, 100]");
  gait_cmd->add_option("--grade", gait.grade_pct, "ground grade, %, [-45, 45], uphill positive");
  gait_cmd->add_option("--terrain", gait.terrain, "hard or soft");
  gait_cmd
      ->add_option("--out", gait.out_dir,
                   "results folder: solution.sto, grf.sto, metabolic.sto, motion.glb, "
                   "verification.json, plots, summary.json")
      ->required();
  gait_cmd->add_flag("--quiet", gait.quiet, "no progress lines on stderr");

  march_cmd = app.add_subcommand(
      "march",
      "A march: hours of loaded walking in which the predicted gait, the physiology and muscle "
      "fatigue act on one another (the gait re-solved as strength fades)");
  march_cmd->add_option("--scenario", march.scenario,
                        "march scenario YAML file, or a built-in: hot-march (4 h at 1.34 m/s with "
                        "30 kg in 32 C; default), road-march (19.3 km with 15.9 kg, self-paced)");
  march_cmd->add_option("--sex", march.sex, "male or female (with --percentile, or alone)");
  march_cmd->add_option("--percentile", march.percentile, "reference body: 5, 50 or 95")
      ->check(documentedRange("march --percentile"));
  march_cmd->add_option("--stature", march.stature_m, "stature, m (with --mass)")
      ->check(documentedRange("march --stature"));
  march_cmd->add_option("--mass", march.mass_kg, "body mass, kg (with --stature)")
      ->check(documentedRange("march --mass"));
  march_cmd->add_option("--cache", march.cache_dir,
                        "folder of solved gaits reused across runs (default "
                        "$XDG_CACHE_HOME/dhsim/gaits or ~/.cache/dhsim/gaits)");
  march_cmd
      ->add_option("--out", march.out_dir,
                   "results folder: march.sto, physiology.sto, gaits/, motion.glb, plots, "
                   "summary.json")
      ->required();
  march_cmd->add_flag("--quiet", march.quiet, "no progress lines on stderr");

  fitness_cmd = app.add_subcommand(
      "fitness-test",
      "A person's Army fitness test: each event a predicted motion within dynamic strength, "
      "verified in the forward simulator and scored on the published tables");
  fitness_cmd->add_option("--sex", fitness.sex, "male or female (with --percentile, or alone)");
  fitness_cmd->add_option("--percentile", fitness.percentile, "reference body: 5, 50 or 95")
      ->check(documentedRange("fitness-test --percentile"));
  fitness_cmd->add_option("--stature", fitness.stature_m, "stature, m (with --mass)")
      ->check(documentedRange("fitness-test --stature"));
  fitness_cmd->add_option("--mass", fitness.mass_kg, "body mass, kg (with --stature)")
      ->check(documentedRange("fitness-test --mass"));
  fitness_cmd->add_option("--age", fitness.age_years, "age on the test day, years (default 25)")
      ->check(documentedRange("fitness-test --age"));
  fitness_cmd
      ->add_option("--vo2max", fitness.vo2max_ml_kg_min, "maximal oxygen uptake, ml/(kg min)")
      ->check(documentedRange("fitness-test --vo2max"));
  fitness_cmd
      ->add_option("--strength-scale", fitness.strength_scale,
                   "x the built-in dynamic strength of every joint (default 1)")
      ->check(documentedRange("fitness-test --strength-scale"));
  fitness_cmd->add_option("--version", fitness.version,
                          "aft (the Army Fitness Test of June 2025; default) or acft-2020");
  fitness_cmd->add_option("--standard", fitness.standard,
                          "general (by sex and age; default) or combat (aft: the male scale)");
  fitness_cmd->add_option("--events", fitness.events,
                          "comma-separated events to run (default: every event dhsim predicts: "
                          "plank, two_mile_run)");
  fitness_cmd->add_option("--scenario", fitness.scenario,
                          "scenario file: the person, test, standard, events and weather "
                          "(studies/fitness_test/fitness_test_scenario.h); the flags override it");
  fitness_cmd->add_option("--cache", fitness.cache_dir,
                          "folder of solved gaits reused across runs (default "
                          "$XDG_CACHE_HOME/dhsim/gaits or ~/.cache/dhsim/gaits)");
  fitness_cmd
      ->add_option("--out", fitness.out_dir,
                   "results folder: one folder per event and summary.json")
      ->required();
  fitness_cmd->add_flag("--quiet", fitness.quiet, "no progress lines on stderr");

  sweep_cmd = app.add_subcommand(
      "sweep",
      "A study over the cases of a sweep file (avatars x equipment x conditions) on a pool of "
      "worker processes: sweep.csv and sweep.json, one row per case");
  sweep_cmd->add_option("--scenario", sweep.sweep_file, "sweep file (studies/sweep/sweep_file.h)")
      ->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "sweep folder: cases/, sweep.csv, sweep.json")
      ->required();
  sweep_cmd->add_option("--jobs", sweep.jobs, "cases run at once (default: the cores)")
      ->check(documentedRange("sweep --jobs"));
  sweep_cmd->add_flag("--resume", sweep.resume, "run only the cases not yet complete in --out");
  sweep_cmd->add_flag("--quiet", sweep.quiet, "no progress lines on stderr");

  report_cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html: a result or sweep folder as one page for a browser (summary, "
      "plots, a 3D viewer of the motion with the plot that follows it; works offline)");
  report_cmd->add_option("dir", report.dir, "result folder or sweep folder")->required();

  for (const auto& [command, flag] :
       std::initializer_list<std::pair<CLI::App*, bool*>>{{avatar_cmd, &avatar.report},
                                                          {simulate_cmd, &simulate.report},
                                                          {physiology_cmd, &physiology.report},
                                                          {lever_cmd, &lever.report},
                                                          {gait_cmd, &gait.report},
                                                          {march_cmd, &march.report},
                                                          {fitness_cmd, &fitness.report},
                                                          {verify_cmd, &verify.report},
                                                          {posture_cmd, &posture.report},
                                                          {reach_cmd, &reach.report},
                                                          {grasp_cmd, &grasp.report},
                                                          {sweep_cmd, &sweep.report}})
    addNoReportFlag(command, *flag);

  ranges_cmd = app.add_subcommand(
      "ranges", "Print the documented range of every number dhsim reads (files and flags)");
  ranges_cmd->add_flag("--markdown", ranges_markdown,
                       "one Markdown document (the content of docs/input-ranges.md)");
}

CommandLine::CommandLine() : impl_(std::make_unique<Impl>()) {}
CommandLine::~CommandLine() = default;

int CommandLine::parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    impl_->app_->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return impl_->app_->exit(e, out, err) == 0 ? 0 : 2;
  }
  return -1;
}

int CommandLine::run(std::ostream& out, std::ostream& err) {
  Impl& i = *impl_;
  if (*i.ranges_cmd) {
    if (i.ranges_markdown) {
      out << inputRangesMarkdown();
    } else {
      for (const models::FieldRanges* table : allInputRanges()) {
        out << table->format() << "\n";
        for (const models::FieldRange& r : table->ranges())
          out << "  " << r.field << "  [" << models::numberText(r.min) << ", "
              << models::numberText(r.max) << "] " << r.unit << "\n";
      }
    }
    return 0;
  }
  if (*i.avatar_cmd) return runAvatarCommand(i.avatar, out, err);
  if (*i.simulate_cmd) return runSimulateCommand(i.simulate, out, err);
  if (*i.physiology_cmd) return runPhysiologyCommand(i.physiology, out, err);
  if (*i.lever_cmd) return runLeverCommand(i.lever, out, err);
  if (*i.gait_cmd) return runGaitCommand(i.gait, out, err);
  if (*i.march_cmd) return runMarchCommand(i.march, out, err);
  if (*i.fitness_cmd) return runFitnessTestCommand(i.fitness, out, err);
  if (*i.verify_cmd) return runVerifyCommand(i.verify, out, err);
  if (*i.grasp_cmd) return runGraspCommand(i.grasp, out, err);
  if (*i.reach_cmd) return runReachCommand(i.reach, out, err);
  if (*i.posture_cmd) return runPostureCommand(i.posture, out, err);
  if (*i.endurance_cmd) return runEnduranceCommand(i.endurance, out, err);
  if (*i.sweep_cmd) return runSweepCommand(i.sweep, out, err);
  if (*i.report_cmd) return runReportCommand(i.report, out, err);
  return 2;
}

}  // namespace dhsim::studies
