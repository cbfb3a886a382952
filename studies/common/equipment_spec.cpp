#include "studies/common/equipment_spec.h"

#include "models/avatar_model.h"
#include "studies/common/scenario_file.h"

namespace dhsim::studies {

engine::EquipmentItem placeEquipment(const models::AvatarModel& model, const EquipmentSpec& spec,
                                     const std::string& source) {
  const int seg = model.findSegment(spec.segment);
  if (seg < 0)
    throw ScenarioError(source + ": equipment (" + spec.name + ").segment: unknown segment '" +
                        spec.segment + "'");
  const int point = model.findPoint(spec.point);
  if (point < 0)
    throw ScenarioError(source + ": equipment (" + spec.name + ").point: unknown point '" +
                        spec.point + "'");
  const Eigen::VectorXd q0 = model.neutralPosture();
  const Eigen::Vector3d c_G =
      model.framePose(q0, model.points()[point].frame) * model.points()[point].position_m +
      spec.offset_m;
  const Eigen::Isometry3d X_GF = model.framePose(q0, model.segments()[seg].frame);
  const Eigen::Vector3d& b = spec.size_m;
  Eigen::Matrix3d box_G = Eigen::Matrix3d::Zero();
  box_G.diagonal() << b.y() * b.y() + b.z() * b.z(), b.x() * b.x() + b.z() * b.z(),
      b.x() * b.x() + b.y() * b.y();
  box_G *= spec.mass_kg / 12.0;
  engine::EquipmentItem item;
  item.name = spec.name;
  item.segment = spec.segment;
  item.mass_kg = spec.mass_kg;
  item.com_m = X_GF.inverse() * c_G;
  item.inertia_kg_m2 = X_GF.linear().transpose() * box_G * X_GF.linear();
  item.size_m = spec.size_m;
  return item;
}

}  // namespace dhsim::studies
