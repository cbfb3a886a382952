// Kinematics of the Simbody conversion (points, CoM, mass, frame poses, point Jacobians and
// velocities) against the textbook DH product (tests/engine/dh_reference), for the built-in 55- and
// 105-DOF avatars and both conversions; PerDof against Merged; the reference's derivatives against
// finite differences.

#include <Simbody.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "models/avatar_scaling.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/multibody/dh_reference.h"

namespace dhsim::test {
namespace {

using engine::AvatarSystem;
using engine::Conversion;
using models::AvatarModel;

constexpr int kPostures = 100;

/// Largest error seen and where; `where` is only formatted for a new maximum.
struct WorstError {
  double value = 0.0;
  std::string where;
  void update(double error, const std::function<std::string()>& where_fn) {
    if (error > value || std::isnan(error)) {
      value = std::isnan(error) ? INFINITY : error;
      where = where_fn();
    }
  }
};

class AvatarKinematicsTest : public ::testing::TestWithParam<AvatarCase> {
 protected:
  const AvatarSystem& system() const {
    return builtinSystem(GetParam().with_hands, GetParam().conversion);
  }
  std::string label() const { return caseName({GetParam(), 0}); }
};

/// Ground positions of every named point and the whole-body CoM equal the DH product; total mass
/// equals the segments' sum and the body mass; getQ returns what setQ set.
TEST_P(AvatarKinematicsTest, PointsComAndMassMatchDhProduct) {
  const AvatarSystem& sys = system();
  const AvatarModel& model = sys.model();
  const DhReference ref(model);
  ASSERT_EQ(ref.numDofs(), model.numDofs());
  ASSERT_EQ(sys.numDofs(), model.numDofs());
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(GetParam().with_hands ? 3105 : 3055);
  WorstError point_err, com_err, q_err;
  double max_abs_p = 0.0;
  for (int s = 0; s < kPostures; ++s) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    sys.setQ(state, q);
    q_err.update((sys.getQ(state) - q).cwiseAbs().maxCoeff(), [] { return std::string("getQ"); });
    const DhPoses poses = ref.poses(q);
    for (int p = 0; p < static_cast<int>(model.points().size()); ++p) {
      const Eigen::Vector3d p_ref = ref.pointPosition(poses, p);
      max_abs_p = std::max(max_abs_p, p_ref.norm());
      const double e = (sys.pointPosition(state, p) - p_ref).norm() / std::max(1.0, p_ref.norm());
      point_err.update(e, [&] { return model.points()[p].name + " posture " + std::to_string(s); });
    }
    const Eigen::Vector3d com_ref = ref.centerOfMass(poses);
    com_err.update((sys.centerOfMass(state) - com_ref).norm() / std::max(1.0, com_ref.norm()),
                   [&] { return "posture " + std::to_string(s); });
  }
  const double mass_err = std::abs(sys.totalMass_kg() - ref.totalMass_kg()) / ref.totalMass_kg();
  std::printf(
      "[measure] %s over %d postures, %zu points (|p| up to %.2f m): point %.2e m (%s), "
      "CoM %.2e m, mass %.2e rel, getQ %.2e\n",
      label().c_str(), kPostures, model.points().size(), max_abs_p, point_err.value,
      point_err.where.c_str(), com_err.value, mass_err, q_err.value);
  EXPECT_LE(point_err.value, 1e-12) << point_err.where;
  EXPECT_LE(com_err.value, 1e-12) << com_err.where;
  EXPECT_LE(mass_err, 1e-14);
  EXPECT_EQ(q_err.value, 0.0);
  EXPECT_NEAR(ref.totalMass_kg(), model.body().mass_kg, 1e-9 * model.body().mass_kg);
}

/// Every frame the conversion keeps equals A_i; frames inside merged joints throw.
TEST_P(AvatarKinematicsTest, FramePosesMatchDhProduct) {
  const AvatarSystem& sys = system();
  const AvatarModel& model = sys.model();
  const DhReference ref(model);
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(GetParam().with_hands ? 4105 : 4055);
  WorstError rot_err, pos_err;
  int hidden = 0;
  for (int f = 0; f < ref.numFrames(); ++f) {
    if (sys.bodyOfFrame(f) < 0) ++hidden;
  }
  for (int s = 0; s < kPostures; ++s) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    sys.setQ(state, q);
    const DhPoses poses = ref.poses(q);
    for (int f = 0; f < ref.numFrames(); ++f) {
      if (sys.bodyOfFrame(f) < 0) {
        if (s == 0) {
          EXPECT_THROW(sys.framePose(state, f), std::exception) << model.frames()[f].name;
        }
        continue;
      }
      const Eigen::Isometry3d x = sys.framePose(state, f);
      const Matrix4& a = poses.frame[f];
      auto where = [&] { return model.frames()[f].name + " posture " + std::to_string(s); };
      rot_err.update((x.linear() - a.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), where);
      pos_err.update((x.translation() - a.topRightCorner<3, 1>()).norm() /
                         std::max(1.0, a.topRightCorner<3, 1>().norm()),
                     where);
    }
  }
  std::printf(
      "[measure] %s frame poses (%d of %d frames hidden in merged joints): rotation %.2e "
      "(%s), origin %.2e m (%s)\n",
      label().c_str(), hidden, ref.numFrames(), rot_err.value, rot_err.where.c_str(), pos_err.value,
      pos_err.where.c_str());
  if (GetParam().conversion == Conversion::PerDof) {
    EXPECT_EQ(hidden, 0);
  }
  EXPECT_LE(rot_err.value, 1e-12) << rot_err.where;
  EXPECT_LE(pos_err.value, 1e-12) << pos_err.where;
}

