#include "studies/fitness_test/fitness_test_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/optimal_control/ipopt_solver.h"
#include "engine/simulation/gltf_export.h"
#include "engine/simulation/trajectory_io.h"
#include "physiology/metabolic_equations.h"
#include "physiology/race_pace.h"
#include "studies/common/body_flags.h"
#include "studies/common/motion_measures.h"
#include "studies/common/result_folder.h"
#include "studies/common/stick_figure_plot.h"
#include "studies/common/time_series_plot.h"
#include "studies/fitness_test/fitness_scoring.h"
#include "studies/fitness_test/fitness_test_scenario.h"
#include "studies/fitness_test/plank_event.h"
#include "studies/fitness_test/two_mile_run_event.h"
#include "studies/gait/gait_analysis.h"
#include "studies/gait/gait_plots.h"
#include "studies/report/result_report.h"
#include "studies/timeline/physiology_results.h"

namespace dhsim::studies {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

double checkedFlag(const char* flag, double value) {
  const std::string violation = fitnessTestFlagRanges().violation(flag, value);
  if (!violation.empty()) throw std::invalid_argument(std::string(flag) + " " + violation);
  return value;
}

/// The scenario (or the defaults) with the command line's flags over it, each range-checked.
FitnessTestScenario scenarioOf(const FitnessTestCommandOptions& o) {
  FitnessTestScenario sc;
  if (o.scenario) sc = loadFitnessTestScenario(*o.scenario);
  FitnessPerson& person = sc.person;
  person.body = bodyFromFlags(person.body, o.body);
  if (o.age_years) person.age_years = checkedFlag("fitness-test --age", *o.age_years);
  if (o.vo2max_ml_kg_min)
    person.vo2max_ml_kg_min = checkedFlag("fitness-test --vo2max", *o.vo2max_ml_kg_min);
  if (o.strength_scale)
    person.strength_scale = checkedFlag("fitness-test --strength-scale", *o.strength_scale);
  if (o.version) sc.version = *o.version;
  if (o.standard) sc.standard = *o.standard;
  if (o.events) {
    std::vector<std::string> events;
    std::stringstream list(*o.events);
    for (std::string event; std::getline(list, event, ',');) events.push_back(event);
    sc.events = events;
  }
  return sc;
}

std::string predictedList() {
  std::string names;
  for (const std::string& e : predictedFitnessEvents()) names += (names.empty() ? "" : ", ") + e;
  return names;
}

/// The events asked for (`field` names them in messages), checked; every predicted event of the
/// test when none are asked for.
std::vector<std::string> eventsOf(const std::optional<std::vector<std::string>>& events,
                                  const std::string& field, const ScoringTable& table) {
  const std::vector<std::string> of_test = testEvents(table);
  std::vector<std::string> asked;
  if (events) {
    for (const std::string& event : *events) {
      if (std::find(of_test.begin(), of_test.end(), event) == of_test.end()) {
        std::string names;
        for (const std::string& e : of_test) names += (names.empty() ? "" : ", ") + e;
        throw std::invalid_argument(field + " " + event + ": not an event of the " + table.test +
                                    " (" + names + ")");
      }
      const auto& predicted = predictedFitnessEvents();
      if (std::find(predicted.begin(), predicted.end(), event) == predicted.end())
        throw std::invalid_argument(
            field + " " + event +
            ": dhsim does not predict this event yet (it predicts: " + predictedList() + ")");
      if (std::find(asked.begin(), asked.end(), event) != asked.end())
        throw std::invalid_argument(field + " " + event + ": named twice");
      asked.push_back(event);
    }
    if (asked.empty()) throw std::invalid_argument(field + ": empty list");
  } else {
    for (const std::string& e : predictedFitnessEvents()) {
      if (std::find(of_test.begin(), of_test.end(), e) != of_test.end()) asked.push_back(e);
    }
  }
  return asked;
}

std::string clockText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return text;
}

struct EventOutcome {
  double raw = 0.0;
  std::string limiting_factor;
  bool verified = false;
  nlohmann::json summary;
};

