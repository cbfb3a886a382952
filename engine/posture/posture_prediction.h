#pragma once
// Posture prediction with Ipopt. The variables are the free DOFs (DH coordinates, bounded by the
// joint limits); point targets are equality constraints whose Jacobian rows are Simbody station
// Jacobians, direction targets inequality constraints from the body's angular-velocity Jacobian,
// floors and obstacle boxes inequality constraints. Gradients: exact for displacement, discomfort,
// potential energy (its gradient is the gravity torque vector from inverse dynamics), effort (the
// gravity torques' Jacobian from the differentiable twin, engine/multibody) and the constraints.
// Ipopt gets the Hessian of the Lagrangian: the constraints' kinematic curvature exactly from the
// point and angular Jacobians (for DOF a on the chain to DOF b, d J_b / d q_a = omega_a x J_b), the
// joint measures' closed-form second derivatives, the twin's gravity-torque Jacobian for potential
// energy and, for effort, the strength ratios' Jacobian and curvature (the third derivative of the
// potential energy along the ratios, by differences of the exact gravity-torque Jacobian).
//
// From a warm start Ipopt minimizes the measure under the constraints directly (at most 30
// iterations). Otherwise, or when that does not reach every target, the closest posture comes
// first: projected damped least squares (Levenberg-Marquardt) on the summed squared distance to the
// targets within the joint limits, regularized by 1e-4 of the joint displacement and then without
// it. If it touches every target, Ipopt minimizes the measure under the target constraints from the
// warm start; otherwise the solution says Unreachable with the closest posture and each residual
// (with direction, floor or obstacle constraints, Ipopt polishes that closest posture under them).
//
// The avatar's force elements must be gravity only (no passive forces, no contact) so that the
// gravity torques are those of the posture.

#include <Eigen/Core>
#include <memory>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/nlp_problem.h"
#include "engine/posture/posture_problem.h"
#include "engine/posture/posture_solution.h"

namespace dhsim::models {
class JointStrength;
}

namespace dhsim::engine {

/// Reusable posture predictor for one avatar: holds one SimTK::State and the strength data, so
/// use one per thread.
class PosturePredictor {
 public:
  /// Reads the built-in strength data for the avatar (effort, gravity torque percentages) when it
  /// fits the model; without it effort is NaN and may not be weighted.
  explicit PosturePredictor(const AvatarSystem& avatar);
  ~PosturePredictor();
  PosturePredictor(const PosturePredictor&) = delete;
  PosturePredictor& operator=(const PosturePredictor&) = delete;

  const AvatarSystem& avatar() const { return avatar_; }
  bool hasStrength() const { return strength_ != nullptr; }

  /// Predicts the posture. `warm_start` (dim numDofs, or empty for the measures' neutral) is the
  /// starting posture; locked DOFs take their held values. Throws std::invalid_argument naming the
  /// field for a bad problem (unknown point or DOF, NaN target, locked value outside the limits,
  /// negative weights, ...).
  PostureSolution solve(const PostureProblem& problem, const Eigen::VectorXd& warm_start = {});

  /// The report of `solve` for a given posture q (dim numDofs), without optimizing: residuals,
  /// measures, joints near limits, gravity torques. status: Reached if every target is within
  /// tolerance, else Unreachable.
  PostureSolution evaluate(const PostureProblem& problem, const Eigen::VectorXd& q);

 private:
  const AvatarSystem& avatar_;
  std::unique_ptr<models::JointStrength> strength_;
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

/// One-off prediction (builds a PosturePredictor).
PostureSolution predictPosture(const AvatarSystem& avatar, const PostureProblem& problem,
                               const Eigen::VectorXd& warm_start = {});

/// The NLP of a posture problem (for derivative checks): variables are the free DOFs in model
/// order; `closest` selects the closest-posture problem instead of the target constraints.
/// `strength` may be null if effort is not weighted.
std::unique_ptr<NlpProblem> makePostureNlp(const AvatarSystem& avatar,
                                           const models::JointStrength* strength,
                                           const PostureProblem& problem,
                                           const Eigen::VectorXd& start, bool closest);

}  // namespace dhsim::engine
