#pragma once
// Residual actuators: weight x integral of sum tau^2 dt over the free global DOFs (N^2 s, N^2 m^2
// s), the penalty on the forces and moments that nothing in the body can make.

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"

namespace dhsim::engine {

class ResidualGoal : public IntegralGoal {
 public:
  ResidualGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  std::vector<bool> is_global_;
};

}  // namespace dhsim::engine