/// VO2 against speed: the predicted gaits' cost, Daniels' and ACSM's running equations and the
/// uptake a race at each speed sustains.
void plotRunningEconomy(const std::string& path, const TwoMileRunPrediction& run,
                        double distance_m) {
  std::map<double, double> predicted;  // speed -> VO2
  for (const RunningGait& g : run.gaits) predicted[g.gait.scenario.speed_m_s] = g.vo2_ml_kg_min;
  const double v_lo = std::max(0.5, predicted.begin()->first - 0.5),
               v_hi = predicted.rbegin()->first + 0.5;
  std::set<double> grid;
  for (int i = 0; i <= 40; ++i) grid.insert(v_lo + (v_hi - v_lo) * i / 40.0);
  for (const auto& [v, vo2] : predicted) grid.insert(v);
  std::vector<double> speed(grid.begin(), grid.end());
  std::vector<std::vector<double>> vo2(4);
  for (double v : speed) {
    // The predicted gaits' cost, linear between neighbouring candidates; not drawn outside them.
    double cost = NAN;
    const auto above = predicted.lower_bound(v);
    if (above != predicted.end() && std::abs(above->first - v) < 1e-9) {
      cost = above->second;
    } else if (above != predicted.end() && above != predicted.begin()) {
      const auto below = std::prev(above);
      cost = below->second +
             (above->second - below->second) * (v - below->first) / (above->first - below->first);
    }
    vo2[0].push_back(cost);
    vo2[1].push_back(physiology::danielsRunningVo2_ml_kg_min(v));
    vo2[2].push_back(physiology::acsmRunningVo2_ml_kg_min(60.0 * v, 0.0));
    vo2[3].push_back(physiology::sustainableVo2maxFraction(distance_m / v) * run.vo2max_ml_kg_min);
  }
  plotTimeSeries(path, "Running economy and the sustainable uptake", "speed (m/s)",
                 "VO2 (mL/(kg min))", speed, vo2,
                 {"predicted gaits", "Daniels & Gilbert", "ACSM", "sustainable"});
}

/// The plank: its folder's files and its outcome. Throws std::runtime_error when the posture
/// cannot be solved.
EventOutcome runPlank(const FitnessPerson& person, ResultFolder& folder, bool quiet,
                      std::ostream& err) {
  if (!quiet) err << "fitness-test: plank: predicting the forearm plank\n" << std::flush;
  const PlankPrediction plank = predictPlank(person);
  if (!plank.solution.success)
    throw std::runtime_error("plank: the posture was not solved: " + plank.solution.message);
  const models::AvatarModel& m = plank.avatar->model();
  const auto angular = engine::angularColumns(m);
  engine::writeSto(plank.solution.trajectory, folder.path("plank/solution.sto"), angular,
                   "plank solution");
  engine::exportMotionGlb(*plank.avatar,
                          wholeBodyMotion(m, plank.posture, plank.solution.trajectory),
                          folder.path("plank/motion.glb"));
  plotSagittalStickFigures(folder.path("plank/posture.png"), "The predicted plank (right side red)",
                           m, {plank.posture});

  EventOutcome out;
  out.raw = plank.hold_s;
  out.limiting_factor = physiology::toString(plank.limiting_group);
  // Verified: Simbody holds the posture over the replayed stretch within 2 deg at every joint.
  constexpr double kHeldWithin_deg = 2.0;
  out.verified = plank.verification.end_reason == "duration" &&
                 plank.verification.max_joint_error_deg <= kHeldWithin_deg;
  nlohmann::json verification = {
      {"replayed_s", plank.problem.duration_s},
      {"end_reason", plank.verification.end_reason},
      {"max_joint_error_deg", plank.verification.max_joint_error_deg},
      {"rms_joint_error_deg", plank.verification.rms_joint_error_deg_all},
      {"within_strength", plank.verification.within_strength},
      {"verified", out.verified},
      {"criterion", "the replay ends at its duration with every joint within 2 deg"}};
  folder.writeJson("plank/verification.json", verification);
  nlohmann::json loads = nlohmann::json::object();
  for (const auto& [group, load] : plank.loads) {
    nlohmann::json g = {{"fraction", load.fraction}, {"dof", load.dof}};
    const auto t = plank.group_hold_s.find(group);
    if (t != plank.group_hold_s.end()) g["hold_s"] = t->second;
    loads[physiology::toString(group)] = g;
  }
  nlohmann::json posture = nlohmann::json::object();
  for (const std::string& dof : plank.problem.free_dofs) {
    const int k = m.dofIndex(dof);
    const bool revolute = m.dof(k).type == models::JointType::Revolute;
    posture[dof + (revolute ? "_deg" : "_m")] = plank.posture[k] * (revolute ? kRadToDeg : 1.0);
  }
  out.summary = {{"status", "solved"},
                 {"ipopt_status", plank.solution.status},
                 {"iterations", plank.solution.iterations},
                 {"starts", plank.starts},
                 {"starts_solved", plank.starts_solved},
                 {"hold_s", plank.hold_s},
                 {"limiting_group", out.limiting_factor},
                 {"group_loads", loads},
                 {"forearm_force_N", plank.forearm_force_N},
                 {"feet_force_N", plank.feet_force_N},
                 {"body_weight_N", plank.avatar->bodyWeight_N()},
                 {"posture", posture},
                 {"verification", verification}};
  folder.writeJson("plank/summary.json", out.summary);
  if (!quiet)
    err << "fitness-test: plank: held " << clockText(plank.hold_s) << " (limited by the "
        << out.limiting_factor << "), replay within " << plank.verification.max_joint_error_deg
        << " deg\n"
        << std::flush;
  return out;
}

