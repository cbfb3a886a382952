#include "engine/optimal_control/goals/effort_goal.h"

namespace dhsim::engine {

EffortGoal::EffortGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                       std::vector<double> torque_scale_Nm)
    : IntegralGoal("effort", weight, layout),
      is_global_(std::move(is_global)),
      scale_(std::move(torque_scale_Nm)) {}

double EffortGoal::integrand(const double* x, int p, double, PointKinematics&) const {
  double sum = 0.0;
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    const double t = at(x, p, CollocationLayout::kTau, i) / scale_[i];
    sum += t * t;
  }
  return sum;
}

void EffortGoal::addIntegrandGradient(const double* x, int p, double, double scale,
                                      PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    const int v = layout().var(p, CollocationLayout::kTau, i);
    grad[v] += 2.0 * scale * x[v] / (scale_[i] * scale_[i]);
  }
}

void EffortGoal::addIntegrandHessian(const double*, int, double, double scale, PointKinematics&,
                                     PointHessian& h) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (!is_global_[i]) h.tau_tau[i] += 2.0 * scale / (scale_[i] * scale_[i]);
  }
}

}  // namespace dhsim::engine
