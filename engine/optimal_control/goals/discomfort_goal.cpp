#include "engine/optimal_control/goals/discomfort_goal.h"

namespace dhsim::engine {

using L = CollocationLayout;

DiscomfortGoal::DiscomfortGoal(double weight, const CollocationLayout& layout,
                               std::vector<bool> is_global, std::vector<JointRange> range,
                               std::vector<double> gamma, std::vector<bool> has_range)
    : IntegralGoal("discomfort", weight, layout),
      is_global_(std::move(is_global)),
      range_(std::move(range)),
      gamma_(std::move(gamma)),
      has_range_(std::move(has_range)) {}

double DiscomfortGoal::integrand(const double* x, int p, double, PointKinematics&) const {
  double sum = 0.0;
  for (int i = 0; i < layout().num_free; ++i) {
    if (counts(i)) sum += discomfortTerm(at(x, p, L::kQ, i), range_[i], gamma_[i], nullptr);
  }
  return sum;
}

void DiscomfortGoal::addIntegrandGradient(const double* x, int p, double, double scale,
                                          PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (!counts(i)) continue;
    double d = 0.0;
    discomfortTerm(at(x, p, L::kQ, i), range_[i], gamma_[i], &d);
    grad[layout().var(p, L::kQ, i)] += scale * d;
  }
}

void DiscomfortGoal::addIntegrandHessian(const double* x, int p, double, double scale,
                                         PointKinematics&, PointHessian& h) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (!counts(i)) continue;
    double d = 0.0, dd = 0.0;
    discomfortTerm(at(x, p, L::kQ, i), range_[i], gamma_[i], &d, &dd);
    h.qu(i, i) += scale * dd;
  }
}

}  // namespace dhsim::engine
