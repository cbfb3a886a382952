#pragma once
// The standing power throw of the 2020 Army Combat Fitness Test: a 10 lb (4.54 kg) medicine ball
// thrown backwards over the head with both hands, the heels at the start line, scored by the
// distance from the line to where the ball lands. The throw is predicted by optimal control over
// the sagittal event model (fitness_person.h) with foot contact and the ball split between the
// hands (lift_task.h): from rest with the ball lowered between the legs (the hands at most at knee
// height; the posture otherwise the thrower's choice) to the release over the head (the hands at
// least at the standing shoulders' height) at a free final time, the feet kept in place with the
// toes on the floor (the heels may rise), every free DOF within its dynamic strength, maximizing
// the ball's drag-free flight from the hands' velocity at release (goals/projectile_range_goal.h)
// less a small effort term. Both hands hold the one ball, so the two sides move alike
// (bilateralCouplings).
//
// Not yet run by `dhsim fitness-test`: for the 50th-percentile male Ipopt reaches its 3000
// iterations (about 3 min) at a throw of 21.9 m, the ball released 1.46 m high at 14.1 m/s and
// 39 deg; people throw 6-12 m (12.5 m scores 100 points). The motion swings the ball up, down
// between the legs and up again, and ends in a whip of the spine (one spine joint at 12 rad/s):
// each of the four spine joints carries the whole lumbar spine's strength (150/250 N m), so the
// trunk acts as four strong actuators in series. Without the sides coupled the right hand alone
// flung its half of the ball (shoulder at 21 rad/s, the left arm at 8) to 30-31 m. A spine whose
// strength is shared among its joints, and the release's speed checked against the strength's
// fastest shortening, come before the throw is scored.

#include <string>

#include "studies/fitness_test/fitness_person.h"
#include "studies/fitness_test/lift_task.h"
#include "studies/common/solution_verification.h"

namespace dhsim::studies {

struct PowerThrowOptions {
  double ball_kg = 4.536;  ///< 10 lb
  /// The squat the guess starts from: the ball's grips this high above the floor, m.
  double guess_grip_height_m = 0.35;
  /// At the start the hands at most this high, in statures: 0.285, the knee's height (the model's
  /// proportions).
  double start_grip_height_per_stature = 0.285;
  /// At release the hands at least this high, in statures: 0.818, the standing shoulders'.
  double release_grip_height_per_stature = 0.818;
  /// Bounds on the duration from rest to release, s; the guess takes the middle.
  double min_duration_s = 0.4, max_duration_s = 1.6;
  int intervals = 12;
  /// Bounds on every free DOF's speed and acceleration (rad/s, rad/s^2; m/s, m/s^2 for the
  /// pelvis' translations).
  double max_speed_rad_s = 25.0, max_acceleration_rad_s2 = 2000.0;
  /// The effort goal's weight per unit of range, s/m: small, so that the distance rules.
  double effort_weight_s = 0.01;
  double replay_feedback_hz = 15.0;
  int max_iterations = 3000;
};

struct PowerThrowPrediction {
  LiftSolve throw_solve;
  /// The ball at release: position (m) and velocity (m/s) in ground; the distance from the start
  /// line (the heels) to the landing, m.
  Eigen::Vector3d release_G_m = Eigen::Vector3d::Zero(),
                  release_velocity_G_m_s = Eigen::Vector3d::Zero();
  double distance_m = 0.0;
  double release_speed_m_s = 0.0, release_angle_deg = 0.0;
  /// The joint group nearest its strength over the throw, and its peak fraction.
  std::string limiting_factor;
  double limiting_fraction = 0.0;
  VerificationReport verification;
};

/// The throw task of `person` (without the ball: solveLift adds it at the grips).
LiftTask powerThrowTask(const FitnessPerson& person, const PowerThrowOptions& options = {});

/// Predicts the standing power throw. A failed solve is returned with
/// throw_solve.solution.success = false (and no distance).
PowerThrowPrediction predictPowerThrow(const FitnessPerson& person,
                                       const PowerThrowOptions& options = {});

}  // namespace dhsim::studies