/// Per joint group of a gait: the mean and peak load (fractions of the fresh dynamic strength) and
/// the rest fraction that drive its fatigue.
nlohmann::json groupLoadsJson(const MarchGait& gait) {
  nlohmann::json loads = nlohmann::json::object();
  for (int k = 0; k < physiology::kNumJointGroups; ++k) {
    if (gait.peak_load[k] <= 0.0) continue;
    loads[physiology::toString(physiology::kAllJointGroups[k])] = {
        {"mean", gait.mean_load[k]},
        {"peak", gait.peak_load[k]},
        {"rest_fraction", gait.rest_fraction[k]}};
  }
  return loads;
}

/// Whether the gait at the pace is still feasible with the strength fatigue leaves at the finish.
nlohmann::json fatigueCheckJson(const TwoMileRunPrediction& run, const TwoMileRunOptions& options) {
  if (!options.check_fatigue) return {{"checked", false}, {"reason", "run.check_fatigue: false"}};
  if (run.fatigued_gait_status.empty())
    return {{"checked", true},
            {"needed", false},
            {"reason", "no joint group lost more than 5 % of its capacity"}};
  nlohmann::json strength = nlohmann::json::object();
  for (int k = 0; k < physiology::kNumJointGroups; ++k)
    strength[physiology::toString(physiology::kAllJointGroups[k])] = run.fatigued_capacity[k];
  nlohmann::json j = {
      {"checked", true},
      {"needed", true},
      {"gait_speed_m_s", run.fatigued_gait_speed_m_s},
      {"strength_fraction", strength},
      {"ipopt_status", run.fatigued_gait_status},
          {"feasible", run.fatigued_gait_feasible ? nlohmann::json(true)
                       : engine::isInfeasibleStatus(run.fatigued_gait_status)
                           ? nlohmann::json(false)
                           : nlohmann::json(nullptr)},
      {"limits_pace", options.fatigue_limits_pace}};
  if (!run.fatigued_binding.empty()) j["binding_constraint"] = run.fatigued_binding;
  return j;
}

/// Strides of the run's motion.glb.
constexpr int kAnimatedStrides = 3;

