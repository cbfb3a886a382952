#include "engine/simulation/gltf_export.h"

#include <Simbody.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

namespace dhsim::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kAround = 16;  ///< capsule vertices around the axis
constexpr int kRings = 6;    ///< rings per hemisphere
constexpr double kTicksPerSecond = 1000.0;

aiVector3D toAi(const Eigen::Vector3d& v) {
  return aiVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z()));
}

aiMatrix4x4 toAi(const Eigen::Isometry3d& x) {
  const Eigen::Matrix4d m = x.matrix();
  aiMatrix4x4 out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i][j] = static_cast<float>(m(i, j));
  return out;
}

/// A capsule from p0 to p1 of radius r, in the segment's frame.
aiMesh* makeCapsule(const std::string& name, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                    double r) {
  Eigen::Vector3d e = p1 - p0;
  const double length = e.norm();
  e = length > 1e-9 ? Eigen::Vector3d(e / length) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d helper =
      std::abs(e.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = e.cross(helper).normalized(), v = e.cross(u);

  auto* mesh = new aiMesh();
  mesh->mName = name;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = 0;
  const int rings = 2 * kRings + 2;  // lower hemisphere rings, then upper, poles included
  mesh->mNumVertices = rings * (kAround + 1);
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  mesh->mNormals = new aiVector3D[mesh->mNumVertices];
  int idx = 0;
  for (int ring = 0; ring < rings; ++ring) {
    const bool upper = ring > kRings;
    const int k = upper ? ring - 1 : ring;  // polar index 0..2*kRings
    const double phi = -kPi / 2 + kPi * k / (2.0 * kRings);
    const Eigen::Vector3d centre = upper ? p1 : p0;
    for (int a = 0; a <= kAround; ++a) {
      const double th = 2.0 * kPi * a / kAround;
      const Eigen::Vector3d n =
          std::cos(phi) * (std::cos(th) * u + std::sin(th) * v) + std::sin(phi) * e;
      mesh->mVertices[idx] = toAi(centre + r * n);
      mesh->mNormals[idx] = toAi(n);
      ++idx;
    }
  }
  mesh->mNumFaces = (rings - 1) * kAround * 2;
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  int f = 0;
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int a = 0; a < kAround; ++a) {
      const unsigned i0 = ring * (kAround + 1) + a, i1 = i0 + 1, i2 = i0 + kAround + 1, i3 = i2 + 1;
      const unsigned tri[2][3] = {{i0, i1, i3}, {i0, i3, i2}};
      for (const auto& t : tri) {
        aiFace& face = mesh->mFaces[f++];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3]{t[0], t[1], t[2]};
      }
    }
  }
  return mesh;
}

/// A box of edge lengths `size` centred on the origin, axis-aligned, with flat-face normals.
aiMesh* makeBox(const std::string& name, const Eigen::Vector3d& size, unsigned material) {
  auto* mesh = new aiMesh();
  mesh->mName = name;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = material;
  mesh->mNumVertices = 24;
  mesh->mVertices = new aiVector3D[24];
  mesh->mNormals = new aiVector3D[24];
  mesh->mNumFaces = 12;
  mesh->mFaces = new aiFace[12];
  const Eigen::Vector3d half = 0.5 * size;
  unsigned v = 0, f = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal[axis] = sign;
      const unsigned first = v;
      for (const auto& [ua, ub] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        Eigen::Vector3d corner;
        corner[axis] = sign * half[axis];
        corner[a] = ua * half[a];
        corner[b] = sign * ub * half[b];  // counter-clockwise seen from outside
        mesh->mVertices[v] = toAi(corner);
        mesh->mNormals[v] = toAi(normal);
        ++v;
      }
      for (const auto& tri : {std::array<unsigned, 3>{0, 1, 2}, {0, 2, 3}}) {
        aiFace& face = mesh->mFaces[f++];
        face.mNumIndices = 3;
        face.mIndices = new unsigned[3]{first + tri[0], first + tri[1], first + tri[2]};
      }
    }
  }
  return mesh;
}

