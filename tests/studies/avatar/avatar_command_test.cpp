// `dhsim avatar` as a user runs it: the real binary, its output, files and exit codes.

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


TEST(AvatarCommand, HelpDescribesEveryFlag) {
  const CommandRun top = runDhsim("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.output.find("avatar"), std::string::npos);
  const CommandRun help = runDhsim("avatar --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag :
       {"--sex", "--percentile", "--stature", "--mass", "--model", "--hands", "--out", "--json"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

TEST(AvatarCommand, JsonSummaryOfTheDefaultAvatar) {
  const CommandRun run = runDhsim("avatar --json");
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
  EXPECT_EQ(runDhsim("avatar --hands --json --percentile 95 --sex female").exit_code, 0);
  const nlohmann::json h = nlohmann::json::parse(runDhsim("avatar --hands --json").output);
  EXPECT_EQ(h["dof"], 105);
}

TEST(AvatarCommand, OutWritesModelGlbAndSummaryThatReload) {
  const auto dir = freshDir("out", false);
  const CommandRun run = runDhsim("avatar --percentile 5 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* f : {"avatar.yaml", "avatar.glb", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const CommandRun again = runDhsim("avatar --json --model " + (dir / "avatar.yaml").string());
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
  const auto bad_file = freshDir("bad_model") / "bad.yaml";
  std::ofstream(bad_file)
      << "units: {length: stature, mass: body_mass, angle: deg}\nbranches:\n"
         "  - {name: a, parent: nowhere, rows: [{name: j, type: revolute, theta: 0, "
         "d: 0, a: 0, alpha: 0, lower: -1, upper: 1, neutral: 0, stiffness: 0}]}\n";
  const Case cases[] = {
      {"avatar --stature 3 --mass 70", "--stature: 3 is outside [1, 2.3] m"},
      {"avatar --stature 1.8 --mass 400", "--mass: 400 is outside [20, 250] kg"},
      {"avatar --stature 1.8", "--stature and --mass go together"},
      {"avatar --percentile 40", "--percentile 40: expected 5, 50 or 95"},
      {"avatar --sex other", "--sex = 'other'"},
      {"avatar --model /nonexistent/avatar.yaml", "cannot open"},
      {"avatar --model " + bad_file.string(), "unknown parent 'nowhere'"},
      {"avatar --conversion fancy", "--conversion = 'fancy'"},
  };
  for (const Case& c : cases) {
    const auto dir = freshDir("bad", false);
    const CommandRun run = runDhsim(c.args + " --out " + dir.string());
    EXPECT_NE(run.exit_code, 0) << c.args;
    EXPECT_NE(run.output.find(c.expect), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << c.args;
  }
  EXPECT_NE(runDhsim("avatar --no-such-flag").exit_code, 0);
}

}  // namespace
