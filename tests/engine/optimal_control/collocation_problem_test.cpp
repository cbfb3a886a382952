// The optimal-control problem's goals and constraints against known answers: tree sparsity and
// threads on the avatar, free final time, residual actuators, periodicity with mirroring and
// average speed, point bounds, each goal's value and gradient, warm starts.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include "engine/optimal_control/collocation.h"
#include "engine/posture/human_performance_measures.h"
#include "engine/simulation/trajectory_io.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/optimal_control/collocation_fixtures.h"
#include "tests/engine/test_models.h"

namespace dhsim::engine {
namespace {

using test::expectGradientMatches;
using test::expectJacobianMatches;
using test::freeTimeLagrangianHessianByDifferences;
using test::hessianOf;
using test::lagrangianHessianByDifferences;
using test::noGravity;
using test::unitMassSlider;

/// The two-link-arm problems below converge in a few dozen iterations with 50 limited-memory pairs
/// and need thousands with Ipopt's 6.
CollocationOptions longHistory() {
  CollocationOptions o;
  o.ipopt.limited_memory_history = 50;
  return o;
}

/// Ipopt with the Hessian of the Lagrangian (a few iterations where limited memory takes hundreds
/// to reach full tolerance).
CollocationOptions exactHessian() {
  CollocationOptions o;
  o.exact_hessian = true;
  return o;
}

/// The default options: the dynamics Jacobian from the twin's exact derivatives.
CollocationOptions exactDerivatives() {
  return CollocationOptions{};
}

/// Random variables in [-1, 1] with the duration (last variable, free final time) set to T.
Eigen::VectorXd randomVariables(const NlpProblem& nlp, unsigned seed, double T = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x(nlp.numVariables());
  for (int i = 0; i < x.size(); ++i) x[i] = unit(rng);
  if (T > 0.0) x[x.size() - 1] = T;
  return x;
}

TEST(CollocationProblem, DynamicsBlocksHaveTheTreeSparsityAndThreadsChangeNothing) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  OcpProblem p;
  p.free_dofs = {"spine1_flexion",  "spine1_bending",     "shoulder_flexion_r",
                 "elbow_flexion_r", "shoulder_flexion_l", "hip_flexion_r"};
  p.intervals = 2;
  p.transcription = "trapezoidal";
  auto nlp = makeCollocationNlp(avatar, p, exactDerivatives());
  expectJacobianMatches(*nlp, "avatar dynamics");
  // The spine carries both arms but not the leg (which hangs from the pelvis); the arms and the leg
  // do not couple with one another. Related pairs (row, column): spine rows 5 each, right-arm rows
  // 4 each, left arm 3, leg 1: 22 per kind (q, u, udot), plus the 6 torques.
  std::vector<int> rows, cols;
  nlp->jacobianPattern(rows, cols);
  int dynamics_entries = 0;
  for (int r : rows) dynamics_entries += r < 6 ? 1 : 0;
  EXPECT_EQ(dynamics_entries, 22 * 3 + 6);

