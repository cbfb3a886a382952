#include "engine/multibody/avatar_tree_plan.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/multibody/spatial_algebra.h"

namespace dhsim::engine {
namespace {

/// Tolerances deciding whether DH rows meet exactly enough to be merged into one mobilizer.
constexpr double kZeroLength_m = 1e-12;
constexpr double kOrthogonal = 1e-12;
/// Axes closer than this to orthogonal, but not within kOrthogonal, are refused: they can only be
/// a right angle written inexactly, and would silently get one mobilizer per DOF.
constexpr double kNearlyOrthogonal = 1e-6;

Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = p;
  return x;
}

Eigen::Isometry3d rotation(const Eigen::Matrix3d& r) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = r;
  return x;
}

/// Rows of `branch` from index `start` that form one exact mobilizer.
int groupLength(const models::AvatarModel& model, const models::Branch& branch, size_t start,
                const std::vector<bool>& attached, Conversion conversion) {
  using models::JointType;
  const auto& frames = model.frames();
  const JointType type = frames[branch.frames[start]].type;
  if (conversion == Conversion::PerDof) return 1;
  std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitZ()};
  Eigen::Matrix3d r_acc = Eigen::Matrix3d::Identity();
  int count = 1;
  while (count < 3 && start + count < branch.frames.size()) {
    const models::DhFrame& cur = frames[branch.frames[start + count - 1]];
    const models::DhFrame& next = frames[branch.frames[start + count]];
    if (next.type != type || attached[branch.frames[start + count - 1]]) break;
    if (std::abs(cur.a_m) > kZeroLength_m) break;
    if (count > 1 && type == JointType::Revolute && std::abs(cur.d_m) > kZeroLength_m) break;
    r_acc = r_acc * cur.transform(0.0).linear();
    const Eigen::Vector3d axis = r_acc * Eigen::Vector3d::UnitZ();
    bool orthogonal = true;
    for (size_t k = 0; k < axes.size(); ++k) {
      const double cosine = std::abs(axis.dot(axes[k]));
      if (cosine >= kOrthogonal && cosine < kNearlyOrthogonal) {
        char text[64];
        std::snprintf(text, sizeof text, "%.3g", cosine);
        throw std::invalid_argument(
            model.source() + ": rows '" + frames[branch.frames[start + k]].name + "' and '" +
            next.name + "': joint axes at cos = " + text +
            " from a right angle, neither exactly orthogonal (one compound mobilizer) nor "
            "clearly not; write the twist alpha as an exact right angle (e.g. 90 deg), or use "
            "the per-dof conversion");
      }
      orthogonal = orthogonal && cosine < kOrthogonal;
    }
    if (!orthogonal) break;
    axes.push_back(axis);
    ++count;
  }
  if (type == JointType::Prismatic && count == 2) return 1;  // no two-axis translation mobilizer
  return count;
}

/// Frames that something is attached to (a segment, a point, a branch): a merged mobilizer must
/// not pass through them.
std::vector<bool> attachedFrames(const models::AvatarModel& m) {
  std::vector<bool> attached(m.frames().size(), false);
  for (const models::Segment& s : m.segments()) attached[s.frame] = true;
  for (const models::Point& p : m.points()) attached[p.frame] = true;
  for (const models::Branch& b : m.branches())
    if (b.parent_frame >= 0) attached[b.parent_frame] = true;
  return attached;
}

/// The mobilizer of the `count` DH rows of `branch` from index i, on body `parent_body` where the
/// frame before them has pose X_BP.
MobilizerPlan planMobilizer(const models::AvatarModel& m, const models::Branch& branch, size_t i,
                            int count, int parent_body, const Eigen::Isometry3d& X_BP) {
  using models::JointType;
  const auto& frames = m.frames();
  const int f = branch.frames[i];
  const JointType type = frames[f].type;
  MobilizerPlan plan;
  plan.parent_body = parent_body;
  std::vector<Eigen::Vector3d> axes;
  Eigen::Matrix3d r_acc = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d t_group = Eigen::Isometry3d::Identity();
  for (int j = 0; j < count; ++j) {
    const models::DhFrame& row = frames[branch.frames[i + j]];
    axes.push_back(r_acc * Eigen::Vector3d::UnitZ());
    r_acc = r_acc * row.transform(0.0).linear();
    t_group = t_group * row.transform(0.0);
    plan.frames.push_back(branch.frames[i + j]);
  }
  Eigen::Matrix3d r_f = Eigen::Matrix3d::Identity();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  plan.signs.assign(count, 1.0);
  if (type == JointType::Revolute) {
    c = frames[f].d_m * Eigen::Vector3d::UnitZ();  // slides along the first axis: commutes
    if (count == 1) {
      plan.kind = "Pin";
    } else {
      r_f.col(0) = axes[0];
      r_f.col(1) = axes[1];
      r_f.col(2) = axes[0].cross(axes[1]);
      if (count == 2) {
        plan.kind = "Universal";
      } else {
        plan.kind = "Gimbal";
        plan.signs[2] = r_f.col(2).dot(axes[2]) > 0.0 ? 1.0 : -1.0;
      }
    }
  } else if (count == 1) {
    plan.kind = "Slider";  // Simbody slides along F's x: turn x onto the DH z axis
    r_f << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  } else {
    plan.kind = "Translation";
    r_f.col(0) = axes[0];
    r_f.col(1) = axes[1];
    r_f.col(2) = axes[0].cross(axes[1]);
    plan.signs[2] = r_f.col(2).dot(axes[2]) > 0.0 ? 1.0 : -1.0;
  }
  const Eigen::Isometry3d X_prevF = translation(c) * rotation(r_f);
  plan.X_PF = X_BP * X_prevF;
  plan.X_BM = (X_prevF.inverse() * t_group).inverse();
  return plan;
}

}  // namespace

