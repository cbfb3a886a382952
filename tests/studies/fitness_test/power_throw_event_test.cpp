#include "studies/fitness_test/power_throw_event.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "studies/fitness_test/event_posture.h"

namespace dhsim::studies {
namespace {

TEST(PowerThrowEvent, TheThrowStartsWithTheBallBetweenTheLegsAndIsMeasuredFromTheHeels) {
  const FitnessPerson person;
  const PowerThrowOptions options;
  const LiftTask task = powerThrowTask(person, options);
  const engine::OcpProblem& p = task.problem;
  const std::unique_ptr<engine::AvatarSystem> avatar = buildEventAvatar(person, task.contact);
  const models::AvatarModel& m = avatar->model();
  const engine::Trajectory& guess = p.initial_guess;
  Eigen::VectorXd start = p.held_posture;
  for (const std::string& dof : p.free_dofs)
    start[m.dofIndex(dof)] = guess.value(0, guess.findColumn("q/" + dof));
  // The guess starts in the squat that lowers the ball to its height, at rest, the heels where
  // they stand; the start bound keeps the hands at most at knee height.
  EXPECT_NEAR(pointHeight_m(m, start, "grip_r"), options.guess_grip_height_m, 1e-6);
  EXPECT_NEAR(pointInGround_m(m, start, "heel_r").x(),
              pointInGround_m(m, p.held_posture, "heel_r").x(), 1e-9);
  for (const std::string& dof : p.free_dofs) EXPECT_EQ(p.initial_u.at(dof), 0.0) << dof;
  int start_bounds = 0, release_bounds = 0;
  for (const engine::PointBound& b : p.point_bounds) {
    if (b.point.rfind("grip_", 0) != 0 || b.whole_motion) continue;
    if (b.time_s == 0.0) {
      ++start_bounds;
      EXPECT_NEAR(b.upper_G_m.z(), options.start_grip_height_per_stature * person.body.stature_m,
                  1e-12);
    } else {
      ++release_bounds;
      EXPECT_EQ(b.time_s, p.duration_s);
      EXPECT_GT(b.lower_G_m.z(), 1.3);  // above the standing shoulders of a 1.715 m man
    }
  }
  EXPECT_EQ(start_bounds, 2);
  EXPECT_EQ(release_bounds, 2);
  // Backwards from the heels: a ball landing 10 m behind them scores 10 m.
  const engine::ProjectileRange& r = p.projectile_range;
  EXPECT_GT(r.weight, 0.0);
  const double heel_x = pointInGround_m(m, p.held_posture, "heel_r").x();
  EXPECT_NEAR(r.direction_G.dot(Eigen::Vector3d(heel_x - 10.0, 0, 0)) - r.line_m, 10.0, 1e-12);
  // Both hands on the one ball: every left DOF follows its right twin.
  EXPECT_EQ(p.couplings.size(), 5u);
  for (const engine::DofCoupling& c : p.couplings) {
    EXPECT_EQ(c.dof.substr(0, c.dof.size() - 2), c.other.substr(0, c.other.size() - 2));
    EXPECT_EQ(c.sign, 1.0);
  }
  EXPECT_GT(p.max_duration_s, p.min_duration_s);
}

}  // namespace
}  // namespace dhsim::studies
