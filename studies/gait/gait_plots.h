#pragma once
// The plots of a predicted stride: the sagittal joint angles, moments and powers and the ground
// reaction forces over the gait cycle, and stick figures every 10 % of it.

#include <string>

#include "engine/simulation/trajectory.h"
#include "studies/common/result_folder.h"
#include "studies/gait/gait_problem.h"

namespace dhsim::studies {

/// Writes joint_angles.png, joint_moments.png (per kg body mass), joint_powers.png,
/// ground_reactions.png (in body weights) and stick_figures.png into `folder` under `prefix`
/// ("" or a subfolder with its slash) for a whole stride (wholeStride) and its reactions
/// (groundReactions).
void writeGaitPlots(ResultFolder& folder, const std::string& prefix, const GaitSetup& setup,
                    const engine::Trajectory& stride, const engine::Trajectory& reactions);

}  // namespace dhsim::studies
