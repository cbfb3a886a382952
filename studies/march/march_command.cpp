#include "studies/march/march_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "studies/common/command_flags.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/simulation/gltf_export.h"
#include "engine/simulation/trajectory_io.h"
#include "physiology/physiology_simulation.h"
#include "studies/common/body_flags.h"
#include "studies/common/result_folder.h"
#include "studies/common/time_series_plot.h"
#include "studies/gait/gait_analysis.h"
#include "studies/gait/gait_library.h"
#include "studies/gait/gait_problem.h"
#include "studies/gait/gait_verification.h"
#include "studies/march/march_scenario.h"
#include "studies/march/march_study.h"
#include "studies/report/result_report.h"
#include "studies/timeline/physiology_results.h"

namespace dhsim::studies {
namespace {

using physiology::kAllJointGroups;
using physiology::kNumJointGroups;

/// Strides of each gait in motion.glb; one when the march has more than kManyStretches stretches.
constexpr int kGlbStrides = 2;
constexpr size_t kManyStretches = 12;

bool leftModelRange(const std::string& reason) {
  return reason.find("model_range") != std::string::npos;
}

MarchScenario scenarioOf(const MarchCommandOptions& o) {
  MarchScenario sc = loadMarchScenario(o.scenario);
  const models::BodyDimensions body =
      bodyFromFlags({sc.person.sex, sc.person.stature_m, sc.person.mass_kg}, o.body);
  sc.person.sex = body.sex;
  sc.person.stature_m = body.stature_m;
  sc.person.mass_kg = body.mass_kg;
  return sc;
}

std::vector<std::string> marchColumns() {
  std::vector<std::string> c = {
      "distance_m",        "walking",       "speed_m_s",        "grade_pct",
      "cadence_steps_min", "step_length_m", "metabolic_rate_W", "demand_metabolic_rate_W",
      "pandolf_rate_W",    "vo2_L_min",     "vo2max_pct",       "hr_bpm",
      "core_temp_C",       "skin_temp_C",   "sweat_rate_L_h",   "respiratory_water_rate_L_h",
      "water_deficit_L",   "drunk_L",       "energy_kJ"};
  for (physiology::JointGroup g : kAllJointGroups)
    c.push_back(std::string("residual_capacity_") + physiology::toString(g));
  for (physiology::JointGroup g : kAllJointGroups)
    c.push_back(std::string("strength_scale_") + physiology::toString(g));
  return c;
}

engine::Trajectory marchTimeline(const MarchResult& r, double vo2max_L_min) {
  engine::Trajectory t(marchColumns());
  for (const MarchSample& s : r.samples) {
    if (t.numRows() > 0 && s.t_s <= t.time_s().back()) continue;
    const physiology::TimelineSample& p = s.person;
    std::vector<double> row = {s.distance_m,
                               s.walking ? 1.0 : 0.0,
                               s.speed_m_s,
                               s.grade_pct,
                               s.cadence_steps_min,
                               s.step_length_m,
                               p.metabolic_rate_W,
                               p.demand_metabolic_rate_W,
                               s.pandolf_rate_W,
                               p.vo2_L_min,
                               100.0 * p.vo2_L_min / vo2max_L_min,
                               p.hr_bpm,
                               p.core_temp_C,
                               p.skin_temp_C,
                               p.sweat_rate_L_h,
                               p.respiratory_water_rate_L_h,
                               p.water_deficit_L,
                               p.drunk_L,
                               p.energy_kJ};
    for (int g = 0; g < kNumJointGroups; ++g) row.push_back(1.0 - p.fatigued[g]);
    for (int g = 0; g < kNumJointGroups; ++g) row.push_back(s.strength_scale[g]);
    t.append(s.t_s, Eigen::Map<const Eigen::VectorXd>(row.data(), static_cast<int>(row.size())));
  }
  return t;
}

nlohmann::json summarize(const MarchScenario& sc, const MarchResult& r) {
  nlohmann::json j;
  const MarchSample& last = r.samples.back();
  double peak_core = -INFINITY, peak_hr = -INFINITY, o2_L = 0.0, walking_s = 0.0;
  std::array<double, kNumJointGroups> min_residual;
  min_residual.fill(1.0);
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const physiology::TimelineSample& p = r.samples[i].person;
    peak_core = std::max(peak_core, p.core_temp_C);
    peak_hr = std::max(peak_hr, p.hr_bpm);
    for (int g = 0; g < kNumJointGroups; ++g)
      min_residual[g] = std::min(min_residual[g], 1.0 - p.fatigued[g]);
    if (i > 0) {
      const double dt = r.samples[i].t_s - r.samples[i - 1].t_s;
      o2_L += 0.5 * (p.vo2_L_min + r.samples[i - 1].person.vo2_L_min) * dt / 60.0;
      if (r.samples[i - 1].walking) walking_s += dt;
    }
  }
  j["scenario"] = sc.name;
  j["status"] = "simulated";
  j["completed"] = r.completed;
  j["end_reason"] = r.end_reason;
  j["body_mass_kg"] = sc.person.mass_kg;
  j["stature_m"] = sc.person.stature_m;
  j["sex"] = models::toString(sc.person.sex);
  j["load_kg"] = sc.load_kg;
  j["end_distance_km"] = r.end_distance_m / 1000.0;
  j["duration_s"] = r.end_s;
  j["walking_s"] = walking_s;
  j["average_speed_m_s"] = r.end_s > 0.0 ? r.end_distance_m / r.end_s : 0.0;
  j["walking_speed_m_s"] = walking_s > 0.0 ? r.end_distance_m / walking_s : 0.0;
  j["energy_kcal"] = last.person.energy_kJ * 1000.0 / kJoulesPerKcal;
  j["demand_energy_kcal"] = last.person.demand_energy_kJ * 1000.0 / kJoulesPerKcal;
  j["water_loss_L"] = last.person.sweat_L + last.person.respiratory_water_L;
  j["sweat_L"] = last.person.sweat_L;
  j["respiratory_water_L"] = last.person.respiratory_water_L;
  j["water_drunk_L"] = last.person.drunk_L;
  j["final_water_deficit_L"] = last.person.water_deficit_L;
  j["body_mass_loss_pct"] = last.person.body_mass_loss_pct;
  j["peak_core_temp_C"] = peak_core;
  j["peak_hr_bpm"] = peak_hr;
  j["mean_vo2_L_min"] = r.end_s > 0.0 ? o2_L / (r.end_s / 60.0) : last.person.vo2_L_min;
  nlohmann::json residual = nlohmann::json::object();
  for (int g = 0; g < kNumJointGroups; ++g)
    residual[physiology::toString(kAllJointGroups[g])] = min_residual[g];
  j["min_residual_capacity"] = residual;
  j["gaits"] = r.gaits.size();
  if (!r.gaits.empty()) {
    j["cadence_first"] = r.gaits.front().cadence_steps_min;
    j["cadence_last"] = r.gaits[static_cast<size_t>(r.samples.back().gait >= 0
                                                        ? r.samples.back().gait
                                                        : static_cast<int>(r.gaits.size()) - 1)]
                            .cadence_steps_min;
    j["step_length_first_m"] = r.gaits.front().step_length_m;
    j["step_length_last_m"] = r.gaits.back().step_length_m;
  }
  j["events"] = nlohmann::json::array();
  for (const MarchEvent& e : r.events)
    j["events"].push_back({{"name", e.name},
                           {"time_s", e.t_s},
                           {"distance_km", e.distance_m / 1000.0},
                           {"detail", e.detail}});
  j["drinks"] = nlohmann::json::array();
  for (const physiology::Drink& d : r.drinks)
    j["drinks"].push_back({{"time_s", d.time_s}, {"volume_L", d.volume_L}});
  j["physiology_steps"] = r.physiology_steps;
  j["definitions"] = {
      {"energy_kcal",
       "aerobic energy expenditure: the integral of the metabolic rate of the simulated VO2 "
       "(march.sto's metabolic_rate_W)"},
      {"metabolic demand",
       "each gait's gross Santos rate (|tau qdot| + maintenance heat + basal), mean over the "
       "stride; pandolf_rate_W is Pandolf's equation for the same walk (Santee's correction "
       "downhill)"},
      {"residual_capacity", "1 - MF of the three-compartment fatigue model per joint group"},
      {"strength_scale",
       "the dynamic strength the current gait was solved with, x the unfatigued strength"}};
  return j;
}

/// The motion of a gait's strides as postures of every DOF, starting at `t0_s` and `x0_m`.
engine::Trajectory gaitPostures(const MarchGait& g, int strides, double t0_s, double x0_m) {
  const GaitSetup setup = buildGait(g.scenario);
  engine::Trajectory postures = fullPostures(setup, repeatedStrides(g.stride, strides));
  const int tx = postures.findColumn("q/pelvis_tx");
  engine::Trajectory shifted(postures.columns());
  const double start = postures.time_s().front();
  for (int r = 0; r < postures.numRows(); ++r) {
    Eigen::VectorXd row = postures.row(r);
    if (tx >= 0) row[tx] += x0_m;
    shifted.append(t0_s + postures.time_s()[static_cast<size_t>(r)] - start, row);
  }
  return shifted;
}

/// A stretch of the march walked with one gait, as motion.glb shows it.
struct MotionSegment {
  int gait = -1;
  double start_km = 0.0, end_km = 0.0;
  double animation_start_s = 0.0, animation_end_s = 0.0;
};

/// The stretches of the march walked with one gait each, in order (rests left out).
std::vector<MotionSegment> walkedStretches(const MarchResult& r) {
  std::vector<MotionSegment> stretches;
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const MarchSample& s = r.samples[k];
    const double next_km =
        (k + 1 < r.samples.size() ? r.samples[k + 1].distance_m : r.end_distance_m) / 1000.0;
    if (!s.walking || s.gait < 0) continue;
    if (!stretches.empty() && stretches.back().gait == s.gait &&
        stretches.back().end_km == s.distance_m / 1000.0) {
      stretches.back().end_km = std::max(stretches.back().end_km, next_km);
      continue;
    }
    stretches.push_back({s.gait, s.distance_m / 1000.0, std::max(s.distance_m / 1000.0, next_km)});
  }
  return stretches;
}