  CollocationOptions threaded = exactDerivatives();
  threaded.threads = 2;
  auto parallel = makeCollocationNlp(avatar, p, threaded);
  const Eigen::VectorXd x = randomVariables(*nlp, 11);
  Eigen::VectorXd g1(nlp->numConstraints()), g2(nlp->numConstraints());
  nlp->constraints(x.data(), g1.data());
  parallel->constraints(x.data(), g2.data());
  EXPECT_EQ(g1, g2);
  std::vector<double> v1(rows.size()), v2(rows.size());
  nlp->jacobianValues(x.data(), v1.data());
  parallel->jacobianValues(x.data(), v2.data());
  double worst = 0.0;
  int nans = 0;
  for (size_t k = 0; k < v1.size(); ++k) {
    worst = std::max(worst, std::abs(v1[k] - v2[k]));
    nans += std::isnan(v1[k]) || std::isnan(v2[k]);
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_EQ(nans, 0);
}

/// A whole solve on the avatar is the same with one and with two collocation threads: each point's
/// dynamics and Jacobian block are computed alone, so Ipopt sees the same numbers bit for bit.
TEST(CollocationProblem, OneAndTwoThreadsGiveTheSameSolution) {
  const AvatarSystem& avatar = test::builtinSystem(false, Conversion::Merged);
  OcpProblem p;
  p.free_dofs = {"shoulder_flexion_r", "elbow_flexion_r", "spine1_flexion"};
  p.intervals = 4;
  p.transcription = "hermite-simpson";
  p.duration_s = 0.6;
  p.initial_q = {{"shoulder_flexion_r", 0.0}, {"elbow_flexion_r", 0.4}, {"spine1_flexion", 0.0}};
  p.final_q = {{"shoulder_flexion_r", 0.8}, {"elbow_flexion_r", 0.9}, {"spine1_flexion", 0.1}};
  p.initial_u =
      p.final_u = {{"shoulder_flexion_r", 0.0}, {"elbow_flexion_r", 0.0}, {"spine1_flexion", 0.0}};
  CollocationOptions one;
  one.ipopt.max_iterations = 60;
  CollocationOptions two = one;
  two.threads = 2;
  const OcpSolution a = solveCollocation(avatar, p, one);
  const OcpSolution b = solveCollocation(avatar, p, two);
  ASSERT_GT(a.iterations, 3);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective, b.objective);
  ASSERT_EQ(a.trajectory.numRows(), b.trajectory.numRows());
  ASSERT_EQ(a.trajectory.columns(), b.trajectory.columns());
  int differing = 0;
  for (int r = 0; r < a.trajectory.numRows(); ++r)
    for (int c = 0; c < a.trajectory.numColumns(); ++c)
      differing += a.trajectory.value(r, c) != b.trajectory.value(r, c);
  EXPECT_EQ(differing, 0);
}

/// Rest to rest over 1 m by minimum T + integral of F^2: the effort of duration T is 12 / T^3, so
/// the optimum is T* = 36^(1/4) s with cost T* + 12 / T*^3.
TEST(CollocationProblem, FreeFinalTimeBalancesTimeAgainstEffort) {
  const AvatarSystem slider(unitMassSlider(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"joint"};
  p.intervals = 10;
  p.duration_s = 1.0;
  p.min_duration_s = 0.5;
  p.max_duration_s = 5.0;
  p.final_time_weight = 1.0;
  p.initial_q = {{"joint", 0.0}};
  p.final_q = {{"joint", 1.0}};
  p.initial_u = p.final_u = {{"joint", 0.0}};
  auto nlp = makeCollocationNlp(slider, p, exactDerivatives());
  const Eigen::VectorXd x = randomVariables(*nlp, 5, 1.3);
  expectJacobianMatches(*nlp, "free final time", x);
  expectGradientMatches(*nlp, x, "free final time");

  CollocationOptions o;
  o.ipopt.tolerance = 1e-10;
  const OcpSolution s = solveCollocation(slider, p, o);
  ASSERT_TRUE(s.success) << s.message;
  const double T = std::pow(36.0, 0.25);
  EXPECT_NEAR(s.duration_s, T, 1e-5);
  EXPECT_NEAR(s.trajectory.time_s().back(), s.duration_s, 1e-12);
  EXPECT_NEAR(s.goals.at("final_time"), T, 1e-5);
  EXPECT_NEAR(s.goals.at("effort"), 12.0 / (T * T * T), 1e-5);
  // The same optimum with the exact Hessian, whose duration row comes from differences in T.
  o.exact_hessian = true;
  const OcpSolution newton = solveCollocation(slider, p, o);
  ASSERT_TRUE(newton.success) << newton.message;
  EXPECT_NEAR(newton.duration_s, T, 1e-5);
  EXPECT_LT(newton.iterations, s.iterations);

  // With a time-varying load the dynamics depend on the duration too.
  AvatarSystem loaded(unitMassSlider(), Conversion::PerDof, noGravity());
  loaded.setExternalLoads(
      {{"mass", [](double t) { return Eigen::Vector3d(0, 0, std::sin(3.0 * t)); }, {}}});
  auto with_load = makeCollocationNlp(loaded, p, exactDerivatives());
  expectJacobianMatches(*with_load, "free final time, time-varying load",
                        randomVariables(*with_load, 6, 1.7));
  auto exact_with_load = makeCollocationNlp(loaded, p, exactHessian());
  const Eigen::VectorXd y = randomVariables(*exact_with_load, 7, 1.7);
  std::mt19937 rng(8);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd lambda(exact_with_load->numConstraints());
  for (int j = 0; j < lambda.size(); ++j) lambda[j] = normal(rng);
  test::expectEntriesMatch(hessianOf(*exact_with_load, y, 0.7, lambda),
                           lagrangianHessianByDifferences(*exact_with_load, y, 0.7, lambda, 1e-5),
                           1e-5, 1e-5, "free final time, time-varying load: Hessian");
}

/// A 1 kg mass on a vertical slider in the global branch held still for 1 s under gravity.
TEST(CollocationProblem, GlobalDofsCarryNoTorqueUnlessResidualActuatorsAreOn) {
  const AvatarSystem slider(unitMassSlider("global"), Conversion::PerDof);
  ASSERT_TRUE(slider.isGlobalDof(0));
  OcpProblem p;
  p.free_dofs = {"joint"};
  p.intervals = 4;
  p.initial_q = p.final_q = {{"joint", 0.0}};
  p.initial_u = p.final_u = {{"joint", 0.0}};
  const OcpSolution falls = solveCollocation(slider, p);
  EXPECT_FALSE(falls.success) << "an unactuated mass cannot hover";

  p.residual_actuators = true;
  p.residual_weight = 2.0;
  const OcpSolution held = solveCollocation(slider, p);
  ASSERT_TRUE(held.success) << held.message;
  const double g = 9.80665;
  const Trajectory& t = held.trajectory;
  for (int i = 0; i < t.numRows(); ++i) EXPECT_NEAR(t.value(i, t.findColumn("tau/joint")), g, 1e-6);
  EXPECT_NEAR(held.goals.at("residual"), 2.0 * g * g * 1.0, 1e-6);
  EXPECT_NEAR(held.goals.at("effort"), 0.0, 1e-12);  // residuals are not muscle effort
}

TEST(CollocationProblem, PeriodicityWithMirroringAndAverageSpeedHold) {
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.duration_s = 1.0;
  // A gait-like swap: each joint ends where the other started, mirrored; the shoulder advances
  // on average 0.4 rad/s.
  p.periodicity = {{"shoulder", "elbow", -1.0}, {"elbow", "shoulder", -1.0}};
  p.average_speeds = {{"shoulder", 0.4}};
  p.initial_q = {{"shoulder", -0.2}};
  auto nlp = makeCollocationNlp(arm, p, exactDerivatives());
  expectJacobianMatches(*nlp, "periodicity and speed");
  const OcpSolution s = solveCollocation(arm, p, longHistory());
  ASSERT_TRUE(s.success) << s.message;
  const Trajectory& t = s.trajectory;
  const int last = t.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return t.value(row, t.findColumn(column)); };
  EXPECT_NEAR(at(last, "q/shoulder"), -at(0, "q/elbow"), 1e-8);
  EXPECT_NEAR(at(last, "q/elbow"), -at(0, "q/shoulder"), 1e-8);
  EXPECT_NEAR(at(last, "u/shoulder"), -at(0, "u/elbow"), 1e-8);
  EXPECT_NEAR(at(last, "u/elbow"), -at(0, "u/shoulder"), 1e-8);
  EXPECT_NEAR((at(last, "q/shoulder") - at(0, "q/shoulder")) / 1.0, 0.4, 1e-8);
  EXPECT_NEAR(at(last, "q/elbow"), 0.2, 1e-8);
}

TEST(CollocationProblem, CoupledDofsMoveAlike) {
  // The elbow follows the shoulder mirrored at every collocation point while the shoulder swings
  // from 0 to 0.6 rad: the elbow ends at -0.6 with the same speeds throughout. Without the
  // coupling the cheapest elbow stays near rest.
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.duration_s = 1.0;
  p.initial_q = {{"shoulder", 0.0}};
  p.final_q = {{"shoulder", 0.6}};
  p.initial_u = {{"shoulder", 0.0}};
  p.final_u = {{"shoulder", 0.0}};
  p.couplings = {{"elbow", "shoulder", -1.0}};
  auto nlp = makeCollocationNlp(arm, p, exactDerivatives());
  OcpProblem free = p;
  free.couplings.clear();
  const int points = 2 * p.intervals + 1;
  EXPECT_EQ(nlp->numConstraints(),
            makeCollocationNlp(arm, free, exactDerivatives())->numConstraints() + points + 1);
  expectJacobianMatches(*nlp, "coupling");
  const OcpSolution s = solveCollocation(arm, p, longHistory());
  ASSERT_TRUE(s.success) << s.message;
  const Trajectory& t = s.trajectory;
  auto at = [&](int row, const std::string& column) { return t.value(row, t.findColumn(column)); };
  for (int row = 0; row < t.numRows(); ++row) {
    EXPECT_NEAR(at(row, "q/elbow"), -at(row, "q/shoulder"), 1e-8) << row;
    EXPECT_NEAR(at(row, "u/elbow"), -at(row, "u/shoulder"), 1e-8) << row;
  }
  EXPECT_NEAR(at(t.numRows() - 1, "q/elbow"), -0.6, 1e-8);
  OcpProblem bad = p;
  bad.couplings = {{"elbow", "elbow"}};
  EXPECT_THROW(makeCollocationNlp(arm, bad, exactDerivatives()), std::invalid_argument);
  bad.couplings = {{"elbow", "shoulder", 2.0}};
  EXPECT_THROW(makeCollocationNlp(arm, bad, exactDerivatives()), std::invalid_argument);
}

TEST(CollocationProblem, SpeedOnlyPeriodicityLetsADofAdvance) {
  // The shoulder turns on at 0.4 rad/s on average and ends the motion at its starting speed, as
  // pelvis_tx of a gait advances with a periodic speed; with its position periodic as well the
  // problem would have no solution.
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.duration_s = 1.0;
  p.periodicity = {{"shoulder", "", 1.0, true}, {"elbow", "", 1.0}};
  p.average_speeds = {{"shoulder", 0.4}};
  p.initial_q = {{"shoulder", 0.0}};
  p.initial_u = {{"shoulder", 0.1}};
  auto nlp = makeCollocationNlp(arm, p, exactDerivatives());
  EXPECT_EQ(nlp->numConstraints(), makeCollocationNlp(
                                       arm,
                                       [&] {
                                         OcpProblem both = p;
                                         both.periodicity[0].speed_only = false;
                                         return both;
                                       }(),
                                       exactDerivatives())
                                           ->numConstraints() -
                                       1);
  expectJacobianMatches(*nlp, "speed-only periodicity");
  const OcpSolution s = solveCollocation(arm, p, longHistory());
  ASSERT_TRUE(s.success) << s.message;
  const Trajectory& t = s.trajectory;
  const int last = t.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return t.value(row, t.findColumn(column)); };
  EXPECT_NEAR(at(last, "u/shoulder"), 0.1, 1e-8);
  EXPECT_NEAR(at(last, "q/shoulder"), 0.4, 1e-8);
  EXPECT_NEAR(at(last, "q/elbow"), at(0, "q/elbow"), 1e-8);
  EXPECT_NEAR(at(last, "u/elbow"), at(0, "u/elbow"), 1e-8);
}

