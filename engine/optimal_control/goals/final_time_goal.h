#pragma once
// Final time: weight x T (s). It depends on the duration alone, whose derivative the NLP takes.

#include "engine/optimal_control/goals/collocation_goal.h"

namespace dhsim::engine {

class FinalTimeGoal : public CollocationGoal {
 public:
  FinalTimeGoal(double weight, const CollocationLayout& layout)
      : CollocationGoal("final_time", weight, layout) {}

  double value(const double* x, const KinematicsAt&) const override {
    return weight() * layout().duration_s(x);
  }
  void addGradient(const double*, const KinematicsAt&, double*) const override {}
  void addPointHessian(const double*, int, double, PointKinematics&, PointHessian&) const override {
  }
};

}  // namespace dhsim::engine
