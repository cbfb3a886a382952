#include "engine/optimal_control/goals/point_tracking_goal.h"

namespace dhsim::engine {

PointTrackingGoal::PointTrackingGoal(const CollocationLayout& layout,
                                     std::vector<PointTracking> trackings,
                                     std::vector<int> point_index)
    : IntegralGoal("point_tracking", 1.0, layout),
      trackings_(std::move(trackings)),
      point_(std::move(point_index)) {}

Eigen::Vector3d PointTrackingGoal::error(int c, int p, double T_s, PointKinematics& k) const {
  return k.position(point_[c]) - trackings_[c].target_G_m(layout().fraction[p] * T_s);
}

double PointTrackingGoal::integrand(const double*, int p, double T_s, PointKinematics& k) const {
  double sum = 0.0;
  for (size_t c = 0; c < trackings_.size(); ++c)
    sum += trackings_[c].weight * error(static_cast<int>(c), p, T_s, k).squaredNorm();
  return sum;
}

void PointTrackingGoal::addIntegrandGradient(const double*, int p, double T_s, double scale,
                                             PointKinematics& k, double* grad) const {
  for (size_t c = 0; c < trackings_.size(); ++c) {
    const Eigen::Vector3d e = error(static_cast<int>(c), p, T_s, k);
    const Eigen::VectorXd g =
        2.0 * scale * trackings_[c].weight * k.jacobian(point_[c]).transpose() * e;
    for (int i = 0; i < layout().num_free; ++i)
      grad[layout().var(p, CollocationLayout::kQ, i)] += g[i];
  }
}

void PointTrackingGoal::addIntegrandHessian(const double*, int p, double T_s, double scale,
                                            PointKinematics& k, PointHessian& h) const {
  const int nf = layout().num_free;
  for (size_t c = 0; c < trackings_.size(); ++c) {
    const double s = 2.0 * scale * trackings_[c].weight;
    if (s == 0.0) continue;
    // Gauss-Newton J^T J plus the position's curvature along the error.
    const Eigen::Vector3d e = error(static_cast<int>(c), p, T_s, k);
    const Eigen::MatrixXd j = k.jacobian(point_[c]);
    h.qu.topLeftCorner(nf, nf) += k.curvature(point_[c], s * e) + s * j.transpose() * j;
  }
}

}  // namespace dhsim::engine
