#pragma once
// What the fitness-test events share to set up and check a predicted motion: a still initial
// guess, and the replay in Simbody's forward simulator.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "studies/common/solution_verification.h"

namespace dhsim::studies {

/// A still initial guess: posture q held for duration_s over `rows` rows, zero speeds and
/// accelerations, the torques that hold it (inverse dynamics; none on the global DOFs).
engine::Trajectory staticGuess(const engine::MultibodyTwin& twin,
                               const engine::AvatarSystem& avatar, const Eigen::VectorXd& q,
                               const std::vector<std::string>& free_dofs, double duration_s,
                               int rows);

/// Replays an event's solution in Simbody (solution_verification.h): the solution's torques as
/// feedforward and PD feedback at `feedback_hz` on the actuated DOFs, the pelvis not driven, the
/// held DOFs locked (one mobilizer per DOF when a compound joint has held and free DOFs), the
/// implicit CPodes integrator for the stiff floor contact of the light segments.
VerificationReport replayEventMotion(const engine::AvatarSystem& avatar,
                                     const engine::OcpProblem& problem,
                                     const engine::OcpSolution& solution, double feedback_hz = 5.0);

}  // namespace dhsim::studies
