#pragma once
// Metabolic energy (the Santos estimate, models/joint_metabolic_cost.h): weight x integral of
// [sum_i (P_i+ / eta+ +
// P_i- / eta-) + sum_i h_i |tau_i| + basal rate] dt over the actuated free DOFs, J, where
// P_i = tau_i u_i, P+ = max(P, 0), P- = max(-P, 0), and eta+ and eta- the muscle efficiencies of
// positive and negative work (both 1: the |tau_i u_i| of methods.md). Written as
// a |P| + b P with a = (1/eta+ + 1/eta-)/2, b = (1/eta+ - 1/eta-)/2, and |x| smoothed as
// sqrt(x^2 + e^2) (e in W for the power, N m for the torque).

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"

namespace dhsim::engine {

class MetabolicGoal : public IntegralGoal {
 public:
  /// `maintenance_heat_W_Nm` (h_i) and `is_global` per free DOF; efficiencies > 0 (CollocationNlp
  /// checks the OcpProblem's).
  MetabolicGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                std::vector<double> maintenance_heat_W_Nm, double basal_rate_W,
                double smooth_abs_epsilon, double positive_work_efficiency = 1.0,
                double negative_work_efficiency = 1.0);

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
  double abs_power_factor_, signed_power_factor_;  ///< a and b
};

}  // namespace dhsim::engine