/// Writes motion.glb: every stretch of the march in order, each as strides of the gait walked
/// there, one after the other along the ground. Returns the stretches with their animation times
/// (summary.json's "motion": where each stretch is in the animation and on the route).
std::vector<MotionSegment> writeMotion(const MarchResult& r, ResultFolder& folder) {
  std::vector<MotionSegment> stretches = walkedStretches(r);
  if (stretches.empty()) return stretches;
  const int strides = stretches.size() > kManyStretches ? 1 : kGlbStrides;
  engine::Trajectory motion;
  for (MotionSegment& stretch : stretches) {
    const bool first = motion.numRows() == 0;
    const int tx = first ? -1 : motion.findColumn("q/pelvis_tx");
    const double t0_s = first ? 0.0 : motion.time_s().back() + 1e-3;
    const double x0_m = tx >= 0 ? motion.value(motion.numRows() - 1, tx) : 0.0;
    const engine::Trajectory part =
        gaitPostures(r.gaits[static_cast<size_t>(stretch.gait)], strides, t0_s, x0_m);
    if (first) motion = engine::Trajectory(part.columns());
    for (int k = 0; k < part.numRows(); ++k)
      motion.append(part.time_s()[static_cast<size_t>(k)], part.row(k));
    stretch.animation_start_s = t0_s;
    stretch.animation_end_s = motion.time_s().back();
  }
  const GaitSetup setup = buildGait(r.gaits.front().scenario);
  engine::exportMotionGlb(*setup.avatar, motion, folder.path("motion.glb"));
  return stretches;
}