TEST(CollocationProblem, PhysicalScalingSolvesTheSameProblem) {
  // The arm's rest-to-rest swing solved with Ipopt's gradient-based scaling and with the physical
  // one: the same optimum. The scale factors are those the option documents.
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof);
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.initial_q = {{"shoulder", -1.0}, {"elbow", 0.3}};
  p.final_q = {{"shoulder", 1.0}, {"elbow", 0.3}};
  p.initial_u = p.final_u = {{"shoulder", 0.0}, {"elbow", 0.0}};
  CollocationOptions physical = exactHessian();
  physical.physical_scaling = true;
  auto nlp = makeCollocationNlp(arm, p, physical);
  double f = 0.0;
  Eigen::VectorXd sx(nlp->numVariables()), sg(nlp->numConstraints());
  ASSERT_TRUE(nlp->scaling(f, sx, sg));
  EXPECT_FALSE(makeCollocationNlp(arm, p, exactHessian())->scaling(f, sx, sg));
  ASSERT_TRUE(nlp->scaling(f, sx, sg));
  const double torque = 0.1 * arm.bodyWeight_N();  // no strength model: 0.1 x body weight x 1 m
  EXPECT_DOUBLE_EQ(sx[0], 1.0);                    // q of the shoulder at point 0
  EXPECT_DOUBLE_EQ(sx[2], 0.1);                    // its u
  EXPECT_DOUBLE_EQ(sx[4], 0.01);                   // its udot
  EXPECT_DOUBLE_EQ(sx[6], 1.0 / torque);           // its tau
  EXPECT_DOUBLE_EQ(sg[0], 1.0 / torque);           // its dynamics row
  const OcpSolution plain = solveCollocation(arm, p, exactHessian());
  const OcpSolution scaled = solveCollocation(arm, p, physical);
  ASSERT_TRUE(plain.success) << plain.message;
  ASSERT_TRUE(scaled.success) << scaled.message;
  EXPECT_NEAR(scaled.objective, plain.objective, 1e-6 * plain.objective);
}

