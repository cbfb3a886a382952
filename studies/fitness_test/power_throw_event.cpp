#include "studies/fitness_test/power_throw_event.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/goals/projectile_range_goal.h"
#include "studies/fitness_test/event_posture.h"

namespace dhsim::studies {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
/// The toes stay on the floor and in place within this, m.
constexpr double kToesInPlace_m = 0.01;
/// The heels may rise this far (onto the toes at release), m, and move along the floor this far
/// as the foot pivots.
constexpr double kHeelRise_m = 0.15, kHeelSlide_m = 0.05;
/// The throw is backwards, over the head.
const Eigen::Vector3d kBackwards = -Eigen::Vector3d::UnitX();

}  // namespace

LiftTask powerThrowTask(const FitnessPerson& person, const PowerThrowOptions& o) {
  LiftTask task;
  task.grips = {"grip_r", "grip_l"};
  task.contact.feet = true;
  const std::unique_ptr<engine::AvatarSystem> avatar = buildEventAvatar(person, task.contact);
  const engine::MultibodyTwin twin(*avatar);
  const models::AvatarModel& m = avatar->model();
  const int tx = m.dofIndex("pelvis_tx"), tz = m.dofIndex("pelvis_tz");

  Eigen::VectorXd stand = m.neutralPosture();
  stand[tz] = supportedHeight_m(twin, stand, tz, avatar->bodyWeight_N());
  const double heel_x = pointInGround_m(m, stand, "heel_r").x();
  // The guess: from a squat with the ball between the legs to standing tall with the arms
  // overhead, accelerating all the way to the release.
  const double knee = bisectRoot(
      [&](double k) {
        return pointHeight_m(m, flatFootedSquat(*avatar, twin, k), "grip_r") -
               o.guess_grip_height_m;
      },
      5.0 * kDegToRad, 110.0 * kDegToRad,
      "power-throw guess: no squat that lowers the ball to guess_grip_height_m");
  Eigen::VectorXd start = flatFootedSquat(*avatar, twin, knee);
  start[tx] += heel_x - pointInGround_m(m, start, "heel_r").x();
  Eigen::VectorXd release = stand;
  for (const char* side : {"_r", "_l"})
    release[m.dofIndex(std::string("shoulder_flexion") + side)] = 150.0 * kDegToRad;

  engine::OcpProblem& p = task.problem;
  p.free_dofs = sagittalEventDofs();
  // Both hands hold the one ball: the two sides move alike.
  p.couplings = bilateralCouplings(p.free_dofs);
  p.held_posture = stand;
  p.duration_s = 0.5 * (o.min_duration_s + o.max_duration_s);
  p.min_duration_s = o.min_duration_s;
  p.max_duration_s = o.max_duration_s;
  p.intervals = o.intervals;
  p.transcription = "hermite-simpson";
  p.interpolate_torque_midpoints = true;
  p.max_speed = o.max_speed_rad_s;
  p.max_acceleration = o.max_acceleration_rad_s2;
  for (const std::string& dof : p.free_dofs) p.initial_u[dof] = 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* side : {"_r", "_l"}) {
    const Eigen::Vector3d toe = pointInGround_m(m, stand, std::string("toe_tip") + side);
    const Eigen::Vector3d heel = pointInGround_m(m, stand, std::string("heel") + side);
    p.point_bounds.push_back(
        {std::string("toe_tip") + side, Eigen::Vector3d(toe.x() - kToesInPlace_m, -inf, -inf),
         Eigen::Vector3d(toe.x() + kToesInPlace_m, inf, toe.z() + kToesInPlace_m)});
    p.point_bounds.push_back(
        {std::string("heel") + side, Eigen::Vector3d(heel.x() - kHeelSlide_m, -inf, -inf),
         Eigen::Vector3d(heel.x() + kHeelSlide_m, inf, heel.z() + kHeelRise_m)});
  }
  // The ball between the legs at the start, over the head at release.
  const double stature_m = person.body.stature_m;
  for (const std::string& grip : task.grips) {
    p.point_bounds.push_back(
        {grip, Eigen::Vector3d(-inf, -inf, -inf),
         Eigen::Vector3d(inf, inf, o.start_grip_height_per_stature * stature_m), false, 0.0});
    p.point_bounds.push_back(
        {grip, Eigen::Vector3d(-inf, -inf, o.release_grip_height_per_stature * stature_m),
         Eigen::Vector3d(inf, inf, inf), false, p.duration_s});
  }
  // The distance from the start line at the heels, along the throw.
  p.projectile_range = {"grip_r", kBackwards, kBackwards.x() * heel_x, 1.0};
  task.effort_weight_s = o.effort_weight_s;

  p.initial_guess = blendedGuess(twin, *avatar, start, release, p.free_dofs, p.duration_s,
                                 2 * p.intervals + 1, GuessBlend::Accelerating);
  task.ipopt_options = contactLiftIpoptOptions();
  task.max_iterations = o.max_iterations;
  return task;
}

PowerThrowPrediction predictPowerThrow(const FitnessPerson& person, const PowerThrowOptions& o) {
  const LiftTask task = powerThrowTask(person, o);
  PowerThrowPrediction out;
  out.throw_solve = solveLift(person, task, o.ball_kg);
  const LiftSolve& solve = out.throw_solve;
  if (!solve.solution.success) return out;
  const models::AvatarModel& m = solve.avatar->model();
  const engine::Trajectory& s = solve.solution.trajectory;
  Eigen::VectorXd q, u, a;
  solutionStateAt(m, solve.problem.held_posture, solve.problem.free_dofs, s, s.numRows() - 1, q, u,
                  a);
  // The hands at release, from Simbody.
  SimTK::State state = solve.avatar->makeState();
  solve.avatar->setQ(state, q);
  solve.avatar->setU(state, u);
  const int grip = m.findPoint("grip_r");
  out.release_G_m = solve.avatar->pointPosition(state, grip);
  out.release_velocity_G_m_s = solve.avatar->pointVelocity(state, grip);
  const engine::ProjectileRange& range = solve.problem.projectile_range;
  out.distance_m = engine::ProjectileRangeGoal::range_m(
      out.release_G_m, out.release_velocity_G_m_s, range.direction_G, range.line_m,
      -engine::gravityVector_G_m_s2(solve.avatar->options()).z());
  out.release_speed_m_s = out.release_velocity_G_m_s.norm();
  out.release_angle_deg = std::atan2(out.release_velocity_G_m_s.z(),
                                     range.direction_G.dot(out.release_velocity_G_m_s)) /
                          kDegToRad;
  for (const auto& loads : groupLoadsAlong(*solve.avatar, solve.problem.held_posture,
                                           solve.problem.free_dofs, s, 1.0)) {
    for (const auto& [group, load] : loads) {
      if (load.fraction > out.limiting_fraction) {
        out.limiting_fraction = load.fraction;
        out.limiting_factor = physiology::toString(group);
      }
    }
  }
  out.verification =
      replayEventMotion(*solve.avatar, solve.problem, solve.solution, o.replay_feedback_hz);
  return out;
}

}  // namespace dhsim::studies
