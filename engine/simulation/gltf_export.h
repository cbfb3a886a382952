#pragma once
// glTF binary (.glb) export through assimp: one node per segment with a capsule sized from the
// segment, optionally animated by a Trajectory. glTF is y-up; a root node turns dhsim's z-up ground
// into it.

#include <Eigen/Core>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::engine {

/// Writes the avatar in posture q (DH coordinates) to `path`. Throws std::runtime_error on failure.
void exportPoseGlb(const AvatarSystem& avatar, const Eigen::VectorXd& q, const std::string& path);

/// Writes the avatar animated along `motion`, whose columns "q/<dof>" give the joint values over
/// time (missing DOFs stay neutral). Throws std::runtime_error on failure.
void exportMotionGlb(const AvatarSystem& avatar, const Trajectory& motion, const std::string& path);

}  // namespace dhsim::engine