nlohmann::json motionJson(const std::vector<MotionSegment>& stretches) {
  nlohmann::json list = nlohmann::json::array();
  for (const MotionSegment& s : stretches) {
    char gait[32];
    std::snprintf(gait, sizeof gait, "gaits/%02d", s.gait);
    list.push_back({{"gait", gait},
                    {"start_km", s.start_km},
                    {"end_km", s.end_km},
                    {"animation_start_s", s.animation_start_s},
                    {"animation_end_s", s.animation_end_s}});
  }
  return list;
}

void writeGaits(const MarchResult& r, ResultFolder& folder, const MarchCommandOptions& o,
                std::ostream& err) {
  for (size_t i = 0; i < r.gaits.size(); ++i) {
    const MarchGait& g = r.gaits[i];
    char name[24];
    std::snprintf(name, sizeof name, "%02zu", i);
    const std::string dir = "gaits/" + std::string(name);
    const GaitSetup setup = buildGait(g.scenario);
    const engine::Trajectory reactions = groundReactions(setup, g.stride);
    const GaitMeasures measures = measureGait(setup, g.stride, reactions);
    const auto angular = engine::angularColumns(setup.avatar->model());
    engine::writeSto(g.stride, folder.path(dir + "/solution.sto"), angular, "march gait",
                     {{"speed_m_s", std::to_string(g.scenario.speed_m_s)}});
    if (!o.quiet) err << "dhsim march: replaying gait " << name << " in the forward simulator\n";
    GaitVerificationOptions replay;
    replay.strides = g.scenario.verification_strides;
    replay.feedback_frequency_hz = g.scenario.verification_frequency_hz;
    replay.feedback_damping_ratio = g.scenario.verification_damping_ratio;
    const GaitVerification verification = verifyGait(setup, g.stride, replay);
    nlohmann::json j = gaitMeasuresJson(measures);
    j["speed_m_s"] = g.scenario.speed_m_s;
    j["grade_pct"] = g.scenario.grade_pct;
    j["terrain"] = g.scenario.terrain;
    j["load_kg"] = g.scenario.load_kg;
    j["strength_scale"] = g.scenario.strength_scale;
    j["first_used_s"] = g.first_used_s;
    j["warm_started"] = g.warm_started;
    j["ipopt_status"] = g.solution.status;
    j["iterations"] = g.solution.iterations;
    j["metabolic_rate_W"] = g.metabolic_rate_W;
    j["pandolf_rate_W"] = g.pandolf_rate_W;
    nlohmann::json mean = nlohmann::json::object(), peak = nlohmann::json::object(),
                   rest = nlohmann::json::object();
    for (int k = 0; k < kNumJointGroups; ++k) {
      mean[physiology::toString(kAllJointGroups[k])] = g.mean_load[k];
      peak[physiology::toString(kAllJointGroups[k])] = g.peak_load[k];
      rest[physiology::toString(kAllJointGroups[k])] = g.rest_fraction[k];
    }
    j["mean_load"] = mean;
    j["peak_load"] = peak;
    j["rest_fraction"] = rest;
    j["verification"] = gaitVerificationJson(verification);
    folder.writeJson(dir + "/summary.json", j);
  }
}

