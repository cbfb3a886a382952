#include "engine/optimal_control/goals/residual_goal.h"

namespace dhsim::engine {

ResidualGoal::ResidualGoal(double weight, const CollocationLayout& layout,
                           std::vector<bool> is_global)
    : IntegralGoal("residual", weight, layout), is_global_(std::move(is_global)) {}

double ResidualGoal::integrand(const double* x, int p, double, PointKinematics&) const {
  double sum = 0.0;
  for (int i = 0; i < layout().num_free; ++i) {
    if (!is_global_[i]) continue;
    const double tau = at(x, p, CollocationLayout::kTau, i);
    sum += tau * tau;
  }
  return sum;
}

void ResidualGoal::addIntegrandGradient(const double* x, int p, double, double scale,
                                        PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (!is_global_[i]) continue;
    const int v = layout().var(p, CollocationLayout::kTau, i);
    grad[v] += 2.0 * scale * x[v];
  }
}

void ResidualGoal::addIntegrandHessian(const double*, int, double, double scale, PointKinematics&,
                                       PointHessian& h) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) h.tau_tau[i] += 2.0 * scale;
  }
}

}  // namespace dhsim::engine
