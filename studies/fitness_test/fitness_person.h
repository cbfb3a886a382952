#pragma once
// The person of a fitness-test study and the avatar an event is predicted on: the scaled body,
// its dynamic strength (scaled per joint group), contact with the floor and the equipment the
// event carries (a bar, kettlebells).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "models/body_dimensions.h"
#include "physiology/joint_group.h"
#include "studies/common/equipment_spec.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

struct FitnessPerson {
  models::BodyDimensions body = models::presetBody(models::Sex::Male, 50);
  double age_years = 25.0;
  /// Maximal oxygen uptake, mL/(kg min); none: the physiology model's estimate for the body.
  std::optional<double> vo2max_ml_kg_min;
  /// x the dynamic strength of every DOF, and of a joint group on top of that.
  double strength_scale = 1.0;
  std::map<physiology::JointGroup, double> group_strength_scale;
};

/// The event's avatar: the person's scaled santos55, joint-torque actuators within dynamic
/// strength (scaled as `person` says), the contact spheres of `contact` and the equipment, placed
/// on the scaled body in its standing neutral posture.
std::unique_ptr<engine::AvatarSystem> buildEventAvatar(
    const FitnessPerson& person, const engine::ContactOptions& contact,
    const std::vector<EquipmentSpec>& equipment = {});

/// The DOFs of a bilaterally symmetric motion in the sagittal plane: the pelvis' forward and
/// vertical position and tilt, the four spine flexions and, on both sides, hip, knee and ankle
/// flexion, shoulder flexion and elbow flexion.
const std::vector<std::string>& sagittalEventDofs();

/// How hard a posture works a joint group: the largest load of its DOFs
/// (physiology/muscle_pool_load.h: |tau| over the strength in its direction, capped at 1), and
/// that DOF.
struct GroupLoad {
  double fraction = 0.0;
  std::string dof;
};

/// The load fraction of every joint group with an actuated DOF among `dofs`, for the torques
/// `tau_Nm` (one per name of `dofs`) at posture `q` (DH order) and the DOFs' speeds `u` (one per
/// name; empty: at rest, the isometric strength).
std::map<physiology::JointGroup, GroupLoad> groupLoads(const engine::AvatarSystem& avatar,
                                                       const Eigen::VectorXd& q,
                                                       const std::vector<std::string>& dofs,
                                                       const Eigen::VectorXd& tau_Nm,
                                                       const Eigen::VectorXd& u = {});

}  // namespace dhsim::studies
