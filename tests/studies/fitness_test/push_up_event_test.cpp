#include "studies/fitness_test/push_up_event.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physiology/endurance.h"
#include "studies/fitness_test/event_posture.h"

namespace dhsim::studies {
namespace {

using physiology::JointGroup;

TEST(PushUpEvent, RepetitionsAreTheEnduranceTimeOverTheCycleTime) {
  const std::map<JointGroup, CycleLoad> loads = {{JointGroup::Shoulder, {0.30, 0.60}},
                                                 {JointGroup::Elbow, {0.10, 0.20}}};
  const double cycle_s = 3.0, rest_s = 1.0, test_s = 900.0;
  std::string limiting;
  double failure_s = 0.0;
  const int reps = cyclicRepetitions(loads, cycle_s, rest_s, test_s, &limiting, &failure_s);
  const double endurance_s = physiology::cyclicEnduranceTime_s(JointGroup::Shoulder, 0.30, 0.60,
                                                               rest_s / cycle_s, test_s + cycle_s);
  ASSERT_TRUE(std::isfinite(endurance_s));
  EXPECT_EQ(reps, static_cast<int>(std::floor(endurance_s / cycle_s)));
  EXPECT_DOUBLE_EQ(failure_s, endurance_s);
  EXPECT_EQ(limiting, "shoulder");
  EXPECT_GT(reps, 5);
}

TEST(PushUpEvent, TheCycleAveragedCountAgreesWithTheHoldsIntegratedOneByOne) {
  // A cycle of a constant load held for work_s and rested for rest_s: the averaged model
  // (cyclicRepetitions) against the three-compartment model followed through every hold and rest.
  for (const auto& [load, work_s, rest_s] :
       {std::tuple<double, double, double>{0.6, 2.0, 1.0}, {0.8, 1.0, 1.0}, {0.7, 1.0, 0.5}}) {
    const double cycle_s = work_s + rest_s;
    const std::map<JointGroup, CycleLoad> loads = {
        {JointGroup::Shoulder, {load * work_s / cycle_s, load}}};
    const int averaged = cyclicRepetitions(loads, cycle_s, rest_s, 3600.0);
    const double resolved_s =
        physiology::intermittentEnduranceTime_s(JointGroup::Shoulder, load, work_s, rest_s, 3600.0);
    ASSERT_TRUE(std::isfinite(resolved_s)) << load;
    const int resolved = static_cast<int>(std::floor(resolved_s / cycle_s));
    EXPECT_NEAR(averaged, resolved, std::max(1.0, 0.03 * resolved)) << load << " " << work_s;
  }
}

TEST(PushUpEvent, LightCyclesEndWithTheTimeLimit) {
  const std::map<JointGroup, CycleLoad> loads = {{JointGroup::Shoulder, {0.05, 0.10}}};
  const double cycle_s = 2.6, rest_s = 1.0, test_s = 120.0;
  std::string limiting;
  const int reps = cyclicRepetitions(loads, cycle_s, rest_s, test_s, &limiting);
  // Repetitions fit while the last one's lowering ends within the time (its release may not).
  int fit = 0;
  while ((fit + 1) * cycle_s - rest_s <= test_s) ++fit;
  EXPECT_EQ(reps, fit);
  EXPECT_EQ(limiting, "time");
}

TEST(PushUpEvent, BadCyclesAreNamed) {
  const std::map<JointGroup, CycleLoad> loads = {{JointGroup::Elbow, {0.2, 0.4}}};
  EXPECT_THROW(cyclicRepetitions(loads, 1.0, 1.0, 120.0), std::invalid_argument);
  EXPECT_THROW(cyclicRepetitions(loads, 2.0, -0.5, 120.0), std::invalid_argument);
  EXPECT_THROW(cyclicRepetitions(loads, 2.0, 0.5, 0.0), std::invalid_argument);
  try {
    cyclicRepetitions({{JointGroup::Elbow, {0.2, 1.3}}}, 2.0, 0.5, 120.0);
    FAIL() << "a peak above the strength was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos) << e.what();
  }
}

TEST(PushUpEvent, ThePushRisesFromTheChestOnTheFloorToStraightArmsOnTheSameHandsAndToes) {
  const FitnessPerson person;
  const PushUpOptions options;
  const LiftTask task = pushUpTask(person, options, 1.0);
  const std::unique_ptr<engine::AvatarSystem> avatar = buildEventAvatar(person, task.contact);
  const models::AvatarModel& m = avatar->model();
  const engine::Trajectory& guess = task.problem.initial_guess;
  auto posture = [&](int row) {
    Eigen::VectorXd q = task.problem.held_posture;
    for (const std::string& dof : task.problem.free_dofs)
      q[m.dofIndex(dof)] = guess.value(row, guess.findColumn("q/" + dof));
    return q;
  };
  const Eigen::VectorXd bottom = posture(0), top = posture(guess.numRows() - 1);
  const double chest_m = options.bottom_shoulder_height_per_stature * person.body.stature_m;
  // The floor carries the body on the palms' and toes' spheres, sunk into it alike at the bottom
  // and, the palms, at the top (the feet pivot on the toes); at the bottom the shoulders are at
  // the chest's height less that sinking.
  const double sunk_m = -lowestSpherePoint_m(*avatar, bottom, "hand_r");
  EXPECT_GT(sunk_m, 0.0);
  EXPECT_LT(sunk_m, 0.03);
  for (const char* group : {"hand_r", "hand_l", "foot_r", "foot_l"})
    EXPECT_NEAR(lowestSpherePoint_m(*avatar, bottom, group), -sunk_m, 1e-6) << group;
  for (const char* group : {"hand_r", "hand_l"})
    EXPECT_NEAR(lowestSpherePoint_m(*avatar, top, group), -sunk_m, 1e-6) << group;
  for (const char* group : {"foot_r", "foot_l"}) {
    EXPECT_LT(lowestSpherePoint_m(*avatar, top, group), 0.0) << group;
    EXPECT_GT(lowestSpherePoint_m(*avatar, top, group), -0.03) << group;
  }
  for (const char* shoulder : {"shoulder_r", "shoulder_l"}) {
    EXPECT_NEAR(pointHeight_m(m, bottom, shoulder), chest_m - sunk_m, 1e-6) << shoulder;
    EXPECT_GT(pointHeight_m(m, top, shoulder), chest_m + 0.3) << shoulder;
  }
  for (const char* point : {"palm_r", "palm_l", "toe_tip_r", "toe_tip_l"})
    EXPECT_LT((pointInGround_m(m, top, point) - pointInGround_m(m, bottom, point)).norm(), 1e-6)
        << point;
  // Across, the palms lie under the shoulders; the arms end straight, the body straight throughout.
  EXPECT_NEAR(pointInGround_m(m, bottom, "palm_r").y(),
              pointInGround_m(m, bottom, "shoulder_r").y(), 1e-6);
  EXPECT_EQ(task.problem.final_q.at("elbow_flexion_r"), 0.0);
  EXPECT_NEAR(top[m.dofIndex("elbow_flexion_l")], 0.0, 1e-9);
  for (const char* dof : {"hip_flexion_r", "knee_flexion_l", "spine2_flexion"}) {
    EXPECT_EQ(std::count(task.problem.free_dofs.begin(), task.problem.free_dofs.end(), dof), 0);
    EXPECT_EQ(top[m.dofIndex(dof)], 0.0) << dof;
  }
  EXPECT_EQ(task.held.size(), 6u);  // both hips and the four spine joints, their torques checked
}

}  // namespace
}  // namespace dhsim::studies