void writePlots(const engine::Trajectory& t, ResultFolder& folder) {
  const std::vector<double> distance_km = [&] {
    std::vector<double> d = timelineColumn(t, "distance_m");
    for (double& v : d) v /= 1000.0;
    return d;
  }();
  std::vector<double> hours = t.time_s();
  for (double& v : hours) v /= 3600.0;
  plotTimeSeries(folder.path("speed.png"), "Walking speed over the route", "distance (km)",
                 "speed (m/s)", distance_km, {timelineColumn(t, "speed_m_s")});
  plotTimeSeries(folder.path("cadence_step_length.png"), "Cadence and step length", "time (h)",
                 "steps/min ; step length (cm)", hours,
                 {timelineColumn(t, "cadence_steps_min"),
                  [&] {
                    std::vector<double> s = timelineColumn(t, "step_length_m");
                    for (double& v : s) v *= 100.0;
                    return s;
                  }()},
                 {"cadence", "step length"});
  plotTimeSeries(folder.path("core_temperature_distance.png"), "Core temperature over the route",
                 "distance (km)", "core temperature (C)", distance_km,
                 {timelineColumn(t, "core_temp_C")});
  plotTimeSeries(
      folder.path("metabolic_rate.png"), "Metabolic rate: the gait and Pandolf", "time (h)",
      "metabolic rate (W)", hours,
      {timelineColumn(t, "demand_metabolic_rate_W"), timelineColumn(t, "pandolf_rate_W")},
      {"gait (Santos)", "Pandolf"});
  std::vector<std::vector<double>> scales;
  std::vector<std::string> names;
  for (const char* g : {"hip", "knee", "ankle"}) {
    scales.push_back(timelineColumn(t, std::string("strength_scale_") + g));
    names.push_back(g);
  }
  plotTimeSeries(folder.path("strength_scale.png"), "Strength the gait was solved with", "time (h)",
                 "strength (x unfatigued)", hours, scales, names);
}

}  // namespace

