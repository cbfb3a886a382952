#include "studies/fitness_test/fitness_person.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/multibody/multibody_twin.h"
#include "models/joint_strength.h"
#include "studies/fitness_test/event_posture.h"
#include "studies/simulate/simulation_scenario.h"

namespace dhsim::studies {

std::unique_ptr<engine::AvatarSystem> buildEventAvatar(
    const FitnessPerson& person, const engine::ContactOptions& contact,
    const std::vector<EquipmentSpec>& equipment) {
  AvatarChoice choice;
  choice.body = person.body;
  const std::shared_ptr<const models::AvatarModel> model = buildAvatarModel(choice);
  engine::AvatarSystemOptions options;
  options.actuators = true;
  options.strength_limited = true;
  options.contact = contact;
  for (const EquipmentSpec& spec : equipment)
    options.equipment.push_back(placeEquipment(*model, spec, "event equipment"));
  auto avatar = std::make_unique<engine::AvatarSystem>(model, engine::Conversion::Merged, options);
  const models::AvatarModel& m = *model;
  for (int k = 0; k < m.numDofs(); ++k) {
    if (avatar->isGlobalDof(k)) continue;
    double scale = person.strength_scale;
    const std::optional<physiology::JointGroup> group =
        physiology::jointGroupOfDof(m.frames()[m.dofFrame(k)].name);
    if (group) {
      const auto it = person.group_strength_scale.find(*group);
      if (it != person.group_strength_scale.end()) scale *= it->second;
    }
    avatar->updStrength().setScale(k, scale);
  }
  return avatar;
}

std::vector<engine::DofCoupling> bilateralCouplings(const std::vector<std::string>& free_dofs) {
  std::vector<engine::DofCoupling> couplings;
  for (const std::string& dof : free_dofs) {
    if (dof.size() < 3 || dof.compare(dof.size() - 2, 2, "_l") != 0) continue;
    const std::string right = dof.substr(0, dof.size() - 2) + "_r";
    if (std::find(free_dofs.begin(), free_dofs.end(), right) != free_dofs.end())
      couplings.push_back({dof, right, 1.0});
  }
  return couplings;
}

const std::vector<std::string>& sagittalEventDofs() {
  static const std::vector<std::string> dofs = {"pelvis_tx",
                                                "pelvis_tz",
                                                "pelvis_tilt",
                                                "spine1_flexion",
                                                "spine2_flexion",
                                                "spine3_flexion",
                                                "spine4_flexion",
                                                "hip_flexion_r",
                                                "hip_flexion_l",
                                                "knee_flexion_r",
                                                "knee_flexion_l",
                                                "ankle_dorsiflexion_r",
                                                "ankle_dorsiflexion_l",
                                                "shoulder_flexion_r",
                                                "shoulder_flexion_l",
                                                "elbow_flexion_r",
                                                "elbow_flexion_l"};
  return dofs;
}

std::map<physiology::JointGroup, GroupLoad> groupLoads(const engine::AvatarSystem& avatar,
                                                       const Eigen::VectorXd& q,
                                                       const std::vector<std::string>& dofs,
                                                       const Eigen::VectorXd& tau_Nm,
                                                       const Eigen::VectorXd& u) {
  if (tau_Nm.size() != static_cast<int>(dofs.size()) ||
      (u.size() != 0 && u.size() != tau_Nm.size()))
    throw std::invalid_argument("groupLoads: one torque (and speed) per DOF expected");
  const models::AvatarModel& m = avatar.model();
  const models::JointStrength& strength = avatar.strength();
  std::map<physiology::JointGroup, GroupLoad> out;
  for (size_t i = 0; i < dofs.size(); ++i) {
    const int k = m.dofIndex(dofs[i]);
    if (avatar.isGlobalDof(k)) continue;
    const std::optional<physiology::JointGroup> group = physiology::jointGroupOfDof(dofs[i]);
    if (!group) continue;
    double tau_min = 0.0, tau_max = 0.0;
    strength.limitsAt(k, q[k], u.size() ? u[i] : 0.0, tau_min, tau_max);
    const double tau = tau_Nm[i];
    const double capacity = tau >= 0.0 ? tau_max : -tau_min;
    const double fraction = capacity > 0.0 ? std::abs(tau) / capacity : INFINITY;
    GroupLoad& g = out[*group];
    if (g.dof.empty() || fraction > g.fraction) g = {fraction, dofs[i]};
  }
  return out;
}

std::vector<std::map<physiology::JointGroup, GroupLoad>> groupLoadsAlong(
    const engine::AvatarSystem& avatar, const Eigen::VectorXd& base_posture,
    const std::vector<std::string>& dofs, const engine::Trajectory& solution, double speed_sign,
    const std::vector<std::string>& held) {
  const models::AvatarModel& m = avatar.model();
  std::vector<int> tau_col;
  for (const std::string& name : dofs) {
    tau_col.push_back(solution.findColumn("tau/" + name));
    if (tau_col.back() < 0)
      throw std::invalid_argument("groupLoadsAlong: the solution lacks a column of " + name);
  }
  std::vector<std::string> all = dofs;
  all.insert(all.end(), held.begin(), held.end());
  const engine::MultibodyTwin twin(avatar);
  std::vector<std::map<physiology::JointGroup, GroupLoad>> out;
  Eigen::VectorXd q, u, a;
  for (int r = 0; r < solution.numRows(); ++r) {
    solutionStateAt(m, base_posture, dofs, solution, r, q, u, a);
    Eigen::VectorXd tau(all.size()), speed = Eigen::VectorXd::Zero(all.size());
    for (size_t i = 0; i < dofs.size(); ++i) {
      speed[i] = speed_sign * u[m.dofIndex(dofs[i])];
      tau[i] = solution.value(r, tau_col[i]);
    }
    if (!held.empty()) {
      const Eigen::VectorXd id = twin.inverseDynamics(q, u, a);
      for (size_t i = 0; i < held.size(); ++i) tau[dofs.size() + i] = id[m.dofIndex(held[i])];
    }
    out.push_back(groupLoads(avatar, q, all, tau, speed));
  }
  return out;
}

}  // namespace dhsim::studies
