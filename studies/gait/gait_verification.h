#pragma once
// Verification of a predicted gait by forward simulation: the stride repeated, replayed in
// Simbody with the same contact, load and grade, the solution's torques as feedforward plus PD
// feedback on the actuated DOFs (the pelvis is not driven: balance must come from the gait), the
// held DOFs locked.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/simulation/simulator.h"
#include "engine/simulation/trajectory.h"
#include "studies/gait/gait_problem.h"

namespace dhsim::studies {

struct GaitVerificationOptions {
  int strides = 3;
  /// PD bandwidth and damping as in VerificationOptions (solution_verification.h). Measured on the
  /// sagittal walk (15 intervals): at 2 Hz the replay falls within its first stride (0.87 s,
  /// 54 deg RMS), at 5 Hz after one stride (1.31 s, 10 deg RMS, 14 cm slip); 8 and 12 Hz fall at
  /// the same point.
  double feedback_frequency_hz = 5.0;
  double feedback_damping_ratio = 1.0;
  /// Implicit: foot contact with the light toe and foot segments makes the replay stiff (the
  /// 46-DOF walk: Runge-Kutta-Merson at 1e-5 simulated 0.055 s in 5 minutes, CPodes at 1e-4 a
  /// stride in 1.8 s, and the same fall time at 1e-4 and 1e-5).
  engine::IntegratorKind integrator = engine::IntegratorKind::CPodes;
  double accuracy = 1e-4;
  /// A fall: the hip point below this fraction of its standing height.
  double fall_fraction = 0.6;
  /// Called after every report with the simulated time, s.
  std::function<void(double t_s)> progress;
};

struct GaitVerification {
  int strides_simulated = 0;
  /// Whole strides replayed before the run ended (all of them unless it fell).
  int strides_completed = 0;
  bool fell = false;
  std::string end_reason;  ///< the simulator's ("duration", "fall: ...")
  double simulated_s = 0.0;
  /// Over the revolute free DOFs and the reports up to the end, deg.
  double rms_joint_error_deg = 0.0;
  /// Largest horizontal travel of a contact sphere's centre while it presses into the ground, cm.
  double max_foot_slip_cm = 0.0;
  /// RMS over the reports of |F_simulated - F_collocated| per foot, in body weights.
  double grf_rms_difference_bw = 0.0;
};

/// Replays `stride` (a whole stride, wholeStride) `options.strides` times. Throws
/// std::invalid_argument for an empty stride.
GaitVerification verifyGait(const GaitSetup& setup, const engine::Trajectory& stride,
                            const GaitVerificationOptions& options = {});

/// The replay's outcome as verification.json writes it.
nlohmann::json gaitVerificationJson(const GaitVerification& verification);

}  // namespace dhsim::studies
