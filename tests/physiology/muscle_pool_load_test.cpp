// The load of a muscle pool: the share of its strength a torque uses, each direction of a DOF a
// pool of its own.

#include "physiology/muscle_pool_load.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physiology/person_strength.h"

namespace dhsim::physiology {
namespace {

TEST(MusclePoolLoad, TheShareOfTheStrengthInThePoolsDirectionCappedAtOne) {
  EXPECT_DOUBLE_EQ(poolLoad(30.0, 120.0), 0.25);
  EXPECT_DOUBLE_EQ(poolLoad(120.0, 120.0), 1.0);
  EXPECT_DOUBLE_EQ(poolLoad(150.0, 120.0), 1.0);  // beyond strength: the whole pool
  EXPECT_DOUBLE_EQ(poolLoad(10.0, 0.0), 1.0);     // a pool with no strength left
  EXPECT_DOUBLE_EQ(poolLoad(0.0, 120.0), 0.0);
  EXPECT_DOUBLE_EQ(poolLoad(-30.0, 120.0), 0.0);  // the torque of the other pool: this one rests
  EXPECT_DOUBLE_EQ(poolLoad(-30.0, 0.0), 0.0);
}

TEST(MusclePoolLoad, EachDirectionOfADofIsAPoolAgainstItsOwnDynamicStrength) {
  const Person person;
  const auto strength = personJointStrengthFor(person, {"knee_flexion_r"});
  ASSERT_NE(strength, nullptr);
  int knee = -1;
  for (int d = 0; d < strength->numDofs(); ++d)
    if (strength->dofName(d) == "knee_flexion_r") knee = d;
  ASSERT_GE(knee, 0);
  const double q = 0.7, u = 1.5;
  const double tau_max = strength->maxTorque(knee, q, u), tau_min = strength->minTorque(knee, q, u);
  ASSERT_GT(tau_max, 0.0);
  ASSERT_LT(tau_min, 0.0);
  // Flexing torque: the flexors' pool works, the extensors' rests; and the other way round.
  EXPECT_NEAR(poolLoad(*strength, knee, q, u, 0.4 * tau_max, +1), 0.4, 1e-12);
  EXPECT_EQ(poolLoad(*strength, knee, q, u, 0.4 * tau_max, -1), 0.0);
  EXPECT_NEAR(poolLoad(*strength, knee, q, u, 0.3 * tau_min, -1), 0.3, 1e-12);
  EXPECT_EQ(poolLoad(*strength, knee, q, u, 0.3 * tau_min, +1), 0.0);
  // The DOF's load is that of the pool its torque calls on.
  for (const double tau : {0.4 * tau_max, 0.3 * tau_min, 2.0 * tau_max, 0.0})
    EXPECT_EQ(dofLoad(*strength, knee, q, u, tau),
              poolLoad(*strength, knee, q, u, tau, tau >= 0.0 ? 1 : -1));
  EXPECT_EQ(dofLoad(*strength, knee, q, u, 2.0 * tau_max), 1.0);
  // The strength follows the speed: shortening faster leaves the flexors less.
  EXPECT_GT(poolLoad(*strength, knee, q, 3.0, 0.4 * tau_max, +1), 0.4);
}

}  // namespace
}  // namespace dhsim::physiology
