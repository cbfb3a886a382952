#pragma once
// The Simbody side of an AvatarSystem: its system, subsystems, mobilized bodies and the maps
// between DH coordinates and Simbody's (internal to engine/multibody; includes Simbody, so only
// the avatar_system*.cpp files include it).

#include <Simbody.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mutex>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/external_load_force.h"
#include "engine/multibody/ground_contact.h"
#include "engine/multibody/joint_actuator_force.h"

namespace dhsim::engine {

inline SimTK::Transform toSimTK(const Eigen::Isometry3d& x) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = x.linear()(i, j);
  const Eigen::Vector3d& p = x.translation();
  return SimTK::Transform(SimTK::Rotation(r, true), SimTK::Vec3(p.x(), p.y(), p.z()));
}

inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) {
  return SimTK::Vec3(v.x(), v.y(), v.z());
}

inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

struct AvatarSystem::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;

  std::vector<SimTK::MobilizedBodyIndex> mobods;  ///< our body index -> Simbody (0 = ground)
  std::vector<MobilizerInfo> infos;
  std::vector<int> dof_u;        ///< DOF -> Simbody q and u index (all mobilizers have nq = nu)
  std::vector<double> dof_sign;  ///< DOF -> sign
  std::vector<int> frame_body;   ///< frame -> our body index, -1 inside a merged joint
  std::vector<int> body_frame;   ///< our body index -> the DH frame at its origin (ground: -1)
  std::vector<ExternalLoad> external_load_list;
  std::vector<PassiveJoint> passive_joints;
  std::vector<Eigen::Isometry3d> X_BF;  ///< frame pose in its body
  std::vector<int> point_body;
  std::vector<SimTK::Vec3> point_station_B;

  Eigen::VectorXd neutral_inertia;
  GroundContact contact;
  JointActuatorForce* actuators = nullptr;      ///< owned by the force subsystem
  SimTK::ForceIndex actuator_force;             ///< invalid without actuators
  ExternalLoadForce* external_loads = nullptr;  ///< owned by the force subsystem

  /// Simbody 3.7's force subsystem is not safe to realize to Dynamics for two States of one
  /// System at once (measured: concurrent inverse dynamics gave wrong residuals); that stage is
  /// serialized, the kinematic stages before it and the residual after it are not.
  mutable std::mutex dynamics_stage;

  Impl() : matter(system), forces(system) {}

  void realizeDynamics(const SimTK::State& state) const {
    system.realize(state, SimTK::Stage::Velocity);
    std::lock_guard<std::mutex> lock(dynamics_stage);
    system.realize(state, SimTK::Stage::Dynamics);
  }

  const SimTK::MobilizedBody& mobod(int body) const {
    return matter.getMobilizedBody(mobods[body]);
  }
};

}  // namespace dhsim::engine