/// The 2-mile run: its folder's files and its outcome. Throws std::runtime_error when no pace
/// could be predicted.
EventOutcome runTwoMileRun(const FitnessTestScenario& sc, const std::string& cache_dir,
                           ResultFolder& folder, bool quiet, std::ostream& err) {
  const FitnessPerson& person = sc.person;
  if (!quiet) err << "fitness-test: two_mile_run: running gaits and the pace\n" << std::flush;
  GaitLibrary library(cache_dir);
  TwoMileRunOptions options;
  options.environment = sc.environment;
  options.core_temp_limit_C = sc.core_temp_limit_C;
  options.fatigue_limits_pace = sc.fatigue_limits_pace;
  options.check_fatigue = sc.check_fatigue;
  options.replay_strides = sc.replay_strides;
  if (!quiet)
    options.progress = [&err](const std::string& line) { err << line << "\n" << std::flush; };
  const TwoMileRunPrediction run = predictTwoMileRun(person, library, options);
  const RunningGait& race = run.gaits.at(static_cast<size_t>(run.race_gait));
  const GaitSetup setup = buildGait(race.gait.scenario);
  const engine::Trajectory reactions = groundReactions(setup, race.gait.stride);
  const auto angular = engine::angularColumns(setup.avatar->model());
  engine::writeSto(race.gait.stride, folder.path("two_mile_run/solution.sto"), angular,
                   "running gait", {{"speed_m_s", std::to_string(race.gait.scenario.speed_m_s)}});
  engine::writeSto(reactions, folder.path("two_mile_run/grf.sto"), angular,
                   "running gait ground reactions");
  engine::exportMotionGlb(*setup.avatar,
                          fullPostures(setup, repeatedStrides(race.gait.stride, kAnimatedStrides)),
                          folder.path("two_mile_run/motion.glb"));
  writeGaitPlots(folder, "two_mile_run/", setup, race.gait.stride, reactions);
  const engine::Trajectory physiology = physiologyTimeline(run.physiology);
  engine::writeSto(physiology, folder.path("two_mile_run/physiology.sto"), {}, "physiology");
  writePhysiologyPlots(physiology, folder, "two_mile_run/");
  plotRunningEconomy(folder.path("two_mile_run/economy.png"), run, options.distance_m);

  EventOutcome out;
  out.raw = run.time_s;
  out.limiting_factor = run.limiting_factor;
  out.verified = options.replay_strides > 0 && !run.verification.fell;
  nlohmann::json verification = gaitVerificationJson(run.verification);
  verification["speed_m_s"] = race.gait.scenario.speed_m_s;
  verification["feedback_frequency_hz"] = options.feedback_frequency_hz;
  verification["verified"] = out.verified;
  verification["criterion"] = options.replay_strides > 0
                                  ? "the replayed strides run to the end without a fall"
                                  : "not replayed (run.replay_strides: 0)";
  folder.writeJson("two_mile_run/verification.json", verification);
  nlohmann::json gaits = nlohmann::json::array();
  for (const RunningGait& g : run.gaits) {
    gaits.push_back({{"speed_m_s", g.gait.scenario.speed_m_s},
                     {"ipopt_status", g.gait.solution.status},
                     {"iterations", g.gait.solution.iterations},
                     {"solve_time_s", g.gait.solution.wall_s},
                     {"cadence_steps_min", g.gait.cadence_steps_min},
                     {"step_length_m", g.gait.step_length_m},
                     {"stance_pct", g.gait.stance_pct},
                     {"flight_pct", g.gait.flight_pct},
                     {"metabolic_rate_W", g.gait.metabolic_rate_W},
                     {"vo2_ml_kg_min", g.vo2_ml_kg_min},
                     {"daniels_vo2_ml_kg_min",
                      physiology::danielsRunningVo2_ml_kg_min(g.gait.scenario.speed_m_s)},
                     {"within_sustainable_uptake", g.within_sustainable},
                     {"group_loads", groupLoadsJson(g.gait)}});
  }
  const physiology::TimelineSample& end = run.physiology.back();
  double peak_core = end.core_temp_C, peak_hr = end.hr_bpm;
  for (const auto& sample : run.physiology) {
    peak_core = std::max(peak_core, sample.core_temp_C);
    peak_hr = std::max(peak_hr, sample.hr_bpm);
  }
  nlohmann::json residual = nlohmann::json::object();
  for (int k = 0; k < physiology::kNumJointGroups; ++k)
    residual[physiology::toString(physiology::kAllJointGroups[k])] = run.residual_capacity[k];
  out.summary = {{"status", "solved"},
                 {"distance_m", options.distance_m},
                 {"time_s", run.time_s},
                 {"speed_m_s", run.speed_m_s},
                 {"limiting_factor", run.limiting_factor},
                 {"vo2max_ml_kg_min", run.vo2max_ml_kg_min},
                 {"sustainable_fraction_of_vo2max", run.sustainable_fraction},
                 {"vo2_ml_kg_min", run.vo2_ml_kg_min},
                 {"metabolic_rate_W", run.metabolic_rate_W},
                 {"gaits", gaits},
                 {"speeds_without_gait", run.unsolved},
                 {"environment",
                  {{"air_temp_C", sc.environment.air_temp_C},
                   {"relative_humidity_pct", sc.environment.relative_humidity_pct},
                   {"wind_m_s", sc.environment.wind_m_s},
                   {"solar_load_W_m2", sc.environment.solar_load_W_m2},
                   {"altitude_m", sc.environment.altitude_m}}},
                 {"core_temp_limit_C", sc.core_temp_limit_C},
                 {"peak_core_temp_C", peak_core},
                 {"peak_heart_rate_bpm", peak_hr},
                 {"energy_kJ", end.energy_kJ},
                 {"residual_capacity_at_finish", residual},
                 {"fatigue_check", fatigueCheckJson(run, options)},
                 {"verification", verification}};
  folder.writeJson("two_mile_run/summary.json", out.summary);
  if (!quiet)
    err << "fitness-test: two_mile_run: " << clockText(run.time_s) << " at " << run.speed_m_s
        << " m/s (limited by " << run.limiting_factor << "), replay "
        << (out.verified ? "ran" : "fell") << "\n"
        << std::flush;
  return out;
}

}  // namespace

