#pragma once
// tau = ID(q, u, udot) of a MultibodyTwin and its exact first derivatives d tau / d q, d tau / d u
// and d tau / d udot = M(q), with gravity, passive joints, contact and point loads: forward-mode
// automatic differentiation through twinInverseDynamics (dual numbers with kDirections derivative
// directions per pass, held inline, so no heap allocation in compute()).

#include <Eigen/Core>
#include <vector>

#include "engine/multibody/dual.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/multibody/twin_algorithms.h"

namespace dhsim::engine {

class DualInverseDynamicsDerivatives {
 public:
  static constexpr int kDirections = 8;
  using Scalar = Dual<kDirections>;

  /// Derivatives by the DOFs in `columns` (model DOF indices; empty: every DOF), in that order.
  explicit DualInverseDynamicsDerivatives(const MultibodyTwin& twin, std::vector<int> columns = {});

  /// Evaluates at q, u, udot (dim numDofs, DH order) with point loads (ground axes).
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u, const Eigen::VectorXd& udot,
               const std::vector<TwinPointLoad>& loads = {});

  const std::vector<int>& columns() const { return columns_; }
  const Eigen::VectorXd& tau() const { return tau_; }  ///< dim numDofs, N m or N
  /// numDofs x columns().size(): d tau / d q, d tau / d u, d tau / d udot (the mass matrix's
  /// columns).
  const Eigen::MatrixXd& tauByQ() const { return tau_q_; }
  const Eigen::MatrixXd& tauByU() const { return tau_u_; }
  const Eigen::MatrixXd& tauByUDot() const { return tau_udot_; }

 private:
  const MultibodyTwin& twin_;
  std::vector<int> columns_;
  TwinWorkspace<Scalar> workspace_;
  std::vector<Scalar> q_, u_, udot_, tau_dual_;
  Eigen::VectorXd tau_;
  Eigen::MatrixXd tau_q_, tau_u_, tau_udot_;
};

}  // namespace dhsim::engine
