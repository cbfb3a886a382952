#pragma once
// Static hand biomechanics (methods.md, hand biomechanics): grasping is slow, so the joint torques
// that hold contact forces are static, tau = sum_k J_k^T (-F_k), with F_k the force the object
// applies to the hand at contact point k (ground frame, N) and J_k that point's Jacobian. The
// same sum gives the wrist, elbow and shoulder torques of the task through the whole arm.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"

namespace SimTK {
class State;
}

namespace dhsim::models {
class JointStrength;
}

namespace dhsim::studies {

/// A force the object applies to the hand at a named point, ground frame, N.
struct ContactForce {
  std::string point;
  Eigen::Vector3d force_G_N = Eigen::Vector3d::Zero();
};

/// tau = sum_k J_k^T (-F_k) (dim numDofs, N m or N) at `state` (realized to Position). Throws
/// std::invalid_argument naming an unknown point or a non-finite force.
Eigen::VectorXd staticContactTorques(const engine::AvatarSystem& avatar, const SimTK::State& state,
                                     const std::vector<ContactForce>& contacts);

/// One DOF's share of a grasp.
struct JointLoad {
  std::string dof;
  double contact_Nm = 0.0;   ///< from the contact forces
  double gravity_Nm = 0.0;   ///< holding the posture against gravity
  double total_Nm = 0.0;     ///< contact + gravity
  double strength_Nm = 0.0;  ///< isometric strength in the direction of total_Nm
  double pct = 0.0;          ///< 100 |total| / strength
  bool warning = false;      ///< pct above the threshold
};

/// The loads of the non-global DOFs moved by the contacts or by gravity: each torque against the
/// strength in its direction (static, zero speed), with a warning above `threshold_pct`.
std::vector<JointLoad> jointLoads(const engine::AvatarSystem& avatar,
                                  const models::JointStrength& strength, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& contact_Nm,
                                  const Eigen::VectorXd& gravity_Nm, double threshold_pct);

}  // namespace dhsim::studies
