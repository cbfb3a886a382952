#pragma once
// One weighted term of the collocation's objective (as OpenSim Moco's MocoGoal): its value, its
// gradient by the variables at a fixed duration and its second derivatives, which the NLP sums
// over its goals. The derivative by a free duration is the NLP's (differences of the objective).

#include <Eigen/Core>
#include <functional>
#include <string>

#include "engine/optimal_control/collocation_layout.h"
#include "engine/optimal_control/goals/point_kinematics.h"

namespace dhsim::engine {

/// One collocation point's block of the Hessian of the Lagrangian: (q, u) x (q, u) (2 nf square,
/// q first), udot x q (nf square), and per free DOF (tau, u) and (tau, tau).
struct PointHessian {
  Eigen::MatrixXd qu, udot_q;
  Eigen::VectorXd tau_u, tau_tau;

  void resize(int nf);
  void setZero();
};

/// The kinematics at a collocation point, for goals on named points.
using KinematicsAt = std::function<PointKinematics&(int point)>;

class CollocationGoal {
 public:
  CollocationGoal(std::string name, double weight, const CollocationLayout& layout)
      : name_(std::move(name)), weight_(weight), layout_(layout) {}
  virtual ~CollocationGoal() = default;
  CollocationGoal(const CollocationGoal&) = delete;
  CollocationGoal& operator=(const CollocationGoal&) = delete;

  /// The name the solution's goal values are reported under.
  const std::string& name() const { return name_; }
  double weight() const { return weight_; }

  /// The goal's value at x, weight included.
  virtual double value(const double* x, const KinematicsAt& kinematics) const = 0;
  /// Adds its gradient by the points' variables (fixed duration) to grad.
  virtual void addGradient(const double* x, const KinematicsAt& kinematics, double* grad) const = 0;
  /// Adds sigma x its second derivatives within point p to h.
  virtual void addPointHessian(const double* x, int p, double sigma, PointKinematics& kinematics,
                               PointHessian& h) const = 0;
  /// True if its Hessian also couples the torque of a DOF at neighbouring points.
  virtual bool couplesNeighbourTorques() const { return false; }
  /// sigma x d2 / (d tau_i at p + 1 d tau_i at p).
  virtual double neighbourTorqueHessian(const double* /*x*/, int /*p*/, int /*i*/,
                                        double /*sigma*/) const {
    return 0.0;
  }

 protected:
  const CollocationLayout& layout() const { return layout_; }

 private:
  std::string name_;
  double weight_;
  const CollocationLayout& layout_;
};

}  // namespace dhsim::engine
