#pragma once
// Measures of a solved motion that every optimal-control study reports: the Santos metabolic rate
// over time, integrals of a column, peak joint torques.

#include <map>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "models/avatar_model.h"

namespace dhsim::studies {

/// The Santos metabolic rate (models/joint_metabolic_cost.h) at every row, without smoothing, W:
/// metabolic/{mechanical,maintenance,basal,total}_W, from the tau/ and u/ columns of the
/// problem's free DOFs that `avatar` actuates (not its global DOFs, whose generalized forces are
/// residuals, not muscle work) and the problem's maintenance heat, basal rate and work
/// efficiencies. Throws std::invalid_argument for a free DOF without its tau/ or u/ column.
engine::Trajectory metabolicRate(const engine::AvatarSystem& avatar,
                                 const engine::OcpProblem& problem,
                                 const engine::Trajectory& solution);

/// Trapezoidal integral of one column over time.
double integrateTrapezoid(const engine::Trajectory& t, const std::string& column);

/// The basal metabolic rate (Mifflin-St Jeor, physiology/motion_demand.h) of the avatar's body at
/// an age, W.
double basalRate_W(const models::AvatarModel& model, double age_years);

/// q/<dof> of every DOF of `model` (DH order) over a motion of some of them: the DOFs `motion` has
/// a q/ column for from it, the others at `base_posture`; for glTF export.
engine::Trajectory wholeBodyMotion(const models::AvatarModel& model,
                                   const Eigen::VectorXd& base_posture,
                                   const engine::Trajectory& motion);

/// max |tau| per DOF over the rows, N m (N for prismatic DOFs).
std::map<std::string, double> peakTorques(const engine::Trajectory& solution,
                                          const std::vector<std::string>& dofs);

}  // namespace dhsim::studies
