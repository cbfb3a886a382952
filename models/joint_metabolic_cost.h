#pragma once
// The Santos joint-space estimate of what a joint's torque costs in metabolic energy (methods.md):
// the metabolic cost of its mechanical work, P+ / eta+ + P- / eta- with P = tau u its power
// (P+ = max(P, 0), P- = max(-P, 0)) and eta+, eta- the muscles' efficiencies of positive and
// negative work, plus the heat of maintaining its torque, h |tau|. A motion's metabolic rate is
// the sum over its actuated DOFs plus the basal rate; every measure of it in dhsim (a solved
// motion's metabolic.sto, the physiology's demand from a motion) and the collocation goal that
// minimizes it (engine/optimal_control/goals/metabolic_goal.h, its |x| smoothed) take it from here.

#include <cmath>

namespace dhsim::models {

struct JointMetabolicCost {
  double positive_work_efficiency = 1.0;  ///< mechanical work out / metabolic energy in, > 0
  double negative_work_efficiency = 1.0;  ///< its magnitude for work absorbed, > 0
  double maintenance_heat_W_Nm = 0.0;     ///< h, W per N m of |torque| (N of |force|)

  /// The metabolic cost of the joint's mechanical power at torque tau_Nm and speed u (rad/s, or
  /// m/s for a prismatic DOF), W.
  double workRate_W(double tau_Nm, double u) const {
    const double power_W = tau_Nm * u;
    return power_W > 0.0 ? power_W / positive_work_efficiency
                         : -power_W / negative_work_efficiency;
  }
  /// The heat of maintaining the torque, W.
  double maintenanceRate_W(double tau_Nm) const {
    return maintenance_heat_W_Nm * std::abs(tau_Nm);
  }
  /// P+ / eta+ + P- / eta- written as a |P| + b P: a = (1/eta+ + 1/eta-) / 2 ...
  double absPowerFactor() const {
    return 0.5 * (1.0 / positive_work_efficiency + 1.0 / negative_work_efficiency);
  }
  /// ... and b = (1/eta+ - 1/eta-) / 2.
  double signedPowerFactor() const {
    return 0.5 * (1.0 / positive_work_efficiency - 1.0 / negative_work_efficiency);
  }
};

}  // namespace dhsim::models
