#pragma once
// The lever-pull study (the published vehicle-cab example): a seated person, pelvis fixed to the
// seat, holds the steering wheel with the left hand while the right hand pulls a transmission lever
// whose handle moves on a straight line against a constant resistance. Every number of the file
// has a documented range (leverScenarioRanges(), docs/input-ranges.md). The scenario file
// (YAML):
//
//   name: lever
//   avatar: {sex: male, percentile: 50}        # --percentile overrides; 5, 50 or 95
//   seat:
//     posture: {hip_flexion_r: 90, knee_flexion_r: 90, ...}  # held DOFs, deg (m for prismatic),
//                                                            # added to the neutral posture
//     feet_on_floor: true      # pelvis_tz set so that the lowest foot point touches z = 0
//   free_branches: [spine, arm_r, arm_l]       # every other DOF is held at the seat posture
//   motion: {duration: 2, intervals: 20, transcription: hermite-simpson,
//            time_law: minimum-jerk,           # or smoothstep (3 s^2 - 2 s^3) or linear
//            interpolate_torque_midpoints: false}  # true: midpoint torques the mean of the ends'
//                                              # (OcpProblem::interpolate_torque_midpoints)
//   handle: {point: grip_r, start: [0.10, -0.30, 0.60], end: [0.10, -0.30, 0.20],
//            tolerance: 0.005, resistance: 5}  # m from the hip point, ground axes; m; N
//   wheel: {point: grip_l, position: [0.40, 0.16, 0.62], tolerance: 0}  # m from the hip point
//   goal: {metabolic_weight: 1, effort_weight: 0, maintenance_heat: 1.0,  # W per N m
//          basal_rate: 80,          # W; absent: Mifflin-St Jeor for the avatar and `age`
//          age: 30, smooth_abs_epsilon: 0.05, strength_limits: true,
//          displacement_weight: 0,   # x integral of sum (q - q_neutral)^2 dt, rad^2 s
//          torque_rate_weight: 0}    # x integral of sum (dtau/dt / strength)^2 dt
//   solver: {max_iterations: 1000, tolerance: 1e-6, constraint_tolerance: 1e-6, max_wall_s: 0,
//            threads: 1,                       # collocation worker threads; 0: one per core
//            central_differences: false,       # true: dynamics Jacobian by central differences
//                                              # instead of the exact derivatives
//            hessian: limited-memory,          # or exact (engine/optimal_control/collocation.h)
//            ipopt: {mu_strategy: adaptive}}   # further Ipopt options by name
//
// Everything but `handle.start` and `handle.end` has the defaults shown. Positions are relative to
// the hip point of the seated avatar (x forward, y left, z up), so they do not move with the
// percentile; the handle's resistance opposes the motion along the line for the whole duration.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "models/body_dimensions.h"
#include "studies/common/scenario_fields.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

struct LeverScenario {
  std::string source;  ///< the file it was read from
  std::string name = "lever";
  models::Sex sex = models::Sex::Male;
  int percentile = 50;

  std::map<std::string, double> seat_posture;  ///< DOF -> deg (revolute) or m, on neutral
  bool feet_on_floor = true;
  std::vector<std::string> free_branches = {"spine", "arm_r", "arm_l"};

  double duration_s = 2.0;
  int intervals = 20;
  std::string transcription = "hermite-simpson";
  std::string time_law = "minimum-jerk";
  /// Hermite–Simpson midpoint torques tied to their intervals' end points
  /// (OcpProblem::interpolate_torque_midpoints).
  bool interpolate_torque_midpoints = false;

  std::string handle_point = "grip_r";
  Eigen::Vector3d handle_start_m = Eigen::Vector3d::Zero();  ///< from the hip point, ground axes
  Eigen::Vector3d handle_end_m = Eigen::Vector3d::Zero();
  double path_tolerance_m = 0.005;
  double resistance_N = 5.0;

  std::string wheel_point = "grip_l";
  Eigen::Vector3d wheel_m = Eigen::Vector3d(0.40, 0.16, 0.62);  ///< from the hip point
  double wheel_tolerance_m = 0.0;

  double metabolic_weight = 1.0;
  double effort_weight = 0.0;
  double displacement_weight = 0.0;
  double torque_rate_weight = 0.0;
  double maintenance_heat_W_Nm = 1.0;
  std::optional<double> basal_rate_W;
  double age_years = 30.0;
  double smooth_abs_epsilon = 0.05;
  bool strength_limits = true;

  ScenarioSolver solver;
  bool central_differences = false;
};

/// Reads a lever scenario file, or the built-in one by name ("lever"). Throws ScenarioError naming
/// the file, the field and the value.
LeverScenario loadLeverScenario(const std::string& path_or_name);

/// Position along the path, s(t / T) in [0, 1], for a time law ("minimum-jerk": 10 s^3 - 15 s^4 +
/// 6 s^5; "smoothstep": 3 s^2 - 2 s^3; "linear"). Rest to rest for the first two.
double pathFraction(const std::string& time_law, double t_over_T);

/// The study built from a scenario: the avatar (actuated, strength-limited), the optimal control
/// problem, the handle's resistance and an initial guess.
struct LeverSetup {
  std::unique_ptr<engine::AvatarSystem> avatar;
  engine::OcpProblem problem;
  std::vector<engine::ExternalLoad> loads;  ///< the handle's resistance (already set on avatar)
  Eigen::Vector3d hip_point_G_m = Eigen::Vector3d::Zero();
  Eigen::VectorXd seat_posture;                 ///< every DOF, DH order (rad, m)
  Eigen::VectorXd start_posture, end_posture;   ///< IK postures for the first and last targets
  double start_miss_m = 0.0, end_miss_m = 0.0;  ///< largest hand-to-target distance of each IK
  std::string start_miss_point, end_miss_point;
  /// q/, u/, udot/ and tau/<dof> of the free DOFs at the collocation points: the posture moves
  /// from start_posture to end_posture with the handle's time law, the torques from inverse
  /// dynamics along it (the handle's resistance included).
  engine::Trajectory guess;
};

/// The collocation and Ipopt options of the scenario's `solver` section.
engine::CollocationOptions leverSolverOptions(const LeverScenario& scenario);

/// Builds the study for `scenario` at `percentile` (5, 50 or 95; throws std::invalid_argument
/// otherwise). Loads of the avatar are set to the handle's resistance.
LeverSetup buildLever(const LeverScenario& scenario, int percentile);

/// Handle target at time t (s), in ground (m), for `setup`'s scenario.
Eigen::Vector3d handleTarget_G_m(const LeverScenario& scenario, const Eigen::Vector3d& hip_G_m,
                                 double t_s);

/// The documented ranges of the scenario's numbers.
const models::FieldRanges& leverScenarioRanges();

}  // namespace dhsim::studies