/// The tip of the two-link arm swings from one side to the other while kept at x <= 0.66 m (it
/// starts at x = 0.652 m); left free, the minimum-effort swing reaches x = 0.68 m.
TEST(CollocationProblem, PointBoundsKeepAPointInsideABox) {
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.initial_q = {{"shoulder", -1.0}, {"elbow", 0.3}};
  p.final_q = {{"shoulder", 1.0}, {"elbow", 0.3}};
  p.initial_u = p.final_u = {{"shoulder", 0.0}, {"elbow", 0.0}};
  const double inf = std::numeric_limits<double>::infinity();
  p.point_bounds = {{"tip", Eigen::Vector3d(-inf, -inf, -inf), Eigen::Vector3d(0.66, inf, inf)}};
  OcpProblem small = p;
  small.intervals = 2;
  expectJacobianMatches(*makeCollocationNlp(arm, small, exactDerivatives()), "point bounds");
  const OcpSolution free_swing = [&] {
    OcpProblem unbounded = p;
    unbounded.point_bounds.clear();
    return solveCollocation(arm, unbounded, longHistory());
  }();
  const OcpSolution s = solveCollocation(arm, p, longHistory());
  ASSERT_TRUE(s.success && free_swing.success) << s.message << " / " << free_swing.message;
  SimTK::State state = arm.makeState();
  auto highest = [&](const Trajectory& t) {
    double y = -inf;  // the largest x
    for (int i = 0; i < t.numRows(); ++i) {
      arm.setQ(state, Eigen::Vector2d(t.value(i, t.findColumn("q/shoulder")),
                                      t.value(i, t.findColumn("q/elbow"))));
      y = std::max(y, arm.pointPosition(state, "tip").x());
    }
    return y;
  };
  EXPECT_GT(highest(free_swing.trajectory), 0.67);  // unconstrained, the bound would be active
  EXPECT_LE(highest(s.trajectory), 0.66 + 1e-7);
}

