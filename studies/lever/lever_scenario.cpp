#include "studies/lever/lever_scenario.h"

#include <Simbody.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "models/avatar_description.h"
#include "models/avatar_scaling.h"
#include "models/joint_strength.h"
#include "models/yaml_reader.h"
#include "physiology/motion_demand.h"
#include "physiology/person.h"
#include "studies/common/motion_measures.h"
#include "studies/common/scenario_fields.h"
#include "studies/common/scenario_posture.h"

namespace dhsim::studies {
namespace {

using Reader = ScenarioReader;
using Fields = ScenarioFields;
constexpr double kDegToRad = M_PI / 180.0;

std::string leverScenarioPath(const std::string& name) {
  return name == "lever" ? builtinScenarioPath(name) : "";
}

/// Damped least squares on the hand points' Jacobians over the free DOFs, with a pull toward
/// `q_ref` in the null space; joint limits kept by clamping (1 deg inside). Returns the largest
/// remaining point error (m) and names that point.
double solveHands(const engine::AvatarSystem& avatar, const std::vector<int>& free,
                  const std::vector<int>& points, const std::vector<Eigen::Vector3d>& targets,
                  const Eigen::VectorXd& q_ref, Eigen::VectorXd& q, std::string& worst_point) {
  const models::AvatarModel& model = avatar.model();
  const int nf = static_cast<int>(free.size()), m = 3 * static_cast<int>(points.size());
  Eigen::VectorXd lower(nf), upper(nf);
  for (int i = 0; i < nf; ++i) {
    const double margin = model.dof(free[i]).type == models::JointType::Revolute ? kDegToRad : 0.0;
    lower[i] = model.dof(free[i]).lower + margin;
    upper[i] = model.dof(free[i]).upper - margin;
  }
  SimTK::State state = avatar.makeState();
  Eigen::VectorXd e(m);
  Eigen::MatrixXd jac(m, nf);
  auto evaluate = [&] {
    avatar.setQ(state, q);
    for (size_t k = 0; k < points.size(); ++k) {
      e.segment<3>(3 * k) = targets[k] - avatar.pointPosition(state, points[k]);
      jac.middleRows<3>(3 * k) = avatar.pointJacobian(state, points[k])(Eigen::all, free);
    }
  };
  constexpr double kDamping = 0.02, kPull = 0.05, kMaxStep = 0.1;
  std::vector<bool> locked(nf);
  for (int iteration = 0; iteration < 1000; ++iteration) {
    evaluate();
    if (e.lpNorm<Eigen::Infinity>() < 1e-7) break;
    // Joints at a limit that the step would push beyond drop out of the step (active set).
    std::fill(locked.begin(), locked.end(), false);
    Eigen::VectorXd dq(nf);
    for (int pass = 0; pass <= nf; ++pass) {
      Eigen::MatrixXd ja = jac;
      for (int i = 0; i < nf; ++i) {
        if (locked[i]) ja.col(i).setZero();
      }
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(
          ja * ja.transpose() + kDamping * kDamping * Eigen::MatrixXd::Identity(m, m));
      Eigen::VectorXd pull(nf);
      for (int i = 0; i < nf; ++i)
        pull[i] = locked[i] ? 0.0 : kPull * (q_ref[free[i]] - q[free[i]]);
      dq = ja.transpose() * ldlt.solve(e) + pull - ja.transpose() * ldlt.solve(ja * pull);
      bool changed = false;
      for (int i = 0; i < nf; ++i) {
        const double x = q[free[i]];
        if (!locked[i] &&
            ((x <= lower[i] + 1e-9 && dq[i] < 0.0) || (x >= upper[i] - 1e-9 && dq[i] > 0.0))) {
          locked[i] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    const double biggest = dq.lpNorm<Eigen::Infinity>();
    if (biggest > kMaxStep) dq *= kMaxStep / biggest;
    for (int i = 0; i < nf; ++i) q[free[i]] = std::clamp(q[free[i]] + dq[i], lower[i], upper[i]);
  }
  evaluate();
  double worst = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const double miss = e.segment<3>(3 * k).norm();
    if (miss >= worst) {
      worst = miss;
      worst_point = model.points()[points[k]].name;
    }
  }
  return worst;
}

/// The built-in avatar scaled to the preset body of `sex` and `percentile`, as a Simbody system
/// with strength-limited joint-torque actuators (DH frames merged into compound mobilizers).
std::unique_ptr<engine::AvatarSystem> leverAvatar(const LeverScenario& sc, int percentile) {
  const models::AvatarDescription description =
      models::loadAvatarDescription(models::builtinAvatarPath(false));
  auto model = std::make_shared<const models::AvatarModel>(
      models::scaleAvatar(description, models::presetBody(sc.sex, percentile)));
  engine::AvatarSystemOptions options;
  options.actuators = true;
  options.strength_limited = true;
  return std::make_unique<engine::AvatarSystem>(model, engine::Conversion::Merged, options);
}

/// Lowers the seat posture `q` along pelvis_tz (m) until the lowest point of the avatar touches
/// the floor, z = 0 in ground.
void putFeetOnFloor(const engine::AvatarSystem& avatar, const LeverScenario& sc,
                    SimTK::State& state, Eigen::VectorXd& q) {
  const models::AvatarModel& model = avatar.model();
  avatar.setQ(state, q);
  double lowest = std::numeric_limits<double>::infinity();
  for (int p = 0; p < static_cast<int>(model.points().size()); ++p)
    lowest = std::min(lowest, avatar.pointPosition(state, p).z());
  const int tz = model.findFrame("pelvis_tz");
  if (tz < 0 || model.frames()[tz].dof < 0)
    throw ScenarioError(sc.source + ": seat.feet_on_floor: the model has no pelvis_tz DOF");
  q[model.frames()[tz].dof] -= lowest;
}

/// The hip point of the seated avatar (`state` at the seat posture), in ground, m: the origin of
/// the scenario's handle and wheel positions.
Eigen::Vector3d hipPoint_G_m(const engine::AvatarSystem& avatar, const LeverScenario& sc,
                             const SimTK::State& state) {
  const int hip = avatar.model().findPoint("hip_point");
  if (hip < 0) throw ScenarioError(sc.source + ": the model has no hip_point");
  return avatar.pointPosition(state, hip);
}

/// The DOFs of the scenario's free branches, in branch order, their frame names appended to
/// `names`; every other DOF, the global ones included, is held at the seat.
std::vector<int> freeDofs(const engine::AvatarSystem& avatar, const LeverScenario& sc,
                          std::vector<std::string>& names) {
  const models::AvatarModel& model = avatar.model();
  const std::string field = sc.source + ": ";
  std::vector<int> free;
  for (size_t b = 0; b < sc.free_branches.size(); ++b) {
    const std::string& name = sc.free_branches[b];
    bool found = false;
    for (const models::Branch& branch : model.branches()) {
      if (branch.name != name) continue;
      found = true;
      for (int f : branch.frames) {
        if (model.frames()[f].dof < 0) continue;
        free.push_back(model.frames()[f].dof);
        names.push_back(model.frames()[f].name);
      }
    }
    if (!found)
      throw ScenarioError(field + "free_branches[" + std::to_string(b) + "]: unknown branch '" +
                          name + "'");
  }
  for (int dof : free) {
    if (avatar.isGlobalDof(dof))
      throw ScenarioError(field + "free_branches: the global DOFs are held at the seat");
  }
  return free;
}

/// The avatar's points (indices) that hold the handle and the wheel.
struct HandPoints {
  int handle = -1;
  int wheel = -1;
};

/// The scenario's handle and wheel points, two different points of the model.
HandPoints handPoints(const models::AvatarModel& model, const LeverScenario& sc) {
  const std::string field = sc.source + ": ";
  HandPoints hands;
  hands.handle = model.findPoint(sc.handle_point);
  if (hands.handle < 0)
    throw ScenarioError(field + "handle.point: unknown point '" + sc.handle_point + "'");
  hands.wheel = model.findPoint(sc.wheel_point);
  if (hands.wheel < 0)
    throw ScenarioError(field + "wheel.point: unknown point '" + sc.wheel_point + "'");
  if (hands.handle == hands.wheel)
    throw ScenarioError(field + "wheel.point: is the handle's point too");
  return hands;
}

/// The pull's held posture `q`, time and mesh, and its targets in ground (m): the handle's point
/// on the handle's line at the time law's pace, the wheel's point on the wheel at `wheel_G`, each
/// within its tolerance; the free DOFs at rest at both ends.
void setPullTargets(engine::OcpProblem& p, const LeverScenario& sc, const Eigen::VectorXd& q,
                    const Eigen::Vector3d& hip_G, const Eigen::Vector3d& wheel_G) {
  p.held_posture = q;
  p.duration_s = sc.duration_s;
  p.intervals = sc.intervals;
  p.transcription = sc.transcription;
  p.interpolate_torque_midpoints = sc.interpolate_torque_midpoints;
  const LeverScenario scenario = sc;
  p.point_targets.push_back(
      {sc.handle_point,
       [scenario, hip_G](double t) { return handleTarget_G_m(scenario, hip_G, t); }, true, 0.0,
       sc.path_tolerance_m});
  p.point_targets.push_back(
      {sc.wheel_point, [wheel_G](double) { return wheel_G; }, true, 0.0, sc.wheel_tolerance_m});
  for (const std::string& name : p.free_dofs) {
    p.initial_u[name] = 0.0;
    p.final_u[name] = 0.0;
  }
}

/// The goal: the weighted metabolic energy, effort (each actuated free DOF's torque scaled by its
/// strength at the seat posture `q`, N m), displacement and torque rate; the basal rate the
/// scenario's or Mifflin-St Jeor's for the avatar (W); strength limits as the scenario says.
void setPullGoals(engine::OcpProblem& p, const LeverScenario& sc,
                  const engine::AvatarSystem& avatar, const std::vector<int>& free,
                  const Eigen::VectorXd& q) {
  p.effort_weight = sc.effort_weight;
  p.displacement_weight = sc.displacement_weight;
  p.torque_rate_weight = sc.torque_rate_weight;
  if (sc.effort_weight > 0.0) {
    for (size_t i = 0; i < free.size(); ++i) {
      if (!avatar.strength().isActuated(free[i])) continue;
      const double peak = avatar.strength().maxTorque(free[i], q[free[i]], 0.0);
      if (peak > 0.0) p.torque_scale[p.free_dofs[i]] = peak;
    }
  }
  p.metabolic_weight = sc.metabolic_weight;
  p.default_maintenance_heat = sc.maintenance_heat_W_Nm;
  p.smooth_abs_epsilon = sc.smooth_abs_epsilon;
  if (sc.basal_rate_W) {
    p.basal_rate_W = *sc.basal_rate_W;
  } else {
    p.basal_rate_W = basalRate_W(avatar.model(), sc.age_years);
  }
  p.strength_limits = sc.strength_limits;
}

/// The handle's resistance (N, ground): constant, opposing the motion along the line; set on the
/// avatar as its external load.
void setHandleResistance(LeverSetup& setup, const LeverScenario& sc) {
  const Eigen::Vector3d resistance =
      sc.resistance_N * (sc.handle_start_m - sc.handle_end_m).normalized();
  setup.loads.push_back({sc.handle_point, [resistance](double) { return resistance; },
                         [](double) { return Eigen::Vector3d::Zero(); }});
  setup.avatar->setExternalLoads(setup.loads);
}

/// The posture the hands' IK starts from and pulls toward: the seat posture `q` with the
/// shoulders flexed 40 deg and the elbows 60 deg, where those DOFs are free.
Eigen::VectorXd reachingPosture(const models::AvatarModel& model, const std::vector<int>& free,
                                const Eigen::VectorXd& q) {
  Eigen::VectorXd q_ref = q;
  for (const char* side : {"r", "l"}) {
    const std::string s(side);
    for (const auto& [dof, deg] : std::vector<std::pair<std::string, double>>{
             {"shoulder_flexion_" + s, 40.0}, {"elbow_flexion_" + s, 60.0}}) {
      const int f = model.findFrame(dof);
      if (f >= 0 && model.frames()[f].dof >= 0 &&
          std::find(free.begin(), free.end(), model.frames()[f].dof) != free.end())
        q_ref[model.frames()[f].dof] += deg * kDegToRad;
    }
  }
  return q_ref;
}

/// The initial guess at the Hermite–Simpson points (2 intervals + 1): the posture moves from
/// `start` to `end` with the handle's time law (its rates by differences of step 1e-4 in t / T);
/// the torques are those of inverse dynamics along it, with the handle's resistance, so the guess
/// satisfies the dynamics. Columns q/, u/, udot/, tau/ of `free_dofs`; `state` is the scratch.
engine::Trajectory pullGuess(const engine::AvatarSystem& avatar, SimTK::State& state,
                             const LeverScenario& sc, const std::vector<int>& free,
                             const std::vector<std::string>& free_dofs,
                             const Eigen::VectorXd& start, const Eigen::VectorXd& end) {
  std::vector<std::string> columns;
  for (const char* kind : {"q/", "u/", "udot/", "tau/"}) {
    for (const std::string& name : free_dofs) columns.push_back(kind + name);
  }
  engine::Trajectory guess(columns);
  const int nf = static_cast<int>(free.size());
  const int rows = 2 * std::max(1, sc.intervals) + 1;
  const Eigen::VectorXd delta = end - start;
  constexpr double kStep = 1e-4;
  for (int k = 0; k < rows; ++k) {
    const double s = static_cast<double>(k) / (rows - 1), T = sc.duration_s;
    const double f = pathFraction(sc.time_law, s);
    const double df = (pathFraction(sc.time_law, std::min(1.0, s + kStep)) -
                       pathFraction(sc.time_law, std::max(0.0, s - kStep))) /
                      (std::min(1.0, s + kStep) - std::max(0.0, s - kStep));
    const double ddf = (pathFraction(sc.time_law, std::min(1.0, s + kStep)) - 2.0 * f +
                        pathFraction(sc.time_law, std::max(0.0, s - kStep))) /
                       (kStep * kStep);
    const Eigen::VectorXd qk = start + f * delta;
    const Eigen::VectorXd uk = (df / T) * delta;
    const Eigen::VectorXd udk = (s > 0.0 && s < 1.0 ? ddf / (T * T) : 0.0) * delta;
    state.setTime(s * T);  // the handle's resistance is a force element of the avatar
    avatar.setQ(state, qk);
    avatar.setU(state, uk);
    const Eigen::VectorXd tau = avatar.inverseDynamics(state, udk);
    Eigen::VectorXd row(4 * nf);
    for (int i = 0; i < nf; ++i) {
      row[i] = qk[free[i]];
      row[nf + i] = uk[free[i]];
      row[2 * nf + i] = udk[free[i]];
      row[3 * nf + i] = tau[free[i]];
    }
    guess.append(s * sc.duration_s, row);
  }
  return guess;
}

}  // namespace

const models::FieldRanges& leverScenarioRanges() {
  static const models::FieldRanges ranges(
      "lever scenario (dhsim lever --scenario)",
      withSolverSection({
          {"avatar.percentile", "1", 5, 95, "reference body: 5, 50 or 95"},
          {"seat.posture.*", "deg (revolute), m (prismatic)", -1000.0, 1000.0,
           "seated posture of a DOF added to the neutral"},
          {"motion.duration", "s", 0.05, 60.0, "duration of the pull"},
          {"motion.intervals", "1", 1, 500, "collocation intervals"},
          {"handle.start", "m", -5.0, 5.0, "handle at the start, from the hip point, ground"},
          {"handle.end", "m", -5.0, 5.0, "handle at the end, from the hip point, ground"},
          {"handle.tolerance", "m", 0.0, 0.5, "allowed distance of the hand from the handle"},
          {"handle.resistance", "N", 0.0, 2000.0, "force the handle resists with"},
          {"wheel.position", "m", -5.0, 5.0, "steering-wheel grip, from the hip point, ground"},
          {"wheel.tolerance", "m", 0.0, 0.5, "allowed distance of the hand from the wheel"},
          {"goal.metabolic_weight", "1/J", 0.0, 1e6, "weight of the metabolic energy"},
          {"goal.effort_weight", "1", 0.0, 1e6, "weight of the squared-torque effort"},
          {"goal.displacement_weight", "1", 0.0, 1e6, "weight of the joint displacement"},
          {"goal.torque_rate_weight", "1", 0.0, 1e6, "weight of the torque-rate smoothness"},
          {"goal.maintenance_heat", "W/(N m)", 0.0, 100.0, "maintenance heat per joint torque"},
          {"goal.basal_rate", "W", 0.0, 500.0, "basal metabolic rate"},
          {"goal.age", "years", 10.0, 100.0, "age, for the basal rate"},
          {"goal.smooth_abs_epsilon", "W or N m", 1e-8, 10.0, "smoothing of the absolute values"},
      }));
  return ranges;
}

double pathFraction(const std::string& time_law, double s) {
  s = std::clamp(s, 0.0, 1.0);
  if (time_law == "minimum-jerk") return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  if (time_law == "smoothstep") return s * s * (3.0 - 2.0 * s);
  if (time_law == "linear") return s;
  throw std::invalid_argument("time_law '" + time_law +
                              "': expected minimum-jerk, smoothstep or linear");
}

LeverScenario loadLeverScenario(const std::string& path_or_name) {
  const std::string builtin = leverScenarioPath(path_or_name);
  const std::string path = builtin.empty() ? path_or_name : builtin;
  Reader r(path, &leverScenarioRanges());
  const YAML::Node root = loadScenarioYaml(path, "lever");
  r.checkKeys(
      root, "",
      {"name", "avatar", "seat", "free_branches", "motion", "handle", "wheel", "goal", "solver"});
  LeverScenario sc;
  sc.source = path;
  sc.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(path).stem().string();

  const Fields avatar(r, mapOrEmpty(root, "avatar"), "avatar", {"sex", "percentile"});
  if (YAML::Node n = avatar.get("sex")) {
    try {
      sc.sex = models::parseSex(r.text(n, "avatar.sex"), "avatar.sex");
    } catch (const std::invalid_argument& e) {
      r.fail("avatar.sex", e.what());
    }
  }
  if (YAML::Node n = avatar.get("percentile")) {
    sc.percentile = r.integer(n, "avatar.percentile");
    if (sc.percentile != 5 && sc.percentile != 50 && sc.percentile != 95)
      r.fail("avatar.percentile", "= " + std::to_string(sc.percentile) + ": expected 5, 50 or 95");
  }

  const Fields seat(r, mapOrEmpty(root, "seat"), "seat", {"posture", "feet_on_floor"});
  if (YAML::Node posture = seat.get("posture")) {
    if (!posture.IsMap()) r.fail("seat.posture", "expected a mapping DOF: value");
    for (const auto& item : posture) {
      const std::string dof = r.key(item.first, "seat.posture");
      sc.seat_posture[dof] = r.number(item.second, "seat.posture." + dof, false, "seat.posture.*");
    }
  }
  seat.flag("feet_on_floor", sc.feet_on_floor);

  if (YAML::Node branches = root["free_branches"]) {
    if (!branches.IsSequence() || branches.size() == 0)
      r.fail("free_branches", "expected a non-empty list of branch names");
    sc.free_branches.clear();
    for (size_t i = 0; i < branches.size(); ++i)
      sc.free_branches.push_back(r.text(branches[i], Reader::index("free_branches", i)));
  }

  const Fields motion(
      r, mapOrEmpty(root, "motion"), "motion",
      {"duration", "intervals", "transcription", "time_law", "interpolate_torque_midpoints"});
  motion.positive("duration", sc.duration_s);
  motion.positiveInt("intervals", sc.intervals);
  motion.text("transcription", sc.transcription);
  if (sc.transcription != "hermite-simpson" && sc.transcription != "trapezoidal")
    r.fail("motion.transcription",
           "'" + sc.transcription + "': expected hermite-simpson or trapezoidal");
  motion.text("time_law", sc.time_law);
  motion.flag("interpolate_torque_midpoints", sc.interpolate_torque_midpoints);
  try {
    pathFraction(sc.time_law, 0.5);
  } catch (const std::invalid_argument& e) {
    r.fail("motion.time_law", e.what());
  }

  if (!root["handle"]) r.fail("handle", "missing field");
  const Fields handle(r, root["handle"], "handle",
                      {"point", "start", "end", "tolerance", "resistance"});
  handle.text("point", sc.handle_point);
  handle.vector3("start", sc.handle_start_m, true);
  handle.vector3("end", sc.handle_end_m, true);
  if ((sc.handle_end_m - sc.handle_start_m).norm() < 1e-6)
    r.fail("handle.end", "must differ from handle.start");
  handle.nonNegative("tolerance", sc.path_tolerance_m);
  handle.nonNegative("resistance", sc.resistance_N);

  const Fields wheel(r, mapOrEmpty(root, "wheel"), "wheel", {"point", "position", "tolerance"});
  wheel.text("point", sc.wheel_point);
  wheel.vector3("position", sc.wheel_m);
  wheel.nonNegative("tolerance", sc.wheel_tolerance_m);

  const Fields goal(
      r, mapOrEmpty(root, "goal"), "goal",
      {"metabolic_weight", "effort_weight", "maintenance_heat", "basal_rate", "age",
       "smooth_abs_epsilon", "strength_limits", "displacement_weight", "torque_rate_weight"});
  goal.nonNegative("metabolic_weight", sc.metabolic_weight);
  goal.nonNegative("effort_weight", sc.effort_weight);
  goal.nonNegative("displacement_weight", sc.displacement_weight);
  goal.nonNegative("torque_rate_weight", sc.torque_rate_weight);
  if (!(sc.metabolic_weight > 0.0 || sc.effort_weight > 0.0))
    r.fail("goal", "metabolic_weight or effort_weight must be positive");
  goal.nonNegative("maintenance_heat", sc.maintenance_heat_W_Nm);
  if (goal.get("basal_rate")) {
    double basal = 0.0;
    goal.nonNegative("basal_rate", basal);
    sc.basal_rate_W = basal;
  }
  goal.positive("age", sc.age_years);
  goal.positive("smooth_abs_epsilon", sc.smooth_abs_epsilon);
  goal.flag("strength_limits", sc.strength_limits);

  const Fields solver(r, mapOrEmpty(root, "solver"), "solver",
                      {"max_iterations", "tolerance", "constraint_tolerance", "max_wall_s",
                       "threads", "central_differences", "hessian", "ipopt"});
  readScenarioSolver(solver, sc.solver);
  solver.flag("central_differences", sc.central_differences);
  return sc;
}

Eigen::Vector3d handleTarget_G_m(const LeverScenario& sc, const Eigen::Vector3d& hip_G_m,
                                 double t_s) {
  const double s = pathFraction(sc.time_law, t_s / sc.duration_s);
  return hip_G_m + sc.handle_start_m + s * (sc.handle_end_m - sc.handle_start_m);
}

engine::CollocationOptions leverSolverOptions(const LeverScenario& sc) {
  engine::CollocationOptions options = sc.solver.collocationOptions();
  options.dynamics_jacobian = sc.central_differences ? engine::DynamicsJacobian::CentralDifferences
                                                     : engine::DynamicsJacobian::Exact;
  return options;
}

LeverSetup buildLever(const LeverScenario& sc, int percentile) {
  if (percentile != 5 && percentile != 50 && percentile != 95)
    throw std::invalid_argument("percentile " + std::to_string(percentile) +
                                ": expected 5, 50 or 95");
  LeverSetup setup;
  setup.avatar = leverAvatar(sc, percentile);
  const engine::AvatarSystem& avatar = *setup.avatar;
  const models::AvatarModel& model = avatar.model();

  Eigen::VectorXd q = scenarioPosture(model, sc.seat_posture, sc.source, "seat.posture",
                                      model.neutralPosture(), JointLimitCheck{true, ""});
  SimTK::State state = avatar.makeState();
  if (sc.feet_on_floor) putFeetOnFloor(avatar, sc, state, q);
  avatar.setQ(state, q);
  setup.hip_point_G_m = hipPoint_G_m(avatar, sc, state);
  setup.seat_posture = q;

  engine::OcpProblem& p = setup.problem;
  const std::vector<int> free = freeDofs(avatar, sc, p.free_dofs);
  const HandPoints hands = handPoints(model, sc);
  const Eigen::Vector3d hip_G = setup.hip_point_G_m;
  const Eigen::Vector3d wheel_G = hip_G + sc.wheel_m;
  setPullTargets(p, sc, q, hip_G, wheel_G);
  setPullGoals(p, sc, avatar, free, q);
  setHandleResistance(setup, sc);

  const Eigen::VectorXd q_ref = reachingPosture(model, free, q);
  setup.start_posture = q_ref;
  setup.start_miss_m = solveHands(avatar, free, {hands.handle, hands.wheel},
                                  {handleTarget_G_m(sc, hip_G, 0.0), wheel_G}, q_ref,
                                  setup.start_posture, setup.start_miss_point);
  setup.end_posture = setup.start_posture;
  setup.end_miss_m = solveHands(avatar, free, {hands.handle, hands.wheel},
                                {handleTarget_G_m(sc, hip_G, sc.duration_s), wheel_G}, q_ref,
                                setup.end_posture, setup.end_miss_point);
  setup.guess =
      pullGuess(avatar, state, sc, free, p.free_dofs, setup.start_posture, setup.end_posture);
  return setup;
}

}  // namespace dhsim::studies
