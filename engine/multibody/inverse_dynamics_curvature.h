#pragma once
// The Hessian of phi(q, u, udot) = lambda^T ID(q, u, udot) of a MultibodyTwin, for multipliers
// lambda (dim numDofs), exact and analytic: the symmetric (q, u) block and the udot x q block
// d(M(q)^T lambda) / d q, with gravity, passive joints, the smooth sphere-ground contact and point
// loads. Ground-frame spatial algebra as in inverse_dynamics_derivatives.h.
//
// The virtual velocity psi_j = sum of lambda_i S_i over the DOFs i on the path to frame j turns
// phi into a sum over bodies, phi = sum_j psi_j . (I_j a_j + v_j x* I_j v_j - phi_ext,j) -
// sum lambda_p passive_p. Along q_k every quantity of the subtree of k turns with S_k, which
// leaves each body's term unchanged but for the parts that come from above k: per DOF k with
// parent frame P (the ground accelerating at -g), w_k = S_k x v_P, rho_k = S_k x psi_P,
// e_k = S_k x a_P - w_k x v_P. Over the subtree of k: composite inertia Ic, momentum h, inertial
// force F, virtual momentum Y = sum I psi, G = sum [psi x* I v + I (v x psi) - v x* I psi], the
// bias Bc = sum (v x*) I - I (v x) and the same Bp with psi for v (both symmetric);
// N x = Bp x - x x* Y, Z_k = S_k x* Y. Then
//   d phi / d q_k = -rho_k . F - e_k . Y + w_k . G,  d phi / d u_k = -S_k . G - 2 w_k . Y,
//   (M lambda)_k = S_k . Y,
// and for DOF j on the path to k (j = k included; composites at k unless said otherwise):
//   d2 phi / dq_j dq_k = rho_j . [Ic e_k + Bc w_k + w_k x* h - S_k x* F] + e_j . [Ic rho_k - Z_k]
//                        + w_j . [Bc rho_k - rho_k x* h - N w_k + S_k x* G],
//   d2 phi / du_j du_k = -S_j . N S_k,
//   d2 phi / dq_j du_k = rho_j . [2 Ic w_k - Bc S_k - S_k x* h] + w_j . N S_k,
//   d2 phi / dq_k du_j = S_j . [-Bc rho_k + rho_k x* h + v_P x* Z_k - S_k x* (v_P x* Y)
//                        - S_k x* G + Bp w_k] + 2 w_j . [Ic rho_k - Z_k]  (j above k),
//   d (M lambda)_k / d q_j = -rho_j . Ic S_k,  d (M lambda)_j / d q_k = S_j . [Z_k - Ic rho_k];
// pairs of DOFs on different branches give zero. An external force on body j (contact sphere or
// point load) adds e(xi) = -psi_j . phi_ext of xi = (x, v_j, psi_j), x its point (contact: the
// sphere centre): with J_k = d xi / d q_k = (S_k applied at x, S_k x v_j - w_k,
// S_k x psi_j - rho_k) and K_k = d xi / d u_k = (0, S_k, 0), d J_k / d q_i = S_i turning J_k (i on
// the path to k) and d K_k / d q_i = (0, S_i x S_k, 0) (i above k), the chain rule with e's
// gradient and Hessian by xi (contact: the force's own second derivatives by the indentation and
// the contact point's velocity from nested dual numbers, the rest by hand). The point's part of
// J_k is linear in S_k, so all terms on one body are first summed in the coordinates
// (S, v_j, psi_j) and then taken along its path once. Passive moments: nested dual numbers.
//
// One per thread: compute() does not allocate.

#include <Eigen/Core>
#include <vector>

#include "engine/multibody/multibody_twin.h"
#include "engine/multibody/spatial_algebra.h"
#include "engine/multibody/twin_algorithms.h"

namespace dhsim::engine {

class InverseDynamicsCurvature {
 public:
  explicit InverseDynamicsCurvature(const MultibodyTwin& twin);

  /// Evaluates at q, u, udot (dim numDofs, DH order) with multipliers lambda (dim numDofs, 1/(N m)
  /// or 1/N of each DOF's generalized force) and point loads (ground axes).
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
               const Eigen::VectorXd& lambda, const std::vector<TwinPointLoad>& loads = {});

