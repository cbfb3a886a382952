#include "studies/fitness_test/deadlift_event.h"
#include "studies/fitness_test/event_posture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dhsim::studies {
namespace {

TEST(DeadliftEvent, ALiftFromTheHandlesToStandingIsPredictedWithinStrength) {
  const FitnessPerson person;
  const DeadliftOptions options;
  const LiftTask task = deadliftTask(person, options);
  const LiftSolve lift = solveLift(person, task, 20.0);
  ASSERT_TRUE(lift.solution.success) << lift.solution.message;
  const models::AvatarModel& m = lift.avatar->model();
  const engine::Trajectory& s = lift.solution.trajectory;
  auto posture = [&](int row) {
    Eigen::VectorXd q = lift.problem.held_posture;
    for (const std::string& dof : lift.problem.free_dofs)
      q[m.dofIndex(dof)] = s.value(row, s.findColumn("q/" + dof));
    return q;
  };
  const Eigen::VectorXd start = posture(0), end = posture(s.numRows() - 1);
  for (const char* grip : {"grip_r", "grip_l"})
    EXPECT_NEAR(pointHeight_m(m, start, grip), options.handle_height_m, 0.0101) << grip;
  for (const char* dof : {"hip_flexion_r", "knee_flexion_l", "pelvis_tilt"})
    EXPECT_NEAR(end[m.dofIndex(dof)], 0.0, 1e-4) << dof;
  // Standing erect, the grips hang well above the handles; the feet flat all along.
  EXPECT_GT(pointHeight_m(m, end, "grip_r"), options.handle_height_m + 0.4);
  for (int row = 0; row < s.numRows(); ++row) {
    for (const char* point : {"heel_r", "toe_tip_l"})
      EXPECT_LT(pointHeight_m(m, posture(row), point),
                pointHeight_m(m, lift.problem.held_posture, point) + 0.0101);
  }
  // The straight back's torques, from inverse dynamics, within its strength; the free DOFs
  // within theirs by the problem's constraints. (The replay is not asserted: see the header.)
  for (const auto& loads : groupLoadsAlong(*lift.avatar, lift.problem.held_posture,
                                           lift.problem.free_dofs, s, 1.0, task.held)) {
    ASSERT_TRUE(loads.count(physiology::JointGroup::Trunk));
    EXPECT_LT(loads.at(physiology::JointGroup::Trunk).fraction, 1.0);
    for (const auto& [group, load] : loads) EXPECT_LT(load.fraction, 1.0 + 1e-4) << load.dof;
  }
}

}  // namespace
}  // namespace dhsim::studies
