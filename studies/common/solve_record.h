#pragma once
// How a collocation study reports its solve in summary.json, the same for every study: Ipopt's
// status and iterations, the optimality error and the constraint violation at the last iterate,
// and, for Ipopt's local-infeasibility verdict, the constraint it could least meet.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/optimal_control/ocp_problem.h"
#include "physiology/joint_group.h"

namespace dhsim::studies {

/// "solved" (Ipopt's Solve_Succeeded or, where a study's options allow it, its acceptable level),
/// "infeasible" (Ipopt's local-infeasibility verdict: a finding about the task), or "not_solved"
/// (any other stop: restoration failed, an iteration or time limit, numerical trouble).
std::string solveStatus(const engine::OcpSolution& solution);

/// Adds `ipopt_status`, `iterations`, `objective`, `optimality_error` (Ipopt's, scaled problem),
/// `constraint_violation` (the largest, in the rows' own units: N m, rad, m) and, when Ipopt found
/// the problem infeasible, `binding_constraint` {kind, dof, sense, time_s, violation,
/// description}.
void recordIpoptSolve(nlohmann::json& summary, const engine::OcpSolution& solution);

/// The joint group whose strength limit is `binding` (none when another constraint bound, or the
/// DOF is in no group).
std::optional<physiology::JointGroup> bindingJointGroup(const engine::BindingConstraint& binding);

}  // namespace dhsim::studies
