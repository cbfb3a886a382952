#pragma once
// The walking study's scenario (YAML) for `dhsim gait`: a person walking at a speed, with a load,
// on a grade and a terrain; the gait is predicted, nothing of it prescribed. Every number of the
// file has a documented range (gaitScenarioRanges(), docs/input-ranges.md).
//
//   name: walk
//   avatar: {sex: male, percentile: 50} | {sex, stature, mass}
//   speed: 1.34                # m/s, average forward speed (0, 6], walking or running
//   grade: 0                   # %, uphill positive (the ground plane tilts gravity back)
//   terrain: hard              # hard | soft | {stiffness, dissipation, static_friction,
//                              #   dynamic_friction, viscous_friction, transition_velocity}
//   load: {mass: 30, placement: backpack}   # kg; backpack | vest | hands; mass 0: none
//   model: full                # full (the 55 DOFs) | sagittal (pelvis tx, tz, tilt and the
//                              #   hips, knees and ankles in flexion)
//   held: [neck_lower_flexion, ...]         # DOFs held at the standing posture
//   strength_scale: {knee: 0.8, ...}        # x the dynamic strength of every DOF of a joint
//                              #   group (ankle, knee, hip, trunk, shoulder, elbow, hand): a
//                              #   weaker (fatigued) or stronger person; 1 when not given
//   guess: arms-held           # full model: solved with the arms held first; or compass, or
//                              #   sagittal (the sagittal model solved first)
//   mesh: {intervals: 10, half_stride: true}   # half_stride: one step, mirrored left/right
//   stride: {min_duration: 0.7, max_duration: 1.6}   # s, the whole stride's duration bounds
//   goal: {metabolic_weight: 1,             # x the Santos metabolic cost of transport, J/(kg m)
//          torque_rate_weight: 1e-3,        # x integral of the squared torque rate / strength
//          maintenance_heat: 1.0,           # W per N m of joint torque
//          positive_work_efficiency: 1,     # muscle efficiencies of positive and negative
//          negative_work_efficiency: 1,     #   joint work (the latter as its magnitude)
//          age: 30,                         # for the basal rate (Mifflin-St Jeor)
//          smooth_abs_epsilon: 0.05,        # W or N m
//          residual_actuators: false, residual_weight: 1,
//          max_joint_speed: 15,             # rad/s or m/s, every free DOF
//          max_joint_acceleration: 300}     # rad/s^2 or m/s^2
//   verification: {strides: 3, feedback_frequency: 5, damping_ratio: 1}   # replay, Hz
//   solver: {max_iterations: 6000, tolerance: 1e-4, constraint_tolerance: 1e-4, max_wall_s: 0,
//            threads: 0, scaling: physical,   # or ipopt (Ipopt's gradient-based scaling)
//            hessian: limited-memory,         # or exact (engine/optimal_control/collocation.h)
//            ipopt: {mu_strategy: adaptive, mu_oracle: loqo, acceptable_tol: 1,
//                    acceptable_iter: 10, acceptable_obj_change_tol: 1e-4,
//                    acceptable_constr_viol_tol: 1e-4}}
//
// Every field is optional; the defaults are the ones shown.

#include <map>
#include <string>
#include <vector>

#include "engine/multibody/system_options.h"
#include "studies/common/avatar_choice.h"
#include "studies/common/scenario_fields.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

/// The terrains dhsim knows by name, as ground contact parameters (feet on): "hard" (the
/// predictive-gait practice values of Serrancoli et al. 2019), "soft" (sand-like).
const std::vector<std::string>& gaitTerrainNames();
/// The contact parameters of a named terrain. Throws std::invalid_argument for an unknown name.
engine::ContactOptions terrainContact(const std::string& name);

/// The Pandolf terrain factor of a gait terrain for the equation-based comparison: hard 1.0
/// (blacktop), soft 2.1 (loose sand) (Pandolf et al. 1977).
double pandolfTerrainFactor(const std::string& terrain);

