#include "engine/optimal_control/goals/joint_displacement_goal.h"

#include "engine/posture/human_performance_measures.h"

namespace dhsim::engine {

using L = CollocationLayout;

JointDisplacementGoal::JointDisplacementGoal(double weight, const CollocationLayout& layout,
                                             std::vector<bool> is_global,
                                             std::vector<double> neutral)
    : IntegralGoal("displacement", weight, layout),
      is_global_(std::move(is_global)),
      neutral_(std::move(neutral)) {}

double JointDisplacementGoal::integrand(const double* x, int p, double, PointKinematics&) const {
  double sum = 0.0;
  for (int i = 0; i < layout().num_free; ++i) {
    if (!is_global_[i]) sum += jointDisplacementTerm(at(x, p, L::kQ, i), neutral_[i], 1.0, nullptr);
  }
  return sum;
}

void JointDisplacementGoal::addIntegrandGradient(const double* x, int p, double, double scale,
                                                 PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    double d = 0.0;
    jointDisplacementTerm(at(x, p, L::kQ, i), neutral_[i], 1.0, &d);
    grad[layout().var(p, L::kQ, i)] += scale * d;
  }
}

void JointDisplacementGoal::addIntegrandHessian(const double* x, int p, double, double scale,
                                                PointKinematics&, PointHessian& h) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    double d = 0.0, dd = 0.0;
    jointDisplacementTerm(at(x, p, L::kQ, i), neutral_[i], 1.0, &d, &dd);
    h.qu(i, i) += scale * dd;
  }
}

}  // namespace dhsim::engine
