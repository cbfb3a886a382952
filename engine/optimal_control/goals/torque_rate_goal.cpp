#include "engine/optimal_control/goals/torque_rate_goal.h"

#include <cmath>

namespace dhsim::engine {

using L = CollocationLayout;

TorqueRateGoal::TorqueRateGoal(double weight, const CollocationLayout& layout,
                               std::vector<double> torque_scale_Nm)
    : CollocationGoal("torque_rate", weight, layout), scale_(std::move(torque_scale_Nm)) {}

double TorqueRateGoal::value(const double* x, const KinematicsAt&) const {
  const L& l = layout();
  const double T = l.duration_s(x);
  double rate = 0.0;
  for (int p = 0; p + 1 < l.num_points; ++p) {
    const double dt = l.step_s(p, T);
    for (int i = 0; i < l.num_free; ++i) {
      const double d = (x[l.var(p + 1, L::kTau, i)] - x[l.var(p, L::kTau, i)]) / scale_[i];
      rate += d * d / dt;
    }
  }
  return weight() * rate;
}

void TorqueRateGoal::addGradient(const double* x, const KinematicsAt&, double* grad) const {
  const L& l = layout();
  const double T = l.duration_s(x);
  for (int p = 0; p + 1 < l.num_points; ++p) {
    const double dt = l.step_s(p, T);
    for (int i = 0; i < l.num_free; ++i) {
      const double d =
          (x[l.var(p + 1, L::kTau, i)] - x[l.var(p, L::kTau, i)]) / (scale_[i] * scale_[i]);
      grad[l.var(p + 1, L::kTau, i)] += 2.0 * weight() * d / dt;
      grad[l.var(p, L::kTau, i)] -= 2.0 * weight() * d / dt;
    }
  }
}

void TorqueRateGoal::addPointHessian(const double* x, int p, double sigma, PointKinematics&,
                                     PointHessian& h) const {
  const L& l = layout();
  const double T = l.duration_s(x);
  for (int side : {-1, 1}) {  // the intervals before and after p
    const int other = p + side;
    if (other < 0 || other >= l.num_points) continue;
    const double dt = T * std::abs(l.fraction[other] - l.fraction[p]);
    for (int i = 0; i < l.num_free; ++i)
      h.tau_tau[i] += 2.0 * sigma * weight() / (scale_[i] * scale_[i] * dt);
  }
}

double TorqueRateGoal::neighbourTorqueHessian(const double* x, int p, int i, double sigma) const {
  const double dt = layout().step_s(p, layout().duration_s(x));
  return -2.0 * sigma * weight() / (scale_[i] * scale_[i] * dt);
}

}  // namespace dhsim::engine
