#include "engine/posture/obstacle_box_norm.h"

#include <cmath>

namespace dhsim::engine {

double boxNorm(const Eigen::Vector3d& p_G, const ResolvedPostureProblem::Box& b,
               Eigen::Vector3d* d_dp) {
  const Eigen::Vector3d u = (p_G - b.centre).cwiseQuotient(b.half);
  const double umax = u.cwiseAbs().maxCoeff();
  if (umax == 0.0) {
    if (d_dp) d_dp->setZero();
    return 0.0;
  }
  const Eigen::Vector3d s = u / umax;  // scaled to avoid overflow
  double sum = 0.0;
  for (int c = 0; c < 3; ++c) sum += std::pow(s[c], kBoxExponent);
  const double norm_s = std::pow(sum, 1.0 / kBoxExponent);
  if (d_dp) {
    for (int c = 0; c < 3; ++c)
      (*d_dp)[c] = std::pow(s[c] / norm_s, kBoxExponent - 1.0) / b.half[c];
  }
  return umax * norm_s;
}

Eigen::Matrix3d boxNormHessian(const Eigen::Vector3d& p_G, const ResolvedPostureProblem::Box& b) {
  const Eigen::Vector3d u = (p_G - b.centre).cwiseQuotient(b.half);
  Eigen::Vector3d d_dp;
  const double norm = boxNorm(p_G, b, &d_dp);
  if (norm == 0.0) return Eigen::Matrix3d::Zero();
  // d_dp_c = (u_c / N)^15 / h_c, so d/dp_d = 15 (u_c / N)^14 / h_c (delta_cd / (h_d N) -
  // u_c d_dp_d / N^2).
  Eigen::Matrix3d h;
  for (int c = 0; c < 3; ++c) {
    const double ratio = u[c] / norm;
    const double factor = (kBoxExponent - 1.0) * std::pow(ratio, kBoxExponent - 2.0) / b.half[c];
    for (int d = 0; d < 3; ++d)
      h(c, d) = factor * ((c == d ? 1.0 / (b.half[d] * norm) : 0.0) - ratio * d_dp[d] / norm);
  }
  return 0.5 * (h + h.transpose());
}

}  // namespace dhsim::engine
