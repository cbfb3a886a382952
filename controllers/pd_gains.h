#pragma once
// Proportional-derivative gains per DOF, scaled with the inertia each joint moves.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::controllers {

struct PdGains {
  Eigen::VectorXd kp;  ///< N m/rad (N/m) per DOF, DH order
  Eigen::VectorXd kd;  ///< N m s/rad (N s/m)
};

/// Gains with the same natural frequency and damping ratio at every joint:
/// kp_i = I_i (2 pi f)^2 and kd_i = 2 zeta sqrt(kp_i I_i), I_i the joint's neutral inertia.
/// Joints that carry the body in stance (hip, knee, ankle and subtalar rows) get at least
/// kp_support = support_gain x m g h (body weight x stature, N m/rad), which an inverted-pendulum
/// body needs to stand on soft contact, and the toes (mtp) a twentieth of it; their kd follows the
/// same formula. Global DOFs get zero.
PdGains inertiaScaledGains(const engine::AvatarSystem& avatar, double frequency_hz = 2.0,
                           double damping_ratio = 1.0, double support_gain = 1.0);

/// Gains for replaying a motion of `free_dofs` with the same bandwidth at every joint whatever the
/// posture: kp_k = scale I_k (2 pi f)^2 and kd_k = scale 2 zeta I_k (2 pi f), I_k the largest
/// inertia the joint moves along the motion (the mass matrix's diagonal at each row of `motion`,
/// its q/ columns of `free_dofs`, the other DOFs at `base_posture`), kg m^2. Global DOFs and the
/// DOFs not in `free_dofs` get zero: the pelvis is not driven. Throws std::invalid_argument for a
/// free DOF without a q/ column.
PdGains motionTrackingGains(const engine::AvatarSystem& avatar, const engine::Trajectory& motion,
                            const std::vector<std::string>& free_dofs,
                            const Eigen::VectorXd& base_posture, double frequency_hz,
                            double damping_ratio, double scale = 1.0);

}  // namespace dhsim::controllers
