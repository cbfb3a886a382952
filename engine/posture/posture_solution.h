#pragma once
// The result of a posture prediction: the posture, whether each target was reached and how far it
// remains, each measure's value, the joints near a limit and the gravity torques relative to
// strength.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dhsim::engine {

struct PostureTargetResult {
  std::string point;
  bool reached = false;
  double residual_m = 0.0;  ///< distance from the point to its target, m
  Eigen::Vector3d position_G_m = Eigen::Vector3d::Zero();
};

struct DirectionTargetResult {
  std::string point;
  bool reached = false;
  double angle_rad = 0.0;  ///< between the axis and the direction
};

/// What posture prediction found.
///   Reached:     every target touched (within the reach tolerance), every constraint held.
///   Unreachable: the targets cannot all be touched; q is the closest posture (least summed
///                squared distance, within the joint limits and the other constraints) and the
///                residuals say how far each target remains.
///   Failed:      the optimizer stopped without a usable posture (see solver_status).
enum class PostureStatus { Reached, Unreachable, Failed };
const char* toString(PostureStatus status);

struct PostureSolution {
  PostureStatus status = PostureStatus::Failed;
  std::string solver_status;  ///< Ipopt's status of the last solve
  Eigen::VectorXd q;          ///< dim numDofs, rad or m, DH order
  std::vector<PostureTargetResult> targets;
  std::vector<DirectionTargetResult> directions;

  double joint_displacement = 0.0;  ///< rad^2, free non-global DOFs
  double discomfort = 0.0;          ///< Marler, dimensionless
  double effort = 0.0;              ///< sum (tau_g / strength)^2; NaN without strength data
  double potential_energy_J = 0.0;  ///< m g z_CoM
  double objective = 0.0;           ///< the weighted measure minimized

  /// Non-global DOF names (locked ones included) within 5% of their range from a limit.
  std::vector<std::string> near_limit;
  /// Joint torques holding the posture against gravity (dim numDofs, N m; global DOFs: the
  /// generalized force their support provides).
  Eigen::VectorXd gravity_torque_Nm;
  /// 100 |tau_g| / strength in tau_g's direction (dim numDofs); NaN for global and locked DOFs
  /// and without strength data.
  Eigen::VectorXd gravity_torque_pct;

  int iterations = 0;  ///< damped least-squares and Ipopt iterations, all phases
  double solve_time_s = 0.0;

  bool allReached() const { return status == PostureStatus::Reached; }
};

}  // namespace dhsim::engine
