#include "studies/fitness_test/push_up_event.h"

#include <Eigen/Dense>
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/multibody/multibody_twin.h"
#include "physiology/endurance.h"
#include "studies/fitness_test/event_posture.h"

namespace dhsim::studies {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
/// A palm or toe counts as on the floor within this of its touching height, m; the palms and
/// toes stay within it of their place along the floor.
constexpr double kOnTheFloor_m = 0.01;

bool heldStraight(const std::string& dof) {
  return dof.rfind("hip_", 0) == 0 || dof.rfind("spine", 0) == 0;
}
bool lockedStraight(const std::string& dof) {
  return dof.rfind("knee_", 0) == 0;
}

/// Sets the DOFs `dofs` of q (both sides alike where a name ends in "_r": the left twin follows)
/// so that residual(q) = 0, by Newton's method with a difference Jacobian. Throws
/// std::invalid_argument with `what` when it does not converge.
Eigen::VectorXd placed(const models::AvatarModel& m, Eigen::VectorXd q,
                       const std::vector<std::string>& dofs,
                       const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& residual,
                       const std::string& what) {
  auto set = [&](Eigen::VectorXd& x, int i, double value) {
    x[m.dofIndex(dofs[i])] = value;
    const std::string& d = dofs[i];
    if (d.size() > 2 && d.compare(d.size() - 2, 2, "_r") == 0)
      x[m.dofIndex(d.substr(0, d.size() - 2) + "_l")] = value;
  };
  const int n = static_cast<int>(dofs.size());
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::VectorXd r = residual(q);
    if (r.norm() < 1e-9) return q;
    Eigen::MatrixXd jacobian(r.size(), n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd x = q;
      const double h = 1e-6;
      set(x, i, q[m.dofIndex(dofs[i])] + h);
      jacobian.col(i) = (residual(x) - r) / h;
    }
    const Eigen::VectorXd step = jacobian.colPivHouseholderQr().solve(-r);
    const double scale = std::min(1.0, 0.3 / std::max(1e-12, step.cwiseAbs().maxCoeff()));
    for (int i = 0; i < n; ++i) set(q, i, q[m.dofIndex(dofs[i])] + scale * step[i]);
  }
  throw std::invalid_argument(what);
}

}  // namespace

int cyclicRepetitions(const std::map<physiology::JointGroup, CycleLoad>& loads, double cycle_s,
                      double rest_s, double test_s, std::string* limiting, double* failure_s) {
  if (!(rest_s >= 0.0))
    throw std::invalid_argument("cyclicRepetitions: rest_s " + std::to_string(rest_s) + " < 0");
  if (!(cycle_s > rest_s))
    throw std::invalid_argument("cyclicRepetitions: cycle_s " + std::to_string(cycle_s) +
                                " is not longer than rest_s");
  if (!(test_s > 0.0))
    throw std::invalid_argument("cyclicRepetitions: test_s " + std::to_string(test_s) +
                                " is not positive");
  double first_failure_s = std::numeric_limits<double>::infinity();
  std::string failing;
  for (const auto& [group, load] : loads) {
    if (!(load.mean >= 0.0 && load.mean <= load.peak && load.peak <= 1.0))
      throw std::invalid_argument(std::string("cyclicRepetitions: the ") +
                                  physiology::toString(group) + " load (mean " +
                                  std::to_string(load.mean) + ", peak " +
                                  std::to_string(load.peak) + ") is outside [0, 1]");
    if (!(load.mean > 0.0)) continue;
    const double t = physiology::cyclicEnduranceTime_s(group, load.mean, load.peak,
                                                       rest_s / cycle_s, test_s + cycle_s);
    if (t < first_failure_s) {
      first_failure_s = t;
      failing = physiology::toString(group);
    }
  }
  // The last repetition needs no release after it.
  const int by_time = static_cast<int>(std::floor((test_s + rest_s) / cycle_s + 1e-9));
  const int by_fatigue = std::isfinite(first_failure_s)
                             ? static_cast<int>(std::floor(first_failure_s / cycle_s + 1e-9))
                             : INT_MAX;
  if (limiting) *limiting = by_fatigue < by_time ? failing : "time";
  if (failure_s) *failure_s = first_failure_s;
  return std::min(by_time, by_fatigue);
}

