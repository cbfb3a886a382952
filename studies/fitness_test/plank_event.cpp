#include "studies/fitness_test/plank_event.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/collocation.h"
#include "physiology/endurance.h"
#include "studies/common/floor_posture.h"
#include "studies/fitness_test/event_motion.h"

namespace dhsim::studies {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
/// A contact point counts as on the floor within this of touching height, m.
constexpr double kOnTheFloor_m = 0.02;

/// The DOFs the standard keeps straight and the muscles hold there: the hips and the spine. The
/// knees, straight, are at their extension limit, where the joint itself carries the load that
/// would overextend them: they are held (locked) instead.
bool keptStraight(const std::string& dof) {
  return dof.rfind("hip_", 0) == 0 || dof.rfind("spine", 0) == 0;
}
bool lockedStraight(const std::string& dof) {
  return dof.rfind("knee_", 0) == 0;
}

}  // namespace

double sustainedHoldTime_s(const std::map<physiology::JointGroup, GroupLoad>& loads, double max_s,
                           physiology::JointGroup* limiting,
                           std::map<physiology::JointGroup, double>* per_group) {
  double hold = std::numeric_limits<double>::infinity(), worst_fraction = -1.0;
  for (const auto& [group, load] : loads) {
    if (!(load.fraction > 0.0)) continue;
    const double t = load.fraction >= 1.0
                         ? 0.0
                         : std::min(max_s, physiology::intermittentEnduranceTime_s(
                                               group, load.fraction, max_s, 0.0, max_s));
    if (per_group) (*per_group)[group] = t;
    // The group that fails first; when none fails within max_s, the most loaded one.
    if (t < hold || (t == hold && load.fraction > worst_fraction)) {
      hold = t;
      worst_fraction = load.fraction;
      if (limiting) *limiting = group;
    }
  }
  return std::min(hold, max_s);
}

