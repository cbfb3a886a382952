#pragma once
// What the twin's tests share: the built-in avatar with every force element the twin models, and
// random states of it with the feet in the floor.

#include <Eigen/Core>
#include <memory>
#include <random>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/multibody_twin.h"

namespace dhsim::test {

/// The built-in avatar (santos105_hands when `with_hands`) with passive joints, a 20 kg backpack
/// on the upper thorax, a point load at the right grip varying with time, on a 12 % uphill grade
/// (gravity tilted), and the feet's and palms' contact spheres unless `contact` is false.
std::unique_ptr<engine::AvatarSystem> everyForceSystem(bool with_hands, bool contact = true);

/// How far a random state goes beyond the plain one.
struct TwinStateOptions {
  /// Every fifth passive joint half a stop width beyond one of its stops (where the stop's moment
  /// curves) instead of within the limits.
  bool into_stops = false;
  /// The lowest sphere moving down into the floor at 5 cm/s (by the pelvis's vertical speed), so
  /// that the smoothed force is not lifted by a fast upward motion.
  bool lowest_sphere_sinking = false;
};

struct TwinState {
  Eigen::VectorXd q, u, udot;
};

/// A random state: every DOF within its limits (5 % off each end), the global DOFs up to 0.3 from
/// neutral, the lowest contact sphere 4 mm into the floor (when there are spheres), speeds up to
/// 1.5 rad/s or m/s so that spheres slide, accelerations up to 5; with `options` as they say.
TwinState randomTwinState(const engine::AvatarSystem& avatar, const engine::MultibodyTwin& twin,
                          std::mt19937& rng, const TwinStateOptions& options = {});

}  // namespace dhsim::test
