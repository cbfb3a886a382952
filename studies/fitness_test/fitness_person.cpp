#include "studies/fitness_test/fitness_person.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/joint_strength.h"
#include "physiology/muscle_pool_load.h"
#include "studies/common/avatar_choice.h"
#include "studies/common/equipment_spec.h"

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
    const double fraction =
        physiology::dofLoad(strength, k, q[k], u.size() ? u[i] : 0.0, tau_Nm[i]);
    GroupLoad& g = out[*group];
    if (g.dof.empty() || fraction > g.fraction) g = {fraction, dofs[i]};
  }
  return out;
}

}  // namespace dhsim::studies
