// The differentiable twin against Simbody, for both built-in avatars with passive joints, twelve
// foot spheres and two palm spheres, a backpack and an external point load on a 12% uphill grade
// (gravity tilted), at random states
// within the joint limits with the lowest sphere pressed into the floor and every sphere sliding:
// inverse dynamics, contact loads, point positions and Jacobians equal to Simbody's; the exact
// derivatives of inverse dynamics equal to central differences of Simbody's inverse dynamics,
// entry by entry; the dynamic strength surfaces equal to Simbody's actuator limits, and their
// derivatives to central differences of those.

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <random>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/dual_inverse_dynamics_derivatives.h"
#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "models/joint_strength.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/multibody/twin_test_states.h"
#include "tests/engine/optimal_control/collocation_fixtures.h"

namespace dhsim::engine {
namespace {

using test::everyForceSystem;

/// A random state within the joint limits (test::randomTwinState: the stops' exponential region left
/// out) and a time for the point load.
struct RandomState {
  Eigen::VectorXd q, u, udot;
  double t_s = 0.0;
};
RandomState randomState(const AvatarSystem& avatar, const MultibodyTwin& twin, std::mt19937& rng) {
  const test::TwinState state = test::randomTwinState(avatar, twin, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  return {state.q, state.u, state.udot, unit(rng)};
}

SimTK::State simbodyState(const AvatarSystem& avatar, const RandomState& s) {
  SimTK::State state = avatar.makeState();
  state.setTime(s.t_s);
  avatar.setQ(state, s.q);
  avatar.setU(state, s.u);
  return state;
}

class MultibodyTwinTest : public ::testing::TestWithParam<bool> {};

TEST_P(MultibodyTwinTest, EqualsSimbodyAtRandomStatesWithContact) {
  const auto avatar = everyForceSystem(GetParam());
  const MultibodyTwin twin(*avatar);
  const models::AvatarModel& m = avatar->model();
  std::mt19937 rng(11);
  int pressed = 0, sliding = 0;  // states with a group pushed up by > 5 N, pushed sideways by > 1 N
  for (int trial = 0; trial < 100; ++trial) {
    bool pushed_up = false, pushed_sideways = false;
    const RandomState s = randomState(*avatar, twin, rng);
    const SimTK::State state = simbodyState(*avatar, s);
    const std::string where = "state " + std::to_string(trial);

    const Eigen::VectorXd tau_simbody = avatar->inverseDynamics(state, s.udot);
    const Eigen::VectorXd tau = twin.inverseDynamics(s.q, s.u, s.udot, twin.externalLoadsAt(s.t_s));
    test::expectEntriesMatch(tau, tau_simbody, 0.0, 1e-10 * tau_simbody.cwiseAbs().maxCoeff(),
                             where + ": inverse dynamics");

    const std::vector<ContactLoad> simbody_loads = avatar->contactLoads(state);
    const std::vector<ContactLoad> loads = twin.contactLoads(s.q, s.u);
    ASSERT_EQ(loads.size(), simbody_loads.size());
    for (size_t g = 0; g < loads.size(); ++g) {
      ASSERT_EQ(loads[g].group, simbody_loads[g].group);
      const double scale = std::max(1.0, simbody_loads[g].force_G_N.norm());
      test::expectEntriesMatch(loads[g].force_G_N, simbody_loads[g].force_G_N, 0.0, 1e-10 * scale,
                               where + ": contact force of " + loads[g].group);
      test::expectEntriesMatch(loads[g].moment_G_Nm, simbody_loads[g].moment_G_Nm, 0.0,
                               1e-10 * scale, where + ": contact moment of " + loads[g].group);
      pushed_up = pushed_up || simbody_loads[g].force_G_N.z() > 5.0;
      pushed_sideways = pushed_sideways || simbody_loads[g].force_G_N.head<2>().norm() > 1.0;
    }
    pressed += pushed_up;
    sliding += pushed_sideways;

    for (int p = 0; p < static_cast<int>(m.points().size()); ++p) {
      test::expectEntriesMatch(twin.pointPosition(s.q, p), avatar->pointPosition(state, p), 0.0,
                               1e-12, where + ": position of " + m.points()[p].name);
      test::expectEntriesMatch(twin.pointJacobian(s.q, p), avatar->pointJacobian(state, p), 0.0,
                               1e-12, where + ": Jacobian of " + m.points()[p].name);
    }
  }
  // The states exercised what they claim: spheres pressed into the floor and sliding on it (in
  // the others the lowest sphere moves up and away fast enough to lift the smoothed force).
  EXPECT_GE(pressed, 50);
  EXPECT_GE(sliding, 50);
}

TEST_P(MultibodyTwinTest, DerivativesEqualCentralDifferencesOfSimbody) {
  const auto avatar = everyForceSystem(GetParam());
  const MultibodyTwin twin(*avatar);
  const int n = avatar->numDofs();
  InverseDynamicsDerivatives derivatives(twin);
  DualInverseDynamicsDerivatives dual(twin);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const RandomState s = randomState(*avatar, twin, rng);
    const std::string where = "state " + std::to_string(trial);
    const std::vector<TwinPointLoad> loads = twin.externalLoadsAt(s.t_s);
    derivatives.compute(s.q, s.u, s.udot, loads);
    dual.compute(s.q, s.u, s.udot, loads);
    SimTK::State state = simbodyState(*avatar, s);
    const Eigen::VectorXd tau_simbody = avatar->inverseDynamics(state, s.udot);
    const double tau_scale = tau_simbody.cwiseAbs().maxCoeff();
    test::expectEntriesMatch(derivatives.tau(), tau_simbody, 0.0, 1e-10 * tau_scale,
                             where + ": tau (analytic)");
    test::expectEntriesMatch(dual.tau(), tau_simbody, 0.0, 1e-10 * tau_scale,
                             where + ": tau (dual numbers)");

    // Central differences of Simbody's inverse dynamics, column by column.
    const double h = 1e-6;
    Eigen::MatrixXd by_q(n, n), by_u(n, n), by_udot(n, n);
    for (int c = 0; c < n; ++c) {
      RandomState plus = s, minus = s;
      plus.q[c] += h;
      minus.q[c] -= h;
      by_q.col(c) = (avatar->inverseDynamics(simbodyState(*avatar, plus), s.udot) -
                     avatar->inverseDynamics(simbodyState(*avatar, minus), s.udot)) /
                    (2 * h);
      plus = s;
      minus = s;
      plus.u[c] += h;
      minus.u[c] -= h;
      by_u.col(c) = (avatar->inverseDynamics(simbodyState(*avatar, plus), s.udot) -
                     avatar->inverseDynamics(simbodyState(*avatar, minus), s.udot)) /
                    (2 * h);
      Eigen::VectorXd a_plus = s.udot, a_minus = s.udot;
      a_plus[c] += h;
      a_minus[c] -= h;
      by_udot.col(c) =
          (avatar->inverseDynamics(state, a_plus) - avatar->inverseDynamics(state, a_minus)) /
          (2 * h);
    }
    // Roundoff of a difference of torques of size |tau| over 2h, and the step's truncation.
    const double absolute = 1e-7 * std::max(1.0, tau_scale);
    test::expectEntriesMatch(derivatives.tauByQ(), by_q, 1e-5, absolute, where + ": d tau / d q");
    test::expectEntriesMatch(derivatives.tauByU(), by_u, 1e-5, absolute, where + ": d tau / d u");
    test::expectEntriesMatch(derivatives.massMatrix(), by_udot, 1e-5, absolute,
                             where + ": d tau / d udot");
    test::expectEntriesMatch(derivatives.massMatrix(), avatar->massMatrix(state), 0.0, 1e-10,
                             where + ": the mass matrix");
    // The two exact methods agree to roundoff.
    const double exact = 1e-9 * std::max(1.0, tau_scale);
    test::expectEntriesMatch(dual.tauByQ(), derivatives.tauByQ(), 1e-9, exact,
                             where + ": d tau / d q, dual numbers vs analytic");
    test::expectEntriesMatch(dual.tauByU(), derivatives.tauByU(), 1e-9, exact,
                             where + ": d tau / d u, dual numbers vs analytic");
    test::expectEntriesMatch(dual.tauByUDot(), derivatives.massMatrix(), 1e-9, exact,
                             where + ": M, dual numbers vs analytic");
    if (::testing::Test::HasFailure()) return;
  }
}

TEST_P(MultibodyTwinTest, StrengthLimitsEqualSimbodyActuatorsAndTheirDifferences) {
  AvatarSystemOptions o;
  o.actuators = true;
  AvatarSystem avatar(test::builtinAvatar(GetParam()), Conversion::Merged, o);
  const models::AvatarModel& m = avatar.model();
  const int n = m.numDofs();
  const int knee = m.dofIndex("knee_flexion_r"), elbow = m.dofIndex("elbow_flexion_l");
  avatar.updStrength().setScale(knee, 0.6);  // a fatigued knee: the twin sees the scale as set
  const MultibodyTwin twin(avatar);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  SimTK::State state = avatar.makeState();
  auto limitsAt = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
    avatar.setQ(state, q);
    avatar.setU(state, u);
    avatar.system().realize(state, SimTK::Stage::Velocity);
    return avatar.actuatorTorques(state);
  };
  int eccentric = 0, concentric = 0, on_floor = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q = m.neutralPosture(), u(n);
    for (int k = 0; k < n; ++k) {
      const models::DhFrame& f = m.dof(k);
      if (!avatar.isGlobalDof(k)) q[k] = f.lower + unit(rng) * (f.upper - f.lower);
      u[k] = 4.0 * sym(rng);  // rad/s: concentric, eccentric and beyond the held speeds
    }
    const AvatarSystem::ActuatorTorques simbody = limitsAt(q, u);
    const double h = 1e-6;
    for (int k = 0; k < n; ++k) {
      const std::string where = "state " + std::to_string(trial) + ", " + m.dof(k).name;
      const MultibodyTwin::StrengthLimits s = twin.strengthLimits(k, q[k], u[k]);
      const double scale = std::max(1.0, std::abs(simbody.max[k]) + std::abs(simbody.min[k]));
      EXPECT_NEAR(s.tau_max, simbody.max[k], 1e-12 * scale) << where;
      EXPECT_NEAR(s.tau_min, simbody.min[k], 1e-12 * scale) << where;
      // Central differences of Simbody's actuator limits: each limit depends on its own DOF only.
      Eigen::VectorXd q_plus = q, q_minus = q, u_plus = u, u_minus = u;
      q_plus[k] += h;
      q_minus[k] -= h;
      u_plus[k] += h;
      u_minus[k] -= h;
      const AvatarSystem::ActuatorTorques qp = limitsAt(q_plus, u), qm = limitsAt(q_minus, u);
      const AvatarSystem::ActuatorTorques up = limitsAt(q, u_plus), um = limitsAt(q, u_minus);
      const double absolute = 1e-6 * scale, relative = 1e-6;
      auto expectSlope = [&](double exact, double numeric, const char* what) {
        EXPECT_NEAR(exact, numeric, absolute + relative * std::abs(numeric))
            << where << ": " << what;
      };
      expectSlope(s.dmax_dq, (qp.max[k] - qm.max[k]) / (2 * h), "d tau_max / d q");
      expectSlope(s.dmax_du, (up.max[k] - um.max[k]) / (2 * h), "d tau_max / d u");
      expectSlope(s.dmin_dq, (qp.min[k] - qm.min[k]) / (2 * h), "d tau_min / d q");
      expectSlope(s.dmin_du, (up.min[k] - um.min[k]) / (2 * h), "d tau_min / d u");
      // Second derivatives: central differences of the exact first derivatives.
      const MultibodyTwin::StrengthCurvature c = twin.strengthCurvature(k, q[k], u[k]);
      const MultibodyTwin::StrengthLimits sq_p = twin.strengthLimits(k, q[k] + h, u[k]);
      const MultibodyTwin::StrengthLimits sq_m = twin.strengthLimits(k, q[k] - h, u[k]);
      const MultibodyTwin::StrengthLimits su_p = twin.strengthLimits(k, q[k], u[k] + h);
      const MultibodyTwin::StrengthLimits su_m = twin.strengthLimits(k, q[k], u[k] - h);
      expectSlope(c.tau_max(0, 0), (sq_p.dmax_dq - sq_m.dmax_dq) / (2 * h), "d2 tau_max / dq2");
      expectSlope(c.tau_max(1, 1), (su_p.dmax_du - su_m.dmax_du) / (2 * h), "d2 tau_max / du2");
      expectSlope(c.tau_max(0, 1), (su_p.dmax_dq - su_m.dmax_dq) / (2 * h), "d2 tau_max / dq du");
      expectSlope(c.tau_max(1, 0), (sq_p.dmax_du - sq_m.dmax_du) / (2 * h), "d2 tau_max / du dq");
      expectSlope(c.tau_min(0, 0), (sq_p.dmin_dq - sq_m.dmin_dq) / (2 * h), "d2 tau_min / dq2");
      expectSlope(c.tau_min(1, 1), (su_p.dmin_du - su_m.dmin_du) / (2 * h), "d2 tau_min / du2");
      expectSlope(c.tau_min(0, 1), (su_p.dmin_dq - su_m.dmin_dq) / (2 * h), "d2 tau_min / dq du");
      expectSlope(c.tau_min(1, 0), (sq_p.dmin_du - sq_m.dmin_du) / (2 * h), "d2 tau_min / du dq");
      // The strength model's own analytic derivatives agree to roundoff.
      if (!avatar.isGlobalDof(k)) {
        double dq = 0.0, du = 0.0;
        avatar.strength().maxTorqueDerivatives(k, q[k], u[k], dq, du);
        EXPECT_NEAR(s.dmax_dq, dq, 1e-12 * scale) << where;
        EXPECT_NEAR(s.dmax_du, du, 1e-12 * scale) << where;
        avatar.strength().minTorqueDerivatives(k, q[k], u[k], dq, du);
        EXPECT_NEAR(s.dmin_dq, dq, 1e-12 * scale) << where;
        EXPECT_NEAR(s.dmin_du, du, 1e-12 * scale) << where;
        eccentric += u[k] < 0.0 && s.dmax_du != 0.0;
        concentric += u[k] > 0.0 && s.dmax_du != 0.0;
        on_floor += s.dmax_dq == 0.0;
      }
    }
    if (::testing::Test::HasFailure()) return;
  }
  // The states reached every branch: both velocity laws and the angle floor.
  EXPECT_GT(eccentric, 100);
  EXPECT_GT(concentric, 100);
  EXPECT_GT(on_floor, 10);
  // At rest (u = 0, the kink between the concentric and eccentric laws) the curvature is that of
  // the concentric branch: one-sided differences of the first derivatives from u = 0 upwards.
  for (int k = 0; k < n; ++k) {
    if (avatar.isGlobalDof(k)) continue;
    const double q0 = m.dof(k).neutral, h = 1e-7;
    const MultibodyTwin::StrengthCurvature c = twin.strengthCurvature(k, q0, 0.0);
    const MultibodyTwin::StrengthLimits at = twin.strengthLimits(k, q0, 0.0);
    const MultibodyTwin::StrengthLimits up = twin.strengthLimits(k, q0, h);
    const double scale = std::max(1.0, std::abs(c.tau_max(1, 1)));
    EXPECT_NEAR(c.tau_max(1, 1), (up.dmax_du - at.dmax_du) / h, 1e-5 * scale) << m.dof(k).name;
    EXPECT_TRUE(std::isfinite(c.tau_min(1, 1))) << m.dof(k).name;
  }
  // A scale changed after the twin was built (fatigue between solves) is seen too.
  avatar.updStrength().setScale(elbow, 0.8);
  const double peak = avatar.strength().positiveCurve(elbow).capacity(0.5, 0.0);
  EXPECT_NEAR(twin.strengthLimits(elbow, 0.5, 0.0).tau_max, 0.8 * peak, 1e-12 * peak);
  EXPECT_NEAR(twin.strengthLimits(knee, 0.5, 0.0).tau_max,
              0.6 * avatar.strength().positiveCurve(knee).capacity(0.5, 0.0), 1e-12 * peak);
}

