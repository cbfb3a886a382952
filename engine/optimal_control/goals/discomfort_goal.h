#pragma once
// Discomfort: weight x integral of Marler's discomfort (human_performance_measures.h) dt over the
// actuated free DOFs with a finite range of motion.

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"
#include "engine/posture/human_performance_measures.h"

namespace dhsim::engine {

class DiscomfortGoal : public IntegralGoal {
 public:
  /// Per free DOF: `is_global`, `range` (rad or m), its discomfort weight `gamma`, and whether it
  /// `has_range` (finite limits, upper above lower).
  DiscomfortGoal(double weight, const CollocationLayout& layout, std::vector<bool> is_global,
                 std::vector<JointRange> range, std::vector<double> gamma,
                 std::vector<bool> has_range);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics&) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics&,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics&,
                           PointHessian& h) const override;

 private:
  bool counts(int i) const { return !is_global_[i] && has_range_[i]; }

  std::vector<bool> is_global_;
  std::vector<JointRange> range_;
  std::vector<double> gamma_;
  std::vector<bool> has_range_;
};

}  // namespace dhsim::engine
