#pragma once
// Simbody force element for the joint torque actuators: the controller's command, clamped to each
// joint's dynamic strength [tau_min(q, u), tau_max(q, u)]. Internal to engine/.

#include <Simbody.h>

#include <memory>
#include <vector>

#include "engine/simulation/controller.h"
#include "models/joint_strength.h"

namespace dhsim::engine {

class AvatarSystem;

class JointActuatorForce : public SimTK::Force::Custom::Implementation {
 public:
  /// `dof_u` and `dof_sign` map DH DOFs to Simbody coordinates; `actuated` marks the DOFs with an
  /// actuator. A null `strength` leaves the torques unlimited.
  JointActuatorForce(const AvatarSystem& avatar, std::shared_ptr<models::JointStrength> strength,
                     std::vector<bool> actuated, std::vector<int> dof_u,
                     std::vector<double> dof_sign);

  void setController(std::shared_ptr<const Controller> controller) {
    controller_ = std::move(controller);
  }
  const Controller* controller() const { return controller_.get(); }
  bool hasStrength() const { return strength_ != nullptr; }
  models::JointStrength& strength() { return *strength_; }
  const models::JointStrength& strength() const { return *strength_; }

  /// Commanded and applied (clamped) torques and the limits at `state`, DH order.
  void evaluate(const SimTK::State& state, Eigen::VectorXd& commanded, Eigen::VectorXd& applied,
                Eigen::VectorXd& tau_min, Eigen::VectorXd& tau_max) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const AvatarSystem& avatar_;
  std::shared_ptr<models::JointStrength> strength_;
  std::shared_ptr<const Controller> controller_;
  std::vector<bool> actuated_;
  std::vector<int> dof_u_;
  std::vector<double> dof_sign_;
  // Scratch for calcForce: one integration runs on one thread per AvatarSystem.
  mutable Eigen::VectorXd q_, u_, commanded_, applied_, tau_min_, tau_max_;
};

}  // namespace dhsim::engine
