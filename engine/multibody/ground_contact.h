#pragma once
// Contact spheres on the avatar against the ground half-space z = 0 (Simbody's
// SmoothSphereHalfSpaceForce), grouped per foot / hand / knee / elbow. Internal to engine/.

#include <Simbody.h>

#include <string>
#include <vector>

#include "engine/multibody/contact_load.h"
#include "engine/multibody/system_options.h"

namespace dhsim::engine {

/// One contact sphere as placed on a body.
struct ContactSphere {
  std::string group;
  int body = -1;         ///< AvatarSystem body index
  SimTK::Vec3 centre_B;  ///< m, in the body frame
  double radius_m = 0.0;
  SimTK::ForceIndex force;  ///< its SmoothSphereHalfSpaceForce
};

class GroundContact {
 public:
  GroundContact() = default;
  /// Adds one sphere of `radius_m` centred at `centre_B` on `body`, with the ground parameters of
  /// `options`.
  void addSphere(SimTK::GeneralForceSubsystem& forces, SimTK::MobilizedBody& body, int body_index,
                 const std::string& group, const SimTK::Vec3& centre_B, double radius_m,
                 const ContactOptions& options);

  const std::vector<ContactSphere>& spheres() const { return spheres_; }
  /// Ground reaction per group; the state must be realized to Velocity.
  std::vector<ContactLoad> loads(const SimTK::State& state, const SimTK::MultibodySystem& system,
                                 const SimTK::GeneralForceSubsystem& forces,
                                 const SimTK::SimbodyMatterSubsystem& matter) const;

 private:
  std::vector<ContactSphere> spheres_;
  std::vector<std::string> groups_;
};

}  // namespace dhsim::engine
