// The analytic Hessian of lambda^T ID (InverseDynamicsCurvature) against central differences of
// the exact first derivatives (InverseDynamicsDerivatives), entry by entry, for both built-in
// avatars with passive joints (some pushed into their stops), twelve foot spheres and two palm
// spheres, a backpack and an external point load on a 12% uphill grade, at random states with the
// lowest sphere pressed into the floor and every sphere sliding; its gradient equal to the
// contracted exact derivatives; and the comparison shown to detect a missing contact curvature and
// wrong multipliers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/inverse_dynamics_curvature.h"
#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "tests/engine/builtin_avatars.h"
#include "tests/engine/multibody/twin_test_states.h"
#include "tests/engine/optimal_control/collocation_fixtures.h"

// Counts heap allocations while enabled, to check that compute() allocates nothing: malloc itself
// is interposed (glibc's __libc_malloc underneath), since Eigen allocates with malloc and operator
// new calls it too.
// Under AddressSanitizer, which owns malloc, the count is left out (the plain build checks it).
#if defined(__SANITIZE_ADDRESS__)
#define DHSIM_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DHSIM_ADDRESS_SANITIZER 1
#endif
#endif
namespace {
bool g_count_allocations = false;
long g_allocations = 0;
}  // namespace
#if !defined(DHSIM_ADDRESS_SANITIZER)
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  return __libc_malloc(size);
}
#endif

