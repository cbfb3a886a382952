// `dhsim physiology` and `dhsim endurance` as a user runs them: the real binary, its output, files
// and exit codes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulation/trajectory_io.h"
#include "physiology/joint_group.h"
#include "physiology/person_strength.h"
#include "studies/common/time_series_plot.h"
#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::CommandRun;
using dhsim::test::freshDir;

using dhsim::test::runDhsim;


bool startsWithPngSignature(const std::filesystem::path& file) {
  std::ifstream is(file, std::ios::binary);
  char header[8] = {};
  is.read(header, 8);
  return is && std::string(header, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

const char* const kPlots[] = {"vo2.png",        "heart_rate.png",       "temperature.png",
                              "sweat_rate.png", "water_deficit.png",    "energy.png",
                              "psi.png",        "residual_capacity.png"};

TEST(TimeSeriesPlot, WritesAPngAndRejectsBadInput) {
  const auto dir = freshDir("plot");
  const std::string png = (dir / "sine.png").string();
  std::vector<double> x, a, b;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(0.1 * i);
    a.push_back(std::sin(0.1 * i));
    b.push_back(std::cos(0.1 * i));
  }
  dhsim::studies::plotTimeSeries(png, "Sine #1", "time (s)", "value (1)", x, {a, b},
                                 {"sin", "cos"});
  EXPECT_TRUE(startsWithPngSignature(png));
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  EXPECT_THROW(dhsim::studies::plotTimeSeries(png, "t", "x", "y", x, {{1.0, 2.0}}),
               std::invalid_argument);
  EXPECT_THROW(dhsim::studies::plotTimeSeries(png, "t", "x", "y", x, {a}, {"a", "b"}),
               std::invalid_argument);
  EXPECT_THROW(
      dhsim::studies::plotTimeSeries((dir / "missing" / "x.png").string(), "t", "x", "y", x, {a}),
      std::runtime_error);
}

TEST(EnduranceCommand, HelpDescribesEveryFlag) {
  const CommandRun endurance = runDhsim("endurance --help");
  EXPECT_EQ(endurance.exit_code, 0);
  for (const char* flag : {"--joint", "--load", "--rest", "--json"})
    EXPECT_NE(endurance.output.find(flag), std::string::npos) << flag;
  const CommandRun physiology = runDhsim("physiology --help");
  EXPECT_EQ(physiology.exit_code, 0);
  for (const char* flag : {"--scenario", "--out", "--quiet", "hot-march"})
    EXPECT_NE(physiology.output.find(flag), std::string::npos) << flag;
}

TEST(EnduranceCommand, ShoulderMatchesTheClosedForm) {
  const auto p = dhsim::physiology::fatigueParameters(dhsim::physiology::JointGroup::Shoulder);
  const double published_s[] = {274.0, 58.0, 14.0};  // physiology.md
  const double loads[] = {0.2, 0.5, 0.8};
  for (int i = 0; i < 3; ++i) {
    char args[64];
    std::snprintf(args, sizeof args, "endurance --joint shoulder --load %g --json", loads[i]);
    const CommandRun run = runDhsim(args, "2>/dev/null");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const nlohmann::json j = nlohmann::json::parse(run.output);
    EXPECT_EQ(j["joint"], "shoulder");
    EXPECT_DOUBLE_EQ(j["load"].get<double>(), loads[i]);
    const double endurance_s = j["endurance_s"].get<double>();
    EXPECT_NEAR(endurance_s, dhsim::physiology::enduranceTime_s(p, loads[i]), 0.01 * endurance_s)
        << loads[i];
    EXPECT_NEAR(endurance_s, published_s[i], 0.01 * published_s[i]) << loads[i];
    EXPECT_FALSE(j.contains("work_s"));
  }
}

TEST(EnduranceCommand, RestBetweenHoldsLengthensEndurance) {
  const CommandRun sustained = runDhsim("endurance --joint elbow --load 0.5 --json", "2>/dev/null");
  const CommandRun intermittent =
      runDhsim("endurance --joint elbow --load 0.5 --rest 10,5 --json", "2>/dev/null");
  ASSERT_EQ(sustained.exit_code, 0) << sustained.output;
  ASSERT_EQ(intermittent.exit_code, 0) << intermittent.output;
  const nlohmann::json s = nlohmann::json::parse(sustained.output);
  const nlohmann::json i = nlohmann::json::parse(intermittent.output);
  EXPECT_DOUBLE_EQ(i["work_s"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(i["rest_s"].get<double>(), 5.0);
  EXPECT_GT(i["endurance_s"].get<double>(), 1.5 * s["endurance_s"].get<double>());

  const CommandRun text = runDhsim("endurance --joint shoulder --load 0.5");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.output.find("endurance 5"), std::string::npos) << text.output;
}

TEST(EnduranceCommand, SustainableLoadHasNoEndurance) {
  const CommandRun run = runDhsim("endurance --joint shoulder --load 0.05 --json", "2>/dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  EXPECT_TRUE(j["endurance_s"].is_null());
  EXPECT_TRUE(j["sustainable"].get<bool>());
}

TEST(EnduranceCommand, BadInputExitsTwoWithAMessage) {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"endurance --joint wrist --load 0.5", "wrist"},
      {"endurance --joint shoulder --load 0", "--load"},
      {"endurance --joint shoulder --load 1.5", "--load: 1.5 is outside [1e-06, 1]"},
      {"endurance --joint shoulder --load -0.2", "--load"},
      {"endurance --joint shoulder --load 0.5 --rest 10", "WORK_S,REST_S"},
      {"endurance --joint shoulder --load 0.5 --rest 10,x", "REST_S"},
      {"endurance --joint shoulder --load 0.5 --rest 0,5",
       "WORK_S = 0: must lie in [0.1, 86400] s"},
      {"endurance --joint shoulder --load 0.5 --rest 10,-1",
       "REST_S = -1: must lie in [0, 86400] s"},
      {"endurance --load 0.5", "--joint"},
  };
  for (const Case& c : cases) {
    const CommandRun run = runDhsim(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
  }
}

/// A 1 h walk in the heat with drinks and a shoulder hold that fails early.
void writeShortScenario(const std::filesystem::path& file) {
  std::ofstream(file) << R"(person: {sex: male, age_years: 25, mass_kg: 75}
environment: {air_temp_C: 35, relative_humidity_pct: 40, carried_load_kg: 20}
demand:
  - {time_s: 0, kind: walking, speed_m_s: 1.34, target_load: {shoulder: 0.5}}
  - {time_s: 1800, kind: walking, speed_m_s: 1.5}
drinks:
  - {time_s: 1200, volume_L: 0.15}
  - {time_s: 2400, volume_L: 0.15}
duration_s: 3600
)";
}

TEST(PhysiologyCommand, WritesTimelinePlotsAndSummary) {
  const auto dir = freshDir("short");
  writeShortScenario(dir / "walk.yaml");
  const auto out = dir / "out";
  const CommandRun run =
      runDhsim("physiology --scenario " + (dir / "walk.yaml").string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("simulated 1.00 h"), std::string::npos) << run.output;

  const dhsim::engine::Trajectory t = dhsim::engine::readSto((out / "physiology.sto").string(), {});
  ASSERT_GT(t.numRows(), 100);
  EXPECT_DOUBLE_EQ(t.time_s().front(), 0.0);
  EXPECT_NEAR(t.time_s().back(), 3600.0, 1e-9);
  for (const char* c : {"vo2_L_min", "hr_bpm", "core_temp_C", "skin_temp_C", "sweat_rate_L_h",
                        "water_deficit_L", "energy_kJ", "metabolic_rate_W", "psi",
                        "residual_capacity_shoulder", "residual_capacity_ankle"}) {
    EXPECT_GE(t.findColumn(c), 0) << c;
  }
  for (const char* plot : kPlots) {
    EXPECT_TRUE(startsWithPngSignature(out / plot)) << plot;
  }

  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_NEAR(s["duration_s"].get<double>(), 3600.0, 1e-9);
  const int mr = t.findColumn("metabolic_rate_W");
  double energy_J = 0.0;
  for (int r = 1; r < t.numRows(); ++r) {
    energy_J += 0.5 * (t.value(r, mr) + t.value(r - 1, mr)) * (t.time_s()[r] - t.time_s()[r - 1]);
  }
  const double energy_kcal = s["energy_kcal"].get<double>();
  EXPECT_NEAR(energy_kcal, energy_J / 4184.0, 0.01 * energy_kcal);
  EXPECT_GT(energy_kcal, 200.0);
  EXPECT_GT(s["water_loss_L"].get<double>(), 0.0);
  EXPECT_GT(s["body_mass_loss_pct"].get<double>(), 0.0);
  EXPECT_GT(s["peak_core_temp_C"].get<double>(), 37.0);
  EXPECT_GT(s["peak_hr_bpm"].get<double>(), 80.0);
  EXPECT_GT(s["mean_vo2_L_min"].get<double>(), 0.5);
  ASSERT_TRUE(s["events"].is_array());
  bool shoulder_failed = false;
  for (const auto& e : s["events"]) {
    ASSERT_TRUE(e.contains("name") && e.contains("time_s")) << e.dump();
    if (e["name"] == "task_failure_shoulder") {
      shoulder_failed = true;
      EXPECT_NEAR(e["time_s"].get<double>(), 58.0, 3.0);
    }
  }
  EXPECT_TRUE(shoulder_failed) << s["events"].dump();
}

/// The integrator stopped by its step limit: the folder says the run failed and why, and holds no
/// timeline; an earlier result there is replaced by that statement, not mixed with it.
TEST(PhysiologyCommand, AnIntegratorFailureIsASealedFailure) {
  const auto dir = freshDir("cvode_failure");
  writeShortScenario(dir / "walk.yaml");
  ASSERT_EQ(runDhsim("physiology --quiet --scenario " + (dir / "walk.yaml").string() + " --out " +
                  (dir / "out").string())
                .exit_code,
            0);
  std::ofstream(dir / "walk.yaml", std::ios::app) << "solver: {max_steps: 2}\n";
  const CommandRun run = runDhsim("physiology --quiet --scenario " + (dir / "walk.yaml").string() +
                               " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  EXPECT_EQ(s["status"], "failed");
  EXPECT_NE(s["message"].get<std::string>().find("CV_TOO_MUCH_WORK"), std::string::npos)
      << s.dump(2);
  for (const char* file : {"physiology.sto", "vo2.png", "timing.json"})
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / file)) << file;
}

