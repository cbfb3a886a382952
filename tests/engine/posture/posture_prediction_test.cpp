// Posture prediction against known answers: the planar two-link arm's analytic inverse kinematics,
// a target beyond the arm's length, the neutral posture as the measures' minimum, the gradients
// against finite differences, merged vs per-DOF Simbody trees, bad input.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "engine/posture/posture_prediction.h"
#include "models/joint_strength.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/optimal_control/collocation_fixtures.h"
#include "tests/engine/test_models.h"

namespace dhsim::engine {
namespace {

using test::hessianOf;
using test::lagrangianHessianByDifferences;

const AvatarSystem& arm() {
  static AvatarSystem system(test::twoLinkArm());
  return system;
}

/// santos55, 50th-percentile male, standing: global and leg DOFs held at neutral.
PostureProblem standing(const models::AvatarModel& m) {
  PostureProblem p;
  for (int k = 0; k < m.numDofs(); ++k) {
    const std::string& branch = m.branches()[m.dof(k).branch].name;
    if (branch == "global" || branch == "leg_r" || branch == "leg_l")
      p.locked_dofs[m.dof(k).name] = m.dof(k).neutral;
  }
  return p;
}

/// A posture with every DOF uniformly inside the middle 80% of its range (global DOFs neutral).
Eigen::VectorXd randomPosture(const AvatarSystem& avatar, std::mt19937& rng) {
  const models::AvatarModel& m = avatar.model();
  Eigen::VectorXd q = m.neutralPosture();
  std::uniform_real_distribution<double> u(0.1, 0.9);
  for (int k = 0; k < m.numDofs(); ++k) {
    if (avatar.isGlobalDof(k)) continue;
    q[k] = m.dof(k).lower + u(rng) * (m.dof(k).upper - m.dof(k).lower);
  }
  return q;
}

TEST(PosturePrediction, TwoLinkArmEqualsTheAnalyticInverseKinematics) {
  const double l = 0.5;  // both links
  const Eigen::Vector2d targets[] = {{0.6, 0.3}, {0.2, 0.7}, {-0.3, 0.5}, {0.8, -0.2}, {0.1, -0.4}};
  for (int measure = 0; measure < 2; ++measure) {
    for (const Eigen::Vector2d& t : targets) {
      // The two analytic solutions (elbow one way or the other); the measures, quadratic in q
      // about zero with equal weights and ranges, pick the one with the smaller q1^2 + q2^2.
      const double c2 = (t.squaredNorm() - 2 * l * l) / (2 * l * l);
      double best = INFINITY;
      Eigen::Vector2d expected;
      for (double sign : {1.0, -1.0}) {
        const double q2 = sign * std::acos(c2);
        const double q1 =
            std::atan2(t.y(), t.x()) - std::atan2(l * std::sin(q2), l + l * std::cos(q2));
        if (q1 * q1 + q2 * q2 < best) {
          best = q1 * q1 + q2 * q2;
          expected = {q1, q2};
        }
      }
      PostureProblem p;
      p.targets = {{"tip", Eigen::Vector3d(t.x(), t.y(), 0.0)}};
      p.weights = measure == 0 ? MeasureWeights{1, 0, 0, 0} : MeasureWeights{0, 1, 0, 0};
      const PostureSolution s = predictPosture(arm(), p);
      ASSERT_EQ(s.status, PostureStatus::Reached) << s.solver_status;
      EXPECT_NEAR(s.q[0], expected[0], 1e-6)
          << "target " << t.transpose() << " measure " << measure;
      EXPECT_NEAR(s.q[1], expected[1], 1e-6)
          << "target " << t.transpose() << " measure " << measure;
      EXPECT_LT(s.targets[0].residual_m, 1e-6);
    }
  }
}

TEST(PosturePrediction, IpoptStartsAtTheStartPostureClampedToTheJointLimits) {
  // The measure's NLP starts where the solve starts (the warm start, or the neutral posture),
  // not at the closest posture: its first constraint values are the tip at that posture, with
  // the elbow moved inside its limits.
  const AvatarSystem limited(test::planarArm(0.5, 0.5, -1.0, 1.0));
  PostureProblem p;
  p.targets = {{"tip", Eigen::Vector3d(0.6, 0.3, 0.0)}};
  p.weights = {1, 0, 0, 0};
  const Eigen::Vector2d start(0.7, 2.0);  // rad; the elbow's upper limit is 1 rad
  auto nlp = makePostureNlp(limited, nullptr, p, start, false);
  ASSERT_EQ(nlp->numConstraints(), 2);  // x and y; the planar arm's tip cannot move in z
  Eigen::VectorXd x(nlp->numVariables());
  nlp->initialGuess(x);
  Eigen::Vector2d g;
  nlp->constraints(x.data(), g.data());
  const double q1 = 0.7, q2 = 1.0;
  EXPECT_NEAR(g[0], 0.5 * std::cos(q1) + 0.5 * std::cos(q1 + q2), 1e-12);
  EXPECT_NEAR(g[1], 0.5 * std::sin(q1) + 0.5 * std::sin(q1 + q2), 1e-12);

  // Without a warm start the neutral posture (straight arm along x) is the start.
  auto from_neutral = makePostureNlp(limited, nullptr, p, Eigen::VectorXd(), false);
  from_neutral->initialGuess(x);
  from_neutral->constraints(x.data(), g.data());
  EXPECT_NEAR(g[0], 1.0, 1e-12);
  EXPECT_NEAR(g[1], 0.0, 1e-12);
}

TEST(PosturePrediction, TwoLinkArmOutOfReachGivesTheRemainingDistance) {
  PostureProblem p;
  p.targets = {{"tip", Eigen::Vector3d(0.0, 3.0, 0.0)}};  // 3 m away, the arm is 1 m long
  const PostureSolution s = predictPosture(arm(), p);
  EXPECT_EQ(s.status, PostureStatus::Unreachable) << s.solver_status;
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_FALSE(s.targets[0].reached);
  EXPECT_NEAR(s.targets[0].residual_m, 2.0, 1e-6);
  EXPECT_NEAR(s.q[0], M_PI / 2, 1e-4);  // pointing at the target, straight
  EXPECT_NEAR(s.q[1], 0.0, 1e-4);
}

TEST(PosturePrediction, AvatarReachesATargetWithinLimits) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  SimTK::State state = avatar.makeState();
  const Eigen::Vector3d shoulder = avatar.pointPosition(state, "shoulder_r");
  PostureProblem p = standing(m);
  p.targets = {
      {"fingertip_r", shoulder + Eigen::Vector3d(0.45, -0.1, 0.15)},
      {"palm_l", avatar.pointPosition(state, "shoulder_l") + Eigen::Vector3d(0.3, 0.1, -0.2)}};
  const PostureSolution s = predictPosture(avatar, p);
  ASSERT_EQ(s.status, PostureStatus::Reached) << s.solver_status;
  for (const PostureTargetResult& t : s.targets) {
    EXPECT_TRUE(t.reached);
    EXPECT_LT(t.residual_m, 1e-6) << t.point;
  }
  avatar.setQ(state, s.q);
  EXPECT_LT((avatar.pointPosition(state, "fingertip_r") - p.targets[0].position_G_m).norm(), 1e-6);
  for (int k = 0; k < m.numDofs(); ++k) {
    EXPECT_GE(s.q[k], m.dof(k).lower - 1e-9) << m.dof(k).name;
    EXPECT_LE(s.q[k], m.dof(k).upper + 1e-9) << m.dof(k).name;
  }
  for (const auto& [name, value] : p.locked_dofs) EXPECT_EQ(s.q[m.dofIndex(name)], value) << name;
  // Arms carried against gravity: shoulder flexion torque is a positive share of its strength.
  EXPECT_GT(s.gravity_torque_pct[m.dofIndex("shoulder_flexion_r")], 0.0);
  EXPECT_TRUE(std::isfinite(s.effort));
}

/// A floor, an obstacle box and a palm direction that the unconstrained posture violates: each
/// holds at the prediction and binds (the posture lies on it and costs more discomfort), and the
/// target is still reached.
TEST(PosturePrediction, FloorObstacleAndDirectionHoldAndBind) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  PosturePredictor predictor(avatar);
  SimTK::State state = avatar.makeState();
  PostureProblem p = standing(m);
  p.targets = {{"fingertip_r",
                avatar.pointPosition(state, "shoulder_r") + Eigen::Vector3d(0.45, -0.1, -0.05)}};
  const PostureSolution free = predictor.solve(p);
  ASSERT_EQ(free.status, PostureStatus::Reached) << free.solver_status;
  avatar.setQ(state, free.q);
  const Eigen::Vector3d elbow = avatar.pointPosition(state, "elbow_r");
  auto check = [&](const PostureProblem& constrained, const std::string& what) {
    const PostureSolution s = predictor.solve(constrained);
    EXPECT_EQ(s.status, PostureStatus::Reached) << what << ": " << s.solver_status;
    EXPECT_LT(s.targets[0].residual_m, 1e-6) << what;
    EXPECT_GT(s.discomfort, free.discomfort) << what;
    avatar.setQ(state, s.q);
    return s;
  };
  {
    PostureProblem floor = p;
    floor.above_floor = {"elbow_r"};
    floor.floor_z_m = elbow.z() + 0.05;
    check(floor, "floor");
    const double z = avatar.pointPosition(state, "elbow_r").z();
    EXPECT_GE(z, floor.floor_z_m - 1e-6);
    EXPECT_LT(z, floor.floor_z_m + 1e-4);  // on the floor: the constraint binds
  }
  {
    PostureProblem box = p;
    box.obstacles = {{"box",
                      elbow - Eigen::Vector3d::Constant(0.04),
                      elbow + Eigen::Vector3d::Constant(0.04),
                      {"elbow_r"}}};
    check(box, "obstacle");
    const Eigen::Vector3d e = avatar.pointPosition(state, "elbow_r");
    const Eigen::Vector3d lower = box.obstacles[0].lower_G_m, upper = box.obstacles[0].upper_G_m;
    EXPECT_FALSE((e.array() > lower.array()).all() && (e.array() < upper.array()).all())
        << "the elbow " << e.transpose() << " lies inside the box";
    // On the circumscribing superquadric: within 8% of the half width beyond a face.
    const Eigen::Vector3d u = (e - 0.5 * (lower + upper)) / 0.04;
    EXPECT_LT(u.cwiseAbs().maxCoeff(), 1.08);
  }
  {
    PostureProblem palm = p;
    const int palm_frame = m.points()[m.findPoint("palm_r")].frame;
    avatar.setQ(state, free.q);
    const Eigen::Vector3d normal_free =
        avatar.framePose(state, palm_frame).linear() * Eigen::Vector3d(0, -1, 0);
    // 60 deg away from where the free posture's palm faces, about the vertical.
    const Eigen::Vector3d wanted =
        Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitZ()) * normal_free;
    palm.directions = {{"palm_r", Eigen::Vector3d(0, -1, 0), wanted, 0.2}};
    const PostureSolution s = check(palm, "direction");
    ASSERT_EQ(s.directions.size(), 1u);
    EXPECT_TRUE(s.directions[0].reached);
    EXPECT_LE(s.directions[0].angle_rad, 0.2 + 1e-6);
    EXPECT_GT(s.directions[0].angle_rad, 0.2 - 1e-4);  // at the edge of the cone: it binds
  }
}