namespace dhsim::engine {
namespace {

using test::everyForceSystem;

/// A random state (test::randomTwinState) with every fifth passive joint pushed into a stop and the
/// lowest sphere sinking, multipliers in [-1, 1], and a time for the point load.
struct RandomState {
  Eigen::VectorXd q, u, udot, lambda;
  double t_s = 0.0;
};
RandomState randomState(const AvatarSystem& avatar, const MultibodyTwin& twin, std::mt19937& rng) {
  const test::TwinState state = test::randomTwinState(avatar, twin, rng, {true, true});
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  RandomState s{state.q, state.u, state.udot, {}, 0.0};
  s.lambda = Eigen::VectorXd::NullaryExpr(s.q.size(), [&] { return sym(rng); });
  s.t_s = unit(rng);
  return s;
}

/// The exact gradient of lambda^T ID by (q, u, udot) (dim 3 numDofs) from the first derivatives.
Eigen::VectorXd exactGradient(InverseDynamicsDerivatives& d, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
                              const Eigen::VectorXd& lambda,
                              const std::vector<TwinPointLoad>& loads) {
  d.compute(q, u, udot, loads);
  const int n = static_cast<int>(q.size());
  Eigen::VectorXd g(3 * n);
  g << d.tauByQ().transpose() * lambda, d.tauByU().transpose() * lambda,
      d.massMatrix().transpose() * lambda;
  return g;
}

/// Central differences of the exact gradient along each q and u (step h): the (q, u) Hessian
/// (2n x 2n, not symmetrized) and d(M^T lambda) / d q (n x n).
struct DifferencedCurvature {
  Eigen::MatrixXd hessian, mass_lambda_by_q;
};
DifferencedCurvature differencedCurvature(InverseDynamicsDerivatives& d, const RandomState& s,
                                          const Eigen::VectorXd& lambda,
                                          const std::vector<TwinPointLoad>& loads, double h) {
  const int n = static_cast<int>(s.q.size());
  DifferencedCurvature out;
  out.hessian.resize(2 * n, 2 * n);
  out.mass_lambda_by_q.resize(n, n);
  for (int c = 0; c < 2 * n; ++c) {
    Eigen::VectorXd q_plus = s.q, q_minus = s.q, u_plus = s.u, u_minus = s.u;
    (c < n ? q_plus[c] : u_plus[c - n]) += h;
    (c < n ? q_minus[c] : u_minus[c - n]) -= h;
    const Eigen::VectorXd column = (exactGradient(d, q_plus, u_plus, s.udot, lambda, loads) -
                                    exactGradient(d, q_minus, u_minus, s.udot, lambda, loads)) /
                                   (2.0 * h);
    out.hessian.col(c) = column.head(2 * n);
    if (c < n) out.mass_lambda_by_q.col(c) = column.tail(n);
  }
  return out;
}

std::string scientific(double x) {
  std::ostringstream out;
  out << std::scientific << x;
  return out.str();
}

/// The worst entry error of `given` against `numeric`, relative to numeric's largest entry.
double worstRelativeError(const Eigen::MatrixXd& given, const Eigen::MatrixXd& numeric) {
  return (given - numeric).cwiseAbs().maxCoeff() / numeric.cwiseAbs().maxCoeff();
}

// The step: an exact gradient's central difference errs by O(h^2 |g'|) (truncation) and
// O(eps |g| / h) (rounding). The stiff contact makes the truncation dominate down to h = 1e-6: at
// these states the worst entry's error falls 100-fold per decade of h, from about 3e-4 of the
// largest entry at h = 1e-4 to 3e-8 at h = 1e-6, and rounding takes over below (about 2e-8 of
// d(M^T lambda)/dq at h = 1e-7). With h = 1e-6 a tolerance of 1e-6 of the largest entry leaves a
// factor of 30 for the differences' own error.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

class InverseDynamicsCurvatureTest : public ::testing::TestWithParam<bool> {};

TEST_P(InverseDynamicsCurvatureTest, EqualsCentralDifferencesOfTheExactGradient) {
  const auto avatar = everyForceSystem(GetParam());
  const MultibodyTwin twin(*avatar);
  const int n = avatar->numDofs();
  InverseDynamicsDerivatives derivatives(twin);
  InverseDynamicsCurvature curvature(twin);
  std::mt19937 rng(7);
  int pressed = 0, stopped = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const RandomState s = randomState(*avatar, twin, rng);
    const std::string where = "state " + std::to_string(trial);
    const std::vector<TwinPointLoad> loads = twin.externalLoadsAt(s.t_s);
    ASSERT_FALSE(loads.empty());
    curvature.compute(s.q, s.u, s.udot, s.lambda, loads);

    // The gradient equals the contracted exact derivatives to roundoff.
    const Eigen::VectorXd g = exactGradient(derivatives, s.q, s.u, s.udot, s.lambda, loads);
    const double g_scale = g.cwiseAbs().maxCoeff();
    test::expectEntriesMatch(curvature.gradient(), g.head(2 * n), 0.0, 1e-10 * g_scale,
                             where + ": gradient by q, u");
    test::expectEntriesMatch(curvature.massTimesLambda(), g.tail(n), 0.0, 1e-10 * g_scale,
                             where + ": M^T lambda");
    // Contact pressed and passive stops engaged: their curvature is in the comparison.
    for (const ContactLoad& c : twin.contactLoads(s.q, s.u)) pressed += c.force_G_N.z() > 5.0;
    for (const PassiveJoint& p : twin.passiveJoints())
      stopped += s.q[p.dof] > p.upper || s.q[p.dof] < p.lower;

    const DifferencedCurvature numeric =
        differencedCurvature(derivatives, s, s.lambda, loads, kStep);
    const double scale = numeric.hessian.cwiseAbs().maxCoeff();
    const double m_scale = numeric.mass_lambda_by_q.cwiseAbs().maxCoeff();
    test::expectEntriesMatch(curvature.hessian(), numeric.hessian, 0.0, kTolerance * scale,
                             where + ": Hessian by (q, u)");
    test::expectEntriesMatch(curvature.massTimesLambdaByQ(), numeric.mass_lambda_by_q, 0.0,
                             kTolerance * m_scale, where + ": d (M^T lambda) / d q");
    worst =
        std::max({worst, worstRelativeError(curvature.hessian(), numeric.hessian),
                  worstRelativeError(curvature.massTimesLambdaByQ(), numeric.mass_lambda_by_q)});
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GE(pressed, 6);
  EXPECT_GE(stopped, 6);
  RecordProperty("worst_relative_error", scientific(worst));
}

TEST_P(InverseDynamicsCurvatureTest, IsSymmetricAsTheDifferencesAre) {
  const auto avatar = everyForceSystem(GetParam());
  const MultibodyTwin twin(*avatar);
  InverseDynamicsDerivatives derivatives(twin);
  InverseDynamicsCurvature curvature(twin);
  std::mt19937 rng(23);
  const RandomState s = randomState(*avatar, twin, rng);
  const std::vector<TwinPointLoad> loads = twin.externalLoadsAt(s.t_s);
  curvature.compute(s.q, s.u, s.udot, s.lambda, loads);
  const Eigen::MatrixXd& h = curvature.hessian();
  EXPECT_EQ((h - h.transpose()).cwiseAbs().maxCoeff(), 0.0);
  // The differences, which know nothing of the symmetry, have it to within the tolerance, so the
  // entry-by-entry comparison checks both orders of every pair of DOFs.
  const Eigen::MatrixXd numeric =
      differencedCurvature(derivatives, s, s.lambda, loads, kStep).hessian;
  EXPECT_LT((numeric - numeric.transpose()).cwiseAbs().maxCoeff(),
            kTolerance * numeric.cwiseAbs().maxCoeff());
  // Repeated evaluation gives the same numbers (no state kept between calls).
  const Eigen::MatrixXd first = h;
  curvature.compute(s.q, 2.0 * s.u, s.udot, s.lambda, loads);
  curvature.compute(s.q, s.u, s.udot, s.lambda, loads);
  EXPECT_EQ((curvature.hessian() - first).cwiseAbs().maxCoeff(), 0.0);
}

/// The comparison has teeth: a curvature without the contact's second derivatives (the same twin
/// without contact: the contact term's Hessian is exactly what is then missing), or one for a
/// multiplier changed by 0.5 in a single DOF (the pelvis's height), misses the differences by more
/// than 100 times the tolerance.
TEST_P(InverseDynamicsCurvatureTest, ComparisonDetectsMissingContactAndWrongMultipliers) {
  const auto avatar = everyForceSystem(GetParam());
  const auto no_contact = everyForceSystem(GetParam(), false);
  const MultibodyTwin twin(*avatar), twin_without(*no_contact);
  ASSERT_FALSE(twin.contactSpheres().empty());
  ASSERT_TRUE(twin_without.contactSpheres().empty());
  InverseDynamicsDerivatives derivatives(twin);
  InverseDynamicsCurvature curvature(twin), without_contact(twin_without);
  std::mt19937 rng(31);
  const RandomState s = randomState(*avatar, twin, rng);
  const std::vector<TwinPointLoad> loads = twin.externalLoadsAt(s.t_s);
  const DifferencedCurvature numeric = differencedCurvature(derivatives, s, s.lambda, loads, kStep);

  curvature.compute(s.q, s.u, s.udot, s.lambda, loads);
  EXPECT_LE(worstRelativeError(curvature.hessian(), numeric.hessian), kTolerance);

  without_contact.compute(s.q, s.u, s.udot, s.lambda, loads);
  const double missing_contact = worstRelativeError(without_contact.hessian(), numeric.hessian);
  EXPECT_GT(missing_contact, 100.0 * kTolerance);
  RecordProperty("missing_contact_error", scientific(missing_contact));

  Eigen::VectorXd wrong = s.lambda;
  wrong[avatar->model().dofIndex("pelvis_tz")] += 0.5;
  curvature.compute(s.q, s.u, s.udot, wrong, loads);
  const double wrong_hessian = worstRelativeError(curvature.hessian(), numeric.hessian);
  const double wrong_mass =
      worstRelativeError(curvature.massTimesLambdaByQ(), numeric.mass_lambda_by_q);
  EXPECT_GT(wrong_hessian, 100.0 * kTolerance);
  EXPECT_GT(wrong_mass, 100.0 * kTolerance);
  RecordProperty("wrong_multiplier_error", scientific(wrong_hessian));
  RecordProperty("wrong_multiplier_mass_error", scientific(wrong_mass));
}

TEST_P(InverseDynamicsCurvatureTest, ComputeDoesNotAllocate) {
#if defined(DHSIM_ADDRESS_SANITIZER)
  GTEST_SKIP() << "AddressSanitizer owns malloc: the allocations are counted in the plain build";
#endif
  const auto avatar = everyForceSystem(GetParam());
  const MultibodyTwin twin(*avatar);
  InverseDynamicsCurvature curvature(twin);
  std::mt19937 rng(3);
  const RandomState s = randomState(*avatar, twin, rng);
  const std::vector<TwinPointLoad> loads = twin.externalLoadsAt(s.t_s);
  g_allocations = 0;
  g_count_allocations = true;
  curvature.compute(s.q, s.u, s.udot, s.lambda, loads);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 0);
  // The counter sees Eigen's allocations and operator new's.
  g_count_allocations = true;
  const Eigen::VectorXd copy = s.lambda;
  const auto boxed = std::make_unique<double>(1.0);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 2);
  EXPECT_EQ(copy.size(), s.lambda.size());
}

INSTANTIATE_TEST_SUITE_P(BuiltinAvatars, InverseDynamicsCurvatureTest,
                         ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& case_info) {
                           return std::string(case_info.param ? "Dof105" : "Dof55");
                         });

}  // namespace
}  // namespace dhsim::engine
