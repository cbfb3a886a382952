#pragma once
// The 3-repetition maximum deadlift of the Army fitness tests (hex bar): the heaviest bar the
// person lifts three times. One lift is predicted by optimal control over the sagittal event
// model (fitness_person.h) with foot contact, the bar's mass split between the hands
// (lift_task.h): from rest with the handles at their height above the floor to rest standing
// erect (hips and knees straight), the handles beside the middle third of the feet (the lifter
// stands in the hex bar's frame), the feet flat and in place on the floor, the back held straight
// (its torques from inverse dynamics, checked against its strength), the elbows locked straight at
// their extension limit, every free DOF within its dynamic strength.
//
// Repetitions: each is the lift, the same path lowered under control (its torques against the
// isometric strength: eccentric strength is higher, so this errs on the safe side) and a pause
// standing with the bar. Each joint group's load over that cycle drives its
// three-compartment fatigue (physiology/endurance.h: cyclicEnduranceTime_s); a bar counts as
// lifted three times when the lift is feasible fresh and no group's residual capacity falls
// below the lift's peak before the third lift ends. The heaviest such bar is found by the lift
// search (lift_task.h).
//
// Not yet run by `dhsim fitness-test`: for the 50th-percentile male it found 22.5 kg (50 lb) in one
// run; in another the search stopped at 23.1 kg on Ipopt's iteration limit (30 kg in a 3 s lift
// likewise). The predicted lift is a stoop: knees almost straight (2 deg), trunk near horizontal
// (pelvis tilted 85 deg), hips flexed 106 deg, the hip at 1.00 of its strength from the start and
// fatigue refusing 23.75 kg by the third lift. There the built-in hip-extension strength
// (Anderson et al. 2007, peaking at 53 deg of flexion) has fallen to 0.64 of its peak, and further
// with the lift's speed; the squat the guess starts from (hips 1.3 x the knees) needs the hips
// still deeper to reach the handles. People lift several times that. The replay in Simbody falls:
// the joints follow within a degree at 10-20 Hz of feedback but the body tips over its feet (no
// balance control in the replay).

#include <map>
#include <string>

#include "studies/fitness_test/fitness_person.h"
#include "studies/fitness_test/lift_task.h"

namespace dhsim::studies {

struct DeadliftOptions {
  /// Handle height above the floor, m: the hex bar's handles in the plane of its sleeves, at the
  /// radius of 450 mm plates (IWF).
  double handle_height_m = 0.225;
  double lift_s = 2.0;   ///< the lift from the floor to standing
  double pause_s = 1.0;  ///< standing with the bar between the lowering and the next lift
  int repetitions = 3;
  int intervals = 8;
  double low_kg = 20.0, high_kg = 300.0;
  double resolution_kg = 1.0;
};

struct DeadliftPrediction {
  LoadSearch search;
  /// At the heaviest bar: each group's load over a repetition (mean over the cycle, peak).
  std::map<physiology::JointGroup, CycleLoad> loads;
  /// The group whose fatigue or strength bound the bar: the first to fail at the lightest bar
  /// refused, or the one closest to its strength in the lift.
  std::string limiting_factor;
  /// Peak joint moments of the heaviest lift, N m: hip and knee (right side) and lumbar
  /// (spine1_flexion, the lowest spine joint).
  double peak_hip_Nm = 0.0, peak_knee_Nm = 0.0, peak_lumbar_Nm = 0.0;
};

/// The lift task of `person` (the guess's starting squat reaches the handles).
LiftTask deadliftTask(const FitnessPerson& person, const DeadliftOptions& options = {});

/// Predicts the 3-repetition maximum deadlift.
DeadliftPrediction predictDeadlift(const FitnessPerson& person, const DeadliftOptions& options = {},
                                   const std::function<void(const LoadTrial&)>& on_trial = {});

}  // namespace dhsim::studies
