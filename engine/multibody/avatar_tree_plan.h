#pragma once
// The plan of an avatar's Simbody tree before it is handed to Simbody: which DH rows make which
// mobilizer, where each DH frame sits on which body, and each body's mass properties (internal to
// engine/multibody; Simbody-free).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/system_options.h"
#include "models/avatar_model.h"

namespace dhsim::engine {

/// One mobilizer before it is handed to Simbody: consecutive DH rows of a branch.
struct MobilizerPlan {
  std::string kind;  ///< "Pin", "Slider", "Universal", "Gimbal", "Translation"
  int parent_body = 0;
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();
  std::vector<int> frames;    ///< DH rows it carries
  std::vector<double> signs;  ///< Simbody coordinate = sign x DH joint variable
};

/// The tree: body b is the body of mobilizers[b - 1] (0 = ground).
struct AvatarTreePlan {
  std::vector<MobilizerPlan> mobilizers;
  std::vector<int> frame_body;          ///< frame -> body, -1 inside a merged joint
  std::vector<Eigen::Isometry3d> X_BF;  ///< frame pose in its body
  std::vector<double> dof_sign;         ///< DOF -> Simbody coordinate sign
};

/// Plans the tree of `model`: one mobilizer per DOF (Conversion::PerDof), or collocated orthogonal
/// rows merged into compound mobilizers where that is exact. Throws std::invalid_argument for
/// joint axes that are nearly but not exactly orthogonal.
AvatarTreePlan planAvatarTree(const models::AvatarModel& model, Conversion conversion);

/// Mass properties per body (ground first), about the body origin in body axes.
struct BodyMassProperties {
  std::vector<double> mass_kg;
  std::vector<Eigen::Vector3d> first_moment_kg_m;
  std::vector<Eigen::Matrix3d> inertia_kg_m2;
};

/// Lumps the segments and the equipment onto the bodies of `tree`; infos[b - 1].segments gets the
/// segments of body b. Throws std::invalid_argument for equipment on an unknown segment or with a
/// non-positive mass.
BodyMassProperties lumpBodyMasses(const models::AvatarModel& model, const AvatarTreePlan& tree,
                                  const std::vector<EquipmentItem>& equipment,
                                  std::vector<MobilizerInfo>& infos);

}  // namespace dhsim::engine
