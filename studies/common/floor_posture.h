#pragma once
// Postures that rest on the floor: points' heights, contact spheres' lowest points, the pelvis
// tilt that levels two contact groups and the height at which the floor carries the body.

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/multibody_twin.h"

namespace dhsim::studies {

/// The root of f on [low, high] by bisection (60 halvings), f changing sign there. Throws
/// std::invalid_argument(no_root) when it does not.
template <class F>
double bisectRoot(F f, double low, double high, const std::string& no_root) {
  double f_low = f(low);
  if ((f_low > 0.0) == (f(high) > 0.0)) throw std::invalid_argument(no_root);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high), f_mid = f(mid);
    if ((f_mid > 0.0) == (f_low > 0.0)) {
      low = mid;
      f_low = f_mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

/// The position in ground of the avatar's named point at posture q (DH order), m. Throws
/// std::invalid_argument for an unknown point.
Eigen::Vector3d pointInGround_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                                const std::string& point);

/// The height above the floor of the avatar's named point at posture q (DH order), m.
double pointHeight_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                     const std::string& point);

/// The lowest point of a group's contact spheres at posture q (DH order), m.
double lowestSpherePoint_m(const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                           const std::string& group);

/// The pelvis tilt in [low_rad, high_rad] at which the contact groups `front` and `back` reach
/// equally low (bisection; the front must rise relative to the back as the tilt grows). Throws
/// std::invalid_argument when they do not cross within the interval.
double tiltLevelling_rad(const engine::AvatarSystem& avatar, Eigen::VectorXd q,
                         const std::string& front, const std::string& back, double low_rad,
                         double high_rad);

/// The value of the vertical DOF `tz` at which the floor's contact carries `weight_N` with the
/// body at rest, the rest of q as given (bisection over +-0.5 m around q[tz]).
double supportedHeight_m(const engine::MultibodyTwin& twin, Eigen::VectorXd q, int tz,
                         double weight_N);

}  // namespace dhsim::studies