  /// 2 numDofs x 2 numDofs, symmetric: the Hessian of lambda^T ID by (q, u), q first.
  const Eigen::MatrixXd& hessian() const { return hessian_; }
  /// numDofs x numDofs: entry (k, j) = d (M(q)^T lambda)_k / d q_j, the Hessian's udot x q block.
  const Eigen::MatrixXd& massTimesLambdaByQ() const { return mass_lambda_by_q_; }
  /// dim 2 numDofs: the gradient of lambda^T ID by (q, u), q first.
  const Eigen::VectorXd& gradient() const { return gradient_; }
  /// dim numDofs: M(q)^T lambda, the gradient by udot.
  const Eigen::VectorXd& massTimesLambda() const { return mass_lambda_; }

 private:
  using Xi = Eigen::Matrix<double, 15, 1>;  ///< (point, body velocity, virtual velocity)
  using XiMatrix = Eigen::Matrix<double, 15, 15>;
  /// (body motion, body velocity, virtual velocity): a point's motion along q_k is S_k applied at
  /// the point, so every external term on one body is summed in these 18 coordinates first.
  using BodyXi = Eigen::Matrix<double, 18, 1>;
  using BodyXiMatrix = Eigen::Matrix<double, 18, 18>;

  /// Axes, velocities, accelerations and virtual velocities of every frame; each body's inertia
  /// and its terms (momentum, inertial force, virtual momentum, G and the two bias matrices),
  /// summed over subtrees.
  void computeBodiesAndComposites(const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
                                  const Eigen::VectorXd& lambda);
  /// The rigid bodies' gradient and Hessian, DOF pair by DOF pair along each path.
  void addRigidBodyCurvature();
  /// Adds an external term e(xi) on frame j at point x (ground, m) by its gradient and Hessian in
  /// xi (point, v_j, psi_j) to the frame's sums in body coordinates.
  void addExternalTerm(int frame, const Eigen::Vector3d& x, const Xi& g, const XiMatrix& h);
  /// The external terms' sums on one frame into the gradient and Hessian, DOF pair by DOF pair
  /// along its path; the sums cleared.
  void addExternalCurvature(int frame);
  void addContactCurvature();
  void addPointLoadCurvature(const std::vector<TwinPointLoad>& loads);
  void addPassiveCurvature(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                           const Eigen::VectorXd& lambda);

  const MultibodyTwin& twin_;
  TwinWorkspace<double> positions_;
  std::vector<std::vector<int>> path_;  ///< DOFs on the path from the ground to each frame
  std::vector<int> parent_frame_;       ///< per DOF: the parent frame of its row (-1: ground)
  SpatialVector a_ground_;
  // Per frame.
  std::vector<SpatialVector> velocity_, acceleration_, psi_;
  /// Composites over each frame's subtree (the frame's own body terms before accumulation).
  std::vector<SpatialMatrix> inertia_, bias_, psi_bias_;
  std::vector<SpatialVector> momentum_, force_, psi_momentum_, g_;
  // Per DOF.
  std::vector<SpatialVector> axis_, w_, rho_, e_;
  /// The per-DOF vectors of the formulas above: A1, A2, A3 (q q), N S (u u, q u), C1 (q u, j on
  /// the path), D1, D2 (q u, j above), Ic S, Z - Ic rho (udot q).
  std::vector<SpatialVector> a1_, a2_, a3_, ns_, c1_, d1_, d2_, is_, zr_;
  /// Per frame: the external terms' gradient and Hessian in body coordinates and sum of x g_x^T
  /// (the points' own curvature), and which frames carry any.
  std::vector<BodyXi> body_gradient_;
  std::vector<BodyXiMatrix> body_hessian_;
  std::vector<Eigen::Matrix3d> point_moment_;
  std::vector<char> is_touched_;
  std::vector<int> touched_;
  // Scratch of addExternalCurvature, one entry per DOF on the path.
  std::vector<BodyXi> xi_by_q_, t_, h_xi_by_q_;
  std::vector<SpatialVector> h_vv_s_;
  Eigen::MatrixXd hessian_, mass_lambda_by_q_;
  Eigen::VectorXd gradient_, mass_lambda_;
};

}  // namespace dhsim::engine
