#pragma once
// Effort: weight x integral of sum_i (tau_i / s_i)^2 dt over the actuated free DOFs, s_i the
// torque scale (N m).

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"

namespace dhsim::engine {

class EffortGoal : public IntegralGoal {
 public:
  /// `is_global` and `torque_scale_Nm` per free DOF.
  EffortGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
             std::vector<double> torque_scale_Nm);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  std::vector<bool> is_global_;
  std::vector<double> scale_;
};

}  // namespace dhsim::engine
