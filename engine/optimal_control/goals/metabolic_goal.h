#pragma once
// Metabolic energy (the Santos estimate, methods.md): weight x integral of [sum_i |tau_i u_i| +
// sum_i h_i |tau_i| + basal rate] dt over the actuated free DOFs, J, with |a| smoothed as
// sqrt(a^2 + e^2) (e in W for the power, N m for the torque).

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"

namespace dhsim::engine {

class MetabolicGoal : public IntegralGoal {
 public:
  /// `maintenance_heat_W_Nm` (h_i) and `is_global` per free DOF.
  MetabolicGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                std::vector<double> maintenance_heat_W_Nm, double basal_rate_W,
                double smooth_abs_epsilon);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  std::vector<bool> is_global_;
  std::vector<double> heat_;
  double basal_rate_W_, e2_;
};

}  // namespace dhsim::engine
