#pragma once
// Torque rate: weight x sum over neighbouring collocation points of sum_i ((tau_i(p + 1) -
// tau_i(p)) / s_i)^2 / dt, s_i the torque scale: the integral of the squared scaled torque rate.

#include <vector>

#include "engine/optimal_control/goals/collocation_goal.h"

namespace dhsim::engine {

class TorqueRateGoal : public CollocationGoal {
 public:
  TorqueRateGoal(double weight, const CollocationLayout& layout,
                 std::vector<double> torque_scale_Nm);

  double value(const double* x, const KinematicsAt& kinematics) const override;
  void addGradient(const double* x, const KinematicsAt& kinematics, double* grad) const override;
  void addPointHessian(const double* x, int p, double sigma, PointKinematics& kinematics,
                       PointHessian& h) const override;
  bool couplesNeighbourTorques() const override { return true; }
  double neighbourTorqueHessian(const double* x, int p, int i, double sigma) const override;

 private:
  std::vector<double> scale_;
};

}  // namespace dhsim::engine
