// `dhsim simulate` as a user runs it: the real binary, its output, files and exit codes.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::CommandRun;
using dhsim::test::freshDir;

using dhsim::test::runDhsim;

TEST(SimulateCommand, BuiltInStandWritesItsResults) {
  const auto dir = freshDir("stand", false);
  const CommandRun run = runDhsim("simulate --scenario stand --quiet --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* f : {"states.sto", "forces.sto", "motion.glb", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(j["end_reason"], "duration");
  EXPECT_NEAR(j["simulated_s"].get<double>(), 5.0, 1e-9);
  const double weight = j["body_weight_N"].get<double>();
  EXPECT_NEAR(weight, 76.5 * 9.80665, 1e-6);
  EXPECT_NEAR(j["final_vertical_grf_N"].get<double>(), weight, 0.01 * weight);
  EXPECT_GT(j["final_pelvis_height_m"].get<double>(), 0.85);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_GT(j["steps"].get<int>(), 0);
  const nlohmann::json timing = nlohmann::json::parse(std::ifstream(dir / "timing.json"));
  for (const char* key : {"wall_s", "real_time_factor"}) {
    EXPECT_GT(timing[key].get<double>(), 0.0) << key;
    EXPECT_FALSE(j.contains(key)) << key << " would make summary.json differ between runs";
  }
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream is(file, std::ios::binary);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

/// The same scenario twice gives byte-identical summary.json and .sto files.
TEST(SimulateCommand, TheSameInputGivesByteIdenticalResults) {
  const auto a = freshDir("same_a", false), b = freshDir("same_b", false);
  ASSERT_EQ(runDhsim("simulate --scenario drop --quiet --out " + a.string()).exit_code, 0);
  ASSERT_EQ(runDhsim("simulate --scenario drop --quiet --out " + b.string()).exit_code, 0);
  for (const char* f : {"summary.json", "states.sto", "forces.sto"}) {
    const std::string first = fileBytes(a / f);
    EXPECT_FALSE(first.empty()) << f;
    EXPECT_TRUE(first == fileBytes(b / f)) << f << " differs between two runs";
  }
}

TEST(SimulateCommand, BuiltInDropFallsOntoKneesHandsAndElbows) {
  const auto dir = freshDir("drop", false);
  const CommandRun run = runDhsim("simulate --scenario drop --quiet --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const std::string reason = j["end_reason"];
  EXPECT_EQ(reason.rfind("fall: ", 0), 0u) << reason;
  EXPECT_EQ(j["contact_spheres"], 12 + 6);
  std::ifstream forces(dir / "forces.sto");
  const std::string text((std::istreambuf_iterator<char>(forces)),
                         std::istreambuf_iterator<char>());
  for (const char* col : {"grf/knee_r/z", "grf/hand_l/z", "grf/elbow_r/z", "cop/foot_l/y"}) {
    EXPECT_NE(text.find(col), std::string::npos) << col;
  }
}

TEST(SimulateCommand, BadScenarioNamesTheFieldAndWritesNothing) {
  const auto scenarios = freshDir("scenarios");
  struct Case {
    std::string yaml, expect;
  };
  const Case cases[] = {
      {"simulation: {duration: -1}\n", "simulation.duration = -1: must lie in [0.001, 86400] s"},
      {"simulation: {integrator: leapfrog}\n", "simulation.integrator"},
      {"controller: {type: telepathy}\n", "controller.type: 'telepathy'"},
      {"controller: {type: tracking}\n", "controller.file: missing field"},
      {"avatar: {stature: 2.9, mass: 80}\n", "avatar.stature = 2.9: must lie in [1, 2.3] m"},
      {"contact: {feet: maybe}\n", "contact.feet: 'maybe' is not true or false"},
      {"initial: {posture: {tail: 10}}\n", "initial.posture.tail: unknown DOF"},
      {"equipment: [{name: pack, segment: wing, mass: 10, point: hip_point}]\n",
       "unknown segment 'wing'"},
      {"simulation: {durration: 5}\n", "simulation.durration: unknown field"},
      {"simulation: [1, 2\n", "not valid YAML"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const auto file = scenarios / ("bad" + std::to_string(i++) + ".yaml");
    std::ofstream(file) << c.yaml;
    const auto dir = freshDir("bad_scenario", false);
    const CommandRun run =
        runDhsim("simulate --quiet --scenario " + file.string() + " --out " + dir.string());
    EXPECT_EQ(run.exit_code, 2) << c.yaml << run.output;
    EXPECT_NE(run.output.find(c.expect), std::string::npos) << c.yaml << "\n" << run.output;
    EXPECT_NE(run.output.find(file.string()), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.yaml;
  }
  EXPECT_NE(runDhsim("simulate --scenario /nonexistent.yaml --out /tmp/x").exit_code, 0);
}

}  // namespace

namespace {

TEST(SimulateCommand, TimedPushTopplesTheStander) {
  const auto dir = freshDir("push_scenarios");
  const std::string base =
      "avatar: {sex: male, percentile: 50}\ncontact: {feet: true}\npassive: {enabled: true}\n"
      "initial: {posture: {ankle_dorsiflexion_r: 3, ankle_dorsiflexion_l: 3, pelvis_tilt: 3}}\n"
      "controller: {type: posture_hold}\n"
      "simulation: {duration: 2.0, integrator: cpodes, fall_height: 0.6}\n";
  std::ofstream(dir / "calm.yaml") << base;
  std::ofstream(dir / "push.yaml") << base
                                   << "loads: [{point: hip_point, time: [0.2, 0.25, 0.55, 0.6], "
                                      "force: [[0,0,0], [400,0,0], [400,0,0], [0,0,0]]}]\n";
  std::ofstream(dir / "badpush.yaml")
      << base << "loads: [{point: hip_point, time: [0.5, 0.2], force: [[1,0,0], [0,0,0]]}]\n";
  auto run = [&](const std::string& scenario) {
    const auto out = freshDir(scenario, false);
    const CommandRun r = runDhsim("simulate --quiet --scenario " +
                                  (dir / (scenario + ".yaml")).string() + " --out " + out.string());
    return std::make_pair(r, out);
  };
  const auto [calm, calm_dir] = run("calm");
  ASSERT_EQ(calm.exit_code, 0) << calm.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(calm_dir / "summary.json"))["end_reason"],
            "duration");
  const auto [push, push_dir] = run("push");
  ASSERT_EQ(push.exit_code, 0) << push.output;
  const std::string reason =
      nlohmann::json::parse(std::ifstream(push_dir / "summary.json"))["end_reason"];
  EXPECT_EQ(reason.rfind("fall: ", 0), 0u) << reason;
  const auto [bad, bad_dir] = run("badpush");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("loads[0].time[1]: times must increase"), std::string::npos)
      << bad.output;
}

}  // namespace

namespace {

TEST(SimulateCommand, AFolderGivenAsTheScenarioIsRefusedAsUnreadable) {
  const auto dir = freshDir("folder_as_scenario");
  const CommandRun run =
      runDhsim("simulate --scenario " + dir.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(dir.string() + ": cannot open the file"), std::string::npos)
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(SimulateCommand, AScenarioNameTooLongForAFileIsRefusedAsUnreadable) {
  const auto dir = freshDir("long_scenario_name");
  const std::string name(300, 'w');
  const CommandRun run =
      runDhsim("simulate --scenario " + name + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(name + ": cannot open the file"), std::string::npos) << run.output;
}

}  // namespace