TEST(PosturePrediction, NeutralHasZeroDisplacementAndTheLowestDiscomfort) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  PosturePredictor predictor(avatar);
  PostureProblem p = standing(m);
  const Eigen::VectorXd neutral = comfortableNeutral(m);
  Eigen::VectorXd q_n = neutral;
  for (const auto& [name, value] : p.locked_dofs) q_n[m.dofIndex(name)] = value;
  const PostureSolution at_neutral = predictor.evaluate(p, q_n);
  EXPECT_EQ(at_neutral.joint_displacement, 0.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q = q_n;
    for (int k = 0; k < m.numDofs(); ++k)
      if (!p.locked_dofs.count(m.dof(k).name))
        q[k] = std::clamp(q[k] + step(rng), m.dof(k).lower, m.dof(k).upper);
    const PostureSolution s = predictor.evaluate(p, q);
    EXPECT_GT(s.discomfort, at_neutral.discomfort);
    EXPECT_GT(s.joint_displacement, 0.0);
  }
  // Without targets, the prediction from anywhere is the neutral posture.
  const Eigen::VectorXd start = randomPosture(avatar, rng);
  for (const MeasureWeights& w : {MeasureWeights{1, 0, 0, 0}, MeasureWeights{0, 1, 0, 0}}) {
    p.weights = w;
    const PostureSolution s = predictor.solve(p, start);
    ASSERT_EQ(s.status, PostureStatus::Reached) << s.solver_status;
    EXPECT_LT((s.q - q_n).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LT(s.joint_displacement, 1e-10);
  }
}

