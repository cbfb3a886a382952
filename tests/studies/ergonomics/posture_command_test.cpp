// `dhsim posture` as a user runs it: the JSON object, the cab scenario's files, percentiles and
// bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.h"

namespace {

using dhsim::test::freshDir;

using dhsim::test::CommandRun;
using dhsim::test::runDhsim;


TEST(PostureCommand, JsonHasTheFieldsOfEveryTarget) {
  const CommandRun run =
      runDhsim("posture --target fingertip_r=0.45,-0.3,1.3 --target palm_l=0.3,0.25,1.1 --json",
               "2>/dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  for (const char* point : {"fingertip_r", "palm_l"}) {
    EXPECT_TRUE(j["reached"][point].get<bool>()) << point;
    EXPECT_LT(j["residual_m"][point].get<double>(), 1e-6) << point;
  }
  EXPECT_EQ(j["status"], "reached");
  EXPECT_GE(j["discomfort"].get<double>(), 0.0);
  EXPECT_GT(j["joint_displacement"].get<double>(), 0.0);
  EXPECT_EQ(j["q"].size(), 55u);
  EXPECT_TRUE(j["q"].contains("shoulder_flexion_r"));
  EXPECT_GT(j["solve_time_ms"].get<double>(), 0.0);
  EXPECT_TRUE(j["near_limit"].is_array());
  EXPECT_TRUE(j["gravity_torque_pct"].contains("shoulder_flexion_r"));
}

TEST(PostureCommand, CabScenarioWritesSummaryAndPose) {
  const auto dir = freshDir("posture_cab", false);
  const CommandRun run = runDhsim("posture --scenario cab --out " + dir.string(), "2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "posture.glb"));
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["dof"], 105);
  EXPECT_TRUE(j["seated"].get<bool>());
  EXPECT_NEAR(j["stature_m"].get<double>(), 1.880, 1e-9);  // 95th-percentile man
  EXPECT_TRUE(j["reached"]["grip_l"].get<bool>());
  EXPECT_TRUE(j["reached"]["index_tip_r"].get<bool>());
  // Seated: the hip point stays on the seat (0.55 m above the floor).
  EXPECT_NEAR(j["q"]["pelvis_tz"].get<double>(), 0.55, 1e-12);
  EXPECT_NEAR(j["q"]["hip_flexion_r"].get<double>(), M_PI / 2, 1e-12);
}

TEST(PostureCommand, ControlBeyondTheFifthPercentilesReachButWithinTheNinetyFifths) {
  // Seated in the cab's seat, a control 1.12 m ahead of the hip point at shoulder height: the
  // 5th-percentile man (1.55 m) cannot touch it even leaning forward, the 95th (1.88 m) can.
  const std::string target =
      " --seated --measure displacement --target fingertip_r=1.12,-0.25,1.0 --json";
  const CommandRun small = runDhsim("posture --percentile 5" + target, "2>/dev/null");
  const CommandRun large = runDhsim("posture --percentile 95" + target, "2>/dev/null");
  ASSERT_EQ(small.exit_code, 0) << small.output;
  ASSERT_EQ(large.exit_code, 0) << large.output;
  const nlohmann::json s = nlohmann::json::parse(small.output);
  const nlohmann::json l = nlohmann::json::parse(large.output);
  EXPECT_EQ(s["status"], "unreachable");
  EXPECT_FALSE(s["reached"]["fingertip_r"].get<bool>());
  EXPECT_GT(s["residual_m"]["fingertip_r"].get<double>(), 0.01);
  EXPECT_EQ(l["status"], "reached");
  EXPECT_TRUE(l["reached"]["fingertip_r"].get<bool>());
  EXPECT_LT(l["residual_m"]["fingertip_r"].get<double>(), 1e-6);
}

TEST(PostureCommand, BadInputExitsWithAClearMessage) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"posture --target fingertip_r=0.4,nan,1.0", "coordinate = nan: must be a number"},
      {"posture --target fingertip_r=0.4,1.0", "fewer than three coordinates"},
      {"posture --target wingtip_r=0.4,0,1.0", "'wingtip_r'"},
      {"posture --target fingertip_r=0.4,0,1.0 --measure comfort", "--measure = 'comfort'"},
      {"posture --target fingertip_r=0.4,0,1.0 --percentile 7", "percentile"},
      {"posture", "--target"},
      {"posture --scenario nowhere.yaml", "nowhere.yaml"},
  };
  for (const Case& c : cases) {
    const auto dir = freshDir("posture_bad", false);
    const CommandRun run = runDhsim(c.args + " --out " + dir.string(), "2>&1");
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.args;
  }
}

}  // namespace

namespace {

TEST(ReachCommand, ScenarioWithoutReachBoxOrWithAnInvertedOneIsRejected) {
  const auto dir = freshDir("reach_bad", false);
  const CommandRun run = runDhsim("reach --scenario cab --out " + dir.string(), "2>&1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("reach: missing section"), std::string::npos) << run.output;
  const auto file = dir.parent_path() / "inverted_reach.yaml";
  std::filesystem::create_directories(dir.parent_path());
  std::ofstream(file) << "avatar: {percentile: 50}\nseated: true\nreach: {point: fingertip_r, "
                         "lower: [0.8, 0, 1], upper: [0.2, 0.5, 1.2], resolution: [3, 3, 2]}\n";
  const CommandRun inverted =
      runDhsim("reach --scenario " + file.string() + " --out " + dir.string(), "2>&1");
  EXPECT_EQ(inverted.exit_code, 2) << inverted.output;
  EXPECT_NE(inverted.output.find("inverted box along axis x"), std::string::npos)
      << inverted.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
}

}  // namespace