struct GaitScenario {
  std::string source;  ///< the file it was read from
  std::string name = "walk";
  AvatarChoice avatar;
  double speed_m_s = 1.34;
  double grade_pct = 0.0;
  std::string terrain = "hard";  ///< a name, or "custom" for parameters given in the file
  engine::ContactOptions contact = terrainContact("hard");
  double load_kg = 0.0;
  std::string load_placement = "backpack";  ///< backpack | vest | hands
  std::string model = "full";               ///< full | sagittal
  std::vector<std::string> held_dofs;
  /// Strength scale per joint group name (physiology::toString(JointGroup)), multiplying both
  /// directions of the dynamic strength of every actuated DOF of the group; groups not named: 1.
  std::map<std::string, double> strength_scale;
  /// The full model's initial guess: "compass" (gait_problem.h), "arms-held" (the problem solved
  /// first from the compass guess with the clavicles, shoulders, elbows and wrists held at the
  /// standing posture, every other DOF and the duration carried over) or "sagittal" (the
  /// sagittal model solved first from the compass guess, its legs and pelvis carried over).
  std::string guess = "arms-held";
  int intervals = 10;
  bool half_stride = true;
  double min_stride_s = 0.7, max_stride_s = 1.6;
  double metabolic_weight = 1.0;
  double torque_rate_weight = 1e-3;
  double maintenance_heat_W_Nm = 1.0;
  double positive_work_efficiency = 1.0;
  double negative_work_efficiency = 1.0;
  double age_years = 30.0;
  double smooth_abs_epsilon = 0.05;
  bool residual_actuators = false;
  double residual_weight = 1.0;
  double max_joint_speed = 15.0;
  double max_joint_acceleration = 300.0;
  /// Ipopt's limited-memory Hessian reaches the optimum's objective long before Ipopt's full
  /// tolerance: the acceptable level stops it once the objective has changed by less than 1e-4
  /// (relative) over 10 iterations, feasible to 1e-4. The adaptive barrier parameter by LOQO's
  /// rule (README, "Walking": from the same guesses the quality function reached poorer optima).
  ScenarioSolver solver{6000,
                        1e-4,
                        1e-4,
                        0.0,
                        0,
                        {{"mu_strategy", "adaptive"},
                         {"mu_oracle", "loqo"},
                         {"acceptable_tol", "1"},
                         {"acceptable_iter", "10"},
                         {"acceptable_obj_change_tol", "1e-4"},
                         {"acceptable_constr_viol_tol", "1e-4"}}};
  /// solver.scaling: physical (CollocationOptions::physical_scaling) or ipopt.
  bool physical_scaling = true;
  /// The forward-simulation replay (gait_verification.h).
  int verification_strides = 3;
  double verification_frequency_hz = 5.0;
  double verification_damping_ratio = 1.0;
};

/// Reads a gait scenario file, or a built-in one by name ("walk", "loaded-walk"). Throws
/// ScenarioError naming the file, the field and the value.
GaitScenario loadGaitScenario(const std::string& path_or_name);

/// Everything of the scenario that changes its solution, as canonical text (one "key: value"
/// line each, numbers with 17 significant digits), together with a fingerprint of the built-in
/// avatar and strength files, the digest of the code that defines the problem (made by the build),
/// Ipopt's version and the BLAS kernels: two scenarios with the same key have the same gait, byte
/// for byte. Leaves out the name, the source, the verification settings, the wall-clock limit and
/// the collocation threads (which do not change the solution, tested).
std::string gaitSolutionKey(const GaitScenario& sc);

/// Checks the values the command line may override (speed, load, grade, terrain), naming
/// `field_prefix` + the field. Throws ScenarioError.
void checkGaitScenario(const GaitScenario& sc, const std::string& field_prefix);

/// The documented ranges of the scenario's numbers.
const models::FieldRanges& gaitScenarioRanges();

}  // namespace dhsim::studies