TEST(PosturePrediction, TargetThreeMetresAwayIsUnreachableByTheArmLength) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  SimTK::State state = avatar.makeState();
  // Straight arm: shoulder to fingertip = upper arm + forearm + hand (0.186 + 0.146 + 0.108
  // of stature in santos55.yaml).
  const double arm_length = (0.186 + 0.146 + 0.108) * m.body().stature_m;
  const Eigen::Vector3d shoulder = avatar.pointPosition(state, "shoulder_r");
  ASSERT_NEAR((avatar.pointPosition(state, "fingertip_r") - shoulder).norm(), arm_length, 1e-12);
  // Only the right arm moves (the shoulder joint centre stays put).
  PostureProblem p;
  for (int k = 0; k < m.numDofs(); ++k)
    if (m.branches()[m.dof(k).branch].name != "arm_r" || m.dof(k).name.rfind("clavicle", 0) == 0)
      p.locked_dofs[m.dof(k).name] = m.dof(k).neutral;
  p.targets = {{"fingertip_r", shoulder + Eigen::Vector3d(3.0, 0.0, 0.0)}};
  const PostureSolution s = predictPosture(avatar, p);
  EXPECT_EQ(s.status, PostureStatus::Unreachable) << s.solver_status;
  EXPECT_FALSE(s.targets[0].reached);
  EXPECT_NEAR(s.targets[0].residual_m, 3.0 - arm_length, 1e-6);
  EXPECT_NEAR(s.q[m.dofIndex("shoulder_flexion_r")], M_PI / 2, 1e-3);
}