int runMarchCommand(const MarchCommandOptions& o, std::ostream& out, std::ostream& err) {
  MarchScenario sc;
  try {
    if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
    sc = scenarioOf(o);
    checkMarchScenario(sc);
  } catch (const ScenarioError& e) {
    err << "dhsim march: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "dhsim march: error: " << e.what() << "\n";
    return 2;
  }
  std::optional<ResultFolder> result_folder;
  if (const int code =
          openReportedResultFolder(result_folder, o.out_dir, "dhsim march", o.report, err))
    return code;
  ResultFolder& folder = *result_folder;
  nlohmann::json summary = {{"scenario", sc.name}};
  try {
    folder.copyFile(sc.source, "scenario.yaml");
    GaitLibrary library(o.cache_dir.value_or(GaitLibrary::defaultFolder()));
    if (!o.quiet)
      err << "dhsim march: " << sc.name << ", " << sc.route.size() << " segment(s), " << sc.load_kg
          << " kg load; gait library "
          << (library.folder().empty() ? "in memory" : library.folder()) << "\n";
    MarchOptions options;
    if (!o.quiet)
      options.progress = [&err](const std::string& line) {
        err << "dhsim march: " << line << std::endl;
      };
    const auto start = std::chrono::steady_clock::now();
    const MarchResult result = simulateMarch(sc, library, options);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (leftModelRange(result.end_reason)) {
      summary["status"] = "out_of_range";
      summary["end_reason"] = result.end_reason;
      summary["end_time_s"] = result.end_s;
      summary["end_distance_km"] = result.end_distance_m / 1000.0;
      summary["message"] = "the person left the physiology model's range of validity (" +
                           result.end_reason + "); no results are reported beyond it";
      folder.commitFailure(summary);
      err << "dhsim march: ended: " << summary["message"].get<std::string>() << "\n";
      return 1;
    }
    const physiology::PhysiologyModel model(sc.person, {});
    const engine::Trajectory timeline = marchTimeline(result, model.seaLevelVo2max_L_min());
    engine::writeSto(timeline, folder.path("march.sto"), {}, "march", {{"scenario", sc.name}});
    const engine::Trajectory physiology = physiologyTimeline(result.physiology);
    engine::writeSto(physiology, folder.path("physiology.sto"), {}, "physiology",
                     {{"scenario", sc.name}});
    // A march that ended where it started (no gait at the first step) has nothing to plot.
    if (timeline.numRows() >= 2 && physiology.numRows() >= 2) {
      writePhysiologyPlots(physiology, folder);
      writePlots(timeline, folder);
    }
    writeGaits(result, folder, o, err);
    const std::vector<MotionSegment> stretches = writeMotion(result, folder);
    summary = summarize(sc, result);
    summary["motion"] = motionJson(stretches);
    // What the gait library held decides how much was solved, not what: the solves and hits and
    // their times go with the wall clock into timing.json, so that summary.json is the same from a
    // cold or a warm library.
    nlohmann::json gait_timing = nlohmann::json::array();
    for (const MarchGait& g : result.gaits)
      gait_timing.push_back({{"cache_hit", g.cache_hit}, {"solve_time_s", g.solution.wall_s}});
    folder.commitWithSummary(summary, {{"wall_s", wall_s},
                                       {"gait_solve_s", result.gait_solve_s},
                                       {"gait_solves", result.gait_solves},
                                       {"cache_hits", result.cache_hits},
                                       {"gaits", gait_timing}});

    char line[400];
    std::snprintf(
        line, sizeof line,
        "%s: %s after %.2f km in %.2f h (%s): %.0f kcal, water loss %.2f L, drunk %.2f "
        "L (body mass loss %.2f %%), peak core %.2f C, peak HR %.0f bpm, %d gait solve(s), "
        "%d from the library\n",
        sc.name.c_str(), result.completed ? "completed" : "ended", result.end_distance_m / 1000.0,
        result.end_s / 3600.0, result.end_reason.c_str(), summary["energy_kcal"].get<double>(),
        summary["water_loss_L"].get<double>(), summary["water_drunk_L"].get<double>(),
        summary["body_mass_loss_pct"].get<double>(), summary["peak_core_temp_C"].get<double>(),
        summary["peak_hr_bpm"].get<double>(), result.gait_solves, result.cache_hits);
    out << line << "wrote " << o.out_dir
        << "/{march.sto, physiology.sto, gaits/, motion.glb, *.png, summary.json"
        << (o.report ? ", report.html}\n" : "}\n");
    return 0;
  } catch (const ScenarioError& e) {
    return sealFailedRun(folder, summary, e.what(), "dhsim march", err);
  } catch (const std::exception& e) {
    return sealFailedRun(folder, summary, e.what(), "dhsim march", err);
  }
}

