#pragma once
// Joint tracking: weight x integral of sum_i (q_i - q_ref,i(t))^2 dt over the actuated free DOFs
// that have a q/<dof> column in the reference trajectory.

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::engine {

class JointTrackingGoal : public IntegralGoal {
 public:
  /// `reference_column` per free DOF: its column in `reference`, or -1 (not tracked).
  JointTrackingGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                    const Trajectory& reference, std::vector<int> reference_column);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  bool counts(int i) const { return !is_global_[i] && column_[i] >= 0; }
  /// q - q_ref at point p.
  double error(const double* x, int p, double T_s, int i) const;

  std::vector<bool> is_global_;
  const Trajectory& reference_;
  std::vector<int> column_;
};

}  // namespace dhsim::engine
