#pragma once
// An optimal control problem over an AvatarSystem, and its solution. The solver (collocation.h)
// transcribes it; the problem itself holds no solver state.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation/trajectory.h"

namespace dhsim::engine {

/// A named point kept at a target (in ground, m): at the collocation point nearest `time_s`, or at
/// every collocation point when `whole_motion` (a hand on the steering wheel; a handle moving on a
/// path: the target then depends on time). tolerance_m = 0: equal; > 0: within that distance,
/// ||x(q(t)) - p(t)|| <= tolerance.
struct PointTarget {
  std::string point;
  std::function<Eigen::Vector3d(double t_s)> target_G_m;
  bool whole_motion = false;
  double time_s = 0.0;
  double tolerance_m = 0.0;
};

/// A point kept inside an axis-aligned box of ground (m; +-infinity leaves a side open: above the
/// floor is lower_G_m.z() = 0), at every collocation point when `whole_motion`, else at the point
/// nearest `time_s`.
struct PointBound {
  std::string point;
  Eigen::Vector3d lower_G_m;
  Eigen::Vector3d upper_G_m;
  bool whole_motion = true;
  double time_s = 0.0;
};

/// Periodicity of a DOF: q(T) = sign q_mirror(0) and u(T) = sign u_mirror(0). For gait the mirror
/// of a left-side DOF is its right-side twin (sign -1 for DOFs whose positive sense flips, such as
/// pelvis_list); empty `mirror_dof`: the DOF itself. `speed_only`: u alone, for a DOF that advances
/// over the motion (pelvis_tx of a gait, whose q is set by an AverageSpeed).
struct Periodicity {
  std::string dof;
  std::string mirror_dof;
  double sign = 1.0;
  bool speed_only = false;
};

/// Two free DOFs that move alike: q_dof = sign q_other at every collocation point and u_dof =
/// sign u_other at the first (the transcription's defects then carry the speeds along): the two
/// sides of a bilaterally symmetric motion, such as both arms holding one ball.
struct DofCoupling {
  std::string dof;
  std::string other;
  double sign = 1.0;
};

/// An average speed of a DOF over the motion: (q(T) - q(0)) / T = speed (m/s or rad/s).
struct AverageSpeed {
  std::string dof;
  double speed = 0.0;
};

/// A projectile released from a named point at the end of the motion (a thrown ball): the goal
/// -weight x its range, m, along the horizontal unit vector direction_G from the line at line_m
/// along it, landing on the floor after a drag-free flight (goals/projectile_range_goal.h). Level
/// ground and the limited-memory Hessian only; weight 0: no such goal.
struct ProjectileRange {
  std::string point;
  Eigen::Vector3d direction_G = -Eigen::Vector3d::UnitX();
  double line_m = 0.0;
  double weight = 0.0;
};

/// A goal term tracking a point: weight x integral of |x(q(t)) - target(t)|^2 dt (m^2 s).
struct PointTracking {
  std::string point;
  std::function<Eigen::Vector3d(double t_s)> target_G_m;
  double weight = 1.0;
};

struct OcpProblem {
  /// DOFs the optimizer moves (DH names); every other DOF is held at `held_posture`.
  std::vector<std::string> free_dofs;
  /// Posture of the held DOFs (DH order, dim numDofs); empty: the neutral posture.
  Eigen::VectorXd held_posture;
  /// Duration of the motion (s); with free final time, its initial guess.
  double duration_s = 1.0;
  /// Free final time: when max_duration_s > 0 the duration is a variable in [min_duration_s,
  /// max_duration_s]. Point targets and bounds "at a time" then keep the collocation point they
  /// have at duration_s (the same fraction of the motion).
  double min_duration_s = 0.0;
  double max_duration_s = 0.0;
  int intervals = 20;
  std::string transcription = "hermite-simpson";  ///< or "trapezoidal"
  /// Hermite–Simpson: each midpoint's torque is the mean of its interval's end points' (OpenSim
  /// Moco's interpolate_control_midpoints). Without it a goal on |tau| solved to full tolerance
  /// can let the torques alternate between the light end points and the heavy midpoints of
  /// Simpson's quadrature.
  bool interpolate_torque_midpoints = false;
  /// Bounds on every free DOF's speed (rad/s or m/s) and acceleration.
  double max_speed = 30.0;
  double max_acceleration = 1e4;
  /// Torque bounds per free DOF [min, max] (N m or N); a DOF not named is bounded by
  /// +-default_torque_bound.
  std::map<std::string, std::pair<double, double>> torque_bounds;
  double default_torque_bound = 1e4;
  /// Endpoint constraints: DOF -> value (rad, m; rad/s, m/s).
  std::map<std::string, double> initial_q, initial_u, final_q, final_u;
  /// Effort goal: effort_weight x integral of sum_i (tau_i / torque_scale_i)^2 dt; scale 1 when not
  /// named.
  double effort_weight = 1.0;
  std::map<std::string, double> torque_scale;
  /// A DOF without a torque_scale is scaled by its isometric strength at neutral (the larger of
  /// |tau_max| and |tau_min|, needs actuators) instead of 1.
  bool normalize_effort_by_strength = false;
  /// Divide each actuated torque by the DOF's dynamic strength at the point's angle and speed in
  /// the torque's direction instead (goals/capacity_effort_goal.h): the squared fraction of the
  /// capacity used, for motions at the limit of strength. Needs strength-limited actuators and
  /// the limited-memory Hessian.
  bool normalize_effort_by_capacity = false;
  /// With normalize_effort_by_capacity: the power of the fraction (>= 2; 2 squares it). A high
  /// power approaches the min/max criterion: the largest fraction of the strength at any joint
  /// and instant as small as it can be (goals/capacity_effort_goal.h).
  double capacity_effort_exponent = 2.0;
  /// Metabolic energy goal (the Santos estimate, methods.md): metabolic_weight x integral of
  /// [sum_i (P_i+ / positive_work_efficiency + P_i- / negative_work_efficiency) + sum_i h_i |tau_i|
  /// + basal_rate_W] dt over the free DOFs, J, P_i = tau_i qdot_i its positive and negative parts
  /// (both efficiencies 1: the |tau_i qdot_i| of methods.md), with the absolute values smoothed as
  /// sqrt(x^2 + eps^2) (eps in W for the power terms and N m for the torque terms). h_i (W per
  /// N m) from maintenance_heat, else default_maintenance_heat.
  double metabolic_weight = 0.0;
  double default_maintenance_heat = 0.0;
  std::map<std::string, double> maintenance_heat;
  double basal_rate_W = 0.0;
  double positive_work_efficiency = 1.0;  ///< mechanical work out / metabolic energy in, > 0
  double negative_work_efficiency = 1.0;  ///< its magnitude for work absorbed, > 0
  double smooth_abs_epsilon = 1e-2;
  /// Joint displacement goal: weight x integral of sum_i (q_i - q_N,i)^2 dt over the free DOFs
  /// outside the global branch (rad^2 s), q_N the model's neutral values.
  double displacement_weight = 0.0;
  /// Discomfort goal: weight x integral of Marler's discomfort (human_performance_measures.h, the
  /// published gamma per DOF) over the same DOFs (s).
  double discomfort_weight = 0.0;
  /// Divide every integral goal (effort, residual, metabolic, displacement, discomfort, joint and
  /// point tracking) by the duration: their means over the motion (J/s for the metabolic goal). A
  /// gait's metabolic cost per distance is the mean rate over its average speed.
  bool integral_goals_per_duration = false;
  /// Final-time goal: weight x T (s).
  double final_time_weight = 0.0;
  /// Joint tracking goal: weight x integral of sum (q - q_ref(t))^2 dt over the free DOFs that have
  /// a "q/<dof>" column in joint_reference (linear between its rows).
  double joint_tracking_weight = 0.0;
  Trajectory joint_reference;
  std::vector<PointTracking> point_tracking;
  ProjectileRange projectile_range;
  /// Torque-rate smoothness goal: weight x sum over neighbouring collocation points of
  /// ((tau_k+1 - tau_k) / scale)^2 / dt (the integral of the squared normalized torque rate).
  double torque_rate_weight = 0.0;
  /// Global (unactuated) DOFs among the free DOFs carry no torque unless residual actuators are
  /// on; then their torques are penalized by residual_weight x integral of sum tau^2 dt.
  bool residual_actuators = false;
  double residual_weight = 1.0;

