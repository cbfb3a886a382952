#pragma once
// One collocation worker's evaluation data (internal to engine/optimal_control).

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/multibody/inverse_dynamics_curvature.h"
#include "engine/multibody/inverse_dynamics_derivatives.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/multibody/twin_algorithms.h"
#include "engine/optimal_control/goals/collocation_goal.h"

namespace dhsim::engine {

/// One worker's evaluation data: its own Simbody state (actuators off), twin workspace and
/// derivatives, and scratch.
struct CollocationWorkspace {
  SimTK::State state;
  std::unique_ptr<TwinWorkspace<double>> twin;
  std::unique_ptr<InverseDynamicsDerivatives> derivatives;
  std::unique_ptr<InverseDynamicsCurvature> curvature;  ///< with derivatives
  std::vector<TwinPointLoad> loads;
  Eigen::VectorXd q_full, u_full, udot_full, tau_full;
  Eigen::VectorXd lambda_full;  ///< the dynamics rows' multipliers on every DOF (0 on held ones)
  double t_s = 0.0;             ///< the loaded point's time
  std::vector<double> base, plus, minus, d_dT;
  Eigen::MatrixXd block_q, block_u, mass;
  PointHessian hessian;  ///< one point's block of the Hessian of the Lagrangian
};

}  // namespace dhsim::engine
