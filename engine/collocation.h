#pragma once
// Direct collocation of an OcpProblem, solved with Ipopt. Dynamics in implicit form: at every
// collocation point the defect is Simbody's inverse-dynamics residual M(q) udot + C(q, u) - G -
// tau_applied - tau, with udot among the variables; kinematic defects come from the transcription.
// Jacobian: dynamics blocks by finite differences on q and u, the udot block from the mass matrix,
// the tau block analytic; the kinematic rows are constant. Inverse dynamics runs at each
// collocation point's time with the joint actuators switched off, so loads set with
// AvatarSystem::setExternalLoads act as they do in forward simulation and a controller left on the
// avatar does not count: tau is the whole joint torque.

#include <memory>

#include "engine/avatar_system.h"
#include "engine/ipopt_solver.h"
#include "engine/ocp_problem.h"

namespace dhsim::engine {

struct CollocationOptions {
  IpoptOptions ipopt;
  bool central_differences = false;  ///< forward differences otherwise
  /// Give Ipopt the Hessian of the Lagrangian (second differences of the inverse dynamics, exact
  /// goals and kinematics) instead of its limited-memory approximation. Fixed duration only (with
  /// a free final time the approximation is used).
  bool exact_hessian = false;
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
