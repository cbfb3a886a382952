#pragma once
// Forward simulation of an AvatarSystem: integrator choice and accuracy, a fixed reporting
// interval, and events that end a run with a stated reason.

#include <functional>
#include <limits>
#include <string>

#include "engine/multibody/avatar_system.h"
#include "engine/simulation/trajectory.h"

namespace dhsim::engine {

enum class IntegratorKind {
  RungeKuttaMerson,   ///< explicit, error-controlled (Simbody RungeKuttaMersonIntegrator)
  CPodes,             ///< implicit BDF, error-controlled (Simbody CPodesIntegrator)
  SemiExplicitEuler,  ///< fixed step (Simbody SemiExplicitEulerIntegrator)
};
const char* toString(IntegratorKind kind);
/// "rkm" | "cpodes" | "semi-explicit-euler"; throws std::invalid_argument naming `field`.
IntegratorKind parseIntegratorKind(const std::string& text, const std::string& field);

struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
  double accuracy = 1e-3;      ///< relative accuracy of error-controlled integrators
  double fixed_step_s = 1e-3;  ///< step of SemiExplicitEuler
  double max_step_s = 0.0;     ///< upper bound on steps; 0: none
  double duration_s = 1.0;
  double report_interval_s = 0.01;
  /// Ends the run when the hip point falls below this height (m); -inf: never.
  double fall_height_m = -std::numeric_limits<double>::infinity();
  /// Ends the run when one DOF's torque stays at its strength limit for this long (s); inf: never.
  double saturation_limit_s = std::numeric_limits<double>::infinity();
  /// Called after every report with the simulated time, s.
  std::function<void(double t_s)> progress;
};

struct SimulationResult {
  /// q/<dof> for every DOF in model order, then u/<dof>, then udot/<dof> (rad, rad/s, rad/s^2 or
  /// m, m/s, m/s^2).
  Trajectory states;
  /// tau/<dof> (applied actuator torques of the actuated DOFs, N m), then per contact group
  /// ("foot_r", "foot_l", ...) grf/<group>/{x,y,z} (N, ground frame), moment/<group>/{x,y,z}
  /// (N m, about the ground origin) and cop/<group>/{x,y} (m; 0 without contact), then com/{x,y,z}
  /// (m) and energy/{kinetic,potential} (J).
  Trajectory forces;
  std::string end_reason;  ///< "duration", "fall: ...", "torque limit: ..."
  double simulated_s = 0.0;
  double wall_s = 0.0;
  long steps = 0;
  /// Largest applied torque beyond its limit over all reports, N m (0 when limits held).
  double max_limit_violation_Nm = 0.0;
  /// DOFs whose torque reached its strength limit at some report.
  std::vector<std::string> saturated_dofs;
};

/// Integrates from `initial` (q, u and time are taken from it). Throws std::invalid_argument for
/// non-physical options.
SimulationResult simulate(const AvatarSystem& avatar, const SimTK::State& initial,
                          const SimulationOptions& options);

}  // namespace dhsim::engine
