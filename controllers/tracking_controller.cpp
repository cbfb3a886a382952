#include "controllers/tracking_controller.h"

#include <Simbody.h>

#include <stdexcept>

#include "engine/multibody/avatar_system.h"

namespace dhsim::controllers {

TrackingController::TrackingController(const engine::AvatarSystem& avatar,
                                       engine::Trajectory reference, PdGains gains)
    : reference_(std::move(reference)),
      gains_(std::move(gains)),
      neutral_(avatar.model().neutralPosture()) {
  if (reference_.numRows() == 0)
    throw std::invalid_argument("TrackingController: the reference is empty");
  bool any = false;
  for (int k = 0; k < avatar.numDofs(); ++k) {
    const std::string& name = avatar.model().dof(k).name;
    q_col_.push_back(reference_.findColumn("q/" + name));
    u_col_.push_back(reference_.findColumn("u/" + name));
    tau_col_.push_back(reference_.findColumn("tau/" + name));
    any = any || q_col_.back() >= 0;
  }
  if (!any)
    throw std::invalid_argument(
        "TrackingController: no column q/<dof> matches a DOF of the avatar");
}

void TrackingController::commandTorques(const engine::AvatarSystem& avatar,
                                        const SimTK::State& state, Eigen::VectorXd& tau) const {
  const double t = state.getTime();
  for (size_t i = 0; i < q_col_.size(); ++i) {
    const int k = static_cast<int>(i);
    const double q_ref = q_col_[i] < 0 ? neutral_[k] : reference_.valueAt(q_col_[i], t);
    const double u_ref = u_col_[i] < 0 ? 0.0 : reference_.valueAt(u_col_[i], t);
    const double ff = tau_col_[i] < 0 ? 0.0 : reference_.valueAt(tau_col_[i], t);
    tau[k] = ff + gains_.kp[k] * (q_ref - avatar.getQ(state, k)) +
             gains_.kd[k] * (u_ref - avatar.getU(state, k));
  }
}

}  // namespace dhsim::controllers