TEST(PhysiologyCommand, BeyondTheModelsRangeTheRunEndsWithItsReasonAndNoResults) {
  // 4999 W in 60 C: the core passes 42 C within the hour (it used to run on to 106 C).
  const auto dir = freshDir("out_of_range");
  std::ofstream(dir / "hot.yaml")
      << "duration_s: 36000\nenvironment: {air_temp_C: 60}\n"
         "demand: [{time_s: 0, kind: metabolic_rate, metabolic_rate_W: 4999}]\n";
  const CommandRun run = runDhsim("physiology --quiet --scenario " + (dir / "hot.yaml").string() +
                               " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("core_temperature_above_model_range"), std::string::npos) << run.output;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  EXPECT_EQ(s["status"], "out_of_range");
  EXPECT_EQ(s["end_reason"], "core_temperature_above_model_range");
  EXPECT_LT(s["end_time_s"].get<double>(), 3600.0);
  for (const char* file : {"physiology.sto", "vo2.png", "timing.json"})
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / file)) << file;
}

/// The same scenario twice gives byte-identical summary.json and physiology.sto.
TEST(PhysiologyCommand, TheSameInputGivesByteIdenticalResults) {
  const auto dir = freshDir("same");
  writeShortScenario(dir / "walk.yaml");
  auto bytes = [](const std::filesystem::path& file) {
    std::ifstream is(file, std::ios::binary);
    std::ostringstream os;
    os << is.rdbuf();
    return os.str();
  };
  for (const char* out : {"a", "b"}) {
    ASSERT_EQ(runDhsim("physiology --quiet --scenario " + (dir / "walk.yaml").string() + " --out " +
                    (dir / out).string())
                  .exit_code,
              0);
  }
  for (const char* file : {"summary.json", "physiology.sto"}) {
    EXPECT_FALSE(bytes(dir / "a" / file).empty()) << file;
    EXPECT_TRUE(bytes(dir / "a" / file) == bytes(dir / "b" / file)) << file << " differs";
  }
}

