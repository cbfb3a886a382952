#pragma once
// What the walking study derives from a solved stride: the ground reaction of each foot from the
// differentiable twin's contact model (the one the collocation's dynamics used), and the gait's
// spatiotemporal, kinetic and metabolic measures.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/simulation/trajectory.h"
#include "studies/gait/gait_problem.h"

namespace dhsim::studies {

/// A foot is in stance while its vertical ground reaction is above this, N (the usual force-plate
/// event threshold).
constexpr double kStanceThreshold_N = 20.0;

/// Per foot ("foot_r", "foot_l") at every row of a motion of the free DOFs (q/ and u/ columns):
/// <foot>/force_{x,y,z}_N (on the foot, ground axes), <foot>/cop_{x,y}_m (centre of pressure on
/// the ground; 0 below 1 N) and <foot>/free_moment_Nm (about the vertical through it).
engine::Trajectory groundReactions(const GaitSetup& setup, const engine::Trajectory& motion);

struct GaitMeasures {
  double stride_time_s = 0.0;
  double cadence_steps_min = 0.0;
  double stride_length_m = 0.0;
  double step_width_m = 0.0;  ///< lateral distance of the feet's mean centres of pressure
  double stance_pct = 0.0;    ///< right foot, % of the stride
  double double_support_pct = 0.0;
  double flight_pct = 0.0;  ///< neither foot in stance (running), % of the stride
  /// Right foot's vertical force peaks in the first and second halves of its stance, in body
  /// weights (body alone, without the load).
  double peak_vgrf_first_bw = 0.0, peak_vgrf_second_bw = 0.0;
  double peak_ap_grf_bw = 0.0;       ///< largest |fore-aft force| of either foot
  double metabolic_rate_W_kg = 0.0;  ///< gross, mean over the stride, per body mass
  std::optional<double>
      pandolf_rate_W_kg;  ///< downhill with Santee's correction (walkingMetabolicRate_W)
  double pandolf_terrain_factor = 1.0;
  double cost_of_transport_J_kg_m = 0.0;
  double mechanical_power_W = 0.0;  ///< mean of sum |tau u| over the actuated DOFs
  std::map<std::string, double> peak_joint_torque_Nm;
  double trunk_lean_deg = 0.0;  ///< mean forward lean of hip point to suprasternale
  double max_residual = 0.0;    ///< largest residual force or moment on the global DOFs
  /// Ground-normal impulse of both feet over the stride (Simpson's rule on the collocation
  /// points) and (body + load) weight x cos(incline) x stride time, N s.
  double normal_impulse_Ns = 0.0, weight_impulse_Ns = 0.0;
};

/// Measures of a whole stride (wholeStride) and its ground reactions.
GaitMeasures measureGait(const GaitSetup& setup, const engine::Trajectory& stride,
                         const engine::Trajectory& reactions);

/// The measures as summary.json writes them (names with their units).
nlohmann::json gaitMeasuresJson(const GaitMeasures& measures);

/// Integral of a column over rows equally spaced in time: Simpson's rule for an even number of
/// intervals, the trapezoid otherwise.
double integrateEquallySpaced(const engine::Trajectory& t, const std::string& column);

}  // namespace dhsim::studies
