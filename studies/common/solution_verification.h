#pragma once
// Verification of an optimal-control solution by forward simulation: the solution's torques as
// feedforward plus PD feedback (TrackingController), the held DOFs locked, and the replay compared
// with the solution.

#include <map>
#include <string>
#include <vector>

#include "engine/multibody/avatar_system.h"
#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/simulator.h"

namespace dhsim::studies {

struct VerificationOptions {
  /// PD gains per free DOF: kp = I (2 pi f)^2, kd = 2 zeta sqrt(kp I), with I the largest inertia
  /// the joint moves along the solution (diagonal of the mass matrix at its postures, kg m^2), so
  /// the feedback has the same bandwidth f at every joint whatever the posture.
  double feedback_frequency_hz = 2.0;
  double feedback_damping_ratio = 1.0;
  /// Multiplies the PD gains; 0 replays the torques open loop.
  double feedback_scale = 1.0;
  engine::IntegratorKind integrator = engine::IntegratorKind::RungeKuttaMerson;
  double accuracy = 1e-6;
  /// Open-loop replays report how long they stay within this of the solution (deg).
  double open_loop_window_deg = 5.0;
};

struct VerificationReport {
  std::map<std::string, double> rms_joint_error_deg;  ///< per free DOF
  double rms_joint_error_deg_all = 0.0;               ///< over all free DOFs and times
  double max_joint_error_deg = 0.0;
  double max_point_error_cm = 0.0;  ///< largest distance from a point target, beyond its tolerance
  bool within_strength = true;      ///< the replayed torques never hit a strength limit
  /// Time the replay stays within open_loop_window_deg of the solution (s).
  double within_window_s = 0.0;
  /// The simulator's end reason ("duration", ...); an open-loop replay stops at the first report
  /// outside the window ("left the window"), so its errors cover the replay up to there.
  std::string end_reason;
};

/// The conversion a replay over `free_dofs` needs: Merged unless a compound joint has both held
/// and free DOFs (the sagittal models' pelvis and hips), then one mobilizer per DOF, so that the
/// held ones lock one by one. The per-DOF tree's massless intermediate bodies make a replay stiff
/// (measured on the 46-DOF walk: no report in two minutes at 1e-3 accuracy), so it is the
/// exception.
engine::Conversion replayConversion(const engine::AvatarSystem& avatar,
                                    const std::vector<std::string>& free_dofs);

/// Replays `solution` of `problem` on `avatar` (built with actuators; a PerDof conversion if held
/// DOFs share a compound joint with free ones). Throws std::invalid_argument if the solution has no
/// trajectory.
VerificationReport verifySolution(engine::AvatarSystem& avatar, const engine::OcpProblem& problem,
                                  const engine::OcpSolution& solution,
                                  const VerificationOptions& options = {});

}  // namespace dhsim::studies