TEST(PhysiologyCommand, BuiltInHotMarch) {
  const auto out = freshDir("hot-march");
  const CommandRun run =
      runDhsim("physiology --quiet --scenario hot-march --out " + out.string(), "2>/dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("hot-march"), std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_NEAR(s["duration_s"].get<double>(), 4 * 3600.0, 1e-6);
  EXPECT_GT(s["water_loss_L"].get<double>(), 1.0);
  EXPECT_EQ(s["drinks"].size(), 7u);
  // Compensable heat with drinking: no limit is reached (core 39.5 C, 2 % body mass, maximal heart
  // rate, VO2max), and the summary's peaks say why.
  EXPECT_EQ(s["events"], nlohmann::json::array()) << s["events"].dump();
  EXPECT_LT(s["peak_core_temp_C"].get<double>(), 39.5);
  EXPECT_LT(s["body_mass_loss_pct"].get<double>(), 2.0);
  EXPECT_LT(s["peak_hr_bpm"].get<double>(), 220.0 - 25.0);
  // Four hours of Pandolf's 411.1 W (70 kg, 30 kg load, 1.34 m/s, level, paved): the demanded
  // energy exactly, the aerobic energy less the oxygen deficit of the first minutes.
  const double pandolf_kcal = 411.1 * 4 * 3600 / 4184.0;
  EXPECT_NEAR(s["demand_energy_kcal"].get<double>(), pandolf_kcal, 0.5);
  EXPECT_LT(s["energy_kcal"].get<double>(), s["demand_energy_kcal"].get<double>());
  EXPECT_GT(s["energy_kcal"].get<double>(), 0.995 * pandolf_kcal);
  for (const char* plot : kPlots) EXPECT_TRUE(startsWithPngSignature(out / plot)) << plot;
}

TEST(PhysiologyCommand, MalformedScenarioExitsTwoNamingTheFieldAndWritesNothing) {
  struct Case {
    const char* yaml;
    const char* field;
  };
  const Case cases[] = {
      {"environment: {relative_humidity_pct: 150}\nduration_s: 600\n", "relative_humidity_pct"},
      {"person: {mass_kg: -70}\nduration_s: 600\n", "mass_kg"},
      {"environment: {air_temprature_C: 30}\nduration_s: 600\n", "air_temprature_C"},
      {"demand: [{time_s: 0, kind: walking, speed_m_s: 1}, {time_s: 0, kind: rest}]\n"
       "duration_s: 600\n",
       "demand[1].time_s"},
      {"environment: {air_temp_C: 30}\n", "duration_s"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const auto dir = freshDir("bad" + std::to_string(i++));
    std::ofstream(dir / "bad.yaml") << c.yaml;
    const auto out = dir / "out";
    const CommandRun run =
        runDhsim("physiology --scenario " + (dir / "bad.yaml").string() + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << c.yaml << run.output;
    EXPECT_NE(run.output.find(c.field), std::string::npos) << c.yaml << run.output;
    EXPECT_FALSE(std::filesystem::exists(out / "summary.json")) << c.yaml;
    EXPECT_FALSE(std::filesystem::exists(out / "physiology.sto")) << c.yaml;
  }
  // A results folder holding what dhsim did not write is refused before any work, untouched.
  const auto dir = freshDir("blocked");
  writeShortScenario(dir / "walk.yaml");
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out" / "notes.txt") << "mine\n";
  const CommandRun blocked = runDhsim("physiology --scenario " + (dir / "walk.yaml").string() +
                                   " --out " + (dir / "out").string());
  EXPECT_EQ(blocked.exit_code, 2) << blocked.output;
  EXPECT_NE(blocked.output.find((dir / "out").string() + ": holds files but no summary.json"),
            std::string::npos)
      << blocked.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "notes.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "physiology.sto"));

  // A rerun into an earlier result replaces it whole: nothing of the earlier run stays beside it.
  std::filesystem::remove_all(dir / "out");
  ASSERT_EQ(runDhsim("physiology --quiet --scenario " + (dir / "walk.yaml").string() + " --out " +
                  (dir / "out").string())
                .exit_code,
            0);
  std::ofstream(dir / "out" / "stale.png") << "from an earlier version\n";
  ASSERT_EQ(runDhsim("physiology --quiet --scenario " + (dir / "walk.yaml").string() + " --out " +
                  (dir / "out").string())
                .exit_code,
            0);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "stale.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));

  const CommandRun missing = runDhsim("physiology --scenario /nonexistent/x.yaml --out /tmp/x");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/x.yaml"), std::string::npos) << missing.output;
}

TEST(PhysiologyCommand, MotionDrivenDemandIsTheSantosEstimate) {
  const auto dir = freshDir("motion");
  // One DOF at a constant 40 N m and 1.5 rad/s for 2 s, sampled at 100 Hz.
  constexpr double kTau_Nm = 40.0, kSpeed_rad_s = 1.5, kH_W_Nm = 0.5;
  dhsim::engine::Trajectory motion({"q/knee_flexion_r", "u/knee_flexion_r", "tau/knee_flexion_r"});
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    Eigen::VectorXd row(3);
    row << kSpeed_rad_s * t, kSpeed_rad_s, kTau_Nm;
    motion.append(t, row);
  }
  dhsim::engine::writeSto(motion, (dir / "motion.sto").string(), [](const std::string& c) {
    return c.rfind("q/", 0) == 0 || c.rfind("u/", 0) == 0;
  });
  std::ofstream(dir / "lever.yaml") << R"(
person: {sex: male, age_years: 25, mass_kg: 70, stature_m: 1.75}
environment: {air_temp_C: 22, relative_humidity_pct: 50}
motion: {file: motion.sto, maintenance_W_Nm: 0.5, max_torque_Nm: 200}
duration_s: 2
)";
  const auto out = dir / "out";
  const CommandRun run =
      runDhsim("physiology --scenario " + (dir / "lever.yaml").string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // Mifflin-St Jeor basal rate: 10 m + 6.25 h_cm - 5 age + 5 kcal/day.
  const double basal_W = (10.0 * 70.0 + 6.25 * 175.0 - 5.0 * 25.0 + 5.0) * 4184.0 / 86400.0;
  const double rate_W = kTau_Nm * kSpeed_rad_s + kH_W_Nm * kTau_Nm + basal_W;
  const dhsim::engine::Trajectory t = dhsim::engine::readSto((out / "physiology.sto").string(), {});
  const int mr = t.findColumn("demand_metabolic_rate_W");
  ASSERT_GE(mr, 0);
  for (int r = 0; r < t.numRows(); ++r) EXPECT_NEAR(t.value(r, mr), rate_W, 1e-9 * rate_W) << r;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_NEAR(s["duration_s"].get<double>(), 2.0, 1e-9);
  const double expected_kcal = rate_W * 2.0 / 4184.0;
  EXPECT_NEAR(s["demand_energy_kcal"].get<double>(), expected_kcal, 0.01 * expected_kcal);
  // The aerobic energy lags: over 2 s VO2 has barely left rest.
  EXPECT_LT(s["energy_kcal"].get<double>(), s["demand_energy_kcal"].get<double>());
  EXPECT_GT(s["o2_deficit_L"].get<double>(), 0.0);
  for (const char* key : {"energy_kcal", "demand_energy_kcal", "o2_deficit_L", "peak_target_load"})
    EXPECT_TRUE(s["definitions"].contains(key)) << key;
  EXPECT_NEAR(s["peak_target_load"]["knee"].get<double>(), kTau_Nm / 200.0, 1e-12);
  // 40 of 200 N m: the knee works at 20 % of its strength.
  EXPECT_LT(s["min_residual_capacity"]["knee"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["min_residual_capacity"]["shoulder"].get<double>(), 1.0);

  // A DOF whose joint group the name does not say must be given one.
  dhsim::engine::Trajectory odd({"q/gizmo", "u/gizmo", "tau/gizmo"});
  odd.append(0.0, Eigen::Vector3d(0.0, 1.0, 5.0));
  odd.append(1.0, Eigen::Vector3d(1.0, 1.0, 5.0));
  dhsim::engine::writeSto(odd, (dir / "odd.sto").string(), {});
  std::ofstream(dir / "odd.yaml") << "motion: {file: odd.sto}\nduration_s: 1\n";
  const CommandRun bad = runDhsim("physiology --scenario " + (dir / "odd.yaml").string() + " --out " +
                               out.string() + "_odd");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("motion.dofs.gizmo.group"), std::string::npos) << bad.output;
  std::ofstream(dir / "missing.yaml") << "motion: {file: nothing.sto}\nduration_s: 1\n";
  const CommandRun missing = runDhsim("physiology --scenario " + (dir / "missing.yaml").string() +
                                   " --out " + out.string() + "_missing");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("nothing.sto"), std::string::npos) << missing.output;
}

TEST(PhysiologyCommand, MotionWithoutStrengthUsesTheJointStrengthModel) {
  const auto dir = freshDir("strength");
  // The right knee holds 40 N m at 30 deg of flexion, still, for 2 s.
  constexpr double kTau_Nm = 40.0, kKnee_rad = 30.0 * M_PI / 180.0;
  dhsim::engine::Trajectory motion({"q/knee_flexion_r", "u/knee_flexion_r", "tau/knee_flexion_r"});
  for (int k = 0; k <= 200; ++k) motion.append(0.01 * k, Eigen::Vector3d(kKnee_rad, 0.0, kTau_Nm));
  dhsim::engine::writeSto(motion, (dir / "hold.sto").string(), [](const std::string& c) {
    return c.rfind("q/", 0) == 0 || c.rfind("u/", 0) == 0;
  });
  std::ofstream(dir / "hold.yaml") << R"(
person: {sex: female, age_years: 30, mass_kg: 62, stature_m: 1.65}
motion: {file: hold.sto}
duration_s: 2
)";
  const auto out = dir / "out";
  const CommandRun run =
      runDhsim("physiology --scenario " + (dir / "hold.yaml").string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // The capacity the forward simulator allows this woman's knee there (Anderson et al. 2007
  // knee flexion, women's peak), from the strength model directly.
  dhsim::physiology::Person p;
  p.sex = dhsim::models::Sex::Female;
  p.age_years = 30.0;
  p.mass_kg = 62.0;
  p.stature_m = 1.65;
  const auto strength = dhsim::physiology::personJointStrength(p, false);
  double capacity_Nm = 0.0;
  for (int d = 0; d < strength->numDofs(); ++d)
    if (strength->dofName(d) == "knee_flexion_r")
      capacity_Nm = strength->maxTorque(d, kKnee_rad, 0.0);
  ASSERT_GT(capacity_Nm, 10.0);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_NEAR(s["peak_target_load"]["knee"].get<double>(), kTau_Nm / capacity_Nm, 1e-3);

  // A DOF the built-in avatars do not have needs its strength.
  dhsim::engine::Trajectory odd({"q/gizmo", "u/gizmo", "tau/gizmo"});
  odd.append(0.0, Eigen::Vector3d(0.0, 1.0, 5.0));
  odd.append(1.0, Eigen::Vector3d(1.0, 1.0, 5.0));
  dhsim::engine::writeSto(odd, (dir / "odd.sto").string(), {});
  std::ofstream(dir / "odd.yaml")
      << "motion: {file: odd.sto, dofs: {gizmo: {group: hand}}}\nduration_s: 1\n";
  const CommandRun bad = runDhsim("physiology --scenario " + (dir / "odd.yaml").string() + " --out " +
                               out.string() + "_odd");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("motion.dofs.gizmo.max_torque_Nm"), std::string::npos) << bad.output;
  std::ofstream(dir / "odd_ok.yaml")
      << "motion: {file: odd.sto, dofs: {gizmo: {group: hand, max_torque_Nm: 10}}}\n"
         "duration_s: 1\n";
  const CommandRun ok = runDhsim("physiology --scenario " + (dir / "odd_ok.yaml").string() +
                              " --out " + out.string() + "_odd_ok");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(PhysiologyCommand, HotMarchReportsProgressOnStderrOnly) {
  const auto dir = freshDir("progress");
  const auto out = dir / "out";
  const auto stdout_file = dir / "stdout.txt";
  // Captures stderr; stdout goes to a file.
  const CommandRun run = runDhsim("physiology --scenario hot-march --out " + out.string(),
                               "2>&1 >" + stdout_file.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream err(run.output);
  std::vector<double> hours;
  for (std::string line; std::getline(err, line);) {
    double done = 0.0, total = 0.0;
    if (std::sscanf(line.c_str(), "dhsim physiology: simulated %lf / %lf h", &done, &total) == 2) {
      EXPECT_DOUBLE_EQ(total, 4.0) << line;
      hours.push_back(done);
    }
  }
  ASSERT_GE(hours.size(), 24u) << run.output;
  for (size_t i = 1; i < hours.size(); ++i) {
    EXPECT_GT(hours[i], hours[i - 1]);
    EXPECT_LE(hours[i] - hours[i - 1], 10.0 / 60.0 + 0.006);
  }
  EXPECT_DOUBLE_EQ(hours.back(), 4.0);

  std::ifstream is(stdout_file);
  std::ostringstream stdout_text;
  stdout_text << is.rdbuf();
  const std::string text = stdout_text.str();
  EXPECT_EQ(text.find("simulated"), std::string::npos) << text;
  ASSERT_EQ(text.rfind("hot-march: ", 0), 0u) << text;
  double duration_h = 0.0, kcal = 0.0;
  ASSERT_EQ(std::sscanf(text.c_str(), "hot-march: %lf h, %lf kcal", &duration_h, &kcal), 2) << text;
  EXPECT_DOUBLE_EQ(duration_h, 4.0);
  // The printed aerobic energy: four hours of Pandolf's 411.1 W less the start's oxygen deficit.
  EXPECT_NEAR(kcal, 411.1 * 4 * 3600 / 4184.0, 0.005 * 1415.0);
  EXPECT_NE(text.find("wrote " + out.string()), std::string::npos) << text;
}

}  // namespace