PlankPrediction predictPlank(const FitnessPerson& person, const PlankOptions& o) {
  PlankPrediction out;
  engine::ContactOptions contact;
  contact.feet = true;
  contact.elbows = true;
  contact.hands = true;
  out.avatar = buildEventAvatar(person, contact);
  const engine::AvatarSystem& avatar = *out.avatar;
  const models::AvatarModel& m = avatar.model();
  const engine::MultibodyTwin twin(avatar);

  // Guesses: prone, upper arms vertical under the shoulders and forearms on the floor, the body
  // tilted until forearms and toes touch alike and lowered until the floor carries the weight.
  const int tilt = m.dofIndex("pelvis_tilt"), tz = m.dofIndex("pelvis_tz");
  auto pronePosture = [&](double ankle_deg, double elbow_deg) {
    Eigen::VectorXd q = m.neutralPosture();
    for (const char* side : {"_r", "_l"}) {
      q[m.dofIndex(std::string("shoulder_flexion") + side)] = 90.0 * kDegToRad;
      q[m.dofIndex(std::string("elbow_flexion") + side)] = elbow_deg * kDegToRad;
      q[m.dofIndex(std::string("ankle_dorsiflexion") + side)] = ankle_deg * kDegToRad;
    }
    q[tilt] =
        tiltLevelling_rad(avatar, q, "elbow_r", "foot_r", 45.0 * kDegToRad, 120.0 * kDegToRad);
    q[tz] = supportedHeight_m(twin, q, tz, avatar.bodyWeight_N());
    return q;
  };
  const Eigen::VectorXd q = pronePosture(0.0, 90.0);

  engine::OcpProblem& p = out.problem;
  for (const std::string& dof : sagittalEventDofs()) {
    if (!lockedStraight(dof)) p.free_dofs.push_back(dof);
  }
  p.held_posture = q;
  p.duration_s = o.replay_s;
  p.intervals = 2;
  p.transcription = "trapezoidal";
  p.max_speed = 1e-3;
  p.max_acceleration = 1e-2;
  for (const std::string& dof : p.free_dofs) {
    p.initial_u[dof] = 0.0;
    p.final_u[dof] = 0.0;
    if (keptStraight(dof)) p.initial_q[dof] = 0.0;
  }
  p.initial_q["pelvis_tx"] = 0.0;
  // Forearms flat on the floor and the toes on it: each contact point within 2 cm of the height
  // at which its sphere touches.
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* side : {"_r", "_l"}) {
    for (const auto& [point, group] : {std::pair<std::string, std::string>{"elbow", "elbow"},
                                       {"palm", "hand"},
                                       {"toe_tip", "foot"}}) {
      const std::string name = point + side;
      const double touch_z =
          pointHeight_m(m, q, name) - lowestSpherePoint_m(avatar, q, group + side);
      p.point_bounds.push_back({name, Eigen::Vector3d(-inf, -inf, -inf),
                                Eigen::Vector3d(inf, inf, touch_z + kOnTheFloor_m)});
    }
  }
  // The trunk above the floor: only the spheres of the forearms, hands and feet meet the ground, so
  // without these bounds the body can sink through it (from one start of the 50th-percentile male
  // a solve reached a 2 % lower effort with the pelvis 10 cm below the floor and the trunk turned
  // past the vertical, and the holds of one sex's sizes no longer agreed).
  for (const char* point : {"hip_point", "suprasternale"})
    p.point_bounds.push_back({point, Eigen::Vector3d(-inf, -inf, 0.0),
                              Eigen::Vector3d(inf, inf, inf)});
  p.effort_weight = 1.0 / o.replay_s;
  p.normalize_effort_by_strength = true;
  p.strength_limits = true;

  engine::CollocationOptions solver;
  solver.physical_scaling = true;
  solver.ipopt.max_iterations = o.max_iterations;
  solver.ipopt.tolerance = 1e-6;
  solver.ipopt.constraint_tolerance = 1e-6;
  // The static problem with stiff contact has more than one local optimum and, from some starts,
  // ends in Ipopt's restoration (the 5th-percentile female from the first guess below, the
  // 95th-percentile male from the second): the best of a few starts is kept.
  for (const auto& [ankle_deg, elbow_deg] :
       {std::pair<double, double>{0.0, 90.0}, {15.0, 90.0}, {0.0, 100.0}, {15.0, 100.0}}) {
    p.initial_guess = staticGuess(twin, avatar, pronePosture(ankle_deg, elbow_deg), p.free_dofs,
                                  o.replay_s, 2 * p.intervals + 1);
    engine::OcpSolution solution = engine::solveCollocation(avatar, p, solver);
    ++out.starts;
    if (solution.success) ++out.starts_solved;
    if (out.starts == 1 || (solution.success &&
                            (!out.solution.success || solution.objective < out.solution.objective)))
      out.solution = std::move(solution);
  }
  if (!out.solution.success) return out;

  const engine::Trajectory& s = out.solution.trajectory;
  out.posture = q;
  Eigen::VectorXd tau(p.free_dofs.size());
  for (size_t i = 0; i < p.free_dofs.size(); ++i) {
    out.posture[m.dofIndex(p.free_dofs[i])] = s.value(0, s.findColumn("q/" + p.free_dofs[i]));
    tau[i] = s.value(0, s.findColumn("tau/" + p.free_dofs[i]));
  }
  out.loads = groupLoads(avatar, out.posture, p.free_dofs, tau);
  out.hold_s = sustainedHoldTime_s(out.loads, o.max_hold_s, &out.limiting_group, &out.group_hold_s);
  for (const engine::ContactLoad& c :
       twin.contactLoads(out.posture, Eigen::VectorXd::Zero(m.numDofs()))) {
    (c.group.rfind("foot_", 0) == 0 ? out.feet_force_N : out.forearm_force_N) += c.force_G_N.z();
  }
  out.verification = replayEventMotion(avatar, p, out.solution);
  return out;
}

}  // namespace dhsim::studies
