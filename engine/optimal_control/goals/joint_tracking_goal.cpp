#include "engine/optimal_control/goals/joint_tracking_goal.h"

namespace dhsim::engine {

using L = CollocationLayout;

JointTrackingGoal::JointTrackingGoal(double weight, const CollocationLayout& layout,
                                     std::vector<bool> is_global, const Trajectory& reference,
                                     std::vector<int> reference_column)
    : IntegralGoal("joint_tracking", weight, layout),
      is_global_(std::move(is_global)),
      reference_(reference),
      column_(std::move(reference_column)) {}

double JointTrackingGoal::error(const double* x, int p, double T_s, int i) const {
  return at(x, p, L::kQ, i) - reference_.valueAt(column_[i], layout().fraction[p] * T_s);
}

double JointTrackingGoal::integrand(const double* x, int p, double T_s, PointKinematics&) const {
  double sum = 0.0;
  for (int i = 0; i < layout().num_free; ++i) {
    if (!counts(i)) continue;
    const double e = error(x, p, T_s, i);
    sum += e * e;
  }
  return sum;
}

void JointTrackingGoal::addIntegrandGradient(const double* x, int p, double T_s, double scale,
                                             PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (counts(i)) grad[layout().var(p, L::kQ, i)] += 2.0 * scale * error(x, p, T_s, i);
  }
}

void JointTrackingGoal::addIntegrandHessian(const double*, int, double, double scale,
                                            PointKinematics&, PointHessian& h) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (counts(i)) h.qu(i, i) += 2.0 * scale;
  }
}

}  // namespace dhsim::engine
