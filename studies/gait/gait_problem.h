#pragma once
// The walking study's optimal control problem (studies/gait/gait_scenario.h): the avatar with foot
// contact on the scenario's terrain and grade and its load as equipment; a half stride mirrored
// left/right (or a whole stride) of free duration, periodic, at the average forward speed; the
// Santos metabolic cost of transport as the goal, every actuated DOF within its dynamic strength.
// Nothing of the gait is prescribed: no joint trajectories, foot placements or contact timing.
//
// The built-in initial guess is not tuned to the answer: the standing posture carried forward at
// the speed, the legs swinging as a compass (each hip from 0.1 + a to 0.1 - a rad over a step, a
// from the step length and the leg length; the swing knee flexing to 1 rad and back) over a step
// of 0.55 s (or the nearest step the stride bounds allow); arms, trunk and the lateral DOFs as they
// stand. Its torques are inverse dynamics along it. By default (guess: arms-held) the full model is
// first solved from it with the arms held hanging, and that gait starts the solve with the arms
// free.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "studies/gait/gait_scenario.h"

namespace dhsim::studies {

/// The DOF a DOF maps to in the left/right mirror image, and the sign of its value there: a "_r"
/// DOF is its "_l" twin (+1, anatomical senses); a midline DOF whose positive sense is a side
/// (pelvis_ty, pelvis_rotation, pelvis_list, the spine's and neck's bending and rotation) is
/// itself with -1; every other DOF itself with +1.
struct MirroredDof {
  std::string dof;
  double sign = 1.0;
};
MirroredDof mirrorOf(const std::string& dof);

struct GaitSetup {
  GaitScenario scenario;
  std::unique_ptr<engine::AvatarSystem> avatar;
  engine::OcpProblem problem;
  /// The standing posture (DH order): neutral, the feet on the terrain under the body's weight.
  Eigen::VectorXd standing_posture;
  double body_mass_kg = 0.0;
  /// The simulated part of the stride: half (one step, mirrored) or whole.
  bool half_stride = true;
};

/// The solver options of a scenario (solver.hessian: limited-memory by default).
engine::CollocationOptions gaitSolverOptions(const GaitScenario& sc);

/// Builds the problem and its initial guess. Throws ScenarioError for a held DOF list that names
/// an unknown DOF or breaks the mirror (one side held, the other free).
GaitSetup buildGait(const GaitScenario& sc);

/// The outcome of solveGait: the solution and how its guess was made.
struct GaitSolve {
  engine::OcpSolution solution;
  std::string guess = "compass";  ///< the guess used (compass when the simpler solve failed)
  int guess_iterations = 0;
  double guess_s = 0.0;
  std::string guess_status;  ///< the simpler solve's Ipopt status
};

/// Solves the problem of `setup`; for the full model with `guess: arms-held` or `sagittal` the
/// simpler problem first (same person, speed, load, grade, terrain and mesh; the arms held, or
/// the sagittal model), its solution (when it succeeds) as the guess of its DOFs and of the
/// duration. `on_stage` is told before each solve ("arms-held guess" or "sagittal guess", "gait").
GaitSolve solveGait(GaitSetup& setup, const engine::CollocationOptions& options,
                    const std::function<void(const std::string& stage)>& on_stage = {});
/// The options of the solve that starts from a simpler problem's solution: Ipopt's barrier
/// starting small (mu_init 1e-4, bound multipliers mu / slack) and the guess moved off its bounds
/// by 1e-6 only, so that the start is not pushed towards the middle of the joint ranges (from the
/// arms hanging, elbows straight at their bound, the default start raised the arms). Options the
/// scenario sets itself are kept.
engine::CollocationOptions warmStartOptions(const engine::CollocationOptions& options);

/// The options of solveGait's gait solve after the guess `guess`: warmStartOptions when it
/// started from a simpler problem's solution, `options` from the compass guess.
engine::CollocationOptions gaitStageOptions(const GaitSolve& guess,
                                            const engine::CollocationOptions& options);

/// The guess part of solveGait alone (its `solution` left empty).
GaitSolve prepareGaitGuess(GaitSetup& setup, const engine::CollocationOptions& options);
/// The simpler problem a guess solves first: `guess: arms-held` the same with the arms
/// (clavicles, shoulders, elbows, wrists) held too, `sagittal` the sagittal model; the scenario
/// itself (guess compass) otherwise.
GaitScenario simplerGaitScenario(const GaitScenario& sc);
/// `guess` with every column that `solution` also has replaced by the solution's value at the
/// same fraction of its duration, the times rescaled to that duration; the other columns kept.
engine::Trajectory carriedOverGuess(const engine::Trajectory& guess,
                                    const engine::Trajectory& solution);

/// The whole stride of a solution (q/, u/, udot/, tau/ columns of the free DOFs): the solved half
/// and its mirror image one step later, pelvis_tx advanced by the step; a whole-stride solution
/// as it is.
engine::Trajectory wholeStride(const GaitSetup& setup, const engine::Trajectory& solution);

/// `strides` whole strides one after another, each advanced by the stride length along
/// pelvis_tx.
engine::Trajectory repeatedStrides(const engine::Trajectory& stride, int strides);

/// Every DOF of the avatar (q/ columns, DH order) over a motion of the free DOFs, the held ones
/// at the standing posture: for glTF export and forward simulation.
engine::Trajectory fullPostures(const GaitSetup& setup, const engine::Trajectory& motion);

}  // namespace dhsim::studies