TEST(PosturePrediction, MergedAndPerDofTreesPredictTheSamePosture) {
  const AvatarSystem& merged = test::builtinSystem(false, Conversion::Merged);
  const AvatarSystem& per_dof = test::builtinSystem(false, Conversion::PerDof);
  SimTK::State state = merged.makeState();
  PostureProblem p = standing(merged.model());
  p.targets = {
      {"fingertip_r", merged.pointPosition(state, "shoulder_r") + Eigen::Vector3d(0.4, 0.1, 0.2)}};
  p.directions = {{"palm_r", Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, -1), 0.2}};
  const PostureSolution a = predictPosture(merged, p);
  const PostureSolution b = predictPosture(per_dof, p);
  ASSERT_EQ(a.status, PostureStatus::Reached) << a.solver_status;
  ASSERT_EQ(b.status, PostureStatus::Reached) << b.solver_status;
  EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_TRUE(a.directions[0].reached);
  EXPECT_LE(a.directions[0].angle_rad, 0.2 + 1e-6);
}

/// Central differences of an NLP's objective and constraints against its gradient and Jacobian.
void checkDerivatives(NlpProblem& nlp, const Eigen::VectorXd& x, double tolerance) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  Eigen::VectorXd grad(n);
  nlp.objectiveGradient(x.data(), grad.data());
  std::vector<int> rows, cols;
  nlp.jacobianPattern(rows, cols);
  std::vector<double> values(rows.size());
  nlp.jacobianValues(x.data(), values.data());
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n);
  for (size_t k = 0; k < rows.size(); ++k) jac(rows[k], cols[k]) = values[k];
  Eigen::MatrixXd fd_jac(m, n);
  Eigen::VectorXd fd_grad(n);
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    Eigen::VectorXd gp(m), gm(m);
    nlp.constraints(xp.data(), gp.data());
    nlp.constraints(xm.data(), gm.data());
    fd_jac.col(i) = (gp - gm) / (2 * h);
    fd_grad[i] = (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * h);
  }
  const double g_scale = std::max(1.0, fd_grad.cwiseAbs().maxCoeff());
  EXPECT_LT((grad - fd_grad).cwiseAbs().maxCoeff(), tolerance * g_scale);
  if (m > 0) {
    const double j_scale = std::max(1.0, fd_jac.cwiseAbs().maxCoeff());
    EXPECT_LT((jac - fd_jac).cwiseAbs().maxCoeff(), tolerance * j_scale)
        << "analytic\n"
        << jac << "\nfinite differences\n"
        << fd_jac;
  }
}

