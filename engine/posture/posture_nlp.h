#pragma once
// The NLP of a posture problem (internal to engine/posture; posture_prediction.h is the public
// face). Its member functions live in two files: posture_nlp.cpp (set-up, bounds, the measures,
// objective, constraints and their gradients) and posture_nlp_hessian.cpp (the Hessian of the
// Lagrangian and the gravity torques' derivatives it needs).

#include <Eigen/Core>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/optimal_control/nlp_problem.h"
#include "engine/posture/resolved_posture_problem.h"

namespace dhsim::models {
class JointStrength;
}

namespace dhsim::engine {

/// Weight of the joint displacement (rad^2) that regularizes the closest-posture objective,
/// relative to the squared distance (m^2): it picks one of the equally close postures and moves the
/// distance only at second order.
constexpr double kClosestRegularization = 1e-4;

/// The strength S > 0 (N m or N) of DOF `dof` at angle q in the direction of torque tau, at zero
/// speed.
double torqueStrength(const models::JointStrength& strength, int dof, double q, double tau);

/// The measures at one posture (unweighted).
struct MeasureValues {
  double displacement = 0.0, discomfort = 0.0, effort = 0.0, potential = 0.0;
};

/// The posture NLP. Variables x_i = scale_i q_free(i). Constraint rows, in order: the point
/// targets' moving axes (not in the closest-posture problem), directions, floors, boxes.
class PostureNlp : public NlpProblem {
 public:
  /// `closest`: minimize the summed squared distance to the targets (regularized by
  /// kClosestRegularization x the displacement) instead of the measure under the target
  /// constraints. `state` and `derivatives` are the caller's scratch, used by every evaluation.
  PostureNlp(const AvatarSystem& avatar, const models::JointStrength* strength,
             ResolvedPostureProblem r, const Eigen::VectorXd& start_q, bool closest,
             SimTK::State& state, InverseDynamicsDerivatives& derivatives);

  int numVariables() const override { return static_cast<int>(r_.free.size()); }
  int numConstraints() const override { return m_; }

  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override;

  void initialGuess(Eigen::VectorXd& x) const override { x = start_; }

  double objective(const double* x) override;

  void objectiveGradient(const double* x, double* gradient) override;

  void constraints(const double* x, double* g) override;

  void jacobianPattern(std::vector<int>& rows, std::vector<int>& columns) const override {
    rows = rows_;
    columns = cols_;
  }

  void jacobianValues(const double* x, double* values) override;

  bool hasHessian() const override { return true; }

  /// Dense lower triangle: with the effort measure every pair of free DOFs couples (the arms both
  /// load the spine), and the problems are small.
  void hessianPattern(std::vector<int>& rows, std::vector<int>& columns) const override;

  /// Exact second derivatives of the kinematic terms (from the point and angular Jacobians) and of
  /// the joint measures; effortHessian() for effort, differences of the gravity torques for
  /// potential energy.
  void hessianValues(const double* x, double sigma, const double* lambda, double* values) override;

  /// q (dim numDofs) of variables x.
  Eigen::VectorXd postureOf(const Eigen::VectorXd& x) const;

 private:
  /// Moves the state and the measures to variables x (no work if x is the current point).
  void update(const double* x);

  bool needGravity() const { return r_.weights.effort > 0.0 || r_.weights.potential > 0.0; }

  double weightedMeasure(const MeasureValues& v) const;

  /// Measures at a state realized to Position at q.
  MeasureValues evaluateMeasures(const SimTK::State& state, const Eigen::VectorXd& q, bool gravity);

  /// Gradient of the weighted measure with respect to q (dim numDofs).
  Eigen::VectorXd measureGradient();

  /// The direction row's body axis in ground.
  Eigen::Vector3d axisG(const ResolvedPostureProblem::Direction& d) const;

  /// The free DOFs' columns of a 3 x numDofs Jacobian.
  Eigen::MatrixXd freeColumns(const Eigen::MatrixXd& jacobian) const {
    return jacobian(Eigen::all, r_.free);
  }

  /// Whether free DOF a lies on the chain from the root to free DOF b (or is b).
  bool before(int a, int b) const { return before_[a * numVariables() + b]; }

  /// Free DOFs that move a point.
  std::vector<int> movers(int point) const;

  /// Adds sum_c f_c d^2 p_c / dq_a dq_b of a point p(q) to h (free DOFs).
  void addPointCurvature(int point, const Eigen::Vector3d& f, Eigen::MatrixXd& h) const;

  /// Adds l d^2 (a_G . d) / dq_a dq_b of a direction row: d (omega_b x a_G) / dq_a = omega_a x
  /// (omega_b x a_G) for a on the chain to b.
  void addDirectionCurvature(const ResolvedPostureProblem::Direction& d, double l,
                             Eigen::MatrixXd& h) const;

  /// Adds factor x the weighted measure's Hessian with respect to the free q.
  void addMeasureHessian(double factor, Eigen::MatrixXd& h);

  /// d G_free / d q_free (free x free) at posture q, G the gravity torques: the twin's exact
  /// derivatives of inverse dynamics at u = udot = 0.
  Eigen::MatrixXd gravityJacobianAt(const Eigen::VectorXd& q);

  /// The effort's Hessian with respect to the free q: 2 (J_r^T J_r + sum_k r_k d2 r_k) for the
  /// strength ratios r_k = tau_k(q) s_k(q_k), s_k = 1 / S_k. With w_k = r_k s_k, sum_k r_k d2 r_k
  /// = d2 (w . G) + the s_k' and s_k'' terms, and d2 (w . G) = d3 V[w] (G is the gradient of the
  /// potential energy V), the derivative along w of the exact dG/dq, by central differences. (The
  /// Gauss-Newton part alone left Ipopt stalled at its iteration limit.)
  Eigen::MatrixXd effortHessian();

  /// The strength ratios r_k = tau_g,k / S_k of the actuated DOFs at a posture realized in state.
  Eigen::VectorXd strengthRatios(const SimTK::State& state, const Eigen::VectorXd& q,
                                 Eigen::VectorXd& gravity_torque) const;

  /// The gravity torques' Jacobian over the free DOFs (numDofs x free; the twin's exact
  /// derivatives) and, with effort weighted, the strength ratios' (actuated x free), at the
  /// current posture. r_k = G_k s_k(q_k) with s_k = 1 / S_k in G_k's direction:
  /// dr_k / dq = s_k dG_k / dq + G_k s_k' e_k, s_k' by central differences of the strength model.
  void gravityDerivatives();

  const AvatarSystem& avatar_;
  const models::JointStrength* strength_;
  ResolvedPostureProblem r_;
  bool closest_;
  SimTK::State& state_;
  InverseDynamicsDerivatives& derivatives_;
  Eigen::VectorXd start_;
  int m_ = 0;
  std::vector<int> rows_, cols_;
  Eigen::VectorXd q_;
  bool valid_ = false, gradient_valid_ = false, gravity_derivatives_valid_ = false;
  MeasureValues measures_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd tau_;       ///< gravity torques at q_, with effort weighted
  std::vector<char> before_;  ///< before(a, b) for free DOFs, row-major
  Eigen::VectorXd ratios_;    ///< strength ratios at q_, with effort weighted
  Eigen::MatrixXd gravity_jacobian_, ratio_jacobian_;
};

}  // namespace dhsim::engine
