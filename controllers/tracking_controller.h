#pragma once
// Feedforward torques plus PD feedback on joint angle and speed errors against a reference motion:
// tau = tau_ff(t) + kp (q_ref(t) - q) + kd (u_ref(t) - u). The actuators still clamp it to
// strength.

#include <vector>

#include "controllers/pd_gains.h"
#include "engine/simulation/controller.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::controllers {

class TrackingController : public engine::Controller {
 public:
  /// `reference` holds q/<dof> (required for every DOF it tracks), optionally u/<dof> and
  /// tau/<dof> (feedforward). DOFs without q/<dof> are held at neutral. Throws
  /// std::invalid_argument if the reference is empty or tracks no DOF.
  TrackingController(const engine::AvatarSystem& avatar, engine::Trajectory reference,
                     PdGains gains);

  void commandTorques(const engine::AvatarSystem& avatar, const SimTK::State& state,
                      Eigen::VectorXd& tau) const override;

 private:
  engine::Trajectory reference_;
  PdGains gains_;
  Eigen::VectorXd neutral_;
  std::vector<int> q_col_, u_col_, tau_col_;
};

}  // namespace dhsim::controllers