const models::FieldRanges& marchFlagRanges() {
  static const models::FieldRanges ranges("dhsim march flags", withBodyFlagRanges("march"));
  return ranges;
}

Subcommand addMarchCommand(CLI::App& dhsim) {
  auto o = std::make_shared<MarchCommandOptions>();
  CLI::App* command = dhsim.add_subcommand(
      "march",
      "A march: hours of loaded walking in which the predicted gait, the physiology and muscle "
      "fatigue act on one another (the gait re-solved as strength fades)");
  command->add_option("--scenario", o->scenario,
                      "march scenario YAML file, or a built-in: hot-march (4 h at 1.34 m/s with "
                      "30 kg in 32 C; default), road-march (19.3 km with 15.9 kg, self-paced)");
  addBodyFlags(command, o->body, marchFlagRanges());
  command->add_option("--cache", o->cache_dir,
                      "folder of solved gaits reused across runs (default "
                      "$XDG_CACHE_HOME/dhsim/gaits or ~/.cache/dhsim/gaits)");
  command
      ->add_option("--out", o->out_dir,
                   "results folder: march.sto, physiology.sto, gaits/, motion.glb, plots, "
                   "summary.json")
      ->required();
  addQuietFlag(command, o->quiet);
  addNoReportFlag(command, o->report);
  return {command,
          [o](std::ostream& out, std::ostream& err) { return runMarchCommand(*o, out, err); }};
}

}  // namespace dhsim::studies
