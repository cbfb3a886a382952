#include "studies/ergonomics/grasp_analysis.h"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

#include "models/joint_strength.h"

namespace dhsim::studies {

Eigen::VectorXd staticContactTorques(const engine::AvatarSystem& avatar, const SimTK::State& state,
                                     const std::vector<ContactForce>& contacts) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(avatar.numDofs());
  for (size_t k = 0; k < contacts.size(); ++k) {
    const ContactForce& c = contacts[k];
    const int p = avatar.model().findPoint(c.point);
    if (p < 0)
      throw std::invalid_argument("contacts[" + std::to_string(k) + "].point = '" + c.point +
                                  "': unknown point of avatar " + avatar.model().source());
    if (!c.force_G_N.allFinite())
      throw std::invalid_argument("contacts[" + std::to_string(k) + "] (" + c.point +
                                  ").force must be finite");
    tau -= avatar.pointJacobian(state, p).transpose() * c.force_G_N;
  }
  return tau;
}

std::vector<JointLoad> jointLoads(const engine::AvatarSystem& avatar,
                                  const models::JointStrength& strength, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& contact_Nm,
                                  const Eigen::VectorXd& gravity_Nm, double threshold_pct) {
  std::vector<JointLoad> loads;
  for (int k = 0; k < avatar.numDofs(); ++k) {
    if (avatar.isGlobalDof(k) || !strength.isActuated(k)) continue;
    if (contact_Nm[k] == 0.0 && gravity_Nm[k] == 0.0) continue;
    JointLoad l;
    l.dof = avatar.model().dof(k).name;
    l.contact_Nm = contact_Nm[k];
    l.gravity_Nm = gravity_Nm[k];
    l.total_Nm = l.contact_Nm + l.gravity_Nm;
    l.strength_Nm =
        l.total_Nm >= 0.0 ? strength.maxTorque(k, q[k], 0.0) : -strength.minTorque(k, q[k], 0.0);
    l.pct = 100.0 * std::abs(l.total_Nm) / l.strength_Nm;
    l.warning = l.pct > threshold_pct;
    loads.push_back(l);
  }
  return loads;
}

}  // namespace dhsim::studies