TEST(PosturePrediction, GradientsMatchFiniteDifferences) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  const models::JointStrength strength(m);
  SimTK::State state = avatar.makeState();
  std::mt19937 rng(3);
  const Eigen::VectorXd q = randomPosture(avatar, rng);
  PostureProblem p = standing(m);
  p.targets = {{"fingertip_r", Eigen::Vector3d(0.4, -0.3, 1.2)},
               {"grip_l", Eigen::Vector3d(0.3, 0.3, 1.0)}};
  p.directions = {{"palm_r", Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 0, 0), 0.3}};
  p.above_floor = {"fingertip_l"};
  p.obstacles = {{"panel",
                  Eigen::Vector3d(0.2, -0.5, 0.8),
                  Eigen::Vector3d(0.6, 0.0, 1.0),
                  {"elbow_r", "wrist_r"}}};
  for (bool closest : {false, true}) {
    // Exact measures: displacement, discomfort, potential energy.
    p.weights = {1.0, 1.0, 0.0, 0.01};
    auto nlp = makePostureNlp(avatar, &strength, p, q, closest);
    Eigen::VectorXd x(nlp->numVariables());
    nlp->initialGuess(x);
    checkDerivatives(*nlp, x, 1e-6);
    // Effort: exact too (the twin's gravity-torque Jacobian).
    p.weights = {0.0, 0.0, 1.0, 0.0};
    auto effort = makePostureNlp(avatar, &strength, p, q, closest);
    checkDerivatives(*effort, x, 1e-6);
  }
}

TEST(PosturePrediction, HessianMatchesDifferencesOfGradientAndJacobian) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  const models::JointStrength strength(m);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = randomPosture(avatar, rng);
  PostureProblem p = standing(m);
  p.targets = {{"fingertip_r", Eigen::Vector3d(0.4, -0.3, 1.2)},
               {"grip_l", Eigen::Vector3d(0.3, 0.3, 1.0)}};
  p.directions = {{"palm_r", Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 0, 0), 0.3}};
  p.above_floor = {"fingertip_l"};
  // A box the elbow and wrist lie near, so that the superquadric's curvature is not negligible.
  SimTK::State state = avatar.makeState();
  avatar.setQ(state, q);
  const Eigen::Vector3d wrist = avatar.pointPosition(state, m.findPoint("wrist_r"));
  p.obstacles = {{"panel",
                  wrist - Eigen::Vector3d(0.1, 0.05, 0.1),
                  wrist + Eigen::Vector3d(0.05, 0.1, 0.05),
                  {"elbow_r", "wrist_r"}}};
  std::normal_distribution<double> normal(0.0, 1.0);
  for (bool closest : {false, true}) {
    p.weights = {1.0, 1.0, 0.0, 0.01};  // displacement, discomfort, potential energy
    auto nlp = makePostureNlp(avatar, &strength, p, q, closest);
    ASSERT_TRUE(nlp->hasHessian());
    Eigen::VectorXd x(nlp->numVariables());
    nlp->initialGuess(x);
    Eigen::VectorXd lambda(nlp->numConstraints());
    for (int j = 0; j < lambda.size(); ++j) lambda[j] = normal(rng);
    for (double sigma : {0.0, 1.0}) {
      const Eigen::MatrixXd given = hessianOf(*nlp, x, sigma, lambda);
      const Eigen::MatrixXd numeric = lagrangianHessianByDifferences(*nlp, x, sigma, lambda, 1e-5);
      test::expectEntriesMatch(
          given, numeric, 1e-5, 1e-5,
          std::string(closest ? "closest" : "measure") + ", sigma " + std::to_string(sigma));
    }
  }
  // Effort: differences of gravity torques inside, so to 1e-4 of the largest entry.
  p.weights = {0.0, 0.0, 1.0, 0.0};
  auto effort = makePostureNlp(avatar, &strength, p, q, false);
  Eigen::VectorXd x(effort->numVariables());
  effort->initialGuess(x);
  Eigen::VectorXd lambda(effort->numConstraints());
  for (int j = 0; j < lambda.size(); ++j) lambda[j] = normal(rng);
  const Eigen::MatrixXd given = hessianOf(*effort, x, 1.0, lambda);
  const Eigen::MatrixXd numeric = lagrangianHessianByDifferences(*effort, x, 1.0, lambda, 1e-5);
  test::expectEntriesMatch(given, numeric, 1e-4, 1e-4, "effort");
}

