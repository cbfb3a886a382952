// The march study on the sagittal gait model and short routes: the gait library returns the
// stored solve and never a damaged entry; fatigue falls under a gait's load and recovers in rests;
// a weak person's march re-solves its gait and ends by strength where a strong one completes; the
// energy and water of march.sto balance; heat without water ends a march early; bad input is
// refused naming its field.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/simulation/trajectory_io.h"
#include "physiology/joint_group.h"
#include "studies/common/content_hash.h"
#include "studies/gait/gait_library.h"
#include "studies/march/march_scenario.h"
#include "studies/march/march_study.h"
#include "tests/studies/study_test_support.h"

namespace dhsim::studies {
namespace {

using dhsim::test::freshDir;

namespace fs = std::filesystem;
using physiology::FatigueParameters;
using physiology::fatigueParameters;
using physiology::JointGroup;
using physiology::threeCompartmentDerivatives;


/// A march scenario file: `body` (route, pace, ...) after the person (a 50th-percentile man) and
/// the gait (the sagittal model on 10 intervals).
std::string scenarioFile(const fs::path& dir, const std::string& body,
                         const std::string& person = "{sex: male, percentile: 50}",
                         const std::string& gait = "{model: sagittal, intervals: 10}") {
  const std::string path = (dir / "march.yaml").string();
  std::ofstream(path) << "name: test-march\nperson: " << person << "\ngait: " << gait << "\n"
                      << body;
  return path;
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream is(path);
  return nlohmann::json::parse(is);
}

GroupValues unfatigued() {
  GroupValues v;
  v.fill(1.0);
  return v;
}

double capacity(const MarchSample& s, JointGroup g) {
  return 1.0 - s.person.fatigued[static_cast<int>(g)];
}

TEST(MarchScenario, BadInputIsRefusedNamingTheFieldAndValue) {
  const fs::path dir = freshDir("bad");
  const struct {
    const char* body;
    const char* expected;
  } cases[] = {
      {"route: [{distance_km: -5}]\n", "route[0].distance_km = -5"},
      {"route: [{distance_km: 5, terrain: ice}]\n", "route[0].terrain: 'ice'"},
      {"route: [{duration_min: 60}]\nrests: [{at_min: 10, duration_min: 20}, {at_min: 20, "
       "duration_min: 5}]\n",
       "rests[1].at_min = 20: overlaps"},
      {"route: [{duration_min: 60, pace: {}}]\n", "route[0].pace: give exactly one"},
      {"route: [{duration_min: 60, pace: {finish_in_min: 30}}]\n",
       "route[0].pace.finish_in_min: a target time needs a segment with a distance_km"},
      {"route: [{distance_km: 1, duration_min: 10}]\n", "route[0]: give exactly one"},
      {"route: []\n", "route: a march needs at least one segment"},
      {"route: [{duration_min: 10}]\nenvironment: {grade_pct: 5}\n",
       "environment.grade_pct: is set by the march itself"},
      {"route: [{duration_min: 10}]\nlimits: {core_temp_C: 45}\n", "limits.core_temp_C = 45"},
      {"route: [{duration_min: 10}]\nlimits: {core_temp_C: 39, core_temp_C: 40}\n",
       "limits.core_temp_C: given twice"},
      {"route: [{duration_min: 10}]\nroute: [{duration_min: 20}]\n", "route: given twice"},
  };
  for (const auto& c : cases) {
    const std::string file = scenarioFile(dir, c.body);
    const fs::path out = dir / "out";
    const test::CommandRun run =
        test::runDhsim("march --scenario " + file + " --out " + out.string() + " --quiet");
    EXPECT_EQ(run.exit_code, 2) << c.body << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.body << run.output;
    EXPECT_FALSE(fs::exists(out)) << c.body;
  }
}

TEST(GaitLibrary, AHitIsTheStoredSolveAndADamagedEntryIsSolvedAgain) {
  const fs::path dir = freshDir("library");
  const MarchScenario sc =
      loadMarchScenario(scenarioFile(dir, "load: {mass: 10}\nroute: [{duration_min: 10}]\n"));
  const GaitScenario g = marchGaitScenario(sc, sc.route[0], 1.3, unfatigued());
  GaitLibrary library((dir / "gaits").string());

  const LibraryGait fresh = library.gait(g);
  ASSERT_TRUE(fresh.solution.success) << fresh.solution.message;
  EXPECT_FALSE(fresh.cache_hit);
  const LibraryGait hit = library.gait(g);
  EXPECT_TRUE(hit.cache_hit);
  EXPECT_EQ(library.solves(), 1);
  EXPECT_EQ(library.hits(), 1);
  ASSERT_EQ(hit.solution.trajectory.numRows(), fresh.solution.trajectory.numRows());
  for (int r = 0; r < fresh.solution.trajectory.numRows(); ++r)
    EXPECT_EQ(hit.solution.trajectory.row(r), fresh.solution.trajectory.row(r)) << r;
  EXPECT_EQ(hit.solution.duration_s, fresh.solution.duration_s);
  EXPECT_EQ(hit.solution.iterations, fresh.solution.iterations);
  // What the march takes from the gait is the same from either.
  const MarchGait a = analyzeMarchGait(g, fresh.solution), b = analyzeMarchGait(g, hit.solution);
  EXPECT_EQ(a.metabolic_rate_W, b.metabolic_rate_W);
  EXPECT_EQ(a.cadence_steps_min, b.cadence_steps_min);
  EXPECT_EQ(a.mean_load, b.mean_load);
  EXPECT_EQ(a.rest_fraction, b.rest_fraction);
  // The gait walks at its speed: the pelvis advances speed x duration over the half stride.
  const engine::Trajectory& t = fresh.solution.trajectory;
  const int tx = t.findColumn("q/pelvis_tx");
  EXPECT_NEAR(t.value(t.numRows() - 1, tx) - t.value(0, tx), 1.3 * fresh.solution.duration_s, 1e-6);

  // The key: every condition that changes the gait, but not the replay's settings nor the thread
  // count (which does not change the solution: GaitCommand.SameInputsGiveTheSameBytes).
  GaitScenario threads = g, replay = g;
  threads.solver.threads = 2;
  EXPECT_EQ(gaitSolutionKey(threads), gaitSolutionKey(g));
  replay.verification_strides = 3;
  EXPECT_EQ(gaitSolutionKey(replay), gaitSolutionKey(g));
  GaitScenario faster = g;
  faster.speed_m_s += 0.01;
  EXPECT_NE(gaitSolutionKey(faster), gaitSolutionKey(g));
  GaitScenario weaker = g;
  weaker.strength_scale["hip"] = 0.9;
  EXPECT_NE(gaitSolutionKey(weaker), gaitSolutionKey(g));

  // A damaged entry is detected and never used: a changed digit of the solution, a missing
  // file, another condition's key under this one's name.
  fs::path entry;
  for (const auto& e : fs::directory_iterator(dir / "gaits")) entry = e.path();
  const std::string csv = (entry / "solution.csv").string(), key = (entry / "key.txt").string(),
                    json = (entry / "entry.json").string();
  auto damaged = [&](const char* expected) {
    std::string problem;
    EXPECT_FALSE(library.stored(g, nullptr, &problem)) << expected;
    EXPECT_NE(problem.find(expected), std::string::npos) << problem;
  };
  fs::copy_file(csv, csv + ".good");
  {
    std::fstream f(csv, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(200);
    const char c = static_cast<char>(f.get());
    f.seekp(200);
    f.put(c == '7' ? '8' : '7');
  }
  damaged("solution.csv does not match its digest");
  fs::copy_file(csv + ".good", csv, fs::copy_options::overwrite_existing);
  ASSERT_TRUE(library.stored(g));
  fs::copy_file(json, json + ".good");
  fs::remove(json);
  damaged("entry.json is missing");
  fs::copy_file(json + ".good", json);
  std::ofstream(key) << gaitSolutionKey(faster);
  damaged("key.txt does not match its digest");

  // The gait of a damaged entry is solved again and stored anew.
  const LibraryGait repaired = library.gait(g);
  EXPECT_FALSE(repaired.cache_hit);
  EXPECT_FALSE(repaired.rejected_entry.empty());
  ASSERT_TRUE(repaired.solution.success);
  EXPECT_EQ(library.solves(), 2);
  EXPECT_TRUE(library.gait(g).cache_hit);
}

TEST(MarchStudy, CapacityFallsUnderAGaitsLoadAndRecoversInARest) {
  const fs::path dir = freshDir("coupling");
  // One gait throughout (a re-solve only after a 50 % fall): walk 8 min, rest 6 min, walk 4 min.
  const MarchScenario sc = loadMarchScenario(
      scenarioFile(dir,
                   "load: {mass: 10}\nroute: [{duration_min: 12}]\npace: {speed_m_s: 1.3}\n"
                   "rests: [{at_min: 8, duration_min: 6, load_off: true}]\n",
                   "{sex: male, percentile: 50, strength_scale: 1.5}",
                   "{model: sagittal, intervals: 10, resolve_capacity_drop: 0.5}"));
  GaitLibrary library("");
  const MarchResult r = simulateMarch(sc, library);
  ASSERT_TRUE(r.completed) << r.end_reason;
  EXPECT_EQ(r.gait_solves, 1);
  EXPECT_NEAR(r.end_s, 18 * 60.0, 1e-6);
  const MarchGait& gait = r.gaits.front();
  EXPECT_NEAR(r.end_distance_m, 12 * 60.0 * 1.3, 1e-6);
  for (JointGroup g : {JointGroup::Hip, JointGroup::Knee, JointGroup::Ankle}) {
    const int k = static_cast<int>(g);
    EXPECT_GT(gait.mean_load[k], 0.0);
    EXPECT_GT(gait.rest_fraction[k], 0.0);
    EXPECT_LT(gait.rest_fraction[k], 1.0);
    double before_rest = 1.0, end_of_rest = 0.0;
    for (size_t i = 1; i < r.samples.size(); ++i) {
      const MarchSample &a = r.samples[i - 1], &b = r.samples[i];
      const double t = a.t_s;
      if (t < 8 * 60.0 - 1e-6) {
        EXPECT_LE(capacity(b, g), capacity(a, g) + 1e-9) << toString(g) << " walking at " << t;
        before_rest = capacity(b, g);
      } else if (t < 14 * 60.0 - 1e-6) {
        EXPECT_GE(capacity(b, g), capacity(a, g) - 1e-9) << toString(g) << " resting at " << t;
        EXPECT_FALSE(a.walking);
        end_of_rest = capacity(b, g);
      }
    }
    // The fall is the three-compartment model's at the gait's mean load and rest fraction (an RK4
    // integration here against the march's CVODE), however large the gait found makes it.
    double y[3] = {1.0, 0.0, 0.0};
    const FatigueParameters fp = fatigueParameters(g);
    const double dt = 0.01;
    for (int step = 0; step < static_cast<int>(8 * 60.0 / dt + 0.5); ++step) {
      double k1[3], k2[3], k3[3], k4[3], tmp[3];
      auto rate = [&](const double* at, double* out) {
        threeCompartmentDerivatives(fp, gait.mean_load[k], at, out, gait.rest_fraction[k]);
      };
      rate(y, k1);
      for (int c = 0; c < 3; ++c) tmp[c] = y[c] + 0.5 * dt * k1[c];
      rate(tmp, k2);
      for (int c = 0; c < 3; ++c) tmp[c] = y[c] + 0.5 * dt * k2[c];
      rate(tmp, k3);
      for (int c = 0; c < 3; ++c) tmp[c] = y[c] + dt * k3[c];
      rate(tmp, k4);
      for (int c = 0; c < 3; ++c) y[c] += dt / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    }
    EXPECT_NEAR(before_rest, 1.0 - y[2], 1e-4) << toString(g);
    EXPECT_LT(before_rest, 1.0 - 1e-4) << toString(g);
    EXPECT_GT(end_of_rest, before_rest + 0.5 * (1.0 - before_rest)) << toString(g);
  }
}

TEST(MarchStudy, AWeakPersonsMarchEndsByStrengthWhereAStrongOneCompletes) {
  const fs::path dir = freshDir("strength");
  // 10 min at 1.3 m/s with 20 kg; the gait solved again after a 15 % fall of a capacity.
  const std::string route =
      "load: {mass: 20}\nroute: [{duration_min: 10}]\npace: {speed_m_s: 1.3}\n";
  const std::string gait = "{model: sagittal, intervals: 10, resolve_capacity_drop: 0.15}";
  GaitLibrary library("");
  const MarchResult weak =
      simulateMarch(loadMarchScenario(scenarioFile(
                        dir, route, "{sex: male, percentile: 50, strength_scale: 0.5}", gait)),
                    library);
  EXPECT_FALSE(weak.completed);
  ASSERT_FALSE(weak.events.empty());
  const std::string detail = weak.events.back().detail;
  EXPECT_EQ(weak.end_reason.rfind("strength_", 0), 0u) << weak.end_reason << ": " << detail;
  // No gait was feasible (Ipopt's verdict from the built-in guess), and the end names the strength
  // that bound: a DOF of the group of the end reason (not simply the weakest group), its sense,
  // when in the stride, what the motion needed and the limit.
  ASSERT_NE(detail.find("no gait"), std::string::npos) << detail;
  {
    const std::string dof_at = "the strength of ";
    const size_t at = detail.find(dof_at);
    ASSERT_NE(at, std::string::npos) << detail;
    const std::string dof = detail.substr(at + dof_at.size(),
                                          detail.find(' ', at + dof_at.size()) - at - dof_at.size());
    const auto group = physiology::jointGroupOfDof(dof);
    ASSERT_TRUE(group.has_value()) << dof;
    EXPECT_EQ(weak.end_reason, std::string("strength_") + toString(*group)) << detail;
    EXPECT_NE(detail.find("against a limit of"), std::string::npos) << detail;
  }
  EXPECT_GE(weak.gait_solves, 2);  // re-solved as the strength fell, until no gait was feasible
  EXPECT_LT(weak.end_s, 600.0);
  const MarchResult strong =
      simulateMarch(loadMarchScenario(scenarioFile(
                        dir, route, "{sex: male, percentile: 50, strength_scale: 2.0}", gait)),
                    library);
  EXPECT_TRUE(strong.completed) << strong.end_reason;
  // Over the time the weak person lasted, the strong one needed fewer gaits.
  int strong_gaits = 0;
  for (const MarchEvent& e : strong.events)
    strong_gaits +=
        e.t_s <= weak.end_s && e.name == "gait";
  EXPECT_LT(strong_gaits, weak.gait_solves);
  double weak_hip = 1.0, strong_hip = 1.0;
  for (const MarchSample& s : weak.samples)
    weak_hip = std::min(weak_hip, capacity(s, JointGroup::Hip));
  for (const MarchSample& s : strong.samples)
    strong_hip = std::min(strong_hip, capacity(s, JointGroup::Hip));
  EXPECT_GT(strong_hip, weak_hip);
}

TEST(MarchStudy, HeatWithoutWaterEndsTheMarchEarly) {
  const fs::path dir = freshDir("heat");
  GaitLibrary library("");
  const MarchResult r = simulateMarch(
      loadMarchScenario(scenarioFile(
          dir,
          "load: {mass: 20}\nroute: [{duration_min: 240}]\npace: {speed_m_s: 1.3}\n"
          "environment: {air_temp_C: 50, relative_humidity_pct: 30, solar_load_W_m2: 100}\n",
          // A strong person, whose muscles the walk does not exhaust: the heat ends the march.
          "{sex: male, percentile: 50, strength_scale: 2.0}",
          "{model: sagittal, intervals: 10, resolve_capacity_drop: 0.5}")),
      library);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(r.end_reason == "core_temperature" || r.end_reason == "body_mass_loss")
      << r.end_reason;
  EXPECT_LT(r.end_s, 240 * 60.0);
  EXPECT_NEAR(r.end_distance_m, 1.3 * r.end_s, 1e-6);
  const physiology::TimelineSample& last = r.samples.back().person;
  // It ends where the limit is entered, not at the next sample.
  if (r.end_reason == "core_temperature") {
    EXPECT_NEAR(last.core_temp_C, 39.5, 1e-3);
  }
  if (r.end_reason == "body_mass_loss") {
    EXPECT_NEAR(last.body_mass_loss_pct, 2.0, 1e-3);
  }
  EXPECT_EQ(r.samples.back().t_s, r.end_s);
}

TEST(MarchCommand, TheTimelineBalancesEnergyAndWaterAndDownhillCostsLess) {
  const fs::path dir = freshDir("command");
  const std::string file = scenarioFile(
      dir,
      "load: {mass: 10}\nroute: [{duration_min: 6, grade_pct: 0}, {duration_min: 6, grade_pct: "
      "-6}]\npace: {speed_m_s: 1.3}\ndrinking: {every_min: 4, volume_L: 0.1}\n"
      "environment: {air_temp_C: 30, relative_humidity_pct: 50}\n",
      "{sex: male, percentile: 50, strength_scale: 2.0}",
      "{model: sagittal, intervals: 10, resolve_capacity_drop: 0.5}");
  const fs::path out = dir / "out";
  const test::CommandRun run =
      test::runDhsim("march --scenario " + file + " --cache " + (dir / "gaits").string() +
                     " --out " + out.string() + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* f : {"march.sto", "physiology.sto", "motion.glb", "summary.json",
                        "gaits/00/solution.sto", "gaits/01/summary.json", "temperature.png",
                        "speed.png", "cadence_step_length.png", "residual_capacity.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const nlohmann::json s = readJson(out / "summary.json");
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_EQ(s["end_reason"], "route_completed");
  EXPECT_NEAR(s["end_distance_km"].get<double>(), 12 * 60 * 1.3 / 1000.0, 1e-9);

  // Run again from the gait library the first run filled: every gait from it, and the same
  // result byte for byte (what the library held is in timing.json alone).
  const fs::path again = dir / "again";
  const test::CommandRun warm =
      test::runDhsim("march --scenario " + file + " --cache " + (dir / "gaits").string() +
                     " --out " + again.string() + " --quiet --no-report");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  const nlohmann::json cold_timing = readJson(out / "timing.json");
  const nlohmann::json warm_timing = readJson(again / "timing.json");
  EXPECT_GT(cold_timing["gait_solves"].get<int>(), 0);
  EXPECT_EQ(warm_timing["gait_solves"], 0);
  EXPECT_EQ(warm_timing["cache_hits"], cold_timing["gait_solves"]);
  for (const char* f : {"summary.json", "march.sto", "physiology.sto", "gaits/00/solution.sto",
                        "gaits/01/summary.json"}) {
    const std::string first = fileBytes((out / f).string());
    EXPECT_FALSE(first.empty()) << f;
    EXPECT_TRUE(fileBytes((again / f).string()) == first) << f;
  }

  // motion.glb walks the route stretch by stretch: level, then downhill from 6 min (0.468 km),
  // end to end along the route and along the animation, each with the gait walked there.
  const nlohmann::json& stretches = s["motion"];
  ASSERT_GE(stretches.size(), 2u) << stretches.dump();
  EXPECT_EQ(stretches.front()["start_km"].get<double>(), 0.0);
  EXPECT_NEAR(stretches.back()["end_km"].get<double>(), s["end_distance_km"].get<double>(), 1e-9);
  bool downhill_starts_at_6_min = false;
  for (size_t i = 0; i < stretches.size(); ++i) {
    const nlohmann::json& st = stretches[i];
    EXPECT_TRUE(fs::is_directory(out / st["gait"].get<std::string>())) << st.dump();
    EXPECT_GT(st["end_km"].get<double>(), st["start_km"].get<double>());
    EXPECT_GT(st["animation_end_s"].get<double>(), st["animation_start_s"].get<double>());
    if (i == 0) continue;
    EXPECT_EQ(st["start_km"].get<double>(), stretches[i - 1]["end_km"].get<double>());
    EXPECT_GT(st["animation_start_s"].get<double>(),
              stretches[i - 1]["animation_end_s"].get<double>());
    EXPECT_NE(st["gait"], stretches[i - 1]["gait"]);
    downhill_starts_at_6_min |= std::abs(st["start_km"].get<double>() - 0.468) < 1e-9;
  }
  EXPECT_TRUE(downhill_starts_at_6_min) << stretches.dump();
  // The report follows them with the march over the route.
  const std::string report = fileBytes((out / "report.html").string());
  EXPECT_NE(report.find("Core temperature and heart rate over the route (march.sto)"),
            std::string::npos);

  // The physiology every 10 s: fine enough for the trapezoid to resolve the VO2 kinetics.
  const engine::Trajectory t = engine::readSto((out / "physiology.sto").string(), {});
  const int rate = t.findColumn("metabolic_rate_W"), sweat = t.findColumn("sweat_rate_L_h"),
            breath = t.findColumn("respiratory_water_rate_L_h");
  ASSERT_GE(breath, 0);
  double energy_J = 0.0, water_L = 0.0;
  for (int r = 1; r < t.numRows(); ++r) {
    const double dt = t.time_s()[r] - t.time_s()[r - 1];
    energy_J += 0.5 * dt * (t.value(r, rate) + t.value(r - 1, rate));
    water_L +=
        0.5 * dt / 3600.0 *
        (t.value(r, sweat) + t.value(r, breath) + t.value(r - 1, sweat) + t.value(r - 1, breath));
  }
  EXPECT_NEAR(energy_J / 4184.0, s["energy_kcal"].get<double>(),
              0.005 * s["energy_kcal"].get<double>());
  EXPECT_NEAR(water_L, s["water_loss_L"].get<double>(), 0.01 * s["water_loss_L"].get<double>());
  double drunk_L = 0.0;
  for (const auto& d : s["drinks"]) drunk_L += d["volume_L"].get<double>();
  EXPECT_NEAR(drunk_L, 0.3, 1e-12);  // at 4 and 8 and 12 min
  EXPECT_NEAR(s["water_drunk_L"].get<double>(), drunk_L, 1e-12);
  EXPECT_NEAR(s["final_water_deficit_L"].get<double>(), s["water_loss_L"].get<double>() - drunk_L,
              1e-9);

  // The march.sto rows are whole minutes (and the changes of activity), with the route's grade.
  const engine::Trajectory minutes = engine::readSto((out / "march.sto").string(), {});
  EXPECT_EQ(minutes.numRows(), 13);
  EXPECT_EQ(minutes.value(12, minutes.findColumn("grade_pct")), -6.0);
  // Downhill (-6 %) the gait predictor solves its own gait, and Pandolf's equation with Santee's
  // correction costs less than level.
  nlohmann::json level, down;
  for (const auto& e : fs::directory_iterator(out / "gaits")) {
    const nlohmann::json g = readJson(e.path() / "summary.json");
    (g["grade_pct"].get<double>() < 0.0 ? down : level) = g;
  }
  ASSERT_FALSE(down.is_null());
  ASSERT_FALSE(level.is_null());
  EXPECT_EQ(down["ipopt_status"], "Solved_To_Acceptable_Level");
  EXPECT_NEAR(down["speed_m_s"].get<double>(), 1.3, 1e-12);
  EXPECT_LT(down["pandolf_rate_W"].get<double>(), level["pandolf_rate_W"].get<double>());
}

}  // namespace
}  // namespace dhsim::studies
