#pragma once
// Direct collocation of an OcpProblem, solved with Ipopt. Dynamics in implicit form: at every
// collocation point the defect is the inverse-dynamics residual M(q) udot + C(q, u) - G -
// tau_applied - tau, with udot among the variables, evaluated by the avatar's differentiable twin
// (engine/multibody: equal to Simbody's inverse dynamics, tested); kinematic defects come from the
// transcription. Jacobian: the twin's exact d tau / d q, d tau / d u and M(q) (or finite
// differences of the inverse dynamics), the tau block analytic; the kinematic rows are constant.
// Inverse dynamics runs at each collocation point's time without the joint actuators, so loads set
// with AvatarSystem::setExternalLoads (before the NLP is made) act as they do in forward
// simulation and a controller left on the avatar does not count: tau is the whole joint torque.

#include <memory>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "engine/optimal_control/ocp_problem.h"

namespace dhsim::engine {

/// How the dynamics rows' Jacobian blocks are computed.
enum class DynamicsJacobian {
  Exact,               ///< the differentiable twin's analytic derivatives
  ForwardDifferences,  ///< forward differences of inverse dynamics (step 1e-7 (1 + |v|))
  CentralDifferences,  ///< central differences (step 1e-5 (1 + |v|))
};

struct CollocationOptions {
  IpoptOptions ipopt;
  DynamicsJacobian dynamics_jacobian = DynamicsJacobian::Exact;
  /// Give Ipopt the Hessian of the Lagrangian (the dynamics rows' from the twin's analytic second
  /// derivatives, exact goals and kinematics; a free duration's row by
  /// differences in T of the Lagrangian's gradient) instead of its limited-memory approximation.
  bool exact_hessian = false;
  /// Scale the NLP by the physics instead of Ipopt's gradient-based scaling: each variable and row
  /// by its kind's size (q 1, u 1 / 10 rad/s, udot 1 / 100 rad/s^2, tau and the dynamics and
  /// strength rows 1 / the DOF's isometric strength, or 1 / body weight (x 1 m) for a global DOF),
  /// so that the limited-memory Hessian starts from comparable curvatures.
  bool physical_scaling = false;
  /// Worker threads for the per-point dynamics and their Jacobian blocks, each with its own
  /// SimTK::State; 0: one per hardware thread.
  int threads = 1;
};

/// The transcribed NLP itself (for derivative checks and benchmarks).
std::unique_ptr<NlpProblem> makeCollocationNlp(const AvatarSystem& avatar,
                                               const OcpProblem& problem,
                                               const CollocationOptions& options);

/// Solves `problem` on `avatar` (a frozen copy of the problem is used). Throws
/// std::invalid_argument for an ill-posed problem (unknown DOF, non-positive duration, ...); a
/// solve that fails is returned with success = false.
OcpSolution solveCollocation(const AvatarSystem& avatar, const OcpProblem& problem,
                             const CollocationOptions& options = {});

}  // namespace dhsim::engine
