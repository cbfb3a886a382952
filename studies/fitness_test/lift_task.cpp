#include "studies/fitness_test/lift_task.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/multibody/multibody_twin.h"
#include "engine/optimal_control/collocation.h"
#include "engine/optimal_control/ipopt_solver.h"
#include "studies/fitness_test/event_posture.h"

namespace dhsim::studies {
namespace {

std::string kilograms(double kg) {
  std::ostringstream s;
  s << kg << " kg";
  return s.str();
}

}  // namespace

std::map<std::string, std::string> contactLiftIpoptOptions() {
  return {{"mu_strategy", "adaptive"},
          {"mu_oracle", "loqo"},
          {"acceptable_tol", "1"},
          {"acceptable_iter", "10"},
          {"acceptable_obj_change_tol", "1e-4"},
          {"acceptable_constr_viol_tol", "1e-4"}};
}

LiftSolve solveLift(const FitnessPerson& person, const LiftTask& task, double load_kg,
                    const engine::Trajectory* warm_start) {
  LiftSolve out;
  std::vector<EquipmentSpec> items;
  if (load_kg > 0.0) {
    for (const std::string& grip : task.grips) {
      const std::string side = grip.substr(grip.size() - 1);
      // A bar's handle or a kettlebell: a uniform 15 cm box centred in the grip.
      items.push_back({"load_" + side, "hand_" + side, grip, load_kg / task.grips.size(),
                       Eigen::Vector3d::Zero(), Eigen::Vector3d(0.15, 0.15, 0.15)});
    }
  }
  out.avatar = buildEventAvatar(person, task.contact, items);
  out.problem = task.problem;
  engine::OcpProblem& p = out.problem;
  p.effort_weight = task.effort_weight_s / p.duration_s;
  p.normalize_effort_by_capacity = true;
  p.strength_limits = true;
  engine::CollocationOptions solver;
  solver.physical_scaling = true;
  solver.ipopt.max_iterations = task.max_iterations;
  solver.ipopt.tolerance = 1e-5;
  solver.ipopt.constraint_tolerance = 1e-5;
  solver.ipopt.extra = task.ipopt_options;
  if (warm_start) p.initial_guess = *warm_start;
  out.solution = engine::solveCollocation(*out.avatar, p, solver);
  out.infeasible = engine::isInfeasibleStatus(out.solution.status);
  return out;
}

std::map<physiology::JointGroup, CycleLoad> repetitionLoads(const LiftSolve& lift,
                                                            const std::vector<std::string>& held,
                                                            double loaded_pause_s, double cycle_s) {
  const engine::Trajectory& s = lift.solution.trajectory;
  const Eigen::VectorXd& base = lift.problem.held_posture;
  const auto& dofs = lift.problem.free_dofs;
  const auto up = groupLoadsAlong(*lift.avatar, base, dofs, s, 1.0, held);
  const auto down = groupLoadsAlong(*lift.avatar, base, dofs, s, 0.0, held);
  std::map<physiology::JointGroup, CycleLoad> loads;  // the mean's integral first
  for (int r = 1; r < s.numRows(); ++r) {
    const double dt = s.time_s()[r] - s.time_s()[r - 1];
    for (const auto* phase : {&up, &down}) {
      for (const auto& [group, load] : (*phase)[r]) {
        CycleLoad& l = loads[group];
        l.mean += 0.5 * (load.fraction + (*phase)[r - 1].at(group).fraction) * dt;
        l.peak = std::max(l.peak, load.fraction);
      }
    }
  }
  for (const auto& [group, load] : up.back()) loads[group].mean += load.fraction * loaded_pause_s;
  for (auto& [group, load] : loads) load.mean /= cycle_s;
  return loads;
}

std::map<std::string, double> peakJointMoments_Nm(const LiftSolve& lift,
                                                  const std::vector<std::string>& dofs) {
  const models::AvatarModel& m = lift.avatar->model();
  const engine::MultibodyTwin twin(*lift.avatar);
  const engine::Trajectory& s = lift.solution.trajectory;
  std::map<std::string, double> peaks;
  for (const std::string& dof : dofs) peaks[dof] = 0.0;
  Eigen::VectorXd q, u, a;
  for (int r = 0; r < s.numRows(); ++r) {
    solutionStateAt(m, lift.problem.held_posture, lift.problem.free_dofs, s, r, q, u, a);
    const Eigen::VectorXd tau = twin.inverseDynamics(q, u, a);
    for (auto& [dof, peak] : peaks) peak = std::max(peak, std::abs(tau[m.dofIndex(dof)]));
  }
  return peaks;
}

LoadSearch heaviestLiftableLoad(
    const FitnessPerson& person, const LiftTask& task, double low_kg, double high_kg,
    double resolution_kg,
    const std::function<std::string(const LiftSolve&, double load_kg)>& also_feasible,
    const std::function<void(const LoadTrial&)>& on_trial) {
  LoadSearch search;
  // The trial's outcome: +1 liftable, 0 not, -1 the solver failed for another reason. Every trial
  // after the first starts from the heaviest lift solved so far.
  auto attempt = [&](double kg) {
    const engine::Trajectory* warm =
        search.heaviest.solution.success ? &search.heaviest.solution.trajectory : nullptr;
    LiftSolve lift = solveLift(person, task, kg, warm);
    // Ipopt's infeasibility is local to its start: a load refused from the lighter lift is tried
    // again from the task's own guess before it counts as refused.
    if (warm && lift.infeasible) lift = solveLift(person, task, kg);
    LoadTrial trial{kg, false, lift.solution.status};
    int outcome = lift.infeasible ? 0 : -1;
    if (lift.solution.success) {
      const std::string refused = also_feasible ? also_feasible(lift, kg) : std::string();
      trial.liftable = refused.empty();
      if (!refused.empty()) trial.status = refused;
      outcome = trial.liftable ? 1 : 0;
    }
    search.trials.push_back(trial);
    if (on_trial) on_trial(trial);
    if (outcome < 0)
      search.message = "the lift of " + kilograms(kg) + " was not solved: " + lift.solution.message;
    if (outcome == 1) search.heaviest = std::move(lift);
    return outcome;
  };
  const int at_low = attempt(low_kg);
  if (at_low != 1) {
    if (at_low == 0) search.message = "even " + kilograms(low_kg) + " cannot be lifted";
    return search;
  }
  // Grow the load by half until it is refused (or high_kg is lifted), then bisect.
  double low = low_kg, high = low_kg;
  while (true) {
    high = std::min(high_kg, 1.5 * low);
    const int outcome = attempt(high);
    if (outcome < 0) return search;
    if (outcome == 0) break;
    low = high;
    if (high >= high_kg) {
      search.message = kilograms(high_kg) + " can still be lifted";
      return search;
    }
  }
  while (high - low > resolution_kg) {
    const double mid = 0.5 * (low + high);
    const int outcome = attempt(mid);
    if (outcome < 0) return search;
    (outcome == 1 ? low : high) = mid;
  }
  search.found = true;
  search.heaviest_kg = low;
  search.lightest_unliftable_kg = high;
  return search;
}

}  // namespace dhsim::studies
