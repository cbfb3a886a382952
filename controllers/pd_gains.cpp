#include "controllers/pd_gains.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

namespace dhsim::controllers {
namespace {

constexpr double kGravity_m_s2 = 9.80665;

/// Share of the support gain a joint needs in stance: the leg joints carry the body; the toes carry
/// part of the forefoot load (a twentieth keeps the light toe segment from making the system
/// stiff).
double supportShare(const std::string& name) {
  for (const char* prefix : {"hip_", "knee_", "ankle_", "subtalar_"}) {
    if (name.rfind(prefix, 0) == 0) return 1.0;
  }
  return name.rfind("mtp_", 0) == 0 ? 0.05 : 0.0;
}

}  // namespace

PdGains inertiaScaledGains(const engine::AvatarSystem& avatar, double frequency_hz,
                           double damping_ratio, double support_gain) {
  const int n = avatar.numDofs();
  const Eigen::VectorXd& inertia = avatar.neutralJointInertia();
  const models::AvatarModel& model = avatar.model();
  const double mgh = avatar.totalMass_kg() * kGravity_m_s2 * model.body().stature_m;
  const double w = 2.0 * M_PI * frequency_hz;
  PdGains g{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int k = 0; k < n; ++k) {
    if (avatar.isGlobalDof(k)) continue;
    double kp = inertia[k] * w * w;
    kp = std::max(kp, supportShare(model.dof(k).name) * support_gain * mgh);
    g.kp[k] = kp;
    g.kd[k] = 2.0 * damping_ratio * std::sqrt(kp * inertia[k]);
  }
  return g;
}

PdGains motionTrackingGains(const engine::AvatarSystem& avatar, const engine::Trajectory& motion,
                            const std::vector<std::string>& free_dofs,
                            const Eigen::VectorXd& base_posture, double frequency_hz,
                            double damping_ratio, double scale) {
  const models::AvatarModel& model = avatar.model();
  std::vector<int> free, q_col;
  for (const std::string& name : free_dofs) {
    free.push_back(model.dofIndex(name));
    q_col.push_back(motion.findColumn("q/" + name));
    if (q_col.back() < 0)
      throw std::invalid_argument("motionTrackingGains: the motion has no column q/" + name);
  }
  PdGains gains{Eigen::VectorXd::Zero(model.numDofs()), Eigen::VectorXd::Zero(model.numDofs())};
  SimTK::State posture = avatar.makeState();
  Eigen::VectorXd inertia = Eigen::VectorXd::Zero(model.numDofs()), q = base_posture;
  for (int row = 0; row < motion.numRows(); ++row) {
    for (size_t i = 0; i < free.size(); ++i) q[free[i]] = motion.value(row, q_col[i]);
    avatar.setQ(posture, q);
    inertia = inertia.cwiseMax(avatar.massMatrix(posture).diagonal());
  }
  const double w = 2.0 * M_PI * frequency_hz;
  for (int k : free) {
    if (avatar.isGlobalDof(k)) continue;
    gains.kp[k] = scale * inertia[k] * w * w;
    gains.kd[k] = scale * 2.0 * damping_ratio * inertia[k] * w;
  }
  return gains;
}

}  // namespace dhsim::controllers