LiftTask pushUpTask(const FitnessPerson& person, const PushUpOptions& o, double push_s) {
  LiftTask task;
  task.contact.feet = true;
  task.contact.hands = true;
  const std::unique_ptr<engine::AvatarSystem> avatar = buildEventAvatar(person, task.contact);
  const engine::AvatarSystem& a = *avatar;
  const engine::MultibodyTwin twin(a);
  const models::AvatarModel& m = a.model();
  const int tilt = m.dofIndex("pelvis_tilt"), tz = m.dofIndex("pelvis_tz");

  // The bottom: prone, the shoulders at the chest's height, the palms under them across and the
  // forearms vertical seen from the side, the upper arms flared out from the body (the shoulder's
  // abduction, which the flexion turns into a horizontal abduction), palms and toes touching.
  const double bottom_shoulder_m = o.bottom_shoulder_height_per_stature * person.body.stature_m;
  auto both = [&](Eigen::VectorXd& q, const std::string& dof, double value) {
    q[m.dofIndex(dof + "_r")] = q[m.dofIndex(dof + "_l")] = value;
  };
  Eigen::VectorXd start = m.neutralPosture();
  start[tilt] = 90.0 * kDegToRad;
  start[tz] = bottom_shoulder_m;
  both(start, "shoulder_flexion", 30.0 * kDegToRad);
  both(start, "shoulder_abduction", o.guess_elbow_flare_deg * kDegToRad);
  both(start, "elbow_flexion", 90.0 * kDegToRad);
  const std::string no_guess =
      "push-up guess: no posture with the chest at the floor and the "
      "palms and toes on it";
  start = placed(
      m, start,
      {"pelvis_tx", "pelvis_tz", "pelvis_tilt", "shoulder_flexion_r", "shoulder_rotation_r",
       "elbow_flexion_r"},
      [&](const Eigen::VectorXd& q) {
        Eigen::VectorXd r(6);
        const Eigen::Vector3d shoulder = pointInGround_m(m, q, "shoulder_r");
        r << pointInGround_m(m, q, "toe_tip_r").x(), lowestSpherePoint_m(a, q, "hand_r"),
            lowestSpherePoint_m(a, q, "foot_r"), shoulder.z() - bottom_shoulder_m,
            pointInGround_m(m, q, "palm_r").y() - shoulder.y(),
            pointInGround_m(m, q, "elbow_r").x() - pointInGround_m(m, q, "wrist_r").x();
        return r;
      },
      no_guess);
  start[tz] = supportedHeight_m(twin, start, tz, a.bodyWeight_N());
  // The top: the palms and toes where they were, the arms straight.
  std::map<std::string, Eigen::Vector3d> on_floor;
  for (const char* point : {"palm_r", "palm_l", "toe_tip_r", "toe_tip_l"})
    on_floor[point] = pointInGround_m(m, start, point);
  Eigen::VectorXd top = start;
  top[tilt] = 70.0 * kDegToRad;
  top[tz] += 0.4;
  both(top, "shoulder_flexion", top[tilt]);
  both(top, "shoulder_abduction", 0.0);
  both(top, "elbow_flexion", 0.0);
  top = placed(
      m, top,
      {"pelvis_tx", "pelvis_tz", "pelvis_tilt", "shoulder_flexion_r", "shoulder_abduction_r"},
      [&](const Eigen::VectorXd& q) {
        const Eigen::Vector3d palm = pointInGround_m(m, q, "palm_r") - on_floor["palm_r"];
        const Eigen::Vector3d toe = pointInGround_m(m, q, "toe_tip_r") - on_floor["toe_tip_r"];
        Eigen::VectorXd r(5);
        r << palm.x(), palm.y(), palm.z(), toe.x(), toe.z();
        return r;
      },
      no_guess);

  engine::OcpProblem& p = task.problem;
  for (const std::string& dof : sagittalEventDofs()) {
    if (heldStraight(dof))
      task.held.push_back(dof);
    else if (!lockedStraight(dof))
      p.free_dofs.push_back(dof);
  }
  for (const char* dof : {"shoulder_abduction_r", "shoulder_abduction_l", "shoulder_rotation_r",
                          "shoulder_rotation_l"})
    p.free_dofs.push_back(dof);
  p.held_posture = top;
  p.duration_s = push_s;
  p.intervals = o.intervals;
  p.transcription = "hermite-simpson";
  p.interpolate_torque_midpoints = true;
  p.max_speed = 15.0;
  p.max_acceleration = 300.0;
  for (const std::string& dof : p.free_dofs) {
    p.initial_u[dof] = 0.0;
    p.final_u[dof] = 0.0;
  }
  for (const char* side : {"_r", "_l"}) p.final_q[std::string("elbow_flexion") + side] = 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [point, at] : on_floor) {
    const std::string group =
        (point.rfind("palm", 0) == 0 ? "hand" : "foot") + point.substr(point.size() - 2);
    const double touch_z = pointHeight_m(m, start, point) - lowestSpherePoint_m(a, start, group);
    const Eigen::Vector3d along(kOnTheFloor_m, kOnTheFloor_m, 0.0);
    Eigen::Vector3d low = at - along, high = at + along;
    low.z() = -inf;
    high.z() = touch_z + kOnTheFloor_m;
    p.point_bounds.push_back({point, low, high});
  }
  for (const char* shoulder : {"shoulder_r", "shoulder_l"}) {
    p.point_bounds.push_back({shoulder, Eigen::Vector3d(-inf, -inf, -inf),
                              Eigen::Vector3d(inf, inf, bottom_shoulder_m), false, 0.0});
  }

  // The guess: a smooth step from the bottom to the top.
  p.initial_guess = blendedGuess(twin, a, start, top, p.free_dofs, push_s, 2 * p.intervals + 1);
  task.ipopt_options = contactLiftIpoptOptions();
  task.max_iterations = 3000;
  return task;
}

