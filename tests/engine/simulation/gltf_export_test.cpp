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