/// Ground-frame poses X_GF of every segment's frame for posture q.
std::vector<Eigen::Isometry3d> segmentPoses(const AvatarSystem& avatar, SimTK::State& state,
                                            const Eigen::VectorXd& q) {
  avatar.setQ(state, q);
  std::vector<Eigen::Isometry3d> poses;
  for (const models::Segment& seg : avatar.model().segments()) {
    poses.push_back(avatar.framePose(state, seg.frame));
  }
  return poses;
}

aiMaterial* colourMaterial(const aiColor4D& colour) {
  auto* material = new aiMaterial();
  material->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  return material;
}

/// A scene with one capsule node per segment under a root that turns z-up into glTF's y-up, and
/// each piece of equipment with a display size as a box node under its segment's node: at its
/// centre of mass, its edges along the ground axes in the neutral posture (as its size is given).
std::unique_ptr<aiScene> buildScene(const AvatarSystem& avatar,
                                    const std::vector<Eigen::Isometry3d>& poses) {
  const auto& segments = avatar.model().segments();
  std::vector<const EquipmentItem*> boxes;
  for (const EquipmentItem& item : avatar.options().equipment)
    if (item.size_m.minCoeff() > 0.0 && avatar.model().findSegment(item.segment) >= 0)
      boxes.push_back(&item);
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 2;
  scene->mMaterials = new aiMaterial*[2];
  scene->mMaterials[0] = colourMaterial(aiColor4D(0.80f, 0.62f, 0.50f, 1.0f));  // skin
  scene->mMaterials[1] = colourMaterial(aiColor4D(0.33f, 0.37f, 0.24f, 1.0f));  // equipment

  scene->mNumMeshes = static_cast<unsigned>(segments.size() + boxes.size());
  scene->mMeshes = new aiMesh*[scene->mNumMeshes];
  scene->mRootNode = new aiNode("dhsim_avatar");
  Eigen::Isometry3d z_up_to_y_up = Eigen::Isometry3d::Identity();
  z_up_to_y_up.linear() = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  scene->mRootNode->mTransformation = toAi(z_up_to_y_up);
  scene->mRootNode->mNumChildren = static_cast<unsigned>(segments.size());
  scene->mRootNode->mChildren = new aiNode*[segments.size()];
  for (size_t s = 0; s < segments.size(); ++s) {
    const models::Segment& seg = segments[s];
    scene->mMeshes[s] = makeCapsule(seg.name, seg.proximal_m, seg.distal_m, seg.radius_m);
    auto* node = new aiNode(seg.name);
    node->mParent = scene->mRootNode;
    node->mTransformation = toAi(poses[s]);
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(s)};
    scene->mRootNode->mChildren[s] = node;
  }
  if (boxes.empty()) return scene;

  SimTK::State state = avatar.makeState();
  const std::vector<Eigen::Isometry3d> neutral =
      segmentPoses(avatar, state, avatar.model().neutralPosture());
  std::vector<std::vector<aiNode*>> children(segments.size());
  for (size_t k = 0; k < boxes.size(); ++k) {
    const EquipmentItem& item = *boxes[k];
    const auto s = static_cast<size_t>(avatar.model().findSegment(item.segment));
    const unsigned mesh = static_cast<unsigned>(segments.size() + k);
    scene->mMeshes[mesh] = makeBox(item.name, item.size_m, 1);
    Eigen::Isometry3d X_FB = Eigen::Isometry3d::Identity();
    X_FB.linear() = neutral[s].linear().transpose();
    X_FB.translation() = item.com_m;
    auto* node = new aiNode(item.name);
    node->mParent = scene->mRootNode->mChildren[s];
    node->mTransformation = toAi(X_FB);
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{mesh};
    children[s].push_back(node);
  }
  for (size_t s = 0; s < segments.size(); ++s) {
    if (children[s].empty()) continue;
    aiNode* parent = scene->mRootNode->mChildren[s];
    parent->mNumChildren = static_cast<unsigned>(children[s].size());
    parent->mChildren = new aiNode*[children[s].size()];
    std::copy(children[s].begin(), children[s].end(), parent->mChildren);
  }
  return scene;
}

