#include "engine/multibody/dual_inverse_dynamics_derivatives.h"

#include <numeric>
#include <stdexcept>
#include <string>

namespace dhsim::engine {

DualInverseDynamicsDerivatives::DualInverseDynamicsDerivatives(const MultibodyTwin& twin,
                                                               std::vector<int> columns)
    : twin_(twin), columns_(std::move(columns)), workspace_(twin) {
  const int n = twin.numDofs();
  if (columns_.empty()) {
    columns_.resize(n);
    std::iota(columns_.begin(), columns_.end(), 0);
  }
  for (int c : columns_) {
    if (c < 0 || c >= n)
      throw std::invalid_argument("DualInverseDynamicsDerivatives: column DOF " +
                                  std::to_string(c) + " outside [0, " + std::to_string(n) + ")");
  }
  q_.resize(n);
  u_.resize(n);
  udot_.resize(n);
  tau_dual_.resize(n);
  tau_.resize(n);
  const int nc = static_cast<int>(columns_.size());
  tau_q_.resize(n, nc);
  tau_u_.resize(n, nc);
  tau_udot_.resize(n, nc);
}

void DualInverseDynamicsDerivatives::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                             const Eigen::VectorXd& udot,
                                             const std::vector<TwinPointLoad>& loads) {
  const int n = twin_.numDofs();
  if (q.size() != n || u.size() != n || udot.size() != n)
    throw std::invalid_argument(
        "DualInverseDynamicsDerivatives::compute: q, u and udot need numDofs entries");
  const int nc = static_cast<int>(columns_.size());
  const int directions = 3 * nc;  // (q, u, udot) of every column
  for (int first = 0; first < directions; first += kDirections) {
    for (int k = 0; k < n; ++k) {
      q_[k] = Scalar(q[k]);
      u_[k] = Scalar(u[k]);
      udot_[k] = Scalar(udot[k]);
    }
    const int last = std::min(directions, first + kDirections);
    for (int d = first; d < last; ++d) {
      std::vector<Scalar>& x = d % 3 == 0 ? q_ : (d % 3 == 1 ? u_ : udot_);
      x[columns_[d / 3]].d[d - first] = 1.0;
    }
    twinInverseDynamics(twin_, q_.data(), u_.data(), udot_.data(), loads, workspace_,
                        tau_dual_.data());
    for (int d = first; d < last; ++d) {
      Eigen::MatrixXd& out = d % 3 == 0 ? tau_q_ : (d % 3 == 1 ? tau_u_ : tau_udot_);
      for (int r = 0; r < n; ++r) out(r, d / 3) = tau_dual_[r].d[d - first];
    }
  }
  for (int r = 0; r < n; ++r) tau_[r] = tau_dual_[r].v;
  if (directions == 0) tau_ = twin_.inverseDynamics(q, u, udot, loads);
}

}  // namespace dhsim::engine
