#pragma once
// Small models and derivative checks shared by the collocation and posture-prediction tests.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/nlp_problem.h"
#include "models/avatar_model.h"

namespace dhsim::test {

/// One DOF rooted at the ground carrying a point-like mass (point "mass") at `com` of its frame; a
/// fixed row first turns the joint axis horizontal (for the pendulum) when `horizontal_axis`. The
/// branch is named `branch` ("global" makes the DOF unactuated).
std::shared_ptr<const models::AvatarModel> oneDof(models::JointType type, bool horizontal_axis,
                                                  double mass, const Eigen::Vector3d& com,
                                                  const std::string& branch = "arm");

/// A 1 kg mass on a vertical slider: with gravity off, the double integrator tau = udot.
std::shared_ptr<const models::AvatarModel> unitMassSlider(const std::string& branch = "arm");

engine::AvatarSystemOptions noGravity();

/// Every entry of `given` within absolute + relative * |numeric| of `numeric`; the failure names
/// the worst entry, so that a wrong small block cannot hide behind large entries.
void expectEntriesMatch(const Eigen::MatrixXd& given, const Eigen::MatrixXd& numeric,
                        double relative, double absolute, const std::string& label);

/// The NLP's sparse Jacobian at `x` against central differences of its constraints, entry by
/// entry (expectEntriesMatch, 1e-6 relative + 1e-6 absolute), and every entry outside the pattern
/// zero. An empty x: random in [-1, 1].
void expectJacobianMatches(engine::NlpProblem& nlp, const std::string& label,
                           Eigen::VectorXd x = {});

/// The objective gradient at `x` against central differences, to `tolerance` (absolute, scaled by
/// max(1, |g|)).
void expectGradientMatches(engine::NlpProblem& nlp, const Eigen::VectorXd& x,
                           const std::string& label, double tolerance = 1e-6);

/// The Hessian of the Lagrangian sigma f + lambda^T g as a full matrix, from the NLP's
/// lower-triangle pattern (every entry of the pattern is checked to lie on or below the diagonal).
Eigen::MatrixXd hessianOf(engine::NlpProblem& nlp, const Eigen::VectorXd& x, double sigma,
                          const Eigen::VectorXd& lambda);

/// Central differences (step `step` (1 + |x_i|)) of sigma grad f + J^T lambda, symmetrized.
Eigen::MatrixXd lagrangianHessianByDifferences(engine::NlpProblem& nlp, const Eigen::VectorXd& x,
                                               double sigma, const Eigen::VectorXd& lambda,
                                               double step);

/// lagrangianHessianByDifferences for a free final time (the last variable): the duration's row
/// and column from differences along T alone (step 1e-3 (1 + T)) of the analytic gradient
/// entries. The objective's derivative by T is itself a difference (step 1e-6), too rough to be
/// differenced again along the other variables.
Eigen::MatrixXd freeTimeLagrangianHessianByDifferences(engine::NlpProblem& nlp,
                                                       const Eigen::VectorXd& x, double sigma,
                                                       const Eigen::VectorXd& lambda, double step);

}  // namespace dhsim::test
