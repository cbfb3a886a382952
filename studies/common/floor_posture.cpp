#include "studies/common/floor_posture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dhsim::studies {

Eigen::Vector3d pointInGround_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                                const std::string& point) {
  const int index = model.findPoint(point);
  if (index < 0)
    throw std::invalid_argument("pointInGround_m: the avatar has no point '" + point + "'");
  const models::Point& p = model.points()[index];
  return model.framePose(q, p.frame) * p.position_m;
}

double pointHeight_m(const models::AvatarModel& model, const Eigen::VectorXd& q,
                     const std::string& point) {
  return pointInGround_m(model, q, point).z();
}

double lowestSpherePoint_m(const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                           const std::string& group) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const engine::ContactSphereInfo& s : avatar.contactSpheres()) {
    if (s.group != group) continue;
    const Eigen::Vector3d c = avatar.model().framePose(q, s.frame) * s.centre_F_m;
    lowest = std::min(lowest, c.z() - s.radius_m);
  }
  if (!std::isfinite(lowest))
    throw std::invalid_argument("lowestSpherePoint_m: no contact spheres in group '" + group + "'");
  return lowest;
}

double tiltLevelling_rad(const engine::AvatarSystem& avatar, Eigen::VectorXd q,
                         const std::string& front, const std::string& back, double low_rad,
                         double high_rad) {
  const int tilt = avatar.model().dofIndex("pelvis_tilt");
  return bisectRoot(
      [&](double angle) {
        q[tilt] = angle;
        return lowestSpherePoint_m(avatar, q, front) - lowestSpherePoint_m(avatar, q, back);
      },
      low_rad, high_rad,
      "tiltLevelling_rad: " + front + " and " + back +
          " do not reach equally low for any tilt in the interval");
}

double supportedHeight_m(const engine::MultibodyTwin& twin, Eigen::VectorXd q, int tz,
                         double weight_N) {
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(q.size());
  double low = q[tz] - 0.5, high = q[tz] + 0.5;  // the vertical force falls as tz rises
  for (int i = 0; i < 80; ++i) {
    q[tz] = 0.5 * (low + high);
    double fz = 0.0;
    for (const engine::ContactLoad& c : twin.contactLoads(q, u)) fz += c.force_G_N.z();
    (fz > weight_N ? low : high) = q[tz];
  }
  return 0.5 * (low + high);
}

}  // namespace dhsim::studies
