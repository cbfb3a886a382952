#include "engine/multibody/ground_contact.h"

#include <algorithm>
#include <cmath>

namespace dhsim::engine {

void GroundContact::addSphere(SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& body,
                              int body_index, const std::string& group, const SimTK::Vec3& centre_B,
                              double radius_m, const ContactOptions& o) {
  SimTK::SmoothSphereHalfSpaceForce contact(forces);
  contact.setStiffness(o.stiffness_N_m2);
  contact.setDissipation(o.dissipation_s_m);
  contact.setStaticFriction(o.static_friction);
  contact.setDynamicFriction(o.dynamic_friction);
  contact.setViscousFriction(o.viscous_friction);
  contact.setTransitionVelocity(o.transition_velocity_m_s);
  contact.setContactSphereBody(body);
  contact.setContactSphereLocationInBody(centre_B);
  contact.setContactSphereRadius(radius_m);
  SimTK::MobilizedBody ground = body.updMatterSubsystem().Ground();
  contact.setContactHalfSpaceBody(ground);
  // The half-space lies on the +x side of its frame (OpenSim Moco convention): turn +x onto -z.
  contact.setContactHalfSpaceFrame(SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis)));
  spheres_.push_back({group, body_index, centre_B, radius_m, contact.getForceIndex()});
  if (std::find(groups_.begin(), groups_.end(), group) == groups_.end()) groups_.push_back(group);
}

std::vector<ContactLoad> GroundContact::loads(const SimTK::State& state,
                                              const SimTK::MultibodySystem& system,
                                              const SimTK::GeneralForceSubsystem& forces,
                                              const SimTK::SimbodyMatterSubsystem& matter) const {
  system.realize(state, SimTK::Stage::Velocity);
  const int nb = matter.getNumBodies();
  SimTK::Vector_<SimTK::SpatialVec> body_forces(nb);
  SimTK::Vector_<SimTK::Vec3> particle_forces(0);
  SimTK::Vector mobility_forces(state.getNU());
  std::vector<ContactLoad> out;
  for (const std::string& group : groups_) {
    ContactLoad load;
    load.group = group;
    SimTK::Vec3 f(0), m(0);
    for (const ContactSphere& s : spheres_) {
      if (s.group != group) continue;
      // calcForceContribution() overwrites its outputs with this one element's forces.
      forces.getForce(s.force).calcForceContribution(state, body_forces, particle_forces,
                                                     mobility_forces);
      for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::SpatialVec& F = body_forces[b];  // about the body origin, in ground
        const SimTK::Vec3 p = matter.getMobilizedBody(b).getBodyOriginLocation(state);
        f += F[1];
        m += F[0] + p % F[1];
      }
    }
    load.force_G_N = Eigen::Vector3d(f[0], f[1], f[2]);
    load.moment_G_Nm = Eigen::Vector3d(m[0], m[1], m[2]);
    setCentreOfPressure(load);
    out.push_back(load);
  }
  return out;
}

}  // namespace dhsim::engine
