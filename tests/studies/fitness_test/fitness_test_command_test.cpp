#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/body_dimensions.h"
#include "physiology/environment.h"
#include "studies/fitness_test/fitness_scoring.h"
#include "studies/fitness_test/fitness_test_scenario.h"
#include "tests/studies/study_test_support.h"

namespace dhsim::studies {
namespace {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path path = test::freshDir(fs::path(name).stem().string()) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(FitnessTestCommand, WritesTheEventsFolderAndScoresItOnTheTables) {
  const fs::path dir = test::freshDir("fitness_test_plank", false);
  const test::CommandRun run = test::runDhsim(
      "fitness-test --sex female --percentile 50 --age 30 --events plank --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("fitness-test: plank: held"), std::string::npos) << run.output;
  for (const char* file : {"summary.json", "plank/summary.json", "plank/solution.sto",
                           "plank/motion.glb", "plank/verification.json", "plank/posture.png"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  const nlohmann::json summary = readJson(dir / "summary.json");
  EXPECT_EQ(summary["version"], "aft");
  EXPECT_EQ(summary["standard"], "general");
  const nlohmann::json& plank = summary["events"]["plank"];
  EXPECT_EQ(plank["unit"], "s");
  EXPECT_TRUE(plank["verified"].get<bool>());
  // The points are the table's for the raw result (female 27-31), the hold the event's own.
  const double raw = plank["raw"].get<double>();
  EXPECT_EQ(
      plank["points"].get<int>(),
      scoreEvent(scoringTable("aft"), "general", "female", 30, "plank", std::floor(raw)).points);
  EXPECT_EQ(plank["scale"], "female 27-31");
  EXPECT_NEAR(raw, readJson(dir / "plank/summary.json")["hold_s"].get<double>(), 1e-9);
  EXPECT_EQ(summary["total_points"].get<int>(), plank["points"].get<int>());
  // Four of the five events are not predicted yet: no pass or fail is claimed.
  EXPECT_TRUE(summary["passed"].is_null());
  EXPECT_EQ(summary["not_run"].size(), 4u);
  fs::remove_all(dir);
}

TEST(FitnessTestCommand, RunsTheTwoMileRunAndScoresItsTimeRoundedUp) {
  const fs::path dir = test::freshDir("fitness_test_run", false);
  const fs::path cache = test::freshDir("fitness_test_run_gaits", false);
  // The fatigue check's solve left out and one stride replayed: the cheapest complete run.
  const fs::path scenario = writeFile("dhsim_fitness_run_scenario.yaml",
                                      "events: [two_mile_run]\n"
                                      "run: {check_fatigue: false, replay_strides: 1}\n");
  const test::CommandRun run =
      test::runDhsim("fitness-test --scenario " + scenario.string() +
                     " --vo2max 30 --age 20 --cache " + cache.string() + " --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("two_mile_run: running gait at"), std::string::npos) << run.output;
  for (const char* file :
       {"two_mile_run/summary.json", "two_mile_run/solution.sto", "two_mile_run/grf.sto",
        "two_mile_run/motion.glb", "two_mile_run/verification.json", "two_mile_run/economy.png",
        "two_mile_run/physiology.sto", "two_mile_run/temperature.png",
        "two_mile_run/joint_moments.png"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  const nlohmann::json summary = readJson(dir / "summary.json");
  const nlohmann::json& event = summary["events"]["two_mile_run"];
  const nlohmann::json detail = readJson(dir / "two_mile_run/summary.json");
  const double raw = event["raw"].get<double>();
  EXPECT_NEAR(raw, detail["time_s"].get<double>(), 1e-9);
  EXPECT_NEAR(raw * detail["speed_m_s"].get<double>(), 2 * 1609.344, 1e-6);
  EXPECT_EQ(event["unit"], "s");
  EXPECT_EQ(event["limiting_factor"], detail["limiting_factor"]);
  // A time is recorded in whole seconds, rounded up (male 17-21).
  EXPECT_EQ(event["points"].get<int>(),
            scoreEvent(scoringTable("aft"), "general", "male", 20, "two_mile_run", std::ceil(raw))
                .points);
  EXPECT_EQ(event["verified"].get<bool>(),
            !readJson(dir / "two_mile_run/verification.json")["fell"].get<bool>());
  EXPECT_FALSE(detail["fatigue_check"]["checked"].get<bool>());
  EXPECT_GT(detail["gaits"].size(), 0u);
  fs::remove_all(dir);
  fs::remove_all(cache);
  fs::remove(scenario);
}

TEST(FitnessTestScenario, ReadsThePersonTestEventsAndWeather) {
  const fs::path file = writeFile("dhsim_fitness_scenario.yaml",
                                  "name: hot-test\n"
                                  "person: {sex: female, percentile: 95, age_years: 33,\n"
                                  "         vo2max_ml_kg_min: 41, strength_scale: 1.2}\n"
                                  "version: acft-2020\nstandard: general\n"
                                  "events: [plank]\n"
                                  "environment: {air_temp_C: 33, relative_humidity_pct: 65}\n"
                                  "run: {core_temp_limit_C: 39, fatigue_limits_pace: true}\n");
  const FitnessTestScenario sc = loadFitnessTestScenario(file.string());
  EXPECT_EQ(sc.name, "hot-test");
  EXPECT_EQ(sc.person.body.sex, models::Sex::Female);
  EXPECT_DOUBLE_EQ(sc.person.body.stature_m, models::presetBody(models::Sex::Female, 95).stature_m);
  EXPECT_DOUBLE_EQ(sc.person.age_years, 33.0);
  EXPECT_DOUBLE_EQ(*sc.person.vo2max_ml_kg_min, 41.0);
  EXPECT_DOUBLE_EQ(sc.person.strength_scale, 1.2);
  EXPECT_EQ(sc.version, "acft-2020");
  ASSERT_TRUE(sc.events.has_value());
  EXPECT_EQ(*sc.events, std::vector<std::string>{"plank"});
  EXPECT_DOUBLE_EQ(sc.environment.air_temp_C, 33.0);
  EXPECT_DOUBLE_EQ(sc.environment.relative_humidity_pct, 65.0);
  EXPECT_DOUBLE_EQ(sc.environment.wind_m_s, physiology::Environment().wind_m_s);
  EXPECT_DOUBLE_EQ(sc.core_temp_limit_C, 39.0);
  EXPECT_TRUE(sc.fatigue_limits_pace);
  fs::remove(file);
}

TEST(FitnessTestScenario, TheShippedHeatScenarioReads) {
  const FitnessTestScenario sc = loadFitnessTestScenario(
      std::string(DHSIM_SOURCE_DIR) + "/studies/scenarios/fitness-test-heat.yaml");
  EXPECT_EQ(sc.name, "fitness-test-heat");
  EXPECT_DOUBLE_EQ(sc.environment.air_temp_C, 32.0);
  EXPECT_FALSE(sc.events.has_value());
}

TEST(FitnessTestCommand, TheFlagsOverrideTheScenario) {
  const fs::path dir = test::freshDir("fitness_test_scenario_flags", false);
  const fs::path file = writeFile("dhsim_fitness_scenario_flags.yaml",
                                  "person: {sex: male, percentile: 5, age_years: 40}\n"
                                  "events: [plank]\n");
  const test::CommandRun run = test::runDhsim("fitness-test --scenario " + file.string() +
                                              " --age 23 --quiet --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = readJson(dir / "summary.json");
  EXPECT_DOUBLE_EQ(summary["person"]["age_years"].get<double>(), 23.0);
  EXPECT_NEAR(summary["person"]["mass_kg"].get<double>(),
              models::presetBody(models::Sex::Male, 5).mass_kg, 1e-9);
  EXPECT_EQ(summary["events"]["plank"]["scale"], "male 22-26");
  fs::remove_all(dir);
  fs::remove(file);
}

TEST(FitnessTestCommand, ABadScenarioIsNamedAndExitsTwoWithoutFiles) {
  const fs::path dir = test::freshDir("fitness_test_bad_scenario", false);
  const struct {
    std::string text, named;
  } cases[] = {
      {"persons: {}\n", "persons"},
      {"person: {percentile: 40}\n", "person.percentile"},
      {"person: {stature_m: 1.8}\n", "stature_m and mass_kg"},
      {"person: {age_years: 12}\n", "person.age_years"},
      {"person: {vo2max_ml_kg_min: 150}\n", "person.vo2max_ml_kg_min"},
      {"person: {sex: other}\n", "person.sex"},
      {"events: []\n", "events"},
      {"events: [deadlift_max]\n", "events: deadlift_max"},
      {"version: apft\n", "version: apft"},
      {"environment: {grade_pct: 5}\n", "environment.grade_pct"},
      {"environment: {relative_humidity_pct: 120}\n", "relative_humidity_pct"},
      {"run: {core_temp_limit_C: 45}\n", "run.core_temp_limit_C"},
      {"run: {pace: 3}\n", "run.pace"},
  };
  for (const auto& c : cases) {
    const fs::path file = writeFile("dhsim_fitness_bad_scenario.yaml", c.text);
    const test::CommandRun run =
        test::runDhsim("fitness-test --scenario " + file.string() + " --out " + dir.string());
    EXPECT_EQ(run.exit_code, 2) << c.text << "\n" << run.output;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.text << "\n" << run.output;
    EXPECT_FALSE(fs::exists(dir)) << c.text;
    fs::remove(file);
  }
}

TEST(FitnessTestCommand, BadInputIsNamedAndExitsTwoWithoutFiles) {
  const fs::path dir = test::freshDir("fitness_test_bad", false);
  const std::string out = " --out " + dir.string();
  const struct {
    std::string args, named;
  } cases[] = {
      {"--events bench", "--events bench"},
      {"--events plank,plank", "named twice"},
      {"--events power_throw", "--events power_throw"},  // not an event of the aft
      {"--age 16", "--age"},
      {"--vo2max 120", "--vo2max"},
      {"--strength-scale 0", "--strength-scale"},
      {"--version apft", "--version apft"},
      {"--version acft-2020 --standard combat", "--standard combat"},
      {"--percentile 40", "--percentile 40"},
      {"--stature 1.8", "--stature and --mass"},
  };
  for (const auto& c : cases) {
    const test::CommandRun run = test::runDhsim("fitness-test " + c.args + out);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
}

}  // namespace
}  // namespace dhsim::studies