/// Every goal at a posture held constant with torques linear in time, where each integral is known
/// in closed form, and every gradient against central differences.
TEST(CollocationProblem, EachGoalHasItsValueAndGradient) {
  AvatarSystemOptions with_gravity;
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof, with_gravity);
  const Eigen::Vector2d c(0.4, 1.1), a(2.0, -3.0);  // posture (rad), torque rates (N m/s)
  SimTK::State state = arm.makeState();
  arm.setQ(state, c);
  const Eigen::Vector3d tip = arm.pointPosition(state, "tip"), offset(0.1, -0.2, 0.05);
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 4;
  p.duration_s = 1.5;
  p.effort_weight = 0.0;
  p.displacement_weight = 2.0;
  p.discomfort_weight = 3.0;
  p.torque_rate_weight = 0.5;
  p.joint_tracking_weight = 4.0;
  p.joint_reference = Trajectory({"q/shoulder"});
  p.joint_reference.append(0.0, Eigen::VectorXd::Constant(1, c[0] - 0.1));
  p.joint_reference.append(1.5, Eigen::VectorXd::Constant(1, c[0] - 0.1));
  p.point_tracking = {{"tip", [&](double) { return Eigen::Vector3d(tip + offset); }, 5.0}};
  auto nlp = makeCollocationNlp(arm, p, {});
  const int n = nlp->numVariables(), points = n / 8;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < points; ++k) {
    const double t = 1.5 * k / (points - 1);  // Hermite-Simpson points are evenly spaced by h/2
    for (int i = 0; i < 2; ++i) {
      x[(k * 4 + 0) * 2 + i] = c[i];
      x[(k * 4 + 3) * 2 + i] = a[i] * t;
    }
  }
  const double T = 1.5;
  const JointRange shoulder{-M_PI, M_PI, 0.0}, elbow{-M_PI, M_PI, 0.0};
  EXPECT_NEAR(nlp->objective(x.data()),
              2.0 * T * c.squaredNorm() +
                  3.0 * T *
                      (discomfortTerm(c[0], shoulder, 1.0, nullptr) +
                       discomfortTerm(c[1], elbow, 1.0, nullptr)) +
                  0.5 * T * a.squaredNorm() + 4.0 * T * 0.01 + 5.0 * T * offset.squaredNorm(),
              1e-9);
  expectGradientMatches(*nlp, randomVariables(*nlp, 8), "all goals");
  OcpProblem timed = p;
  timed.min_duration_s = 0.5;
  timed.max_duration_s = 3.0;
  timed.final_time_weight = 0.7;
  timed.effort_weight = 1.0;
  timed.metabolic_weight = 0.2;
  auto free_time = makeCollocationNlp(arm, timed, {});
  expectGradientMatches(*free_time, randomVariables(*free_time, 9, 1.2), "all goals, free time",
                        1e-5);
}

