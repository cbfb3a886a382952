#pragma once
// Simbody force element for the passive joint moments of PassiveJointOptions. Internal to engine/.

#include <Simbody.h>

#include <vector>

namespace dhsim::engine {

/// Per-DOF parameters in Simbody's coordinate order (u index), signs already applied.
struct PassiveJointParameters {
  int u_index = -1;
  double sign = 1.0;  ///< Simbody coordinate = sign x DH joint variable
  double lower = 0.0, upper = 0.0, neutral = 0.0;  ///< DH joint variable, rad or m
  double stop_gain = 0.0;                          ///< k, N m/rad (N/m)
  double stop_width = 0.0;                         ///< w, rad (m)
  double stiffness = 0.0;                          ///< K, N m/rad (N/m)
  double damping = 0.0;                            ///< c, N m s/rad (N s/m)
};

class PassiveJointForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit PassiveJointForce(std::vector<PassiveJointParameters> joints);

  /// Passive moment on one joint, in the DH sense (N m or N).
  static double moment(const PassiveJointParameters& p, double q, double qdot);
  /// Elastic energy of one joint's stops and stiffness, J.
  static double energy(const PassiveJointParameters& p, double q);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  std::vector<PassiveJointParameters> joints_;
};

}  // namespace dhsim::engine
