#include "studies/fitness_test/deadlift_event.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/multibody/multibody_twin.h"
#include "physiology/endurance.h"
#include "studies/fitness_test/event_posture.h"
#include "studies/simulate/simulation_scenario.h"

namespace dhsim::studies {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
/// The handles at their height within this at the start, m.
constexpr double kHandleTolerance_m = 0.01;
/// The feet flat on the floor: heels and toes at most this above their standing height, m.
constexpr double kFeetFlat_m = 0.01;

}  // namespace

LiftTask deadliftTask(const FitnessPerson& person, const DeadliftOptions& o) {
  LiftTask task;
  task.grips = {"grip_r", "grip_l"};
  task.contact.feet = true;
  const std::unique_ptr<engine::AvatarSystem> avatar = buildEventAvatar(person, task.contact);
  const engine::MultibodyTwin twin(*avatar);
  const models::AvatarModel& m = avatar->model();

  // The guess: from the squat that puts the grips at the handles to standing.
  const double knee = bisectRoot(
      [&](double k) {
        return pointHeight_m(m, flatFootedSquat(*avatar, twin, k), "grip_r") - o.handle_height_m;
      },
      5.0 * kDegToRad, 110.0 * kDegToRad,
      "deadlift guess: no squat that reaches the handles in the interval");
  Eigen::VectorXd stand = m.neutralPosture();
  const int tz = m.dofIndex("pelvis_tz");
  stand[tz] = supportedHeight_m(twin, stand, tz, avatar->bodyWeight_N());
  Eigen::VectorXd start = flatFootedSquat(*avatar, twin, knee);
  start[m.dofIndex("pelvis_tx")] +=
      pointInGround_m(m, stand, "heel_r").x() - pointInGround_m(m, start, "heel_r").x();

  engine::OcpProblem& p = task.problem;
  // The back held straight (its torques checked against its strength); the elbows locked
  // straight at their extension limit, where the joint carries the bar's pull.
  for (const std::string& dof : sagittalEventDofs()) {
    if (dof.rfind("spine", 0) == 0)
      task.held.push_back(dof);
    else if (dof.rfind("elbow_", 0) != 0)
      p.free_dofs.push_back(dof);
  }
  p.held_posture = stand;
  p.duration_s = o.lift_s;
  p.intervals = o.intervals;
  p.transcription = "hermite-simpson";
  p.interpolate_torque_midpoints = true;
  p.max_speed = 15.0;
  p.max_acceleration = 300.0;
  for (const std::string& dof : p.free_dofs) {
    p.initial_u[dof] = 0.0;
    p.final_u[dof] = 0.0;
    const bool straightened =
        dof.rfind("hip_", 0) == 0 || dof.rfind("knee_", 0) == 0 || dof == "pelvis_tilt";
    if (straightened) p.final_q[dof] = 0.0;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // The feet stand where they stood (the heels within 1 cm along the floor of their place when
  // standing erect) and flat (heels and toes within 1 cm of their standing height).
  for (const char* point : {"heel_r", "heel_l", "toe_tip_r", "toe_tip_l"}) {
    const Eigen::Vector3d at = pointInGround_m(m, stand, point);
    const double along = point[0] == 'h' ? kFeetFlat_m : inf;
    p.point_bounds.push_back({point, Eigen::Vector3d(at.x() - along, -inf, -inf),
                              Eigen::Vector3d(at.x() + along, inf, at.z() + kFeetFlat_m)});
  }
  // The handles at their height, over the middle third of the feet: the hex bar's handles are
  // set beside the middle of the feet.
  const double heel_x = pointInGround_m(m, stand, "heel_r").x();
  const double foot_m = pointInGround_m(m, stand, "toe_tip_r").x() - heel_x;
  for (const std::string& grip : task.grips) {
    p.point_bounds.push_back(
        {grip, Eigen::Vector3d(heel_x + foot_m / 3.0, -inf, o.handle_height_m - kHandleTolerance_m),
         Eigen::Vector3d(heel_x + 2.0 * foot_m / 3.0, inf, o.handle_height_m + kHandleTolerance_m),
         false, 0.0});
  }
  p.initial_guess =
      blendedGuess(twin, *avatar, start, stand, p.free_dofs, o.lift_s, 2 * p.intervals + 1);
  task.ipopt_options = contactLiftIpoptOptions();
  task.max_iterations = 3000;
  return task;
}

DeadliftPrediction predictDeadlift(const FitnessPerson& person, const DeadliftOptions& o,
                                   const std::function<void(const LoadTrial&)>& on_trial) {
  const LiftTask task = deadliftTask(person, o);
  const double cycle_s = 2.0 * o.lift_s + o.pause_s;
  // The third lift ends after two whole cycles and one lift.
  const double through_s = (o.repetitions - 1) * cycle_s + o.lift_s;
  DeadliftPrediction out;
  std::map<double, std::string> refused_by;  // load_kg -> the group that refused it
  auto loadsOf = [&](const LiftSolve& lift) {
    return repetitionLoads(lift, task.held, o.pause_s, cycle_s);
  };
  auto fatigueCheck = [&](const LiftSolve& lift, double kg) -> std::string {
    const auto loads = loadsOf(lift);
    for (const auto& [group, load] : loads) {
      if (load.peak > 1.0) {
        refused_by[kg] = physiology::toString(group);
        return std::string("strength: the held ") + physiology::toString(group) +
               " is beyond its strength";
      }
    }
    for (const auto& [group, load] : loads) {
      if (!(load.mean > 0.0)) continue;
      const double fails_s =
          physiology::cyclicEnduranceTime_s(group, load.mean, load.peak, 0.0, through_s);
      if (std::isfinite(fails_s)) {
        refused_by[kg] = physiology::toString(group);
        return std::string("fatigue: the ") + physiology::toString(group) +
               " cannot lift it a third time";
      }
    }
    return "";
  };
  out.search = heaviestLiftableLoad(person, task, o.low_kg, o.high_kg, o.resolution_kg,
                                    fatigueCheck, on_trial);
  if (!out.search.found) return out;
  const LiftSolve& best = out.search.heaviest;
  out.loads = loadsOf(best);
  // What bound it: the group whose fatigue or strength refused the lightest bar refused, else
  // (the lift itself infeasible) the group nearest its strength in the heaviest lift.
  const auto refused = refused_by.find(out.search.lightest_unliftable_kg);
  if (refused != refused_by.end()) {
    out.limiting_factor = refused->second;
  } else {
    double worst = -1.0;
    for (const auto& [group, load] : out.loads) {
      if (load.peak > worst) {
        worst = load.peak;
        out.limiting_factor = physiology::toString(group);
      }
    }
  }
  // Peak moments along the heaviest lift; the straight back's from inverse dynamics.
  const auto peaks =
      peakJointMoments_Nm(best, {"hip_flexion_r", "knee_flexion_r", "spine1_flexion"});
  out.peak_hip_Nm = peaks.at("hip_flexion_r");
  out.peak_knee_Nm = peaks.at("knee_flexion_r");
  out.peak_lumbar_Nm = peaks.at("spine1_flexion");
  return out;
}

}  // namespace dhsim::studies
