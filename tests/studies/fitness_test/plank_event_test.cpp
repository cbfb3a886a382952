#include "studies/fitness_test/plank_event.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/multibody/avatar_system.h"
#include "physiology/endurance.h"

namespace dhsim::studies {
namespace {

const PlankPrediction& referencePlank() {
  static const PlankPrediction plank = predictPlank(FitnessPerson{});
  return plank;
}

TEST(PlankEvent, HoldTimeIsTheEnduranceOfThePosturesLoadFraction) {
  const PlankPrediction& plank = referencePlank();
  ASSERT_TRUE(plank.solution.success) << plank.solution.message;
  // The closed-form endurance time of each group's sustained hold (the integrated model's
  // controller follows the load within a fraction of a second).
  double expected = INFINITY;
  physiology::JointGroup first = physiology::JointGroup::Hand;
  for (const auto& [group, load] : plank.loads) {
    const double t =
        physiology::enduranceTime_s(physiology::fatigueParameters(group), load.fraction);
    if (t < expected) {
      expected = t;
      first = group;
    }
  }
  ASSERT_TRUE(std::isfinite(expected));
  EXPECT_NEAR(plank.hold_s, expected, 0.005 * expected);
  EXPECT_EQ(plank.limiting_group, first);
  EXPECT_GT(plank.hold_s, 10.0);
}

TEST(PlankEvent, TheFloorCarriesTheBodyOnForearmsAndToesWithTheBodyStraight) {
  const PlankPrediction& plank = referencePlank();
  ASSERT_TRUE(plank.solution.success) << plank.solution.message;
  const double weight = plank.avatar->bodyWeight_N();
  EXPECT_NEAR(plank.forearm_force_N + plank.feet_force_N, weight, 1e-3 * weight);
  // Both supports carry a share: neither a forearm stand nor a body lying on its feet.
  EXPECT_GT(plank.forearm_force_N, 0.4 * weight);
  EXPECT_GT(plank.feet_force_N, 0.1 * weight);
  const models::AvatarModel& m = plank.avatar->model();
  for (const char* dof :
       {"hip_flexion_r", "hip_flexion_l", "spine1_flexion", "spine4_flexion", "knee_flexion_r"})
    EXPECT_NEAR(plank.posture[m.dofIndex(dof)], 0.0, 1e-6) << dof;
  // Prone: the pelvis tilted forward within 30 deg of horizontal.
  EXPECT_NEAR(plank.posture[m.dofIndex("pelvis_tilt")], M_PI / 2, M_PI / 6);
  // Every load within isometric strength, and Simbody holds the posture.
  for (const auto& [group, load] : plank.loads) EXPECT_LT(load.fraction, 1.0) << load.dof;
  EXPECT_LT(plank.verification.max_joint_error_deg, 1.0);
}

TEST(PlankEvent, AHeavierPersonOfTheSameStrengthHoldsShorterAStrongerOneLonger) {
  const PlankPrediction& reference = referencePlank();
  ASSERT_TRUE(reference.solution.success);
  FitnessPerson heavier;
  heavier.body.mass_kg = 95.0;
  // Strength scales with m g h (models/joint_strength.h): the same strength at the same stature.
  heavier.strength_scale = FitnessPerson{}.body.mass_kg / heavier.body.mass_kg;
  const PlankPrediction heavy = predictPlank(heavier);
  ASSERT_TRUE(heavy.solution.success) << heavy.solution.message;
  EXPECT_LT(heavy.hold_s, 0.9 * reference.hold_s);

  FitnessPerson stronger;
  stronger.strength_scale = 1.3;
  const PlankPrediction strong = predictPlank(stronger);
  ASSERT_TRUE(strong.solution.success) << strong.solution.message;
  EXPECT_GT(strong.hold_s, 1.1 * reference.hold_s);
}

TEST(PlankEvent, EveryReferenceBodyHoldsAsLongAsItsSexsOtherSizes) {
  // Strength scales with m g h (models/joint_strength.h) and a plank's joint moments with the
  // same m g h (the bodies are scaled copies): the load fractions, and so the holds, are those of
  // one shape for every size of a sex.
  for (models::Sex sex : {models::Sex::Male, models::Sex::Female}) {
    std::vector<double> holds;
    for (int percentile : {5, 50, 95}) {
      FitnessPerson person;
      person.body = models::presetBody(sex, percentile);
      const PlankPrediction plank = predictPlank(person);
      ASSERT_TRUE(plank.solution.success) << percentile << ": " << plank.solution.message;
      EXPECT_LT(plank.verification.max_joint_error_deg, 1.0) << percentile;
      holds.push_back(plank.hold_s);
    }
    EXPECT_NEAR(holds[0], holds[1], 0.01 * holds[1]);
    EXPECT_NEAR(holds[2], holds[1], 0.01 * holds[1]);
  }
}

TEST(PlankEvent, SustainedHoldTimeNamesTheGroupThatFailsFirst) {
  std::map<physiology::JointGroup, GroupLoad> loads;
  loads[physiology::JointGroup::Trunk] = {0.3, "spine1_flexion"};
  loads[physiology::JointGroup::Shoulder] = {0.3, "shoulder_flexion_r"};
  physiology::JointGroup limiting = physiology::JointGroup::Hand;
  std::map<physiology::JointGroup, double> per_group;
  const double hold = sustainedHoldTime_s(loads, 3600.0, &limiting, &per_group);
  // The shoulder fatigues faster than the trunk at the same load (F 0.0182 against 0.00755 /s).
  EXPECT_EQ(limiting, physiology::JointGroup::Shoulder);
  EXPECT_LT(per_group.at(physiology::JointGroup::Shoulder),
            per_group.at(physiology::JointGroup::Trunk));
  EXPECT_EQ(hold, per_group.at(physiology::JointGroup::Shoulder));
  // A load the group can sustain indefinitely is capped at max_s.
  loads.clear();
  loads[physiology::JointGroup::Trunk] = {0.05, "spine1_flexion"};
  EXPECT_EQ(sustainedHoldTime_s(loads, 600.0, &limiting), 600.0);
  // Beyond strength, no hold at all.
  loads[physiology::JointGroup::Elbow] = {1.2, "elbow_flexion_r"};
  EXPECT_EQ(sustainedHoldTime_s(loads, 600.0, &limiting), 0.0);
  EXPECT_EQ(limiting, physiology::JointGroup::Elbow);
}

}  // namespace
}  // namespace dhsim::studies
