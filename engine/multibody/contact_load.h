#pragma once

#include <Eigen/Core>
#include <string>

namespace dhsim::engine {

/// The ground's push on one group of contact spheres (a foot, a hand, a knee, an elbow).
struct ContactLoad {
  std::string group;                                      ///< "foot_r", "hand_l", ...
  Eigen::Vector3d force_G_N = Eigen::Vector3d::Zero();    ///< ground reaction force, ground frame
  Eigen::Vector3d moment_G_Nm = Eigen::Vector3d::Zero();  ///< about the ground origin
  /// Centre of pressure on the ground plane z = 0 (m); zero while the vertical force is below 1 N
  /// (as force-plate exports do), see `in_contact`.
  Eigen::Vector3d cop_G_m = Eigen::Vector3d::Zero();
  bool in_contact = false;  ///< vertical force of at least 1 N
};

/// Sets `in_contact` and `cop_G_m` from the load's force and moment.
inline void setCentreOfPressure(ContactLoad& load) {
  load.in_contact = load.force_G_N.z() >= 1.0;
  load.cop_G_m = Eigen::Vector3d::Zero();
  if (load.in_contact) {
    load.cop_G_m = Eigen::Vector3d(-load.moment_G_Nm.y() / load.force_G_N.z(),
                                   load.moment_G_Nm.x() / load.force_G_N.z(), 0.0);
  }
}

}  // namespace dhsim::engine
