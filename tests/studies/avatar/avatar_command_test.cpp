// `dhsim avatar` as a user runs it: the real binary, its output, files and exit codes.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/studies/dhsim_runner.h"

namespace {

using dhsim::test::CommandRun;

CommandRun dhsim(const std::string& args) {
  return dhsim::test::runDhsim(args);
}

std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "dhsim_cli_test" / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(AvatarCommand, HelpDescribesEveryFlag) {
  const CommandRun top = dhsim("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.output.find("avatar"), std::string::npos);
  const CommandRun help = dhsim("avatar --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag :
       {"--sex", "--percentile", "--stature", "--mass", "--model", "--hands", "--out", "--json"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

TEST(AvatarCommand, JsonSummaryOfTheDefaultAvatar) {
  const CommandRun run = dhsim("avatar --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["dof"], 55);
  EXPECT_NEAR(j["mass_kg"].get<double>(), 76.5, 1e-9);
  EXPECT_NEAR(j["stature_m"].get<double>(), 1.715, 1e-12);
  const double com = j["com_height_m"].get<double>() / 1.715;
  EXPECT_GT(com, 0.53);
  EXPECT_LT(com, 0.58);
  EXPECT_EQ(j["branches"]["spine"], 12);
  EXPECT_EQ(j["branches"]["neck"], 5);
  EXPECT_LT(j["bodies"].get<int>(), 55);  // merged mobilizers
  EXPECT_EQ(dhsim("avatar --hands --json --percentile 95 --sex female").exit_code, 0);
  const nlohmann::json h = nlohmann::json::parse(dhsim("avatar --hands --json").output);
  EXPECT_EQ(h["dof"], 105);
}

TEST(AvatarCommand, OutWritesModelGlbAndSummaryThatReload) {
  const auto dir = freshDir("out");
  const CommandRun run = dhsim("avatar --percentile 5 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* f : {"avatar.yaml", "avatar.glb", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const CommandRun again = dhsim("avatar --json --model " + (dir / "avatar.yaml").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const nlohmann::json a = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  const nlohmann::json b = nlohmann::json::parse(again.output);
  EXPECT_EQ(a["dof"], b["dof"]);
  EXPECT_NEAR(a["mass_kg"].get<double>(), 55.0, 1e-9);
  EXPECT_NEAR(b["mass_kg"].get<double>(), 55.0, 1e-9);
  EXPECT_NEAR(a["com_height_m"].get<double>(), b["com_height_m"].get<double>(), 1e-12);
}

TEST(AvatarCommand, BadInputGetsAClearMessageAndNoResults) {
  struct Case {
    std::string args, expect;
  };
  const auto bad_file = std::filesystem::temp_directory_path() / "dhsim_cli_test" / "bad.yaml";
  std::filesystem::create_directories(bad_file.parent_path());
  std::ofstream(bad_file)
      << "units: {length: stature, mass: body_mass, angle: deg}\nbranches:\n"
         "  - {name: a, parent: nowhere, rows: [{name: j, type: revolute, theta: 0, "
         "d: 0, a: 0, alpha: 0, lower: -1, upper: 1, neutral: 0, stiffness: 0}]}\n";
  const Case cases[] = {
      {"avatar --stature 3 --mass 70", "--stature: 3 is outside [1, 2.3] m"},
      {"avatar --stature 1.8 --mass 400", "--mass: 400 is outside [20, 250] kg"},
      {"avatar --stature 1.8", "--stature and --mass go together"},
      {"avatar --percentile 40", "percentile = 40"},
      {"avatar --sex other", "--sex = 'other'"},
      {"avatar --model /nonexistent/avatar.yaml", "cannot open"},
      {"avatar --model " + bad_file.string(), "unknown parent 'nowhere'"},
      {"avatar --conversion fancy", "--conversion = 'fancy'"},
  };
  for (const Case& c : cases) {
    const auto dir = freshDir("bad");
    const CommandRun run = dhsim(c.args + " --out " + dir.string());
    EXPECT_NE(run.exit_code, 0) << c.args;
    EXPECT_NE(run.output.find(c.expect), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.args;
  }
  EXPECT_NE(dhsim("avatar --no-such-flag").exit_code, 0);
}

}  // namespace

namespace {

TEST(SimulateCommand, BuiltInStandWritesItsResults) {
  const auto dir = freshDir("stand");
  const CommandRun run = dhsim("simulate --scenario stand --quiet --out " + dir.string());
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
  const auto a = freshDir("same_a"), b = freshDir("same_b");
  ASSERT_EQ(dhsim("simulate --scenario drop --quiet --out " + a.string()).exit_code, 0);
  ASSERT_EQ(dhsim("simulate --scenario drop --quiet --out " + b.string()).exit_code, 0);
  for (const char* f : {"summary.json", "states.sto", "forces.sto"}) {
    const std::string first = fileBytes(a / f);
    EXPECT_FALSE(first.empty()) << f;
    EXPECT_TRUE(first == fileBytes(b / f)) << f << " differs between two runs";
  }
}

TEST(SimulateCommand, BuiltInDropFallsOntoKneesHandsAndElbows) {
  const auto dir = freshDir("drop");
  const CommandRun run = dhsim("simulate --scenario drop --quiet --out " + dir.string());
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
  const auto scenarios = std::filesystem::temp_directory_path() / "dhsim_cli_test" / "scenarios";
  std::filesystem::create_directories(scenarios);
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
    const auto dir = freshDir("bad_scenario");
    const CommandRun run =
        dhsim("simulate --quiet --scenario " + file.string() + " --out " + dir.string());
    EXPECT_EQ(run.exit_code, 2) << c.yaml << run.output;
    EXPECT_NE(run.output.find(c.expect), std::string::npos) << c.yaml << "\n" << run.output;
    EXPECT_NE(run.output.find(file.string()), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.yaml;
  }
  EXPECT_NE(dhsim("simulate --scenario /nonexistent.yaml --out /tmp/x").exit_code, 0);
}

}  // namespace

namespace {

TEST(SimulateCommand, TimedPushTopplesTheStander) {
  const auto dir = std::filesystem::temp_directory_path() / "dhsim_cli_test";
  std::filesystem::create_directories(dir);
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
    const auto out = freshDir(scenario);
    const CommandRun r = dhsim("simulate --quiet --scenario " +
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
