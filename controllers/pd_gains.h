#pragma once
// Proportional-derivative gains per DOF, scaled with the inertia each joint moves.

#include <Eigen/Core>

#include "engine/multibody/avatar_system.h"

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

}  // namespace dhsim::controllers
