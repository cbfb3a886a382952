#pragma once
// The posture closest to a problem's point targets within the joint limits, by damped least
// squares (internal to engine/posture).

#include <Eigen/Core>

#include "engine/multibody/avatar_system.h"
#include "engine/posture/resolved_posture_problem.h"

namespace dhsim::engine {

/// The free DOFs that bring the targets' points closest to their targets within the joint limits:
/// projected Levenberg-Marquardt on sum |p_i - t_i|^2 + regularization * displacement, from
/// `start` (dim numDofs). Returns the posture (dim numDofs); `iterations` gets the steps taken.
/// `state` is scratch.
Eigen::VectorXd closestPostureLm(const AvatarSystem& avatar, SimTK::State& state,
                                 const ResolvedPostureProblem& r, const Eigen::VectorXd& start,
                                 double regularization, int& iterations);

}  // namespace dhsim::engine
