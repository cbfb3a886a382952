#include "engine/multibody/external_load_force.h"

namespace dhsim::engine {

void ExternalLoadForce::calcForce(const SimTK::State& state,
                                  SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                  SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double t = state.getTime();
  for (const ResolvedExternalLoad& r : loads_) {
    const SimTK::MobilizedBody& body = matter_.getMobilizedBody(r.body);
    if (r.load.force_G_N) {
      const Eigen::Vector3d f = r.load.force_G_N(t);
      body.applyForceToBodyPoint(state, r.station_B, SimTK::Vec3(f.x(), f.y(), f.z()), body_forces);
    }
    if (r.load.moment_G_Nm) {
      const Eigen::Vector3d m = r.load.moment_G_Nm(t);
      body.applyBodyTorque(state, SimTK::Vec3(m.x(), m.y(), m.z()), body_forces);
    }
  }
}

}  // namespace dhsim::engine
