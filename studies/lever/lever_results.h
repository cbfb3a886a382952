#pragma once
// What the lever study derives from a solution and writes: the metabolic rate over time, peak
// torques, an independent check of the hand paths, the verification report as JSON, and the
// whole-body motion for display.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "studies/common/motion_measures.h"
#include "studies/common/solution_verification.h"
#include "studies/lever/lever_scenario.h"

namespace dhsim::studies {

/// Uses `setup.guess` as the solver's starting point.
void applyLeverGuess(LeverSetup& setup);

/// Largest distance of the handle point from the moving handle and of the wheel point from the
/// wheel over the trajectory's rows, m, recomputed from its q/ columns on the avatar, and the path
/// of the hand that was checked.
struct LeverPathCheck {
  double max_handle_error_m = 0.0;
  double max_wheel_error_m = 0.0;
  /// At the solution's times: hand/{x,y,z}_m, the handle point on the avatar, and
  /// handle/{x,y,z}_m, the handle it holds, m in the ground frame (x forward, y left, z up).
  engine::Trajectory hand_path;
};
LeverPathCheck checkLeverPath(const LeverSetup& setup, const LeverScenario& scenario,
                              const engine::Trajectory& solution);

/// rms_joint_error_deg (overall), rms_joint_error_deg_per_dof, max_joint_error_deg,
/// max_point_error_cm, within_strength, within_window_s, end_reason.
nlohmann::json verificationJson(const VerificationReport& report);

/// q/<dof> of every DOF: the free DOFs from `solution`, the others at the seat posture.
engine::Trajectory fullMotion(const LeverSetup& setup, const engine::Trajectory& solution);

}  // namespace dhsim::studies
