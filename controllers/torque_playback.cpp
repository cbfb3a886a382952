#include "controllers/torque_playback.h"

#include <Simbody.h>

#include <stdexcept>

#include "engine/multibody/avatar_system.h"

namespace dhsim::controllers {

TorquePlayback::TorquePlayback(const engine::AvatarSystem& avatar, engine::Trajectory torques)
    : torques_(std::move(torques)) {
  if (torques_.numRows() == 0)
    throw std::invalid_argument("TorquePlayback: the torque trajectory is empty");
  bool any = false;
  for (int k = 0; k < avatar.numDofs(); ++k) {
    column_.push_back(torques_.findColumn("tau/" + avatar.model().dof(k).name));
    any = any || column_.back() >= 0;
  }
  if (!any)
    throw std::invalid_argument("TorquePlayback: no column tau/<dof> matches a DOF of the avatar");
}

void TorquePlayback::commandTorques(const engine::AvatarSystem&, const SimTK::State& state,
                                    Eigen::VectorXd& tau) const {
  const double t = state.getTime();
  for (size_t k = 0; k < column_.size(); ++k) {
    tau[static_cast<Eigen::Index>(k)] = column_[k] < 0 ? 0.0 : torques_.valueAt(column_[k], t);
  }
}

}  // namespace dhsim::controllers
