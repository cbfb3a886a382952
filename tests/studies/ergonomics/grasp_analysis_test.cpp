// Static grasp torques: a planar two-link finger against the hand-computed J^T F, the 105-DOF hand
// against inverse dynamics with the same point loads, and `dhsim grasp` as a user runs it.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "models/avatar_scaling.h"
#include "studies/ergonomics/grasp_analysis.h"
#include "tests/engine/test_models.h"
#include "tests/studies/study_test_support.h"

namespace dhsim::studies {
namespace {

TEST(GraspAnalysis, PlanarFingerTorquesEqualTheHandComputedJacobianTranspose) {
  const double l1 = 0.045, l2 = 0.025;  // proximal and middle phalanx, m
  const engine::AvatarSystem finger(test::planarArm(l1, l2, 0.0, 1.9));
  SimTK::State state = finger.makeState();
  const double q1 = 0.5, q2 = 0.7;
  finger.setQ(state, Eigen::Vector2d(q1, q2));
  const Eigen::Vector3d f(-3.0, 4.0, 0.0);  // N, on the fingertip
  const Eigen::VectorXd tau = staticContactTorques(finger, state, {{"tip", f}});
  // p = (l1 c1 + l2 c12, l1 s1 + l2 s12): J = [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2
  // c12]]
  const double s1 = std::sin(q1), c1 = std::cos(q1), s12 = std::sin(q1 + q2),
               c12 = std::cos(q1 + q2);
  const double tau1 = -((-l1 * s1 - l2 * s12) * f.x() + (l1 * c1 + l2 * c12) * f.y());
  const double tau2 = -((-l2 * s12) * f.x() + (l2 * c12) * f.y());
  EXPECT_NEAR(tau[0], tau1, 1e-14);
  EXPECT_NEAR(tau[1], tau2, 1e-14);
}

TEST(GraspAnalysis, HandTorquesEqualInverseDynamicsWithTheContactLoads) {
  auto model = std::make_shared<const models::AvatarModel>(
      models::scaleAvatar(models::loadAvatarDescription(models::builtinAvatarPath(true)),
                          models::presetBody(models::Sex::Male, 50)));
  const engine::AvatarSystem avatar(model);
  SimTK::State state = avatar.makeState();
  Eigen::VectorXd q = model->neutralPosture();
  for (const char* finger : {"index", "middle", "ring", "little"}) {
    q[model->dofIndex(std::string(finger) + "_mcp_flexion_r")] = 0.8;
    q[model->dofIndex(std::string(finger) + "_pip_flexion_r")] = 1.0;
    q[model->dofIndex(std::string(finger) + "_dip_flexion_r")] = 0.5;
  }
  q[model->dofIndex("shoulder_flexion_r")] = 0.9;
  avatar.setQ(state, q);
  std::vector<ContactForce> contacts;
  std::vector<engine::PointForce> loads;
  int k = 0;
  for (const char* pad : {"index_distal_pad_r", "index_middle_pad_r", "middle_proximal_pad_r",
                          "ring_distal_pad_r", "little_middle_pad_r", "thumb_distal_pad_r"}) {
    const Eigen::Vector3d f(1.0 + k, -0.5 * k, 2.0 - k);
    contacts.push_back({pad, f});
    loads.push_back({model->findPoint(pad), f});
    ++k;
  }
  const Eigen::VectorXd tau = staticContactTorques(avatar, state, contacts);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(avatar.numDofs());
  const Eigen::VectorXd by_dynamics =
      avatar.inverseDynamics(state, zero, loads) - avatar.inverseDynamics(state, zero);
  EXPECT_LT((tau - by_dynamics).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NE(tau[model->dofIndex("index_dip_flexion_r")], 0.0);
  EXPECT_NE(tau[model->dofIndex("shoulder_flexion_r")], 0.0);  // the task through the arm
  EXPECT_EQ(tau[model->dofIndex("elbow_flexion_l")], 0.0);
  EXPECT_THROW(staticContactTorques(avatar, state, {{"nail_r", Eigen::Vector3d::Zero()}}),
               std::invalid_argument);
}

TEST(GraspCommand, LeverGraspReportsFingerAndArmLoads) {
  const auto dir = test::freshDir("grasp", false);
  const test::CommandRun run = test::runDhsim("grasp --scenario lever-grasp --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["posture"]["status"], "reached");
  for (const char* dof :
       {"index_dip_flexion_r", "wrist_flexion_r", "elbow_flexion_r", "shoulder_flexion_r"}) {
    ASSERT_TRUE(j["joints"].contains(dof)) << dof;
    EXPECT_GE(j["joints"][dof]["pct"].get<double>(), 0.0);
  }
  EXPECT_NEAR(j["contact_force_N"][0].get<double>(), 5.0, 1e-6);  // the 5 N pull
  EXPECT_TRUE(j["warnings"].is_array());
  EXPECT_TRUE(std::filesystem::exists(dir / "posture.glb"));
  const test::CommandRun bad =
      test::runDhsim("grasp --scenario cab --out " + dir.string() + "_bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("grasp: missing section"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace dhsim::studies