PushUpPrediction predictPushUps(const FitnessPerson& person, const PushUpOptions& o,
                                const std::function<void(const PushUpPace&)>& on_pace) {
  if (o.push_s.empty()) throw std::invalid_argument("predictPushUps: no push_s candidates");
  PushUpPrediction out;
  std::vector<double> durations = o.push_s;
  std::sort(durations.begin(), durations.end());
  std::vector<LiftSolve> pushes;
  for (double push_s : durations) {
    const LiftTask task = pushUpTask(person, o, push_s);
    if (out.held.empty()) out.held = task.held;
    const LiftSolve* neighbour = nullptr;
    for (const LiftSolve& s : pushes)
      if (s.solution.success) neighbour = &s;
    LiftSolve push =
        solveLift(person, task, 0.0, neighbour ? &neighbour->solution.trajectory : nullptr);
    if (neighbour && !push.solution.success) push = solveLift(person, task, 0.0);
    PushUpPace pace;
    pace.push_s = push_s;
    pace.cycle_s = 2.0 * push_s + o.release_s;
    pace.status = push.solution.status;
    pace.solved = push.solution.success;
    if (pace.solved) {
      pace.loads = repetitionLoads(push, task.held, 0.0, pace.cycle_s);
      bool beyond = false;
      for (const auto& [group, load] : pace.loads) {
        if (load.peak > 1.0) {  // a held group beyond its strength: not even one push
          beyond = true;
          pace.limiting_factor = physiology::toString(group);
        }
      }
      if (!beyond) {
        pace.repetitions = cyclicRepetitions(pace.loads, pace.cycle_s, o.release_s, o.test_s,
                                             &pace.limiting_factor, &pace.failure_s);
      }
    }
    if (on_pace) on_pace(pace);
    out.paces.push_back(pace);
    pushes.push_back(std::move(push));
  }
  for (size_t i = 0; i < out.paces.size(); ++i) {
    if (out.paces[i].solved &&
        (out.best < 0 || out.paces[i].repetitions > out.paces[out.best].repetitions))
      out.best = static_cast<int>(i);
  }
  if (out.best < 0) return out;
  const PushUpPace& best = out.paces[out.best];
  out.push = std::move(pushes[out.best]);
  out.repetitions = best.repetitions;
  out.limiting_factor = best.limiting_factor;
  const auto peaks =
      peakJointMoments_Nm(out.push, {"shoulder_flexion_r", "elbow_flexion_r", "hip_flexion_r"});
  out.peak_shoulder_Nm = peaks.at("shoulder_flexion_r");
  out.peak_elbow_Nm = peaks.at("elbow_flexion_r");
  out.peak_hip_Nm = peaks.at("hip_flexion_r");
  out.verification = replayEventMotion(*out.push.avatar, out.push.problem, out.push.solution,
                                       o.replay_feedback_hz);
  return out;
}

}  // namespace dhsim::studies