void writeGlb(const aiScene& scene, const std::string& path) {
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, "glb2", path) != aiReturn_SUCCESS) {
    throw std::runtime_error("cannot write " + path + ": " + exporter.GetErrorString());
  }
}

}  // namespace

void exportPoseGlb(const AvatarSystem& avatar, const Eigen::VectorXd& q, const std::string& path) {
  SimTK::State state = avatar.makeState();
  std::unique_ptr<aiScene> scene = buildScene(avatar, segmentPoses(avatar, state, q));
  writeGlb(*scene, path);
}

void exportMotionGlb(const AvatarSystem& avatar, const Trajectory& motion,
                     const std::string& path) {
  if (motion.numRows() < 1) throw std::invalid_argument("exportMotionGlb: the trajectory is empty");
  const models::AvatarModel& model = avatar.model();
  std::vector<int> column_of_dof(model.numDofs(), -1);
  for (int k = 0; k < model.numDofs(); ++k)
    column_of_dof[k] = motion.findColumn("q/" + model.dof(k).name);

  SimTK::State state = avatar.makeState();
  const Eigen::VectorXd neutral = model.neutralPosture();
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  for (int r = 0; r < motion.numRows(); ++r) {
    Eigen::VectorXd q = neutral;
    for (int k = 0; k < model.numDofs(); ++k) {
      if (column_of_dof[k] >= 0) q[k] = motion.value(r, column_of_dof[k]);
    }
    frames.push_back(segmentPoses(avatar, state, q));
  }
  std::unique_ptr<aiScene> scene = buildScene(avatar, frames.front());

  const size_t nseg = model.segments().size();
  const unsigned nkeys = static_cast<unsigned>(motion.numRows());
  auto* anim = new aiAnimation();
  anim->mName = "motion";
  anim->mTicksPerSecond = kTicksPerSecond;
  anim->mDuration = motion.duration_s() * kTicksPerSecond;
  anim->mNumChannels = static_cast<unsigned>(nseg);
  anim->mChannels = new aiNodeAnim*[nseg];
  const double t0 = motion.time_s().front();
  for (size_t s = 0; s < nseg; ++s) {
    auto* channel = new aiNodeAnim();
    channel->mNodeName = model.segments()[s].name;
    channel->mNumPositionKeys = channel->mNumRotationKeys = channel->mNumScalingKeys = nkeys;
    channel->mPositionKeys = new aiVectorKey[nkeys];
    channel->mRotationKeys = new aiQuatKey[nkeys];
    channel->mScalingKeys = new aiVectorKey[nkeys];
    for (unsigned r = 0; r < nkeys; ++r) {
      const double ticks = (motion.time_s()[r] - t0) * kTicksPerSecond;
      const Eigen::Isometry3d& x = frames[r][s];
      const Eigen::Quaterniond quat(x.linear());
      channel->mPositionKeys[r] = aiVectorKey(ticks, toAi(x.translation()));
      channel->mRotationKeys[r] = aiQuatKey(
          ticks, aiQuaternion(static_cast<float>(quat.w()), static_cast<float>(quat.x()),
                              static_cast<float>(quat.y()), static_cast<float>(quat.z())));
      channel->mScalingKeys[r] = aiVectorKey(ticks, aiVector3D(1.0f, 1.0f, 1.0f));
    }
    anim->mChannels[s] = channel;
  }
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation* [1] { anim };
  writeGlb(*scene, path);
}

}  // namespace dhsim::engine