TEST(DualInverseDynamicsDerivatives, ColumnsAreTheNamedDofs) {
  const auto avatar = everyForceSystem(false);
  const MultibodyTwin twin(*avatar);
  std::mt19937 rng(2);
  const RandomState s = randomState(*avatar, twin, rng);
  const std::vector<int> some = {avatar->model().dofIndex("knee_flexion_r"),
                                 avatar->model().dofIndex("pelvis_tz"), 0};
  DualInverseDynamicsDerivatives all(twin), subset(twin, some);
  all.compute(s.q, s.u, s.udot);
  subset.compute(s.q, s.u, s.udot);
  for (size_t c = 0; c < some.size(); ++c) {
    EXPECT_EQ(subset.tauByQ().col(c), all.tauByQ().col(some[c]));
    EXPECT_EQ(subset.tauByU().col(c), all.tauByU().col(some[c]));
    EXPECT_EQ(subset.tauByUDot().col(c), all.tauByUDot().col(some[c]));
  }
  EXPECT_THROW(DualInverseDynamicsDerivatives(twin, {avatar->numDofs()}), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(BuiltinAvatars, MultibodyTwinTest, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& case_info) {
                           return std::string(case_info.param ? "Dof105" : "Dof55");
                         });

}  // namespace
}  // namespace dhsim::engine
