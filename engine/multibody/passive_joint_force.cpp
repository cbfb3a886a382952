#include "engine/multibody/passive_joint_force.h"

#include <cmath>

#include "engine/multibody/twin_algorithms.h"

namespace dhsim::engine {

PassiveJointForce::PassiveJointForce(std::vector<PassiveJointParameters> joints)
    : joints_(std::move(joints)) {}

double PassiveJointForce::moment(const PassiveJoint& p, double q, double qdot) {
  return twinPassiveMoment(p, q, qdot);
}

double PassiveJointForce::energy(const PassiveJoint& p, double q) {
  double e = 0.5 * p.stiffness * (q - p.neutral) * (q - p.neutral);
  const double w = p.stop_width;
  const double beyond = q > p.upper ? q - p.upper : (q < p.lower ? p.lower - q : 0.0);
  if (beyond > 0.0) {
    const double d = beyond / w;
    e += p.stop_gain * w * w * (std::exp(d) - 1.0 - d - 0.5 * d * d);
  }
  return e;
}

void PassiveJointForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                                  SimTK::Vector_<SimTK::Vec3>&,
                                  SimTK::Vector& mobility_forces) const {
  const double* q = state.getQ().getContiguousScalarData();
  const double* u = state.getU().getContiguousScalarData();
  double* f = mobility_forces.updContiguousScalarData();
  for (const PassiveJointParameters& p : joints_) {
    const int i = p.u_index;
    f[i] += p.sign * moment(p, p.sign * q[i], p.sign * u[i]);
  }
}

SimTK::Real PassiveJointForce::calcPotentialEnergy(const SimTK::State& state) const {
  const double* q = state.getQ().getContiguousScalarData();
  double e = 0.0;
  for (const PassiveJointParameters& p : joints_) e += energy(p, p.sign * q[p.u_index]);
  return e;
}

}  // namespace dhsim::engine
