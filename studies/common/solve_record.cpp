#include "studies/common/solve_record.h"

#include <cmath>

#include "engine/optimal_control/ipopt_solver.h"

namespace dhsim::studies {

std::string solveStatus(const engine::OcpSolution& solution) {
  if (solution.success) return "solved";
  return engine::isInfeasibleStatus(solution.status) ? "infeasible" : "not_solved";
}

void recordIpoptSolve(nlohmann::json& summary, const engine::OcpSolution& solution) {
  summary["ipopt_status"] = solution.status;
  summary["iterations"] = solution.iterations;
  summary["objective"] = solution.objective;
  summary["optimality_error"] = std::isfinite(solution.optimality_error)
                                    ? nlohmann::json(solution.optimality_error)
                                    : nlohmann::json(nullptr);
  summary["constraint_violation"] = solution.max_constraint_violation;
  const engine::BindingConstraint& b = solution.binding;
  if (!b.kind.empty()) {
    summary["binding_constraint"] = {{"kind", b.kind},
                                     {"dof", b.dof},
                                     {"sense", b.sense},
                                     {"time_s", b.time_s},
                                     {"violation", b.violation},
                                     {"description", b.description}};
  }
}

std::optional<physiology::JointGroup> bindingJointGroup(const engine::BindingConstraint& binding) {
  if (binding.kind != "strength") return std::nullopt;
  return physiology::jointGroupOfDof(binding.dof);
}

}  // namespace dhsim::studies
