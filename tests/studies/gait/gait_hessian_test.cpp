// The exact Hessian of the gait's Lagrangian, foot contact and the free stride duration included,
// against differences of the NLP's own gradient and Jacobian.

#include <gtest/gtest.h>

#include <random>

#include "engine/optimal_control/collocation.h"
#include "studies/gait/gait_problem.h"
#include "studies/gait/gait_scenario.h"
#include "tests/engine/optimal_control/collocation_fixtures.h"

namespace {

TEST(GaitHessian, MatchesDifferencesOfTheLagrangianGradientWithContact) {
  dhsim::studies::GaitScenario sc = dhsim::studies::loadGaitScenario("walk");
  sc.model = "sagittal";
  sc.guess = "compass";
  sc.intervals = 2;
  dhsim::studies::GaitSetup setup = dhsim::studies::buildGait(sc);
  dhsim::engine::CollocationOptions options = dhsim::studies::gaitSolverOptions(sc);
  options.exact_hessian = true;
  options.threads = 1;
  auto nlp = dhsim::engine::makeCollocationNlp(*setup.avatar, setup.problem, options);
  ASSERT_TRUE(nlp->hasHessian());
  Eigen::VectorXd x(nlp->numVariables());
  nlp->initialGuess(x);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Off the guess, so that no joint speed sits on the kink of the strength's velocity law at 0.
  for (int i = 0; i + 1 < x.size(); ++i) x[i] += 0.05 * normal(rng);
  Eigen::VectorXd lambda(nlp->numConstraints());
  for (int j = 0; j < lambda.size(); ++j) lambda[j] = normal(rng);
  const Eigen::MatrixXd given = dhsim::test::hessianOf(*nlp, x, 1.0, lambda);
  const Eigen::MatrixXd numeric =
      dhsim::test::freeTimeLagrangianHessianByDifferences(*nlp, x, 1.0, lambda, 1e-6);
  dhsim::test::expectEntriesMatch(given, numeric, 1e-4, 1e-4, "sagittal gait");
}

}  // namespace
