#include "studies/fitness_test/lift_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/multibody/multibody_twin.h"
#include "models/joint_strength.h"

namespace dhsim::studies {
namespace {

/// A curl: the right elbow alone lifts a load in the hand from hanging to horizontal in 4 s, rest
/// to rest; the rest of the body held standing, fixed in space.
LiftTask curl() {
  LiftTask task;
  task.grips = {"grip_r"};
  engine::OcpProblem& p = task.problem;
  p.free_dofs = {"elbow_flexion_r"};
  p.duration_s = 4.0;
  p.intervals = 12;
  p.transcription = "hermite-simpson";
  p.interpolate_torque_midpoints = true;
  p.initial_q["elbow_flexion_r"] = 0.0;
  p.final_q["elbow_flexion_r"] = M_PI / 2;
  p.initial_u["elbow_flexion_r"] = 0.0;
  p.final_u["elbow_flexion_r"] = 0.0;
  return task;
}

TEST(LiftTask, AReducedLifterFindsTheHeaviestLoadItsStrengthHoldsStill) {
  const FitnessPerson person;
  const LoadSearch search = heaviestLiftableLoad(person, curl(), 1.0, 40.0, 0.05);
  ASSERT_TRUE(search.found) << search.message;

  // Analytic: at rest at elbow angle q the torque needed is tau_0(q) + m g L(q), linear in m
  // (inverse dynamics of the arm without and with a 1 kg load); the lift must pass every angle,
  // so the heaviest load is the least over q of (S(q) - tau_0(q)) / (dtau/dm)(q), S the isometric
  // flexion strength. A slow lift ending at rest approaches it.
  const LiftSolve empty = solveLift(person, curl(), 0.0);
  const LiftSolve one_kg = solveLift(person, curl(), 1.0);
  ASSERT_TRUE(empty.solution.success && one_kg.solution.success);
  const engine::MultibodyTwin twin0(*empty.avatar), twin1(*one_kg.avatar);
  const models::AvatarModel& m = empty.avatar->model();
  const int elbow = m.dofIndex("elbow_flexion_r");
  double analytic = INFINITY;
  for (int i = 0; i <= 90; ++i) {
    Eigen::VectorXd q = m.neutralPosture(), zero = Eigen::VectorXd::Zero(m.numDofs());
    q[elbow] = i * M_PI / 180.0;
    const double tau0 = twin0.inverseDynamics(q, zero, zero)[elbow];
    const double per_kg = twin1.inverseDynamics(q, zero, zero)[elbow] - tau0;
    double tau_min = 0.0, tau_max = 0.0;
    empty.avatar->strength().limitsAt(elbow, q[elbow], 0.0, tau_min, tau_max);
    if (per_kg > 1e-9) analytic = std::min(analytic, (tau_max - tau0) / per_kg);
  }
  ASSERT_TRUE(std::isfinite(analytic));
  std::printf("heaviest %.3f kg (analytic %.3f), %zu trials\n", search.heaviest_kg, analytic,
              search.trials.size());
  EXPECT_LE(search.heaviest_kg, analytic + 0.05);
  EXPECT_GT(search.heaviest_kg, 0.97 * analytic);
  EXPECT_LE(search.lightest_unliftable_kg - search.heaviest_kg, 0.05);
  ASSERT_TRUE(search.heaviest.solution.success);
}

TEST(LiftTask, AStrongerLifterLiftsMoreAndTheSearchSaysWhenItCannotBracket) {
  const FitnessPerson person;
  FitnessPerson stronger;
  stronger.strength_scale = 1.5;
  const LoadSearch base = heaviestLiftableLoad(person, curl(), 1.0, 60.0, 0.2);
  const LoadSearch strong = heaviestLiftableLoad(stronger, curl(), 1.0, 60.0, 0.2);
  ASSERT_TRUE(base.found && strong.found) << base.message << strong.message;
  EXPECT_GT(strong.heaviest_kg, 1.3 * base.heaviest_kg);
  // Nothing unliftable below the upper end: reported, not bracketed.
  const LoadSearch light = heaviestLiftableLoad(person, curl(), 0.5, 1.0, 0.1);  // 0.75, 1.0
  EXPECT_FALSE(light.found);
  EXPECT_NE(light.message.find("can still be lifted"), std::string::npos) << light.message;
  // A check that refuses every lift: even the lightest is reported.
  const LoadSearch refused =
      heaviestLiftableLoad(person, curl(), 1.0, 60.0, 0.2,
                           [](const LiftSolve&, double) { return std::string("refused"); });
  EXPECT_FALSE(refused.found);
  EXPECT_NE(refused.message.find("cannot be lifted"), std::string::npos) << refused.message;
}

}  // namespace
}  // namespace dhsim::studies
