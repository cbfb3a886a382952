#include "engine/optimal_control/goals/metabolic_goal.h"

#include <cmath>

#include "models/joint_metabolic_cost.h"

namespace dhsim::engine {

using L = CollocationLayout;

MetabolicGoal::MetabolicGoal(double weight, const CollocationLayout& layout,
                             std::vector<bool> is_global, std::vector<double> maintenance_heat_W_Nm,
                             double basal_rate_W, double smooth_abs_epsilon,
                             double positive_work_efficiency, double negative_work_efficiency)
    : IntegralGoal("metabolic", weight, layout),
      is_global_(std::move(is_global)),
      heat_(std::move(maintenance_heat_W_Nm)),
      basal_rate_W_(basal_rate_W),
      e2_(smooth_abs_epsilon * smooth_abs_epsilon),
      abs_power_factor_(
          models::JointMetabolicCost{positive_work_efficiency, negative_work_efficiency}
              .absPowerFactor()),
      signed_power_factor_(
          models::JointMetabolicCost{positive_work_efficiency, negative_work_efficiency}
              .signedPowerFactor()) {}

double MetabolicGoal::integrand(const double* x, int p, double, PointKinematics&) const {
  double power = basal_rate_W_;
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    const double u = at(x, p, L::kU, i), tau = at(x, p, L::kTau, i);
    power += abs_power_factor_ * std::sqrt(tau * tau * u * u + e2_) +
             signed_power_factor_ * tau * u + heat_[i] * std::sqrt(tau * tau + e2_);
  }
  return power;
}

void MetabolicGoal::addIntegrandGradient(const double* x, int p, double, double scale,
                                         PointKinematics&, double* grad) const {
  for (int i = 0; i < layout().num_free; ++i) {
    if (is_global_[i]) continue;
    const double u = at(x, p, L::kU, i), tau = at(x, p, L::kTau, i);
    const double power = std::sqrt(tau * tau * u * u + e2_), torque = std::sqrt(tau * tau + e2_);
    const double a = abs_power_factor_, b = signed_power_factor_;
    grad[layout().var(p, L::kTau, i)] +=
        scale * (a * tau * u * u / power + b * u + heat_[i] * tau / torque);
    grad[layout().var(p, L::kU, i)] += scale * (a * tau * tau * u / power + b * tau);
  }
}

void MetabolicGoal::addIntegrandHessian(const double* x, int p, double, double scale,
                                        PointKinematics&, PointHessian& h) const {
  const int nf = layout().num_free;
  for (int i = 0; i < nf; ++i) {
    if (is_global_[i]) continue;
    // sqrt(a^2 + e^2), a = tau u: d2/dtau2 = u^2 e^2 / P^3, d2/du2 = tau^2 e^2 / P^3,
    // d2/dtau du = a (a^2 + 2 e^2) / P^3; sqrt(tau^2 + e^2): d2/dtau2 = e^2 / Q^3.
    const double u = at(x, p, L::kU, i), tau = at(x, p, L::kTau, i);
    const double a = tau * u;
    const double power = std::sqrt(a * a + e2_), power3 = power * power * power;
    const double torque = std::sqrt(tau * tau + e2_);
    const double k = abs_power_factor_;
    h.tau_tau[i] +=
        scale * (k * u * u * e2_ / power3 + heat_[i] * e2_ / (torque * torque * torque));
    h.qu(nf + i, nf + i) += scale * k * tau * tau * e2_ / power3;
    h.tau_u[i] += scale * (k * a * (a * a + 2.0 * e2_) / power3 + signed_power_factor_);
  }
}

}  // namespace dhsim::engine
