#pragma once
// Simbody force element for the passive joint moments of PassiveJointOptions. Internal to engine/.

#include <Simbody.h>

#include <vector>

#include "engine/multibody/avatar_system.h"

namespace dhsim::engine {

/// A passive joint (DH sense) and where its DOF sits among Simbody's coordinates.
struct PassiveJointParameters : PassiveJoint {
  int u_index = -1;
  double sign = 1.0;  ///< Simbody coordinate = sign x DH joint variable
};

class PassiveJointForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit PassiveJointForce(std::vector<PassiveJointParameters> joints);

  /// Passive moment on one joint, in the DH sense (N m or N).
  static double moment(const PassiveJoint& p, double q, double qdot);
  /// Elastic energy of one joint's stops and stiffness, J.
  static double energy(const PassiveJoint& p, double q);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  std::vector<PassiveJointParameters> joints_;
};

}  // namespace dhsim::engine
