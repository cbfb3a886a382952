#pragma once
// Lifting a load held in the hands as an optimal control problem, and the heaviest load that can
// be lifted: the load is equipment on the hand segments (its mass and inertia move with them),
// the lift runs from rest to rest within dynamic strength at every collocation point, the squared
// fractions of the strength at hand minimized (OcpProblem::normalize_effort_by_capacity: a lift
// near the limit spreads its load by what each joint can give at its angle and speed). The heaviest
// load is found by bisection on the mass: a load is liftable when the solve succeeds and
// `also_feasible` (fatigue over repetitions, say) agrees; it is not when Ipopt finds the problem
// infeasible or the check refuses it. Any other solver failure is not taken for infeasibility: the
// search stops and says so.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "physiology/joint_group.h"
#include "studies/fitness_test/fitness_person.h"

namespace dhsim::studies {

struct LiftTask {
  /// The points that hold the load, each carrying an equal share ("grip_r", "grip_l").
  std::vector<std::string> grips;
  engine::ContactOptions contact;
  /// DOFs held still and straight (not free) whose torques the caller checks (the deadlift's
  /// straight back).
  std::vector<std::string> held;
  /// The problem without its avatar: free DOFs, held posture, duration, endpoint constraints,
  /// point bounds and targets, the guess. Goals and strength limits are set by solveLift.
  engine::OcpProblem problem;
  /// The effort goal's weight times the duration (its mean over the motion).
  double effort_weight_s = 1.0;
  int max_iterations = 1500;
  /// Further Ipopt options by name.
  std::map<std::string, std::string> ipopt_options;
};

/// Ipopt's options for a lift with foot contact, as the gait's solves: the barrier parameter by
/// LOQO's rule (the limited-memory Hessian of a problem with stiff contact) and an acceptable
/// point after ten iterations within 1e-4 of the constraints and of the objective's change.
std::map<std::string, std::string> contactLiftIpoptOptions();

struct LiftSolve {
  std::unique_ptr<engine::AvatarSystem> avatar;
  engine::OcpProblem problem;
  engine::OcpSolution solution;
  /// The solve ended because the lift cannot be done (Ipopt: infeasible, or restoration failed
  /// from a start within the constraints); false for other failures (iteration or time limits).
  bool infeasible = false;
};

/// The largest |tau| of each of `dofs` along `lift`'s solution, N m (N for a slider), from inverse
/// dynamics: held DOFs included.
std::map<std::string, double> peakJointMoments_Nm(const LiftSolve& lift,
                                                  const std::vector<std::string>& dofs);

/// Each joint group's load over a repetition, fractions of the fresh strength: the mean over the
/// cycle and the peak.
struct CycleLoad {
  double mean = 0.0, peak = 0.0;
};

/// The loads of a repetition of `lift`: the lift itself against the dynamic strength, the same
/// path lowered against the isometric strength (eccentric strength is higher: this errs on the
/// safe side), `loaded_pause_s` held in the lift's final posture, the rest of `cycle_s` resting.
/// The DOFs `held` join with their torques from inverse dynamics (groupLoadsAlong).
std::map<physiology::JointGroup, CycleLoad> repetitionLoads(const LiftSolve& lift,
                                                            const std::vector<std::string>& held,
                                                            double loaded_pause_s, double cycle_s);

/// Solves the lift of `load_kg` (0: the hands empty) by `person`; from `warm_start` (a solved
/// lift of the same task) as the guess when given (Ipopt's own start options: with its warm-start
/// options, 19.2 kg were found infeasible in the curl of the tests, which lifts 19.9 from a cold
/// start), else from the task's guess.
LiftSolve solveLift(const FitnessPerson& person, const LiftTask& task, double load_kg,
                    const engine::Trajectory* warm_start = nullptr);

/// One trial of the search.
struct LoadTrial {
  double load_kg = 0.0;
  bool liftable = false;
  std::string status;  ///< Ipopt's status, or why the check refused it
};

struct LoadSearch {
  bool found = false;  ///< a liftable load was bracketed to the resolution
  double heaviest_kg = 0.0;
  double lightest_unliftable_kg = 0.0;
  std::string message;  ///< when not found: why
  std::vector<LoadTrial> trials;
  LiftSolve heaviest;  ///< the solve of the heaviest liftable load
};

/// The heaviest load in [low_kg, high_kg] to resolution_kg: from low_kg the load grows by half
/// until a trial is refused, then the bracket is bisected; every trial after the first starts
/// from the heaviest lift solved so far, and one Ipopt finds infeasible from there is solved again
/// from the task's guess before it counts as refused. `also_feasible` may refuse a solved lift,
/// naming why in its string (empty: accepted); `on_trial` is told of each trial. When low_kg is not
/// liftable or high_kg is, the search reports it (found = false). Ipopt's infeasibility is local to
/// its start: from warm starts alone the curl of the tests bracketed 19.5-19.7 kg (it varied with
/// memory layout), against 20.2 kg held still (the analytic bound).
LoadSearch heaviestLiftableLoad(
    const FitnessPerson& person, const LiftTask& task, double low_kg, double high_kg,
    double resolution_kg,
    const std::function<std::string(const LiftSolve&, double load_kg)>& also_feasible = {},
    const std::function<void(const LoadTrial&)>& on_trial = {});

}  // namespace dhsim::studies
