#pragma once
// Joint displacement from the neutral posture: weight x integral of sum_i (q_i - q_N,i)^2 dt over
// the actuated free DOFs (human_performance_measures.h).

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"

namespace dhsim::engine {

class JointDisplacementGoal : public IntegralGoal {
 public:
  /// `neutral` (rad or m) and `is_global` per free DOF.
  JointDisplacementGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                        std::vector<double> neutral);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  std::vector<bool> is_global_;
  std::vector<double> neutral_;
};

}  // namespace dhsim::engine
