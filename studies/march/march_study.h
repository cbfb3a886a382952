#pragma once
// A march: hours of walking in which the predicted gait, the physiology and muscle fatigue act on
// one another.
//
// Each walking condition (speed, grade, terrain, load and the person's current strength) gets its
// gait from the gait predictor through a GaitLibrary. From the gait come the metabolic demand (its
// gross Santos rate) and each joint group's load, |tau| / tau_max(q, u) (or tau / tau_min) as a
// fraction of the person's unfatigued dynamic strength. They drive the physiology ODE (VO2, heart
// rate, heat balance, water, three-compartment fatigue). The muscles of each direction of each DOF
// are a pool of their own, resting (3CC-r) while the torque has the other sign; a group fatigues
// as its most strained pool. The fatigue model is driven by the stride's mean load and rest
// fraction instead of the load within the stride: its controller follows the load within 0.1 s
// (L = 10/s) while fatigue and recovery act over minutes (F, R ~ 1e-3..1e-2 /s), so MF sees F times
// the mean load and the stride's mean recovery rate (threeCompartmentDerivatives; tested against
// the load pattern itself, which for hours would take a CVODE step every few ms).
//
// The residual capacity 1 - MF of each group scales the strength of its DOFs; when a group's
// capacity has fallen by more than MarchScenario::resolve_capacity_drop since its gait was solved,
// the gait is solved again with the weaker strength (warm-started from the current one) and the
// march goes on with it, a self-paced segment slowing down where the asked pace has no gait. Rests
// let capacity recover (the 3CC-r rest recovery). The march ends when the route is done, or at the
// first limit (MarchLimits) with its reason, time and distance.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "engine/optimal_control/ocp_problem.h"
#include "engine/simulation/trajectory.h"
#include "physiology/joint_group.h"
#include "physiology/physiology_simulation.h"
#include "studies/gait/gait_library.h"
#include "studies/gait/gait_scenario.h"
#include "studies/march/march_scenario.h"

namespace dhsim::studies {

using GroupValues = std::array<double, physiology::kNumJointGroups>;

/// Time between the physiology samples of a march, s (VO2 and heart rate change with time
/// constants of 30-60 s, which a minute would not resolve).
constexpr double kPhysiologySample_s = 10.0;

/// A gait solved (or found in the library) during the march, and what the march takes from it.
struct MarchGait {
  GaitScenario scenario;  ///< the condition it was solved for
  engine::OcpSolution solution;
  bool cache_hit = false;
  bool warm_started = false;
  std::string rejected_entry;  ///< a damaged library entry solved again ("" when none)
  double first_used_s = 0.0;   ///< march time at which it was first walked
  /// The whole stride (q/, u/, udot/, tau/ of the free DOFs).
  engine::Trajectory stride;
  double metabolic_rate_W = 0.0;  ///< gross, mean over the stride (Santos estimate)
  double pandolf_rate_W = 0.0;    ///< the equation for the same condition (walkingMetabolicRate_W)
  double external_work_W = 0.0;   ///< raising the body and load uphill (0 level and downhill)
  double cadence_steps_min = 0.0;
  double step_length_m = 0.0;
  double stride_time_s = 0.0;
  double stance_pct = 0.0;  ///< right foot, % of the stride
  /// % of the stride with neither foot in stance (GaitMeasures::flight_pct): running's flight.
  double flight_pct = 0.0;
  /// Per joint group, fraction of unfatigued strength: the stride's mean load of the group's most
  /// strained muscle pool (analyzeMarchGait) and the largest load of any of its pools.
  GroupValues mean_load{}, peak_load{};
  /// The fraction of the stride that pool rests (its DOF's torque has the other sign).
  GroupValues rest_fraction{};
};

/// The state of the march at one time.
struct MarchSample {
  double t_s = 0.0;
  double distance_m = 0.0;
  bool walking = false;
  double speed_m_s = 0.0;
  double grade_pct = 0.0;
  int gait = -1;  ///< index into MarchResult::gaits while walking
  double cadence_steps_min = 0.0, step_length_m = 0.0;
  double pandolf_rate_W = 0.0;  ///< the equation's rate for the same walk (0 at rest)
  physiology::TimelineSample person;
  GroupValues strength_scale{};  ///< of the gait being walked (1 at rest)
};

/// Something that happened: a physiology limit entered ("core_temperature", ...), a gait solve
/// ("gait": a new gait, solved or from the library alike), a rest, a drink, the end ("end").
struct MarchEvent {
  std::string name;
  double t_s = 0.0;
  double distance_m = 0.0;
  std::string detail;
};

struct MarchResult {
  bool completed = false;
  /// "route_completed", or why the march ended early: "core_temperature", "body_mass_loss",
  /// "heart_rate_max", "vo2max_overload", "strength_<group>" (Ipopt found no gait feasible within
  /// the fatigued strength from the built-in guess, the group's strength the constraint it could
  /// least meet; or a group's mean load passed its residual capacity), "gait_infeasible" (no gait
  /// feasible, another constraint binding),
  /// "gait_not_solved" (a gait solve failed otherwise: a numerical failure, not a finding), or a
  /// physiology event of leaving the model's range ("core_temperature_above_model_range", ...).
  std::string end_reason;
  double end_s = 0.0;
  double end_distance_m = 0.0;
  /// Every whole minute of march time, at every change of activity and at the end.
  std::vector<MarchSample> samples;
  /// The person every kPhysiologySample_s of march time, at every change and at the end.
  std::vector<physiology::TimelineSample> physiology;
  std::vector<MarchGait> gaits;
  std::vector<MarchEvent> events;
  std::vector<physiology::Drink> drinks;
  int gait_solves = 0;
  int cache_hits = 0;
  double gait_solve_s = 0.0;  ///< wall-clock time of the gait solves of this run
  long physiology_steps = 0;
};

struct MarchOptions {
  /// Told about progress: every progress_interval_s of march time and at each gait solve.
  std::function<void(const std::string& line)> progress;
  double progress_interval_s = 600.0;
};

/// Runs the march. Throws ScenarioError for a scenario checkMarchScenario() refuses and
/// std::runtime_error when the physiology integration fails.
MarchResult simulateMarch(const MarchScenario& sc, GaitLibrary& library,
                          const MarchOptions& options = {});

/// The gait condition of the march's person and load at `speed_m_s` on `segment`, with the joint
/// groups' residual capacities `strength_scale` (times the person's MarchScenario::strength_scale).

GaitScenario marchGaitScenario(const MarchScenario& sc, const MarchSegment& segment,
                               double speed_m_s, const GroupValues& strength_scale);

/// What the march takes from a solved gait of condition `sc` (the loads as fractions of the
/// person's unfatigued strength: the built-in model x `person_strength_scale`, whatever the
/// fatigue in the scenario's strength_scale).
MarchGait analyzeMarchGait(const GaitScenario& sc, const engine::OcpSolution& solution,
                           double person_strength_scale = 1.0);

}  // namespace dhsim::studies
