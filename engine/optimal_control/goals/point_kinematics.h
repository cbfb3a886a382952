#pragma once
// The avatar's kinematics at one collocation point's posture, as the goals on named points see
// it: Simbody's positions, Jacobians and position curvatures over the free DOFs.

#include <Eigen/Core>

namespace dhsim::engine {

class PointKinematics {
 public:
  virtual ~PointKinematics() = default;
  /// Position of a named point (index into AvatarModel::points), ground axes, m.
  virtual Eigen::Vector3d position(int point) = 0;
  /// d position / d q over the free DOFs, 3 x nf.
  virtual Eigen::MatrixXd jacobian(int point) = 0;
  /// sum_a f_a d2 position_a / dq dq over the free DOFs, nf x nf (AvatarSystem::
  /// pointPositionCurvature).
  virtual Eigen::MatrixXd curvature(int point, const Eigen::Vector3d& f) = 0;
};

}  // namespace dhsim::engine