const std::vector<std::string>& predictedFitnessEvents() {
  static const std::vector<std::string> events = {"plank", "two_mile_run"};
  return events;
}

int runFitnessTestCommand(const FitnessTestCommandOptions& o, std::ostream& out,
                          std::ostream& err) {
  FitnessTestScenario sc;
  const ScoringTable* table = nullptr;
  std::vector<std::string> events;
  std::string sex;
  try {
    if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
    sc = scenarioOf(o);
    const std::string version_field = o.version ? "--version " : "version: ";
    const std::string standard_field = o.standard ? "--standard " : "standard: ";
    if (sc.version != "aft" && sc.version != "acft-2020")
      throw std::invalid_argument(version_field + sc.version + ": expected aft or acft-2020");
    table = &scoringTable(sc.version);
    if (!table->standards.count(sc.standard))
      throw std::invalid_argument(standard_field + sc.standard + ": the " + sc.version +
                                  " has no such standard");
    sex = sc.person.body.sex == models::Sex::Male ? "male" : "female";
    events = eventsOf(sc.events, o.events ? "--events" : "events:", *table);
    // A scale for every event at this sex and age, before any work.
    for (const std::string& event : events)
      scoreEvent(*table, sc.standard, sex, sc.person.age_years, event, 0.0);
  } catch (const std::exception& e) {
    err << "dhsim fitness-test: " << e.what() << "\n";
    return 2;
  }

  std::optional<ResultFolder> result_folder;
  if (const int code =
          openReportedResultFolder(result_folder, o.out_dir, "dhsim fitness-test", o.report, err))
    return code;
  ResultFolder& folder = *result_folder;
  const FitnessPerson& person = sc.person;
  nlohmann::json summary = {{"version", sc.version}, {"standard", sc.standard}};
  if (o.scenario) summary["scenario"] = sc.name;
  summary["person"] = {{"sex", sex},
                       {"stature_m", person.body.stature_m},
                       {"mass_kg", person.body.mass_kg},
                       {"age_years", person.age_years},
                       {"strength_scale", person.strength_scale}};
  if (person.vo2max_ml_kg_min) summary["person"]["vo2max_ml_kg_min"] = *person.vo2max_ml_kg_min;
  try {
    std::vector<EventScore> scores;
    nlohmann::json event_results = nlohmann::json::object();
    for (const std::string& event : events) {
      EventOutcome outcome;
      if (event == "plank") {
        outcome = runPlank(person, folder, o.quiet, err);
      } else if (event == "two_mile_run") {
        outcome = runTwoMileRun(sc, o.cache_dir.value_or(GaitLibrary::defaultFolder()), folder,
                                o.quiet, err);
      } else {
        throw std::logic_error("no prediction for " + event);
      }
      // A result is scored as it would be recorded: whole seconds or repetitions, a time
      // rounded up and a count or hold rounded down.
      const double recorded =
          table->higher_better.at(event) ? std::floor(outcome.raw) : std::ceil(outcome.raw);
      const EventScore score =
          scoreEvent(*table, sc.standard, sex, person.age_years, event, recorded);
      scores.push_back(score);
      event_results[event] = {{"raw", outcome.raw},
                              {"unit", table->units.at(event)},
                              {"points", score.points},
                              {"scale", score.scale},
                              {"limiting_factor", outcome.limiting_factor},
                              {"verified", outcome.verified}};
    }
    const TestOutcome outcome = testOutcome(*table, sc.standard, scores);
    summary["status"] = "completed";
    summary["events"] = event_results;
    summary["total_points"] = outcome.total_points;
    std::vector<std::string> not_run;
    for (const std::string& event : testEvents(*table)) {
      if (!event_results.contains(event)) not_run.push_back(event);
    }
    // Pass or fail needs every event of the test; with some not run it is not claimed.
    if (not_run.empty()) {
      summary["passed"] = outcome.passed;
      summary["failed"] = outcome.failed;
    } else {
      summary["passed"] = nullptr;
      summary["not_run"] = not_run;
    }
    summary["scoring_sources"] = table->sources;
    folder.writeJson("summary.json", summary);
    folder.commit();
    out << summary.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    return sealFailedRun(folder, summary, e.what(), "dhsim fitness-test", err);
  }
}