/// Point Jacobians d p_G/dq from Simbody equal the reference's from dA/dq, and point velocities
/// equal J qdot.
TEST_P(AvatarKinematicsTest, PointJacobiansAndVelocitiesMatchDhDerivatives) {
  const AvatarSystem& sys = system();
  const AvatarModel& model = sys.model();
  const DhReference ref(model);
  const int n = model.numDofs();
  SimTK::State state = sys.makeState();
  std::mt19937_64 rng(GetParam().with_hands ? 5105 : 5055);
  WorstError jac_err, vel_err;
  double max_jac = 0.0;
  for (int s = 0; s < kPostures; ++s) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    Eigen::VectorXd qd(n);
    for (int k = 0; k < n; ++k) qd[k] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    sys.setQ(state, q);
    sys.setU(state, qd);
    const DhPoses poses = ref.poses(q);
    for (int p = 0; p < static_cast<int>(model.points().size()); ++p) {
      const Eigen::MatrixXd j_ref = ref.pointJacobian(poses, p);
      const Eigen::MatrixXd j_sim = sys.pointJacobian(state, p);
      max_jac = std::max(max_jac, j_ref.cwiseAbs().maxCoeff());
      Eigen::Index row = 0, col = 0;
      const double e = (j_sim - j_ref).cwiseAbs().maxCoeff(&row, &col);
      jac_err.update(e, [&] {
        return model.points()[p].name + " wrt " + model.dof(int(col)).name + " posture " +
               std::to_string(s);
      });
      const Eigen::Vector3d v_ref = j_ref * qd;
      vel_err.update((sys.pointVelocity(state, p) - v_ref).norm() / std::max(1.0, v_ref.norm()),
                     [&] { return model.points()[p].name + " posture " + std::to_string(s); });
    }
  }
  std::printf(
      "[measure] %s point Jacobians (entries up to %.2f m/rad): %.2e (%s); velocities "
      "%.2e m/s (%s)\n",
      label().c_str(), max_jac, jac_err.value, jac_err.where.c_str(), vel_err.value,
      vel_err.where.c_str());
  EXPECT_LE(jac_err.value, 1e-12) << jac_err.where;
  EXPECT_LE(vel_err.value, 1e-12) << vel_err.where;
}

INSTANTIATE_TEST_SUITE_P(Builtin, AvatarKinematicsTest,
                         ::testing::Values(AvatarCase{false, Conversion::PerDof},
                                           AvatarCase{false, Conversion::Merged},
                                           AvatarCase{true, Conversion::PerDof},
                                           AvatarCase{true, Conversion::Merged}),
                         caseName);

class ConversionCrossCheckTest : public ::testing::TestWithParam<bool> {};

