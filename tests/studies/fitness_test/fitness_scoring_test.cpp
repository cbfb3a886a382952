#include "studies/fitness_test/fitness_scoring.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dhsim::studies {
namespace {

int points(const std::string& test, const std::string& standard, const std::string& sex, double age,
           const std::string& event, double raw) {
  return scoreEvent(scoringTable(test), standard, sex, age, event, raw).points;
}

TEST(FitnessScoring, The2020TableScoresItsPublishedAnchors) {
  // physiology.md: 60 points = deadlift 140 lb, throw 4.5 m, 10 push-ups, sprint-drag-carry
  // 3:00, run 21:00; 100 points = 340 lb, 12.5 m, 60 push-ups, run 13:30; for every soldier.
  for (const char* sex : {"male", "female"}) {
    for (double age : {18.0, 45.0}) {
      EXPECT_EQ(points("acft-2020", "general", sex, age, "deadlift", 140), 60);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "power_throw", 4.5), 60);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "hand_release_push_ups", 10), 60);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "sprint_drag_carry", 180), 60);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "two_mile_run", 21 * 60), 60);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "deadlift", 340), 100);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "power_throw", 12.5), 100);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "hand_release_push_ups", 60), 100);
      EXPECT_EQ(points("acft-2020", "general", sex, age, "two_mile_run", 13 * 60 + 30), 100);
    }
  }
}

TEST(FitnessScoring, AResultBetweenRowsScoresTheRowItMeets) {
  // AFT, male 17-21 deadlift rows ... [100, 340], [98, 330] ... [60, 150], [50, 130] ...
  // [0, 80]: no interpolation.
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 340), 100);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 400), 100);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 339), 98);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 330), 98);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 150), 60);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 149), 50);
  EXPECT_EQ(points("aft", "general", "male", 19, "deadlift", 79), 0);
  // Lower is better for times: sprint-drag-carry [100, 89], [99, 91]; plank [60, 90], [58, 89].
  EXPECT_EQ(points("aft", "general", "male", 19, "sprint_drag_carry", 89), 100);
  EXPECT_EQ(points("aft", "general", "male", 19, "sprint_drag_carry", 90), 99);
  EXPECT_EQ(points("aft", "general", "male", 19, "plank", 90), 60);
  EXPECT_EQ(points("aft", "general", "male", 19, "plank", 89.5), 58);
  // The published 60-point anchors of the male 22-26 scale: 150 lb, 14 push-ups, 2:31, 1:25.
  EXPECT_EQ(points("aft", "general", "male", 24, "deadlift", 150), 60);
  EXPECT_EQ(points("aft", "general", "male", 24, "hand_release_push_ups", 14), 60);
  EXPECT_EQ(points("aft", "general", "male", 24, "sprint_drag_carry", 151), 60);
  EXPECT_EQ(points("aft", "general", "male", 24, "plank", 85), 60);
  // The age group's bounds: 21.9 is 17-21, 22 is 22-26.
  EXPECT_EQ(points("aft", "general", "male", 21.9, "deadlift", 340), 100);
  EXPECT_EQ(points("aft", "general", "male", 22, "deadlift", 340), 99);
}

TEST(FitnessScoring, TheCombatStandardScoresEveryoneOnTheMaleScale) {
  const double general = points("aft", "general", "female", 19, "deadlift", 150);
  EXPECT_EQ(points("aft", "combat", "female", 19, "deadlift", 150), 60);
  EXPECT_GT(general, 60);
  EXPECT_THROW(points("acft-2020", "combat", "male", 19, "deadlift", 150), std::invalid_argument);
}

TEST(FitnessScoring, PassRulesCountEveryEventAndTheTotal) {
  const ScoringTable& aft = scoringTable("aft");
  std::vector<EventScore> scores;
  for (const std::string& event : testEvents(aft)) scores.push_back({event, 0.0, 60, ""});
  ASSERT_EQ(scores.size(), 5u);
  EXPECT_TRUE(testOutcome(aft, "general", scores).passed);  // 300 >= 300
  EXPECT_FALSE(testOutcome(aft, "combat", scores).passed);  // 300 < 350
  EXPECT_EQ(testOutcome(aft, "general", scores).total_points, 300);
  scores[0].points = 59;
  scores[1].points = 100;
  const TestOutcome one_low = testOutcome(aft, "general", scores);
  EXPECT_FALSE(one_low.passed);
  ASSERT_EQ(one_low.failed.size(), 1u);
  EXPECT_NE(one_low.failed[0].find(scores[0].event), std::string::npos);
  scores.pop_back();
  EXPECT_FALSE(testOutcome(aft, "general", scores).passed);  // an event not scored
  const ScoringTable& acft = scoringTable("acft-2020");
  EXPECT_EQ(testEvents(acft).size(), 6u);
  EXPECT_EQ(acft.standards.at("general").minimum_total_points, 360);
}

TEST(FitnessScoring, MissingScalesAndBadFilesAreNamed) {
  EXPECT_THROW(points("aft", "general", "male", 16, "deadlift", 200), std::invalid_argument);
  EXPECT_THROW(points("aft", "general", "male", 25, "power_throw", 10), std::invalid_argument);
  EXPECT_THROW(scoringTable("apft"), std::invalid_argument);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "dhsim_bad_scoring.yaml";
  {
    std::ofstream out(file);
    out << "test: x\ntitle: x\nsources: [a]\nunits: {deadlift: lb}\nbetter: {deadlift: higher}\n"
           "standards: {general: {minimum_event_points: 60, minimum_total_points: 60}}\n"
           "scales:\n  - {sex: male, age: [17, 21], events: {deadlift: [[100, 300], [90, "
           "310]]}}\n";
  }
  try {
    readScoringTable(file.string());
    FAIL() << "a row that improves as points fall was accepted";
  } catch (const FitnessScoringError& e) {
    EXPECT_NE(std::string(e.what()).find("scales[0].events.deadlift[1]"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dhsim::studies