const models::FieldRanges& fitnessTestFlagRanges() {
  static const models::FieldRanges ranges(
      "dhsim fitness-test flags",
      withBodyFlagRanges("fitness-test", {
                                             {"fitness-test --age", "years", 17.0, 100.0,
                                              "age on the test day (the tables begin at 17)"},
                                             {"fitness-test --vo2max", "ml/(kg min)", 15.0, 95.0,
                                              "maximal oxygen uptake"},
                                             {"fitness-test --strength-scale", "1", 0.2, 3.0,
                                              "x the built-in dynamic strength of every joint"},
                                         }));
  return ranges;
}

Subcommand addFitnessTestCommand(CLI::App& dhsim) {
  auto o = std::make_shared<FitnessTestCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "fitness-test",
      "A person's Army fitness test: each event a predicted motion within dynamic strength, "
      "verified in the forward simulator and scored on the published tables");
  addBodyFlags(command, o->body, fitnessTestFlagRanges());
  command->add_option("--age", o->age_years, "age on the test day, years (default 25)")
      ->check(documentedRange(fitnessTestFlagRanges(), "fitness-test --age"));
  command->add_option("--vo2max", o->vo2max_ml_kg_min, "maximal oxygen uptake, ml/(kg min)")
      ->check(documentedRange(fitnessTestFlagRanges(), "fitness-test --vo2max"));
  command
      ->add_option("--strength-scale", o->strength_scale,
                   "x the built-in dynamic strength of every joint (default 1)")
      ->check(documentedRange(fitnessTestFlagRanges(), "fitness-test --strength-scale"));
  command->add_option("--version", o->version,
                      "aft (the Army Fitness Test of June 2025; default) or acft-2020");
  command->add_option("--standard", o->standard,
                      "general (by sex and age; default) or combat (aft: the male scale)");
  command->add_option("--events", o->events,
                      "comma-separated events to run (default: every event dhsim predicts: "
                      "plank, two_mile_run)");
  command->add_option("--scenario", o->scenario,
                      "scenario file: the person, test, standard, events and weather "
                      "(studies/fitness_test/fitness_test_scenario.h); the flags override it");
  command->add_option("--cache", o->cache_dir,
                      "folder of solved gaits reused across runs (default "
                      "$XDG_CACHE_HOME/dhsim/gaits or ~/.cache/dhsim/gaits)");
  command->add_option("--out", o->out_dir, "results folder: one folder per event and summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command, [o](std::ostream& out, std::ostream& err) {
            return runFitnessTestCommand(*o, out, err);
          }};
}

}  // namespace dhsim::studies