/// Effort as the fraction of the strength at hand (normalize_effort_by_capacity, the goal of
/// motions at the limit of strength): its gradient through the problem against differences, and
/// the problems it refuses (no strength-limited actuators; the exact Hessian, which it lacks).
TEST(CollocationProblem, CapacityEffortTakesTheStrengthAtHandFromTheAvatar) {
  AvatarSystemOptions with_actuators;
  with_actuators.actuators = true;
  const AvatarSystem avatar(test::builtinAvatar(false), Conversion::Merged, with_actuators);
  OcpProblem p;
  p.free_dofs = {"shoulder_flexion_r", "elbow_flexion_r", "knee_flexion_r"};
  p.intervals = 2;
  p.duration_s = 0.5;
  p.effort_weight = 1.0;
  p.normalize_effort_by_capacity = true;
  p.strength_limits = true;
  for (const double exponent : {2.0, 4.0}) {
    p.capacity_effort_exponent = exponent;
    auto nlp = makeCollocationNlp(avatar, p, exactDerivatives());
    expectGradientMatches(*nlp, randomVariables(*nlp, 3), "capacity effort", 1e-5);
  }
  EXPECT_THROW(makeCollocationNlp(avatar, p, exactHessian()), std::invalid_argument);
  const AvatarSystem& unactuated = test::builtinSystem(false, Conversion::Merged);
  p.strength_limits = false;
  EXPECT_THROW(makeCollocationNlp(unactuated, p, exactDerivatives()), std::invalid_argument);
}

/// Every goal, exact and tolerance targets, a point bound and strength limits on the avatar's
/// spine and right arm: the Hessian against differences of the gradient and the Jacobian.
TEST(CollocationProblem, HessianMatchesDifferencesOfTheLagrangianGradient) {
  AvatarSystemOptions with_actuators;
  with_actuators.actuators = true;
  const AvatarSystem avatar(test::builtinAvatar(false), Conversion::Merged, with_actuators);
  SimTK::State state = avatar.makeState();
  const Eigen::Vector3d hand = avatar.pointPosition(state, "grip_r");
  OcpProblem p;
  p.free_dofs = {"spine1_flexion", "shoulder_flexion_r", "shoulder_abduction_r", "elbow_flexion_r"};
  p.intervals = 1;
  p.duration_s = 0.8;
  p.effort_weight = 0.3;
  p.normalize_effort_by_strength = true;
  p.metabolic_weight = 0.1;
  p.default_maintenance_heat = 1.0;
  p.smooth_abs_epsilon = 0.5;
  p.displacement_weight = 2.0;
  p.discomfort_weight = 3.0;
  p.torque_rate_weight = 0.5;
  p.joint_tracking_weight = 4.0;
  p.joint_reference = Trajectory({"q/elbow_flexion_r"});
  p.joint_reference.append(0.0, Eigen::VectorXd::Constant(1, 0.3));
  p.joint_reference.append(0.8, Eigen::VectorXd::Constant(1, 0.9));
  p.point_tracking = {
      {"elbow_r", [&](double t) { return Eigen::Vector3d(0.2, -0.3, 1.2 + t); }, 5.0}};
  p.point_targets = {{"grip_r", [&](double) { return Eigen::Vector3d(hand); }, false, 0.8, 0.0},
                     {"grip_r", [&](double t) { return Eigen::Vector3d(hand.x(), hand.y(), t); },
                      true, 0.0, 0.05}};
  p.point_bounds = {{"fingertip_r", Eigen::Vector3d(-1, -1, 0.4), Eigen::Vector3d(1, 1, 1.6)}};
  p.strength_limits = true;
  CollocationOptions exact;
  exact.exact_hessian = true;
  // Fixed, then free final time (the duration's row: the time-dependent targets and tracking, the
  // quadrature and the defects' coefficients).
  for (const bool free_time : {false, true}) {
    SCOPED_TRACE(free_time ? "free final time" : "fixed duration");
    if (free_time) {
      p.min_duration_s = 0.5;
      p.max_duration_s = 1.5;
    }
    auto nlp = makeCollocationNlp(avatar, p, exact);
    ASSERT_TRUE(nlp->hasHessian());
    // A posture inside the joint limits, moderate speeds, accelerations and torques.
    const Eigen::VectorXd unit = randomVariables(*nlp, 21, free_time ? 0.9 : 0.0);
    Eigen::VectorXd x = unit;
    const int nf = 4;
    for (int k = 0; k < x.size() / (4 * nf); ++k) {
      for (int i = 0; i < nf; ++i) {
        x[(k * 4 + 0) * nf + i] = 0.3 + 0.2 * unit[(k * 4 + 0) * nf + i];
        x[(k * 4 + 3) * nf + i] = 10.0 * unit[(k * 4 + 3) * nf + i];
      }
    }
    std::mt19937 rng(4);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int dynamics_rows = nlp->numVariables() / (4 * nf) * nf;  // nf per collocation point
    // (sigma, multipliers on the dynamics rows, on the others, tolerance, step of this check): the
    // goals and the kinematic and strength rows are exact up to the differences of this check (the
    // goals' gradient is analytic, so a small step; the Jacobian's rows need a larger one against
    // its rounding); the dynamics curvature comes from central differences of the twin's exact
    // gradient, O(h^2).
    const std::tuple<double, bool, bool, double, double> cases[] = {{1.0, false, false, 1e-6, 1e-6},
                                                                    {0.0, false, true, 1e-5, 1e-4},
                                                                    {0.0, true, false, 1e-5, 1e-4}};
    for (const auto& [sigma, on_dynamics, on_others, tolerance, step] : cases) {
      Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nlp->numConstraints());
      for (int j = 0; j < lambda.size(); ++j) {
        if (j < dynamics_rows ? on_dynamics : on_others) lambda[j] = normal(rng);
      }
      const Eigen::MatrixXd given = hessianOf(*nlp, x, sigma, lambda);
      const Eigen::MatrixXd numeric =
          free_time ? freeTimeLagrangianHessianByDifferences(*nlp, x, sigma, lambda, step)
                    : lagrangianHessianByDifferences(*nlp, x, sigma, lambda, step);
      const Eigen::ArrayXXd error =
          (given - numeric).array().abs() / (tolerance * (1.0 + numeric.array().abs()));
      Eigen::Index r = 0, c = 0;
      EXPECT_LT(error.maxCoeff(&r, &c), 1.0)
          << "sigma " << sigma << (on_dynamics ? ", dynamics rows" : "")
          << (on_others ? ", other rows" : "") << ": entry (" << r << ", " << c << ") "
          << given(r, c) << " vs " << numeric(r, c);
      EXPECT_GT(given.cwiseAbs().maxCoeff(), 10.0 * tolerance);  // not trivially zero
      if (free_time && (sigma != 0.0 || on_others)) {  // the dynamics rows do not involve T
        EXPECT_GT(given.row(x.size() - 1).cwiseAbs().maxCoeff(), 10.0 * tolerance);
      }
    }
  }
  // Without the option the solver approximates the Hessian.
  EXPECT_FALSE(makeCollocationNlp(avatar, p, {})->hasHessian());
}

