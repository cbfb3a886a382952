#pragma once
// Joint torques played back from a Trajectory's "tau/<dof>" columns, linear in time.

#include <vector>

#include "engine/simulation/controller.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::controllers {

class TorquePlayback : public engine::Controller {
 public:
  /// DOFs without a "tau/<dof>" column get zero. Throws std::invalid_argument if `torques` has no
  /// row or no such column at all.
  TorquePlayback(const engine::AvatarSystem& avatar, engine::Trajectory torques);

  void commandTorques(const engine::AvatarSystem& avatar, const SimTK::State& state,
                      Eigen::VectorXd& tau) const override;

 private:
  engine::Trajectory torques_;
  std::vector<int> column_;  ///< per DOF, -1 if absent
};

}  // namespace dhsim::controllers