/// With the effort measure the solve converges to Ipopt's tolerance, and the posture beats the
/// other measures' postures on effort.
TEST(PosturePrediction, EffortIsMinimizedToTolerance) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  const models::AvatarModel& m = avatar.model();
  PosturePredictor predictor(avatar);
  SimTK::State state = avatar.makeState();
  PostureProblem p = standing(m);
  p.targets = {{"fingertip_r",
                avatar.pointPosition(state, "shoulder_r") + Eigen::Vector3d(0.45, -0.1, -0.05)}};
  p.weights = {0.0, 0.0, 1.0, 0.0};
  const PostureSolution effort = predictor.solve(p);
  ASSERT_EQ(effort.status, PostureStatus::Reached) << effort.solver_status;
  EXPECT_EQ(effort.solver_status, "Solve_Succeeded");
  for (const MeasureWeights& other : {MeasureWeights{1, 0, 0, 0}, MeasureWeights{0, 1, 0, 0}}) {
    p.weights = other;
    const PostureSolution s = predictor.solve(p);
    ASSERT_EQ(s.status, PostureStatus::Reached) << s.solver_status;
    EXPECT_LT(effort.effort, s.effort);
  }
}

TEST(PosturePrediction, BadInputNamesTheField) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  auto message = [&](const PostureProblem& p) {
    try {
      predictPosture(avatar, p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  PostureProblem p = standing(avatar.model());
  p.targets = {{"fingertip_r", Eigen::Vector3d(0.3, NAN, 1.0)}};
  EXPECT_NE(message(p).find("targets[0].position_G_m"), std::string::npos) << message(p);
  p.targets = {{"fingertip_x", Eigen::Vector3d(0.3, 0.0, 1.0)}};
  EXPECT_NE(message(p).find("'fingertip_x'"), std::string::npos) << message(p);
  p.targets = {{"fingertip_r", Eigen::Vector3d(0.3, 0.0, 1.0)}};
  p.locked_dofs["elbow_bend_r"] = 0.0;
  EXPECT_NE(message(p).find("locked_dofs.elbow_bend_r"), std::string::npos) << message(p);
  p.locked_dofs.erase("elbow_bend_r");
  p.locked_dofs["elbow_flexion_r"] = -1.0;
  EXPECT_NE(message(p).find("locked_dofs.elbow_flexion_r"), std::string::npos) << message(p);
  p.locked_dofs.erase("elbow_flexion_r");
  p.obstacles = {{"panel", Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0.4, 1, 1), {"wrist_r"}}};
  EXPECT_NE(message(p).find("inverted box"), std::string::npos) << message(p);
  p.obstacles.clear();
  p.weights = {0, 0, 0, 0};
  EXPECT_NE(message(p).find("weights"), std::string::npos) << message(p);
  // The two-link arm has no strength data: effort cannot be weighted.
  PostureProblem q;
  q.targets = {{"tip", Eigen::Vector3d(0.5, 0.5, 0)}};
  q.weights = {0, 0, 1, 0};
  EXPECT_THROW(predictPosture(arm(), q), std::invalid_argument);
}

/// A load on the system would enter the potential energy's gradient (inverse dynamics) but not its
/// value: the predictor refuses it instead of mixing the two.
TEST(PosturePrediction, ExternalLoadsOnTheSystemAreRefused) {
  AvatarSystem loaded(test::twoLinkArm());
  loaded.setExternalLoads({{"tip", [](double) { return Eigen::Vector3d(0, 0, -10); },
                            [](double) { return Eigen::Vector3d::Zero(); }}});
  PostureProblem p;
  p.targets = {{"tip", Eigen::Vector3d(0.5, 0.5, 0)}};
  p.weights = {0, 0, 0, 1};
  try {
    predictPosture(loaded, p);
    ADD_FAILURE() << "a loaded system was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("external loads"), std::string::npos) << e.what();
  }
  loaded.setExternalLoads({});
  EXPECT_EQ(predictPosture(loaded, p).status, PostureStatus::Reached);
}

}  // namespace
}  // namespace dhsim::engine