/// The same q through PerDof and Merged gives the same points, Jacobians, mass matrix and inverse
/// dynamics; Merged has fewer bodies.
TEST_P(ConversionCrossCheckTest, PerDofAndMergedAgree) {
  const AvatarSystem& per_dof = builtinSystem(GetParam(), Conversion::PerDof);
  const AvatarSystem& merged = builtinSystem(GetParam(), Conversion::Merged);
  const AvatarModel& model = per_dof.model();
  const int n = model.numDofs();
  EXPECT_LT(merged.numBodies(), per_dof.numBodies());
  SimTK::State s_per = per_dof.makeState(), s_mer = merged.makeState();
  std::mt19937_64 rng(GetParam() ? 6105 : 6055);
  WorstError point_err, jac_err, mass_err, tau_err;
  for (int s = 0; s < kPostures; ++s) {
    const Eigen::VectorXd q = randomPosture(model, rng);
    Eigen::VectorXd qd(n), qdd(n);
    for (int k = 0; k < n; ++k) {
      qd[k] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
      qdd[k] = std::uniform_real_distribution<double>(-10.0, 10.0)(rng);
    }
    per_dof.setQ(s_per, q);
    merged.setQ(s_mer, q);
    per_dof.setU(s_per, qd);
    merged.setU(s_mer, qd);
    const std::string posture = "posture " + std::to_string(s);
    for (int p = 0; p < static_cast<int>(model.points().size()); ++p) {
      const Eigen::Vector3d a = per_dof.pointPosition(s_per, p);
      point_err.update((merged.pointPosition(s_mer, p) - a).norm() / std::max(1.0, a.norm()),
                       [&] { return model.points()[p].name + " " + posture; });
      jac_err.update(
          (merged.pointJacobian(s_mer, p) - per_dof.pointJacobian(s_per, p)).cwiseAbs().maxCoeff(),
          [&] { return model.points()[p].name + " " + posture; });
    }
    const Eigen::MatrixXd m_per = per_dof.massMatrix(s_per);
    mass_err.update((merged.massMatrix(s_mer) - m_per).norm() / m_per.norm(),
                    [&] { return posture; });
    const Eigen::VectorXd tau_per = per_dof.inverseDynamics(s_per, qdd);
    tau_err.update((merged.inverseDynamics(s_mer, qdd) - tau_per).norm() / tau_per.norm(),
                   [&] { return posture; });
  }
  std::printf(
      "[measure] %d DOFs PerDof (%d bodies) vs Merged (%d bodies) over %d postures: points "
      "%.2e m, Jacobians %.2e, M %.2e rel, inverse dynamics %.2e rel\n",
      n, per_dof.numBodies(), merged.numBodies(), kPostures, point_err.value, jac_err.value,
      mass_err.value, tau_err.value);
  EXPECT_LE(point_err.value, 1e-12) << point_err.where;
  EXPECT_LE(jac_err.value, 1e-12) << jac_err.where;
  EXPECT_LE(mass_err.value, 1e-12) << mass_err.where;
  EXPECT_LE(tau_err.value, 1e-12) << tau_err.where;
}

/// The reference's dA_j/dq_k and d2A_j/dq_k dq_m against central differences of A_j(q), and the
/// ancestry rule (dA_j/dq_k = 0 exactly when DOF k does not move frame j).
TEST_P(ConversionCrossCheckTest, ReferenceDerivativesMatchFiniteDifferences) {
  const AvatarModel& model = *builtinAvatar(GetParam());
  const DhReference ref(model);
  const int n = model.numDofs();
  std::mt19937_64 rng(GetParam() ? 7105 : 7055);
  const Eigen::VectorXd q = randomPosture(model, rng);
  const DhPoses p0 = ref.poses(q);
  const double h = 1e-6;
  WorstError first_err, second_err;
  double off_path = 0.0;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const DhPoses pp = ref.poses(qp), pm = ref.poses(qm);
    for (int j = 0; j < ref.numFrames(); ++j) {
      const Matrix4 fd = (pp.frame[j] - pm.frame[j]) / (2 * h);
      if (!ref.dofMovesFrame(k, j)) {
        off_path = std::max(off_path, fd.cwiseAbs().maxCoeff());
        continue;
      }
      first_err.update((ref.frameDerivative(p0, j, k) - fd).cwiseAbs().maxCoeff(),
                       [&] { return model.frames()[j].name + " wrt " + model.dof(k).name; });
      // d/dq_k of dA_j/dq_m for every m on j's path.
      for (int m : ref.dofPath(j)) {
        const Matrix4 fd2 =
            (ref.frameDerivative(pp, j, m) - ref.frameDerivative(pm, j, m)) / (2 * h);
        second_err.update((ref.frameSecondDerivative(p0, j, k, m) - fd2).cwiseAbs().maxCoeff(),
                          [&] {
                            return model.frames()[j].name + " wrt " + model.dof(k).name + ", " +
                                   model.dof(m).name;
                          });
      }
    }
  }
  std::printf(
      "[measure] %d DOFs reference vs central differences (h = %.0e): dA/dq %.2e (%s), "
      "d2A/dq2 %.2e (%s), off-path %.1e\n",
      n, h, first_err.value, first_err.where.c_str(), second_err.value, second_err.where.c_str(),
      off_path);
  EXPECT_LE(first_err.value, 1e-8) << first_err.where;
  EXPECT_LE(second_err.value, 1e-8) << second_err.where;
  EXPECT_EQ(off_path, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Builtin, ConversionCrossCheckTest, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return std::string(param_info.param ? "Dof105" : "Dof55");
                         });

}  // namespace
}  // namespace dhsim::test