AvatarTreePlan planAvatarTree(const models::AvatarModel& m, Conversion conversion) {
  using models::JointType;
  const auto& frames = m.frames();
  const int n = static_cast<int>(frames.size());
  const std::vector<bool> attached = attachedFrames(m);

  AvatarTreePlan tree;
  tree.frame_body.assign(n, -1);
  tree.X_BF.assign(n, Eigen::Isometry3d::Identity());
  tree.dof_sign.assign(m.numDofs(), 1.0);
  auto bodyOf = [&](int frame) { return frame < 0 ? 0 : tree.frame_body[frame]; };
  auto poseOf = [&](int frame) {
    return frame < 0 ? Eigen::Isometry3d::Identity() : tree.X_BF[frame];
  };
  for (const models::Branch& branch : m.branches()) {
    int prev = branch.parent_frame;
    size_t i = 0;
    while (i < branch.frames.size()) {
      const int f = branch.frames[i];
      if (frames[f].type == JointType::Fixed) {
        tree.frame_body[f] = bodyOf(prev);
        tree.X_BF[f] = poseOf(prev) * frames[f].transform(0.0);
        prev = f;
        ++i;
        continue;
      }
      const int count = groupLength(m, branch, i, attached, conversion);
      MobilizerPlan plan = planMobilizer(m, branch, i, count, bodyOf(prev), poseOf(prev));
      const int body = static_cast<int>(tree.mobilizers.size()) + 1;
      for (int j = 0; j < count; ++j) {
        const int fj = branch.frames[i + j];
        tree.dof_sign[frames[fj].dof] = plan.signs[j];
      }
      const int last = branch.frames[i + count - 1];
      tree.frame_body[last] = body;
      tree.X_BF[last] = Eigen::Isometry3d::Identity();
      tree.mobilizers.push_back(std::move(plan));
      prev = last;
      i += count;
    }
  }
  return tree;
}

BodyMassProperties lumpBodyMasses(const models::AvatarModel& m, const AvatarTreePlan& tree,
                                  const std::vector<EquipmentItem>& equipment,
                                  std::vector<MobilizerInfo>& infos) {
  const size_t nb = tree.mobilizers.size() + 1;
  BodyMassProperties bodies;
  std::vector<double>& mass = bodies.mass_kg;
  std::vector<Eigen::Vector3d>& first_moment = bodies.first_moment_kg_m;
  std::vector<Eigen::Matrix3d>& inertia_o = bodies.inertia_kg_m2;
  mass.assign(nb, 0.0);
  first_moment.assign(nb, Eigen::Vector3d::Zero());
  inertia_o.assign(nb, Eigen::Matrix3d::Zero());
  auto lump = [&](int frame, double mass_kg, const Eigen::Vector3d& com_F,
                  const Eigen::Matrix3d& i_com_F) {
    const int b = tree.frame_body[frame];
    const Eigen::Isometry3d& X = tree.X_BF[frame];
    const Eigen::Vector3d com = X * com_F;
    const Eigen::Matrix3d i_com = X.linear() * i_com_F * X.linear().transpose();
    mass[b] += mass_kg;
    first_moment[b] += mass_kg * com;
    inertia_o[b] += inertiaAboutOrigin(mass_kg, com, i_com);
    return b;
  };
  infos.resize(tree.mobilizers.size());
  for (size_t s = 0; s < m.segments().size(); ++s) {
    const models::Segment& seg = m.segments()[s];
    const int b = lump(seg.frame, seg.mass_kg, seg.com_m, seg.inertia_kg_m2);
    if (b > 0) infos[b - 1].segments.push_back(static_cast<int>(s));
  }
  for (const EquipmentItem& item : equipment) {
    const int s = m.findSegment(item.segment);
    if (s < 0) {
      throw std::invalid_argument("equipment '" + item.name + "': unknown segment '" +
                                  item.segment + "'");
    }
    if (!std::isfinite(item.mass_kg) || item.mass_kg <= 0.0 || !item.com_m.allFinite() ||
        !item.inertia_kg_m2.allFinite()) {
      throw std::invalid_argument("equipment '" + item.name +
                                  "': mass = " + std::to_string(item.mass_kg) +
                                  " kg must be positive, CoM and inertia finite");
    }
    lump(m.segments()[s].frame, item.mass_kg, item.com_m, item.inertia_kg_m2);
  }
  return bodies;
}

}  // namespace dhsim::engine
