#pragma once
// A rigid item a scenario puts on a segment (a backpack, a vest, a load in the hands), as the
// scenario gives it: at a named point of the standing neutral posture, a uniform box.

#include <Eigen/Core>
#include <string>

#include "engine/multibody/system_options.h"

namespace dhsim::models {
class AvatarModel;
}

namespace dhsim::studies {

struct EquipmentSpec {
  std::string name, segment, point;
  double mass_kg = 0.0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  ///< from `point`, ground axes, neutral
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();    ///< uniform box
};

/// An item placed in the standing neutral posture (its centre of mass at spec.point + offset, a
/// uniform box), expressed in its segment's frame. Throws ScenarioError naming `source`, the item
/// and an unknown segment or point.
engine::EquipmentItem placeEquipment(const models::AvatarModel& model, const EquipmentSpec& spec,
                                     const std::string& source);

}  // namespace dhsim::studies
