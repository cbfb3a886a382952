// Verification by forward simulation of collocation solutions.

#include <gtest/gtest.h>

#include <Simbody.h>

#include "engine/optimal_control/collocation.h"
#include "studies/common/solution_verification.h"
#include "tests/engine/test_models.h"

namespace dhsim::studies {
namespace {

struct ArmCase {
  std::unique_ptr<engine::AvatarSystem> arm;
  engine::OcpProblem problem;
  engine::OcpSolution solution;
};

/// The two-link arm's tip moved along a line in 1 s, minimum effort, solved by collocation.
ArmCase solveArm() {
  engine::AvatarSystemOptions o;
  o.gravity = false;
  o.actuators = true;
  o.strength_limited = false;
  ArmCase c;
  c.arm = std::make_unique<engine::AvatarSystem>(test::twoLinkArm(), engine::Conversion::PerDof, o);
  const Eigen::Vector3d a(0.8, 0.1, 0.0), b(0.3, 0.5, 0.0);
  c.problem.free_dofs = {"shoulder", "elbow"};
  c.problem.duration_s = 1.0;
  c.problem.intervals = 25;
  c.problem.held_posture = Eigen::Vector2d(0.3, 1.0);
  c.problem.initial_u = c.problem.final_u = {{"shoulder", 0.0}, {"elbow", 0.0}};
  c.problem.point_targets = {
      {"tip",
       [a, b](double t) { return Eigen::Vector3d(a + (3 * t * t - 2 * t * t * t) * (b - a)); },
       true, 0.0, 1e-3}};
  c.solution = engine::solveCollocation(*c.arm, c.problem);
  return c;
}

/// The same, solved once per test binary.
ArmCase& solvedArm() {
  static ArmCase solved = solveArm();
  return solved;
}

TEST(SolutionVerification, ReplayOfASolvedMotionTracksItClosely) {
  ArmCase& c = solvedArm();
  ASSERT_TRUE(c.solution.success) << c.solution.message;
  const VerificationReport closed = verifySolution(*c.arm, c.problem, c.solution);
  std::cout << "[measure] closed-loop replay: rms " << closed.rms_joint_error_deg_all
            << " deg, max " << closed.max_joint_error_deg << " deg, point "
            << closed.max_point_error_cm << " cm\n";
  EXPECT_EQ(closed.end_reason, "duration");
  EXPECT_LT(closed.rms_joint_error_deg_all, 0.1);
  EXPECT_LT(closed.max_point_error_cm, 0.1);
  EXPECT_TRUE(closed.within_strength);
  EXPECT_EQ(closed.rms_joint_error_deg.size(), 2u);
  // Open loop, the torques alone reproduce the motion: the dynamics of the solution are those of
  // the forward simulation.
  VerificationOptions open;
  open.feedback_scale = 0.0;
  const VerificationReport replay = verifySolution(*c.arm, c.problem, c.solution, open);
  std::cout << "[measure] open-loop replay: rms " << replay.rms_joint_error_deg_all
            << " deg, within 5 deg for " << replay.within_window_s << " s\n";
  EXPECT_LT(replay.max_joint_error_deg, 1.0);
  EXPECT_NEAR(replay.within_window_s, 1.0, 1e-9);
}

TEST(SolutionVerification, ADoctoredSolutionFailsItsReplay) {
  ArmCase& c = solvedArm();
  ASSERT_TRUE(c.solution.success) << c.solution.message;
  // Halve the torques: open loop, the arm falls behind the recorded motion.
  const engine::Trajectory& t = c.solution.trajectory;
  engine::Trajectory doctored(t.columns());
  for (int i = 0; i < t.numRows(); ++i) {
    Eigen::VectorXd row = t.row(i);
    for (int col = 0; col < t.numColumns(); ++col) {
      if (t.columns()[col].rfind("tau/", 0) == 0) row[col] *= 0.5;
    }
    doctored.append(t.time_s()[i], row);
  }
  engine::OcpSolution bad = c.solution;
  bad.trajectory = doctored;
  VerificationOptions open;
  open.feedback_scale = 0.0;
  const VerificationReport r = verifySolution(*c.arm, c.problem, bad, open);
  EXPECT_GT(r.max_joint_error_deg, 5.0);
  EXPECT_LT(r.within_window_s, 1.0);
  EXPECT_GT(r.max_point_error_cm, 1.0);
}

}  // namespace
}  // namespace dhsim::studies
