#pragma once
// tau = ID(q, u, udot) of a MultibodyTwin and its exact first derivatives d tau / d q,
// d tau / d u and d tau / d udot = M(q), analytic (Carpentier & Mansard 2018, "Analytical
// derivatives of rigid body dynamics algorithms", in ground-frame spatial algebra), with gravity,
// passive joints, contact and point loads.
//
// With S_k the spatial axis of DOF k, P its parent frame, w_k = S_k x v_P, e_k = S_k x a_P -
// w_k x v_P, and over the subtree of k the composite inertia Ic, momentum h, inertial force F and
// Bc = sum (v_j x*) I_j - I_j (v_j x):
//   d tau_i / d q_k   = S_i . [S_k x* F_k - Ic_k e_k - w_k x* h_k - Bc_k w_k]  (i ancestor of k
//                       or k), -S_i . [Ic_i e_k + w_k x* h_i + Bc_i w_k]      (i descendant of k),
//   d tau_i / d u_k   = S_i . [Bc_m S_k - 2 Ic_m w_k + S_k x* h_m],  m the deeper of i and k,
//   d tau_i / d udot_k = S_i . Ic_m S_k.
// A force on the body of frame j, phi = [x x f; f] with x and f functions of the body's motion
// (contact) or of x only (loads), adds -S_i . d phi / d q_k (i above k on j's path) or
// -S_i . (d phi / d q_k - S_k x* phi) (k above i) for DOFs i, k on j's path; the contact force's
// own derivatives by its centre, angular velocity and centre velocity come from dual numbers.
//
// One per thread: compute() does not allocate.

#include <Eigen/Core>
#include <vector>

#include "engine/multibody/multibody_twin.h"
#include "engine/multibody/spatial_algebra.h"
#include "engine/multibody/twin_algorithms.h"

namespace dhsim::engine {

class InverseDynamicsDerivatives {
 public:
  explicit InverseDynamicsDerivatives(const MultibodyTwin& twin);

  /// Evaluates at q, u, udot (dim numDofs, DH order) with point loads (ground axes).
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
               const std::vector<TwinPointLoad>& loads = {});

  const Eigen::VectorXd& tau() const { return tau_; }  ///< dim numDofs, N m or N
  /// numDofs x numDofs: d tau / d q, d tau / d u, d tau / d udot (the mass matrix).
  const Eigen::MatrixXd& tauByQ() const { return tau_q_; }
  const Eigen::MatrixXd& tauByU() const { return tau_u_; }
  const Eigen::MatrixXd& massMatrix() const { return mass_; }

 private:
  /// Spatial axes, velocities and accelerations of every frame at the positions of the last
  /// twinPositions() and speeds u, udot (dim numDofs); each frame's own inertia, momentum,
  /// inertial force and bias matrix (v x*) I - I (v x). a_ground: the ground's acceleration
  /// (gravity reversed).
  void computeMotionAndInertia(const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
                               const SpatialVector& a_ground);
  /// Zeroes the derivatives and the external wrenches of the last evaluation.
  void clearDerivatives();
  /// The contact spheres' wrenches about the ground origin and their derivatives.
  void addContactWrenches();
  /// The point loads' wrenches (constant force and moment at a point moving with its frame) and
  /// their derivatives.
  void addPointLoadWrenches(const std::vector<TwinPointLoad>& loads);
  /// The composites over each subtree (inertia, bias, momentum, inertial and external force), tau,
  /// and per DOF Ic S, Bc^T S and S x* h.
  void accumulateSubtrees();
  /// The rigid bodies' derivatives and the mass matrix, DOF k by DOF k.
  void addRigidBodyDerivatives(const SpatialVector& a_ground);
  /// The passive joints' moments and their derivatives by q and u (dim numDofs).
  void addPassiveJoints(const Eigen::VectorXd& q, const Eigen::VectorXd& u);
  /// Marks a frame as carrying external forces in this evaluation.
  void touch(int frame);
  /// Adds the derivatives of the external wrench phi on a frame, which depends on q and u through
  /// d phi / d q_k and d phi / d u_k (columns in the order of path_[frame]).
  void addExternalForceDerivatives(int frame, const SpatialVector& phi,
                                   const Eigen::Matrix<double, 6, Eigen::Dynamic>& phi_by_q,
                                   const Eigen::Matrix<double, 6, Eigen::Dynamic>& phi_by_u);

  const MultibodyTwin& twin_;
  TwinWorkspace<double> positions_;
  /// DOFs on the path from the ground to each frame, root first.
  std::vector<std::vector<int>> path_;
  /// DOFs below each DOF (its subtree without itself).
  std::vector<std::vector<int>> descendants_;
  std::vector<SpatialVector> axis_;  ///< per DOF
  std::vector<SpatialVector> velocity_, acceleration_, momentum_, inertial_force_, external_;
  std::vector<SpatialMatrix> inertia_, bias_;  ///< composite Ic and Bc per frame
  /// Per DOF: Ic S, Bc^T S and S x* h over its subtree.
  std::vector<SpatialVector> axis_inertia_, axis_bias_, axis_momentum_;
  /// Per frame: the external wrench on it and its derivatives (columns along path_), and which
  /// frames carry one.
  std::vector<SpatialVector> frame_wrench_;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> frame_wrench_by_q_, frame_wrench_by_u_;
  std::vector<char> is_touched_;
  std::vector<int> touched_;
  Eigen::VectorXd tau_;
  Eigen::MatrixXd tau_q_, tau_u_, mass_;
};

}  // namespace dhsim::engine