/// A solution written to .sto and read back is the initial guess, on its own mesh and resampled to
/// a finer one. (Ipopt restarts its limited-memory Hessian and barrier from scratch, so a primal
/// warm start saves feasibility work, not necessarily iterations.)
TEST(CollocationProblem, WarmStartFromASolutionFileIsResampledToTheMesh) {
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof);
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 5;
  p.initial_q = {{"shoulder", -0.5}, {"elbow", 0.2}};
  p.final_q = {{"shoulder", 0.8}, {"elbow", 1.4}};
  p.initial_u = p.final_u = {{"shoulder", 0.0}, {"elbow", 0.0}};
  const OcpSolution cold = solveCollocation(arm, p, longHistory());
  ASSERT_TRUE(cold.success) << cold.message;
  const std::string file = ::testing::TempDir() + "/dhsim_warm_start.sto";
  writeSto(cold.trajectory, file, angularColumns(arm.model()));
  OcpProblem warm = p;
  warm.initial_guess = readSto(file, angularColumns(arm.model()));
  std::remove(file.c_str());
  auto guess = [&](const OcpProblem& problem) {
    auto nlp = makeCollocationNlp(arm, problem, {});
    Eigen::VectorXd x(nlp->numVariables()), g(nlp->numConstraints());
    nlp->initialGuess(x);
    nlp->constraints(x.data(), g.data());
    return std::make_tuple(x, g.lpNorm<Eigen::Infinity>(), nlp->objective(x.data()));
  };
  const auto [x_warm, violation, objective] = guess(warm);
  EXPECT_LT(violation, 1e-8);  // the solution itself, through the file
  EXPECT_NEAR(objective, cold.objective, 1e-9 * cold.objective);
  // On a mesh twice as fine the resampled guess's joint angles lie far closer to the fine
  // solution's than the default (linear) guess's do.
  warm.intervals = p.intervals * 2;
  OcpProblem fine = p;
  fine.intervals = warm.intervals;
  const OcpSolution fine_cold = solveCollocation(arm, fine, exactHessian());
  ASSERT_TRUE(fine_cold.success) << fine_cold.message;
  Eigen::VectorXd x_fine(std::get<0>(guess(fine)).size());
  for (int i = 0; i < fine_cold.trajectory.numRows(); ++i)
    x_fine.segment(8 * i, 8) = fine_cold.trajectory.row(i);
  auto angleError = [&](const Eigen::VectorXd& x) {  // over the joint angles (rad)
    double sum = 0.0;
    for (int i = 0; i < fine_cold.trajectory.numRows(); ++i)
      sum += (x.segment(8 * i, 2) - x_fine.segment(8 * i, 2)).squaredNorm();
    return std::sqrt(sum);
  };
  const double resampled = angleError(std::get<0>(guess(warm)));
  const double linear = angleError(std::get<0>(guess(fine)));
  EXPECT_LT(resampled, 0.25 * linear) << resampled << " vs " << linear;
  const OcpSolution fine_warm = solveCollocation(arm, warm, exactHessian());
  ASSERT_TRUE(fine_warm.success) << fine_warm.message;
  // The warm start reaches the cold start's optimum on the same mesh.
  EXPECT_NEAR(fine_warm.objective, fine_cold.objective, 1e-6 * fine_cold.objective);
}

