#include "engine/multibody/joint_actuator_force.h"

#include <algorithm>
#include <limits>

#include "engine/multibody/avatar_system.h"

namespace dhsim::engine {

JointActuatorForce::JointActuatorForce(const AvatarSystem& avatar,
                                       std::shared_ptr<models::JointStrength> strength,
                                       std::vector<bool> actuated, std::vector<int> dof_u,
                                       std::vector<double> dof_sign)
    : avatar_(avatar),
      strength_(std::move(strength)),
      actuated_(std::move(actuated)),
      dof_u_(std::move(dof_u)),
      dof_sign_(std::move(dof_sign)) {
  const Eigen::Index n = static_cast<Eigen::Index>(dof_u_.size());
  q_.setZero(n);
  u_.setZero(n);
  commanded_.setZero(n);
  applied_.setZero(n);
  tau_min_.setZero(n);
  tau_max_.setZero(n);
}

void JointActuatorForce::evaluate(const SimTK::State& state, Eigen::VectorXd& commanded,
                                  Eigen::VectorXd& applied, Eigen::VectorXd& tau_min,
                                  Eigen::VectorXd& tau_max) const {
  const double* q = state.getQ().getContiguousScalarData();
  const double* u = state.getU().getContiguousScalarData();
  const Eigen::Index n = static_cast<Eigen::Index>(dof_u_.size());
  for (Eigen::Index k = 0; k < n; ++k) {
    q_[k] = dof_sign_[k] * q[dof_u_[k]];
    u_[k] = dof_sign_[k] * u[dof_u_[k]];
  }
  commanded.setZero(n);
  if (controller_) controller_->commandTorques(avatar_, state, commanded);
  tau_min.resize(n);
  tau_max.resize(n);
  if (strength_) {
    strength_->limits(q_, u_, tau_min, tau_max);
  } else {
    tau_min.setConstant(-std::numeric_limits<double>::infinity());
    tau_max.setConstant(std::numeric_limits<double>::infinity());
  }
  applied.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    applied[k] = actuated_[k] ? std::clamp(commanded[k], tau_min[k], tau_max[k]) : 0.0;
  }
}

void JointActuatorForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                                   SimTK::Vector_<SimTK::Vec3>&,
                                   SimTK::Vector& mobility_forces) const {
  if (!controller_) return;
  evaluate(state, commanded_, applied_, tau_min_, tau_max_);
  double* f = mobility_forces.updContiguousScalarData();
  for (size_t k = 0; k < dof_u_.size(); ++k)
    f[dof_u_[k]] += dof_sign_[k] * applied_[static_cast<Eigen::Index>(k)];
}

}  // namespace dhsim::engine
