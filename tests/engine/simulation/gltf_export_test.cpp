// glTF export re-imports through assimp with one node per segment and the motion's duration.

#include <gtest/gtest.h>

#include <Simbody.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <filesystem>

#include "engine/simulation/gltf_export.h"
#include "tests/engine/builtin_avatars.h"

namespace dhsim::engine {
namespace {

std::shared_ptr<const models::AvatarModel> maleModel() {
  return test::builtinAvatar(false);
}

const aiNode* findNode(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i) {
    if (const aiNode* found = findNode(node->mChildren[i], name)) return found;
  }
  return nullptr;
}

TEST(GltfExport, PoseHasOneMeshNodePerSegmentAtItsPlace) {
  const AvatarSystem avatar(maleModel());
  const std::string path = (std::filesystem::temp_directory_path() / "dhsim_pose.glb").string();
  exportPoseGlb(avatar, avatar.model().neutralPosture(), path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  EXPECT_EQ(scene->mNumMeshes, avatar.model().segments().size());
  SimTK::State state = avatar.makeState();
  for (const models::Segment& seg : avatar.model().segments()) {
    const aiNode* node = findNode(scene->mRootNode, seg.name);
    ASSERT_NE(node, nullptr) << seg.name;
    EXPECT_EQ(node->mNumMeshes, 1u);
    // The node's translation (relative to the z-up root) is the frame origin in ground.
    const Eigen::Vector3d p = avatar.framePose(state, seg.frame).translation();
    EXPECT_NEAR(node->mTransformation.a4, p.x(), 1e-6) << seg.name;
    EXPECT_NEAR(node->mTransformation.b4, p.y(), 1e-6) << seg.name;
    EXPECT_NEAR(node->mTransformation.c4, p.z(), 1e-6) << seg.name;
  }
}

TEST(GltfExport, EquipmentIsABoxOfItsSizeAtItsCentreOfMassMovingWithItsSegment) {
  const auto model = maleModel();
  AvatarSystemOptions options;
  EquipmentItem pack;
  pack.name = "backpack";
  pack.segment = "thorax_upper";
  pack.mass_kg = 30.0;
  pack.com_m = Eigen::Vector3d(-0.12, 0.02, 0.05);
  pack.size_m = Eigen::Vector3d(0.25, 0.35, 0.50);
  EquipmentItem unseen = pack;  // no display size: weight only, nothing drawn
  unseen.name = "plate";
  unseen.size_m.setZero();
  options.equipment = {pack, unseen};
  const AvatarSystem avatar(model, Conversion::Merged, options);
  const std::string path =
      (std::filesystem::temp_directory_path() / "dhsim_pose_pack.glb").string();
  Eigen::VectorXd q = model->neutralPosture();
  q[model->dofIndex("spine1_flexion")] = 0.3;  // the trunk leans forward, the pack with it
  exportPoseGlb(avatar, q, path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  EXPECT_EQ(scene->mNumMeshes, model->segments().size() + 1);
  EXPECT_EQ(findNode(scene->mRootNode, "plate"), nullptr);
  const aiNode* node = findNode(scene->mRootNode, "backpack");
  ASSERT_NE(node, nullptr);
  ASSERT_NE(node->mParent, nullptr);
  EXPECT_STREQ(node->mParent->mName.C_Str(), "thorax_upper");
  ASSERT_EQ(node->mNumMeshes, 1u);
  const aiMesh* box = scene->mMeshes[node->mMeshes[0]];
  ASSERT_EQ(box->mNumFaces, 12u);
  // Its vertices, carried to the ground frame, are the box of the pack's size about its centre of
  // mass, turned as the segment has turned from the neutral posture.
  SimTK::State state = avatar.makeState();
  avatar.setQ(state, model->neutralPosture());
  const int frame = model->segments()[model->findSegment("thorax_upper")].frame;
  const Eigen::Matrix3d R_neutral = avatar.framePose(state, frame).linear();
  avatar.setQ(state, q);
  const Eigen::Isometry3d X_GF = avatar.framePose(state, frame);
  const Eigen::Vector3d centre_G = X_GF * pack.com_m;
  const Eigen::Matrix3d R_turn = X_GF.linear() * R_neutral.transpose();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  aiMatrix4x4 X_GB = node->mParent->mTransformation * node->mTransformation;
  for (unsigned v = 0; v < box->mNumVertices; ++v) {
    const aiVector3D p = X_GB * box->mVertices[v];
    const Eigen::Vector3d local = R_turn.transpose() * (Eigen::Vector3d(p.x, p.y, p.z) - centre_G);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  EXPECT_LT((hi - lo - pack.size_m).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((hi + lo).cwiseAbs().maxCoeff(), 1e-5);
  // Each face's normal points out of the box.
  for (unsigned f = 0; f < box->mNumFaces; ++f) {
    const aiFace& face = box->mFaces[f];
    const aiVector3D a = box->mVertices[face.mIndices[0]], b = box->mVertices[face.mIndices[1]],
                     c = box->mVertices[face.mIndices[2]];
    const aiVector3D n = (b - a) ^ (c - a);
    const aiVector3D middle = (a + b + c) / 3.0f;
    EXPECT_GT(n * middle, 0.0f) << "face " << f;
  }
}

TEST(GltfExport, MotionDurationEqualsTheTrajectory) {
  const AvatarSystem avatar(maleModel());
  Trajectory motion({"q/knee_flexion_r", "q/shoulder_flexion_l"});
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.25 + i / 20.0;
    Eigen::VectorXd row(2);
    row << 1.2 * std::sin(t), 0.5 * t;
    motion.append(t, row);
  }
  const std::string path = (std::filesystem::temp_directory_path() / "dhsim_motion.glb").string();
  exportMotionGlb(avatar, motion, path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  const aiAnimation* anim = scene->mAnimations[0];
  EXPECT_NEAR(anim->mDuration / anim->mTicksPerSecond, motion.duration_s(), 1e-3);
  EXPECT_EQ(anim->mNumChannels, avatar.model().segments().size());
  // The shank turns with the knee: its last rotation key differs from the first.
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    if (std::string(ch->mNodeName.C_Str()) != "shank_r") continue;
    ASSERT_EQ(ch->mNumRotationKeys, 31u);
    const aiQuaternion a = ch->mRotationKeys[0].mValue, b = ch->mRotationKeys[30].mValue;
    const double dot = std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
    const double angle = 2.0 * std::acos(std::min(1.0, dot));
    EXPECT_GT(angle, 0.1);
  }
  EXPECT_THROW(exportMotionGlb(avatar, Trajectory({"q/knee_flexion_r"}), path),
               std::invalid_argument);
}

}  // namespace
}  // namespace dhsim::engine
