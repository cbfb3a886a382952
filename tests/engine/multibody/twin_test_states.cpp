#include "tests/engine/multibody/twin_test_states.h"

#include <algorithm>
#include <cmath>

#include "tests/engine/builtin_avatars.h"

namespace dhsim::test {

std::unique_ptr<engine::AvatarSystem> everyForceSystem(bool with_hands, bool contact) {
  engine::AvatarSystemOptions o;
  o.passive.enabled = true;
  o.contact.feet = contact;
  o.contact.hands = contact;
  engine::EquipmentItem pack;
  pack.name = "backpack";
  pack.segment = "thorax_upper";
  pack.mass_kg = 20.0;
  pack.com_m = Eigen::Vector3d(-0.05, -0.2, 0.1);
  pack.inertia_kg_m2 = Eigen::Vector3d(0.4, 0.3, 0.2).asDiagonal();
  o.equipment.push_back(pack);
  o.ground_incline_rad = std::atan(0.12);
  auto avatar = std::make_unique<engine::AvatarSystem>(builtinAvatar(with_hands),
                                                       engine::Conversion::Merged, o);
  avatar->setExternalLoads(
      {{"grip_r", [](double t) { return Eigen::Vector3d(30.0 * t, -12.0, 45.0); },
        [](double t) { return Eigen::Vector3d(1.5, 2.0 * t, -0.7); }}});
  return avatar;
}

TwinState randomTwinState(const engine::AvatarSystem& avatar, const engine::MultibodyTwin& twin,
                          std::mt19937& rng, const TwinStateOptions& options) {
  const models::AvatarModel& m = avatar.model();
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  TwinState s;
  const int n = m.numDofs();
  s.q = m.neutralPosture();
  for (int k = 0; k < n; ++k) {
    if (avatar.isGlobalDof(k)) {
      s.q[k] += 0.3 * sym(rng);
      continue;
    }
    const models::DhFrame& f = m.dof(k);
    s.q[k] = f.lower + (0.05 + 0.9 * unit(rng)) * (f.upper - f.lower);
  }
  if (options.into_stops) {
    const std::vector<engine::PassiveJoint>& passive = twin.passiveJoints();
    for (size_t i = 0; i < passive.size(); i += 5) {
      const engine::PassiveJoint& p = passive[i];
      s.q[p.dof] = unit(rng) < 0.5 ? p.upper + 0.5 * p.stop_width : p.lower - 0.5 * p.stop_width;
    }
  }
  const std::vector<engine::ContactSphereInfo>& spheres = twin.contactSpheres();
  const int tz = m.dofIndex("pelvis_tz");
  auto centre_z = [&](const Eigen::VectorXd& q, int i) {
    return (m.framePose(q, spheres[i].frame) * spheres[i].centre_F_m).z();
  };
  auto bottom = [&](const Eigen::VectorXd& q, int i) { return centre_z(q, i) - spheres[i].radius_m; };
  int lowest = 0;
  for (int i = 1; i < static_cast<int>(spheres.size()); ++i)
    if (bottom(s.q, i) < bottom(s.q, lowest)) lowest = i;
  if (!spheres.empty()) s.q[tz] += -bottom(s.q, lowest) - 0.004;
  s.u = 1.5 * Eigen::VectorXd::NullaryExpr(n, [&] { return sym(rng); });
  if (options.lowest_sphere_sinking && !spheres.empty()) {
    const double dt = 1e-6;
    const double v_z =
        (centre_z(s.q + dt * s.u, lowest) - centre_z(s.q - dt * s.u, lowest)) / (2 * dt);
    s.u[tz] += -v_z - 0.05;
  }
  s.udot = 5.0 * Eigen::VectorXd::NullaryExpr(n, [&] { return sym(rng); });
  return s;
}

}  // namespace dhsim::test
