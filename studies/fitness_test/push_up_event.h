#pragma once
// The hand-release push-ups of the Army fitness tests: as many repetitions as the person does in
// two minutes. One push is predicted by optimal control over the sagittal event model
// (fitness_person.h) and the shoulders' abduction and rotation, with palm and foot contact
// (lift_task.h: rest to rest within dynamic strength, the squared fractions of the strength at
// hand minimized): from the prone position, the chest at the floor, to straight arms, the palms
// and toes staying where they are on the floor, the body held straight from shoulders to heels
// (hips and spine held, their torques from inverse dynamics; the knees locked straight), ankles,
// shoulders and elbows free (the elbows may flare out from the body).
//
// A repetition is the push, the same path lowered under control (its torques against the
// isometric strength, as the deadlift's lowering) and the release on the floor: the hands lifted
// and replaced with the body lying on it, which rests every group (3CC-r). Each group's load over
// the cycle drives its three-compartment fatigue (physiology/endurance.h: cyclicEnduranceTime_s);
// the set ends when the first group's residual capacity falls below the cycle's peak load, or at
// the end of the two minutes. The pace is the person's choice: among candidate push durations the
// one with the most repetitions (the faster of equals).
//
// Not yet run by `dhsim fitness-test`: for the 50th-percentile male the push is solved at 0.8, 1.0
// and 1.3 s (2-20 s each; 0.6 s is refused), and at every pace the shoulder's flexion reaches 1.00
// of its dynamic strength as the body leaves the floor (about 65-88 N m), the elbow 0.83-0.98: no
// repetition counts. With the whole body's strength at 0.9 the push is still solved, at 0.8 not
// within 3000 iterations, so it needs some 0.8-0.9 of the shoulder; a sixth or tenth power of the
// capacity fraction in the goal (towards the min/max criterion) did not converge either. People
// do 20-50. The reason is the DH shoulder's strength: each DOF's strength depends on its own angle
// and speed only, so the push's moment about the trunk's transverse axis falls to the flexion
// DOF's 90 N m (an isometric value with the arm at the side), while people push with the
// pectoralis major in horizontal adduction, the shoulder's strongest action. A shoulder strength
// that depends on the plane of elevation is needed before this event can be scored.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "physiology/joint_group.h"
#include "studies/fitness_test/fitness_person.h"
#include "studies/fitness_test/lift_task.h"
#include "studies/common/solution_verification.h"

namespace dhsim::studies {

struct PushUpOptions {
  double test_s = 120.0;  ///< the event's time limit
  /// On the floor between the lowering and the next push: lifting the hands, moving the arms out
  /// and back and replacing them (the standard's hand release), s.
  double release_s = 1.0;
  /// Candidate durations of the push from the floor to straight arms, s.
  std::vector<double> push_s = {0.6, 0.8, 1.0, 1.3};
  /// At the bottom the chest is on the floor: the shoulder joint centres at most this above it, in
  /// statures. 0.072 is half the chest depth of ANSUR II men (about 0.247 m) over the
  /// 50th-percentile stature (1.715 m): the glenohumeral centres lie about midway through the
  /// chest.
  double bottom_shoulder_height_per_stature = 0.072;
  /// The shoulder's abduction at the bottom in the guess, deg: with the arm flexed forward it
  /// flares the elbow out from the body. The optimizer moves it freely.
  double guess_elbow_flare_deg = 45.0;
  int intervals = 8;
  double replay_feedback_hz = 10.0;
};

/// The repetitions of a cycle of `cycle_s` repeated from a rested start within `test_s`, the
/// cycle's last `rest_s` resting every group: as many as fit in the time (the last needs no rest
/// after it) and as completed before the first group's three-compartment failure
/// (cyclicEnduranceTime_s with the rest fraction rest_s / cycle_s), whichever is fewer.
/// `limiting` gets the failing group's name, or "time" when the time limit ends the set first;
/// `failure_s` the first failure (infinity when no group fails within test_s plus one cycle).
/// Throws std::invalid_argument naming the value for cycle_s <= rest_s, rest_s < 0, test_s <= 0
/// or a load outside [0, 1].
int cyclicRepetitions(const std::map<physiology::JointGroup, CycleLoad>& loads, double cycle_s,
                      double rest_s, double test_s, std::string* limiting = nullptr,
                      double* failure_s = nullptr);

/// One candidate pace.
struct PushUpPace {
  double push_s = 0.0, cycle_s = 0.0;
  std::string status;  ///< Ipopt's status of the push
  bool solved = false;
  std::map<physiology::JointGroup, CycleLoad> loads;
  int repetitions = 0;
  std::string limiting_factor;
  double failure_s = 0.0;
};

struct PushUpPrediction {
  std::vector<PushUpPace> paces;
  int best = -1;                  ///< index into paces; -1 when no push was solved
  LiftSolve push;                 ///< the best pace's push
  std::vector<std::string> held;  ///< the DOFs held straight in the push
  int repetitions = 0;
  std::string limiting_factor;
  /// Peak joint moments of the push, N m (right side): shoulder flexion, elbow and, held, hip.
  double peak_shoulder_Nm = 0.0, peak_elbow_Nm = 0.0, peak_hip_Nm = 0.0;
  VerificationReport verification;
};

/// The push task of `person` at one push duration.
LiftTask pushUpTask(const FitnessPerson& person, const PushUpOptions& options, double push_s);

/// Predicts the hand-release push-ups; `on_pace` is told of each candidate as it is solved. The
/// candidates are solved from the task's guess, each after the first from its neighbour's push.
PushUpPrediction predictPushUps(const FitnessPerson& person, const PushUpOptions& options = {},
                                const std::function<void(const PushUpPace&)>& on_pace = {});

}  // namespace dhsim::studies
