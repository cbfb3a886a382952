#pragma once
// Point tracking: sum over the tracked points of weight x integral of |x(q(t)) - target(t)|^2 dt
// (m^2 s), the points' positions from Simbody.

#include <vector>

#include "engine/optimal_control/goals/integral_goal.h"
#include "engine/optimal_control/ocp_problem.h"

namespace dhsim::engine {

class PointTrackingGoal : public IntegralGoal {
 public:
  /// `point_index`: each tracking's point (index into AvatarModel::points).
  PointTrackingGoal(const CollocationLayout& layout, std::vector<PointTracking> trackings,
                    std::vector<int> point_index);

 protected:
  double integrand(const double* x, int p, double T_s, PointKinematics& k) const override;
  void addIntegrandGradient(const double* x, int p, double T_s, double scale, PointKinematics& k,
                            double* grad) const override;
  void addIntegrandHessian(const double* x, int p, double T_s, double scale, PointKinematics& k,
                           PointHessian& h) const override;

 private:
  /// Position minus target of tracking c at point p, m.
  Eigen::Vector3d error(int c, int p, double T_s, PointKinematics& k) const;

  std::vector<PointTracking> trackings_;
  std::vector<int> point_;
};

}  // namespace dhsim::engine
