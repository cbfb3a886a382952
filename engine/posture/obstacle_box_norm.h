#pragma once
// The superquadric that stands for an obstacle box in posture prediction, and its derivatives
// (internal to engine/posture).

#include <Eigen/Core>

#include "engine/posture/resolved_posture_problem.h"

namespace dhsim::engine {

/// The box's superquadric norm (sum u_i^16)^(1/16), u = (p - c)/h, of a point at p_G (ground, m):
/// 1 on the superquadric's surface, below 1 inside. `d_dp` (may be null) gets its gradient with
/// respect to p_G, 1/m.
double boxNorm(const Eigen::Vector3d& p_G, const ResolvedPostureProblem::Box& b,
               Eigen::Vector3d* d_dp);

/// Second derivatives of boxNorm with respect to p_G (3 x 3, 1/m^2).
Eigen::Matrix3d boxNormHessian(const Eigen::Vector3d& p_G, const ResolvedPostureProblem::Box& b);

}  // namespace dhsim::engine