  std::vector<PointTarget> point_targets;
  std::vector<PointBound> point_bounds;
  std::vector<Periodicity> periodicity;
  std::vector<DofCoupling> couplings;
  std::vector<AverageSpeed> average_speeds;
  /// Initial guess: columns q/, u/, udot/, tau/<dof> (a solution or a .sto read with
  /// trajectory_io), resampled to the mesh over its own duration; DOFs or kinds it lacks take the
  /// default guess, linear from the initial to the final posture. Empty: the default guess.
  Trajectory initial_guess;
  /// Keep each actuated free DOF's torque within its dynamic strength, tau_min(q, u) <= tau <=
  /// tau_max(q, u), at every collocation point (needs an AvatarSystem built with actuators).
  bool strength_limits = false;
};

/// The constraint a solve could least meet at its last iterate: for Ipopt's local-infeasibility
/// verdict, what the motion cannot do.
struct BindingConstraint {
  /// "strength" (a joint torque beyond the DOF's strength), "dynamics" (an inverse-dynamics
  /// residual), "defect" (the transcription), "target" (a point target), "average_speed", or
  /// "other" (a point bound, periodicity or coupling row); "" when there is none.
  std::string kind;
  std::string dof;    ///< the free DOF the row belongs to ("" for none)
  /// For "strength": "positive" (tau above tau_max, the moment in the DOF's positive sense) or
  /// "negative" (tau below tau_min).
  std::string sense;
  double time_s = 0.0;     ///< when in the motion (the collocation point, or the interval's start)
  double violation = 0.0;  ///< by how much, in the row's own units (N m or N for strength)
  std::string description;  ///< all of it in words
};

struct OcpSolution {
  bool success = false;
  std::string status;   ///< Ipopt's status ("Solve_Succeeded", ...)
  std::string message;  ///< on failure: what failed and the worst constraint
  int iterations = 0;
  double objective = 0.0;
  /// Ipopt's optimality error on the scaled problem at the last iterate (what its `tol` bounds);
  /// NaN when the solve stopped before a first iterate.
  double optimality_error = std::numeric_limits<double>::quiet_NaN();
  /// When Ipopt found the problem locally infeasible: the row it could least meet (largest
  /// violation on the scaled problem).
  BindingConstraint binding;
  /// Each goal's value at the solution (weight included): "effort", "metabolic", "displacement",
  /// "discomfort", "final_time", "joint_tracking", "point_tracking", "torque_rate", "residual".
  std::map<std::string, double> goals;
  double max_constraint_violation = 0.0;  ///< over dynamics and kinematic defects
  double wall_s = 0.0;
  double duration_s = 0.0;  ///< the motion's duration (the solved one with free final time)
  /// time, then q/<dof>, u/<dof>, udot/<dof>, tau/<dof> of the free DOFs at every collocation
  /// point.
  Trajectory trajectory;
};

}  // namespace dhsim::engine