/// Interpolated torque midpoints: the rows hold at the solution (a metabolic goal with the exact
/// Hessian, which without them does not converge on this problem: the torques may trade between
/// the light end points and the heavy midpoints of Simpson's quadrature) and their Jacobian is
/// exact.
TEST(CollocationProblem, InterpolatedTorqueMidpointsAreTheMeansOfTheirEnds) {
  const AvatarSystem arm(test::twoLinkArm(), Conversion::PerDof);
  OcpProblem p;
  p.free_dofs = {"shoulder", "elbow"};
  p.intervals = 6;
  p.initial_q = {{"shoulder", -0.5}, {"elbow", 0.2}};
  p.final_q = {{"shoulder", 0.8}, {"elbow", 1.4}};
  p.initial_u = p.final_u = {{"shoulder", 0.0}, {"elbow", 0.0}};
  p.effort_weight = 0.0;
  p.metabolic_weight = 1.0;
  p.default_maintenance_heat = 1.0;
  p.smooth_abs_epsilon = 0.1;
  p.interpolate_torque_midpoints = true;
  auto nlp = makeCollocationNlp(arm, p, {});
  test::expectJacobianMatches(*nlp, "interpolated torque midpoints");
  const OcpSolution s = solveCollocation(arm, p, exactHessian());
  ASSERT_TRUE(s.success) << s.message;
  const Trajectory& t = s.trajectory;
  const int tau = t.findColumn("tau/elbow");
  double largest = 0.0;
  for (int k = 0; k < p.intervals; ++k) {
    const double mid = t.row(2 * k + 1)[tau],
                 ends = 0.5 * (t.row(2 * k)[tau] + t.row(2 * k + 2)[tau]);
    EXPECT_NEAR(mid, ends, 1e-6) << "interval " << k;
    largest = std::max(largest, std::abs(mid));
  }
  EXPECT_GT(largest, 0.1);  // the torques are not trivially zero
}

TEST(CollocationProblem, BadProblemsNameTheField) {
  const AvatarSystem slider(unitMassSlider(), Conversion::PerDof, noGravity());
  OcpProblem p;
  p.free_dofs = {"joint"};
  auto expectMessage = [&](const OcpProblem& bad, const std::string& field) {
    try {
      makeCollocationNlp(slider, bad, {});
      ADD_FAILURE() << "no error for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  OcpProblem bad = p;
  bad.max_duration_s = 0.5;  // below duration_s = 1
  bad.min_duration_s = 0.1;
  expectMessage(bad, "max_duration_s");
  bad = p;
  bad.periodicity = {{"joint", "knee", 1.0}};
  expectMessage(bad, "periodicity[0].mirror_dof");
  bad = p;
  bad.average_speeds = {{"joint", std::nan("")}};
  expectMessage(bad, "average_speeds[0].speed");
  bad = p;
  bad.point_bounds = {{"mass", Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 0)}};
  expectMessage(bad, "point_bounds[0]");
  bad = p;
  bad.point_tracking = {{"nose", [](double) { return Eigen::Vector3d::Zero(); }, 1.0}};
  expectMessage(bad, "point_tracking[0].point");
  bad = p;
  bad.joint_tracking_weight = 1.0;
  expectMessage(bad, "joint_reference");
  bad = p;
  bad.normalize_effort_by_strength = true;
  expectMessage(bad, "normalize_effort_by_strength");
}

}  // namespace
}  // namespace dhsim::engine
