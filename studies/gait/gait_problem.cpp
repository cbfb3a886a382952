#include "studies/gait/gait_problem.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>

#include "engine/multibody/multibody_twin.h"
#include "models/joint_strength.h"
#include "physiology/joint_group.h"
#include "studies/common/equipment_spec.h"
#include "studies/common/floor_posture.h"
#include "studies/common/motion_measures.h"
#include "studies/common/scenario_fields.h"

namespace dhsim::studies {
namespace {

/// Duration of one step of the initial guess, s (a stride of 1.1 s: cadence 109 steps/min).
constexpr double kGuessStep_s = 0.55;

const std::vector<std::string>& sagittalDofs() {
  static const std::vector<std::string> dofs = {
      "pelvis_tx",           "pelvis_tz",      "pelvis_tilt",    "hip_flexion_r",
      "hip_flexion_l",       "knee_flexion_r", "knee_flexion_l", "ankle_dorsiflexion_r",
      "ankle_dorsiflexion_l"};
  return dofs;
}

/// The clavicles, shoulders, elbows and wrists of both sides.
std::vector<std::string> armDofs() {
  std::vector<std::string> out;
  for (const char* side : {"_r", "_l"}) {
    for (const char* joint : {"clavicle_elevation", "clavicle_protraction", "shoulder_flexion",
                              "shoulder_abduction", "shoulder_rotation", "elbow_flexion",
                              "elbow_pronation", "wrist_flexion", "wrist_deviation"})
      out.push_back(std::string(joint) + side);
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The load as equipment items (the hands' load split between the two grips).
std::vector<engine::EquipmentItem> loadItems(const models::AvatarModel& model,
                                             const GaitScenario& sc) {
  if (sc.load_kg <= 0.0) return {};
  std::vector<EquipmentSpec> specs;
  if (sc.load_placement == "backpack") {
    // Centre of mass 20 cm behind and 15 cm below the suprasternal notch standing: a framed
    // military pack worn high on the back.
    specs.push_back({"backpack", "thorax_upper", "suprasternale", sc.load_kg,
                     Eigen::Vector3d(-0.20, 0.0, -0.15), Eigen::Vector3d(0.25, 0.35, 0.50)});
  } else if (sc.load_placement == "vest") {
    // A plate carrier: front and back plates around the chest, centre of mass inside the thorax.
    specs.push_back({"vest", "thorax", "suprasternale", sc.load_kg,
                     Eigen::Vector3d(-0.08, 0.0, -0.18), Eigen::Vector3d(0.28, 0.36, 0.35)});
  } else {
    for (const char* side : {"r", "l"}) {
      specs.push_back({std::string("load_") + side, std::string("hand_") + side,
                       std::string("grip_") + side, 0.5 * sc.load_kg, Eigen::Vector3d::Zero(),
                       Eigen::Vector3d(0.15, 0.15, 0.25)});
    }
  }
  std::vector<engine::EquipmentItem> items;
  for (const EquipmentSpec& s : specs) items.push_back(placeEquipment(model, s, sc.source));
  return items;
}

/// The avatar as a Simbody system: strength-limited joint-torque actuators, foot contact with the
/// scenario's terrain on the ground inclined by its grade, the load as equipment; each joint
/// group's strength scaled as the scenario says.
std::unique_ptr<engine::AvatarSystem> walkingAvatar(
    const std::shared_ptr<const models::AvatarModel>& model, const GaitScenario& sc) {
  const models::AvatarModel& m = *model;
  engine::AvatarSystemOptions options;
  options.actuators = true;
  options.strength_limited = true;
  options.contact = sc.contact;
  options.contact.feet = true;
  options.equipment = loadItems(m, sc);
  options.ground_incline_rad = std::atan(sc.grade_pct / 100.0);
  auto avatar = std::make_unique<engine::AvatarSystem>(model, engine::Conversion::Merged, options);
  for (int k = 0; k < m.numDofs(); ++k) {
    const std::optional<physiology::JointGroup> group =
        physiology::jointGroupOfDof(m.frames()[m.dofFrame(k)].name);
    if (!group || avatar->isGlobalDof(k)) continue;
    const auto scale = sc.strength_scale.find(physiology::toString(*group));
    if (scale != sc.strength_scale.end()) avatar->updStrength().setScale(k, scale->second);
  }
  return avatar;
}

/// The free DOFs, DH order: those of the scenario's model (sagittal or full) that it does not
/// hold. Throws ScenarioError for a held DOF the model does not have, for pelvis_tx or pelvis_tz
/// held, and for a DOF free while its mirror is held.
std::vector<std::string> freeDofs(const models::AvatarModel& m, const GaitScenario& sc) {
  auto field = [&](const std::string& f) { return sc.source + ": " + f; };
  for (size_t i = 0; i < sc.held_dofs.size(); ++i) {
    if (m.findFrame(sc.held_dofs[i]) < 0 || m.frames()[m.findFrame(sc.held_dofs[i])].dof < 0)
      throw ScenarioError(field(ScenarioReader::index("held", i)) + ": unknown DOF '" +
                          sc.held_dofs[i] + "'");
  }
  auto isHeld = [&](const std::string& dof) {
    return std::find(sc.held_dofs.begin(), sc.held_dofs.end(), dof) != sc.held_dofs.end();
  };
  std::vector<std::string> free;
  for (int k = 0; k < m.numDofs(); ++k) {
    const std::string& name = m.frames()[m.dofFrame(k)].name;
    const bool in_model =
        sc.model == "full" ||
        std::find(sagittalDofs().begin(), sagittalDofs().end(), name) != sagittalDofs().end();
    if (in_model && !isHeld(name)) free.push_back(name);
  }
  for (const char* name : {"pelvis_tx", "pelvis_tz"}) {
    if (std::find(free.begin(), free.end(), name) == free.end())
      throw ScenarioError(field("held") + ": " + std::string(name) + " must stay free to walk");
  }
  for (const std::string& name : free) {
    const std::string twin_dof = mirrorOf(name).dof;
    if (std::find(free.begin(), free.end(), twin_dof) == free.end())
      throw ScenarioError(field("held") + ": " + name + " is free but its mirror " + twin_dof +
                          " is held; hold both sides or neither");
  }
  return free;
}

/// The motion's duration (s; free within the scenario's stride times, starting at the guess's
/// step or the nearest the bounds allow), the Hermite-Simpson mesh and the bounds on the joints'
/// speeds and accelerations.
void setTimeMeshAndBounds(engine::OcpProblem& p, const GaitScenario& sc) {
  const double share = sc.half_stride ? 0.5 : 1.0;
  p.duration_s =
      std::clamp(kGuessStep_s / 0.5 * share, share * sc.min_stride_s, share * sc.max_stride_s);
  p.min_duration_s = share * sc.min_stride_s;
  p.max_duration_s = share * sc.max_stride_s;
  p.intervals = sc.intervals;
  p.transcription = "hermite-simpson";
  p.interpolate_torque_midpoints = true;
  p.max_speed = sc.max_joint_speed;
  p.max_acceleration = sc.max_joint_acceleration;
}

/// Periodicity (a half stride ends in the mirror image of its start) and the average forward
/// speed. Shifting the whole motion along pelvis_tx changes nothing, so it starts at 0; a whole
/// stride's lateral position likewise.
void setPeriodicity(engine::OcpProblem& p, const GaitScenario& sc) {
  for (const std::string& name : p.free_dofs) {
    const MirroredDof mirror = sc.half_stride ? mirrorOf(name) : MirroredDof{name, 1.0};
    p.periodicity.push_back({name, mirror.dof, mirror.sign, name == "pelvis_tx"});
  }
  p.average_speeds.push_back({"pelvis_tx", sc.speed_m_s});
  p.initial_q["pelvis_tx"] = 0.0;
  if (!sc.half_stride &&
      std::find(p.free_dofs.begin(), p.free_dofs.end(), "pelvis_ty") != p.free_dofs.end())
    p.initial_q["pelvis_ty"] = 0.0;
}

/// The goal: metabolic energy per distance per body mass, J/(kg m) = mean rate / (v m), with the
/// torque-rate smoothing and the residual actuators' cost; every actuated DOF within its strength.
void setMetabolicGoal(engine::OcpProblem& p, const GaitScenario& sc, const models::AvatarModel& m,
                      double body_mass_kg) {
  p.integral_goals_per_duration = true;
  p.metabolic_weight = sc.metabolic_weight / (sc.speed_m_s * body_mass_kg);
  p.basal_rate_W = basalRate_W(m, sc.age_years);
  p.default_maintenance_heat = sc.maintenance_heat_W_Nm;
  p.positive_work_efficiency = sc.positive_work_efficiency;
  p.negative_work_efficiency = sc.negative_work_efficiency;
  p.smooth_abs_epsilon = sc.smooth_abs_epsilon;
  p.effort_weight = 0.0;
  p.normalize_effort_by_strength = true;
  p.torque_rate_weight = sc.torque_rate_weight;
  p.residual_actuators = sc.residual_actuators;
  p.residual_weight = sc.residual_weight;
  p.strength_limits = true;
}

/// The compass gait of the initial guess (gait_problem.h) over a motion of T s from the standing
/// posture: its step's geometry and the DOFs it moves (DH indices).
struct CompassGait {
  Eigen::VectorXd standing;  ///< every DOF, DH order (rad, m)
  double T = 0.0;            ///< the motion's duration, s
  double speed_m_s = 0.0;
  bool half_stride = true;
  double leg_m = 0.0;  ///< hip to ankle, standing, m
  double swing = 0.0;  ///< each hip's swing either side of its offset, rad
  int tx = -1, tz = -1, hip_r = -1, hip_l = -1, knee_r = -1, knee_l = -1;
};

/// The compass gait over `T` s from the standing posture `q` (DH order): the leg's length and the
/// hips' swing that cover a step at the scenario's speed.
CompassGait compassGait(const models::AvatarModel& m, const GaitScenario& sc,
                        const Eigen::VectorXd& q, double T) {
  CompassGait g;
  g.standing = q;
  g.T = T;
  g.speed_m_s = sc.speed_m_s;
  g.half_stride = sc.half_stride;
  const double share = sc.half_stride ? 0.5 : 1.0;
  g.leg_m = (m.framePose(q, m.dofFrame(m.dofIndex("hip_flexion_r"))).translation() -
             m.framePose(q, m.dofFrame(m.dofIndex("ankle_dorsiflexion_r"))).translation())
                .norm();
  const double step_m = sc.speed_m_s * T / (2.0 * share);
  g.swing = std::asin(std::min(0.9, 0.5 * step_m / g.leg_m));
  g.tz = m.dofIndex("pelvis_tz");
  g.tx = m.dofIndex("pelvis_tx");
  g.hip_r = m.dofIndex("hip_flexion_r");
  g.hip_l = m.dofIndex("hip_flexion_l");
  g.knee_r = m.dofIndex("knee_flexion_r");
  g.knee_l = m.dofIndex("knee_flexion_l");
  return g;
}

/// q, u and udot of every DOF (DH order; rad, m, per s, per s^2) of the compass gait at the
/// fraction s of the motion.
struct CompassPose {
  Eigen::VectorXd q, u, udot;
};

CompassPose compassPose(const CompassGait& g, double s) {
  constexpr double kHipOffset = 0.1, kStanceKnee = 0.1, kSwingKnee = 1.0;
  const double t = s * g.T;
  // In each step the right leg is in stance and the left swings; a whole stride repeats it
  // mirrored.
  const bool second = !g.half_stride && s > 0.5;
  const double sl = g.half_stride ? s : (second ? 2.0 * s - 1.0 : 2.0 * s);
  const double T_step = g.half_stride ? g.T : 0.5 * g.T;
  CompassPose pose{g.standing, Eigen::VectorXd::Zero(g.standing.size()),
                   Eigen::VectorXd::Zero(g.standing.size())};
  Eigen::VectorXd &qg = pose.q, &ug = pose.u, &ag = pose.udot;
  const int stance_hip = second ? g.hip_l : g.hip_r, swing_hip = second ? g.hip_r : g.hip_l;
  const int stance_knee = second ? g.knee_l : g.knee_r, swing_knee = second ? g.knee_r : g.knee_l;
  qg[g.tx] = g.speed_m_s * t;
  ug[g.tx] = g.speed_m_s;
  qg[stance_hip] = kHipOffset + g.swing - 2.0 * g.swing * sl;
  ug[stance_hip] = -2.0 * g.swing / T_step;
  qg[swing_hip] = kHipOffset - g.swing + 2.0 * g.swing * sl;
  ug[swing_hip] = 2.0 * g.swing / T_step;
  qg[stance_knee] = kStanceKnee;
  const double w = M_PI / T_step;
  qg[swing_knee] = kStanceKnee + (kSwingKnee - kStanceKnee) * std::sin(M_PI * sl);
  ug[swing_knee] = (kSwingKnee - kStanceKnee) * w * std::cos(M_PI * sl);
  ag[swing_knee] = -(kSwingKnee - kStanceKnee) * w * w * std::sin(M_PI * sl);
  qg[g.tz] -= g.leg_m * (1.0 - std::cos(g.swing * (1.0 - 2.0 * sl)));
  return pose;
}

/// The built-in initial guess (gait_problem.h): the compass gait from the standing posture `q`
/// over `T` s at the Hermite-Simpson points, its torques by inverse dynamics along it (zero for
/// the global DOFs). Columns q/, u/, udot/ and tau/ of `free_dofs`.
engine::Trajectory compassGuess(const engine::MultibodyTwin& twin,
                                const engine::AvatarSystem& avatar, const GaitScenario& sc,
                                const std::vector<std::string>& free_dofs, const Eigen::VectorXd& q,
                                double T) {
  const models::AvatarModel& m = avatar.model();
  const CompassGait gait = compassGait(m, sc, q, T);
  const int nf = static_cast<int>(free_dofs.size());
  std::vector<int> dof(nf);
  for (int i = 0; i < nf; ++i) dof[i] = m.dofIndex(free_dofs[i]);
  std::vector<std::string> columns;
  for (const char* kind : {"q/", "u/", "udot/", "tau/"})
    for (const std::string& name : free_dofs) columns.push_back(kind + name);
  engine::Trajectory guess(columns);
  const int rows = 2 * sc.intervals + 1;
  for (int r = 0; r < rows; ++r) {
    const double s = static_cast<double>(r) / (rows - 1), t = s * T;
    const CompassPose pose = compassPose(gait, s);
    const Eigen::VectorXd tau = twin.inverseDynamics(pose.q, pose.u, pose.udot);
    Eigen::VectorXd row(4 * nf);
    for (int i = 0; i < nf; ++i) {
      row[i] = pose.q[dof[i]];
      row[nf + i] = pose.u[dof[i]];
      row[2 * nf + i] = pose.udot[dof[i]];
      row[3 * nf + i] = avatar.isGlobalDof(dof[i]) ? 0.0 : tau[dof[i]];
    }
    guess.append(t, row);
  }
  return guess;
}

}  // namespace

MirroredDof mirrorOf(const std::string& dof) {
  if (endsWith(dof, "_r")) return {dof.substr(0, dof.size() - 2) + "_l", 1.0};
  if (endsWith(dof, "_l")) return {dof.substr(0, dof.size() - 2) + "_r", 1.0};
  if (dof == "pelvis_ty" || dof == "pelvis_rotation" || dof == "pelvis_list" ||
      dof.find("bending") != std::string::npos || dof.find("rotation") != std::string::npos)
    return {dof, -1.0};
  return {dof, 1.0};
}

engine::CollocationOptions gaitSolverOptions(const GaitScenario& sc) {
  engine::CollocationOptions options = sc.solver.collocationOptions();
  options.physical_scaling = sc.physical_scaling;
  return options;
}

GaitSetup buildGait(const GaitScenario& sc) {
  checkGaitScenario(sc, sc.source + ": ");
  GaitSetup setup;
  setup.scenario = sc;
  setup.half_stride = sc.half_stride;
  const std::shared_ptr<const models::AvatarModel> model = buildAvatarModel(sc.avatar);
  const models::AvatarModel& m = *model;
  setup.body_mass_kg = m.body().mass_kg;
  setup.avatar = walkingAvatar(model, sc);
  const engine::AvatarSystem& avatar = *setup.avatar;
  const engine::MultibodyTwin twin(avatar);

  engine::OcpProblem& p = setup.problem;
  p.free_dofs = freeDofs(m, sc);
  Eigen::VectorXd q = m.neutralPosture();
  const int tz = m.dofIndex("pelvis_tz");
  q[tz] = supportedHeight_m(twin, q, tz, avatar.bodyWeight_N());
  setup.standing_posture = q;
  p.held_posture = q;
  setTimeMeshAndBounds(p, sc);
  setPeriodicity(p, sc);
  setMetabolicGoal(p, sc, m, setup.body_mass_kg);
  p.initial_guess = compassGuess(twin, avatar, sc, p.free_dofs, q, p.duration_s);
  return setup;
}

GaitSolve solveGait(GaitSetup& setup, const engine::CollocationOptions& options,
                    const std::function<void(const std::string&)>& on_stage) {
  const GaitScenario& sc = setup.scenario;
  if (on_stage && sc.model == "full" && sc.guess != "compass") on_stage(sc.guess + " guess");
  GaitSolve out = prepareGaitGuess(setup, options);
  if (on_stage) on_stage("gait");
  out.solution =
      engine::solveCollocation(*setup.avatar, setup.problem, gaitStageOptions(out, options));
  return out;
}

engine::CollocationOptions gaitStageOptions(const GaitSolve& guess,
                                            const engine::CollocationOptions& options) {
  return guess.guess == "compass" ? options : warmStartOptions(options);
}

engine::CollocationOptions warmStartOptions(const engine::CollocationOptions& options) {
  engine::CollocationOptions warm = options;
  const std::map<std::string, std::string> keep_in_place = {{"mu_init", "1e-4"},
                                                            {"bound_mult_init_method", "mu-based"},
                                                            {"bound_push", "1e-6"},
                                                            {"bound_frac", "1e-6"}};
  for (const auto& [name, value] : keep_in_place) warm.ipopt.extra.emplace(name, value);
  return warm;
}

GaitScenario simplerGaitScenario(const GaitScenario& sc) {
  GaitScenario simpler = sc;
  simpler.guess = "compass";
  if (sc.guess == "sagittal") {
    simpler.model = "sagittal";
    simpler.held_dofs.clear();
  } else if (sc.guess == "arms-held") {
    for (const std::string& dof : armDofs()) {
      if (std::find(simpler.held_dofs.begin(), simpler.held_dofs.end(), dof) ==
          simpler.held_dofs.end())
        simpler.held_dofs.push_back(dof);
    }
  }
  return simpler;
}

engine::Trajectory carriedOverGuess(const engine::Trajectory& guess,
                                    const engine::Trajectory& solution) {
  engine::Trajectory merged(guess.columns());
  const double T = solution.duration_s();
  const double t0 = solution.time_s().front();
  for (int r = 0; r < guess.numRows(); ++r) {
    const double s = static_cast<double>(r) / (guess.numRows() - 1);
    Eigen::VectorXd row = guess.row(r);
    for (int c = 0; c < guess.numColumns(); ++c) {
      const int from = solution.findColumn(guess.columns()[c]);
      if (from >= 0) row[c] = solution.valueAt(from, t0 + s * T);
    }
    merged.append(s * T, row);
  }
  return merged;
}

GaitSolve prepareGaitGuess(GaitSetup& setup, const engine::CollocationOptions& options) {
  GaitSolve out;
  const GaitScenario& sc = setup.scenario;
  if (sc.model != "full" || sc.guess == "compass") return out;
  const GaitSetup simple = buildGait(simplerGaitScenario(sc));
  const engine::OcpSolution first =
      engine::solveCollocation(*simple.avatar, simple.problem, options);
  out.guess_iterations = first.iterations;
  out.guess_s = first.wall_s;
  out.guess_status = first.status;
  if (!first.success) return out;
  out.guess = sc.guess;
  setup.problem.initial_guess = carriedOverGuess(setup.problem.initial_guess, first.trajectory);
  setup.problem.duration_s = first.duration_s;
  return out;
}

engine::Trajectory wholeStride(const GaitSetup& setup, const engine::Trajectory& solution) {
  if (!setup.half_stride) return solution;
  const std::vector<std::string>& columns = solution.columns();
  const int nc = static_cast<int>(columns.size());
  std::vector<int> source(nc);
  std::vector<double> sign(nc);
  for (int c = 0; c < nc; ++c) {
    const std::string& name = columns[c];
    const size_t slash = name.find('/');
    const MirroredDof mirror = mirrorOf(name.substr(slash + 1));
    source[c] = solution.findColumn(name.substr(0, slash + 1) + mirror.dof);
    sign[c] = mirror.sign;
  }
  const int tx = solution.findColumn("q/pelvis_tx");
  const int last = solution.numRows() - 1;
  const double step_s = solution.time_s()[last] - solution.time_s()[0];
  const double step_m = tx >= 0 ? solution.value(last, tx) - solution.value(0, tx) : 0.0;
  engine::Trajectory out(columns);
  for (int r = 0; r <= last; ++r) out.append(solution.time_s()[r], solution.row(r));
  for (int r = 1; r <= last; ++r) {
    Eigen::VectorXd row(nc);
    for (int c = 0; c < nc; ++c) row[c] = sign[c] * solution.value(r, source[c]);
    if (tx >= 0) row[tx] += step_m;
    out.append(solution.time_s()[r] + step_s, row);
  }
  return out;
}

engine::Trajectory repeatedStrides(const engine::Trajectory& stride, int strides) {
  const int tx = stride.findColumn("q/pelvis_tx");
  const int last = stride.numRows() - 1;
  const double duration = stride.time_s()[last] - stride.time_s()[0];
  const double length = tx >= 0 ? stride.value(last, tx) - stride.value(0, tx) : 0.0;
  engine::Trajectory out(stride.columns());
  for (int k = 0; k < strides; ++k) {
    for (int r = k == 0 ? 0 : 1; r <= last; ++r) {
      Eigen::VectorXd row = stride.row(r);
      if (tx >= 0) row[tx] += k * length;
      out.append(stride.time_s()[r] + k * duration, row);
    }
  }
  return out;
}

engine::Trajectory fullPostures(const GaitSetup& setup, const engine::Trajectory& motion) {
  return wholeBodyMotion(setup.avatar->model(), setup.standing_posture, motion);
}

}  // namespace dhsim::studies
