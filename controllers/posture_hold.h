#pragma once
// PD control to a fixed posture, for standing and planks: tau = kp (q* - q) - kd u, plus, when
// standing, an ankle strategy that keeps the centre of mass where the posture puts it over the
// feet: both ankles add k (x_ref - x_com) - d v_com, with x_ref = feet centre + the posture's CoM
// offset, k = balance_gain x m g and d = balance_gain x m sqrt(g h_com) (critical damping of the
// inverted pendulum the body makes over its ankles).

#include "controllers/pd_gains.h"
#include "engine/simulation/controller.h"

namespace dhsim::controllers {

/// The neutral posture leaning forward at the ankles by `lean_rad` (ankle dorsiflexion and pelvis
/// tilt), the body straight: human quiet standing keeps the centre of mass a few centimetres in
/// front of the ankles (3 deg: about 5 cm for a 1.7 m person).
Eigen::VectorXd quietStandingPosture(const models::AvatarModel& model, double lean_rad = 0.05);

class PostureHold : public engine::Controller {
 public:
  /// Holds `posture` (DH order, rad or m) with `gains`. balance_gain 0 turns the ankle strategy
  /// off; it is off anyway when the avatar has no ankle_dorsiflexion_{r,l} or foot points.
  PostureHold(const engine::AvatarSystem& avatar, Eigen::VectorXd posture, PdGains gains,
              double balance_gain = 1.0);
  /// Holds quietStandingPosture() with inertiaScaledGains().
  explicit PostureHold(const engine::AvatarSystem& avatar);

  void commandTorques(const engine::AvatarSystem& avatar, const SimTK::State& state,
                      Eigen::VectorXd& tau) const override;

  const Eigen::VectorXd& posture() const { return posture_; }
  const PdGains& gains() const { return gains_; }

 private:
  Eigen::VectorXd posture_;
  PdGains gains_;
  // ankle strategy
  bool balance_ = false;
  int ankle_r_ = -1, ankle_l_ = -1;
  int feet_points_[4] = {-1, -1, -1, -1};  ///< heel and toe tip of both feet
  double com_offset_x_m_ = 0.0;            ///< CoM ahead of the feet centre in the posture
  double k_balance_ = 0.0, d_balance_ = 0.0;
};

}  // namespace dhsim::controllers
