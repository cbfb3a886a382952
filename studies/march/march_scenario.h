#pragma once
// The march study's scenario (YAML) for `dhsim march`: who marches (the person and their fitness),
// what they carry, the route in segments with a pace policy each, rests, drinking, the weather over
// time, the limits that end the march, and how the gait is predicted. Every number has a documented
// range (marchScenarioRanges(), docs/input-ranges.md).
//
//   name: hot-march
//   person: {sex: male, percentile: 50,     # or stature_m and mass_kg (then no percentile)
//            strength_scale: 1,             # x the built-in dynamic strength (a weaker or
//                                           #   stronger person), before fatigue
//            age_years: 25, vo2max_ml_kg_min: 48, fitness: average, heat_acclimatized: false,
//            start_water_deficit_L: 0, ...}   # the fields of the physiology scenario's person
//   load: {mass: 30, placement: backpack}    # kg; backpack | vest | hands; placement: as the gait
//   route:                                   # walked in order; each segment has a distance or a
//     - {distance_km: 5, grade_pct: 0, terrain: hard}        #   duration, a grade, a terrain
//     - {duration_min: 60, grade_pct: -3, terrain: soft,      #   (hard | soft) and a pace
//        pace: {vo2max_pct: 45}}
//   pace: {speed_m_s: 1.34}   # the pace of segments without their own, one of:
//                             #   speed_m_s (fixed); vo2max_pct or heart_rate_bpm (self-paced:
//                             #   the fastest speed whose gait costs at most that); finish_in_min
//                             #   (a segment with a distance: the speed that covers it in that
//                             #   walking time)
//   rests: {every_min: 50, duration_min: 10, load_off: true}   # after every 50 min of walking; or
//          [{at_min: 120, duration_min: 15, load_off: true}]  #   a list at march times
//   drinking: {every_min: 30, volume_L: 0.25}  # or {at: [{at_min, volume_L}]} or
//             {replace_losses: {every_min: 15, tolerated_deficit_L: 0.5, max_volume_L: 0.5}}
//   environment: {air_temp_C: 32, relative_humidity_pct: 40, wind_m_s: 0.5,
//                 mean_radiant_temp_C: 32, solar_load_W_m2: 0, altitude_m: 0,
//                 clothing: {insulation_clo, evaporative_resistance_m2kPa_W}}
//   environment_changes: [{at_min: 120, environment: {air_temp_C: 35}}]
//   limits: {core_temp_C: 39.5, body_mass_loss_pct: 2, heart_rate_margin_bpm: 1,
//            heart_rate_hold_min: 2, min_speed_m_s: 0.6}
//   gait: {model: sagittal, intervals: 15, resolve_capacity_drop: 0.05, speed_step_m_s: 0.05,
//          max_iterations: 3000}             # Ipopt's limit for each gait solve
//
// Every field is optional but route; the defaults are the ones shown (limits: see MarchLimits).
// The grade and terrain of the weather's physiology come from the route, the load from `load`.

#include <optional>
#include <string>
#include <vector>

#include "models/field_range.h"
#include "physiology/environment.h"
#include "physiology/person.h"
#include "physiology/scenario.h"
#include "studies/gait/gait_scenario.h"

namespace dhsim::studies {

/// How fast a segment is walked.
struct MarchPace {
  enum class Kind { Speed, Vo2maxFraction, HeartRate, FinishTime };
  Kind kind = Kind::Speed;
  double speed_m_s = 1.34;        ///< Kind::Speed
  double vo2max_fraction = 0.45;  ///< Kind::Vo2maxFraction (0-1)
  double heart_rate_bpm = 140.0;  ///< Kind::HeartRate
  double finish_in_s = 3600.0;    ///< Kind::FinishTime: walking time of the segment
};

struct MarchSegment {
  std::optional<double> distance_m;  ///< one of distance_m and duration_s
  std::optional<double> duration_s;
  double grade_pct = 0.0;
  std::string terrain = "hard";  ///< a gait terrain name (gaitTerrainNames())
  MarchPace pace;
};

struct MarchRest {
  double at_s = 0.0;  ///< march time (walking and resting) at which it starts
  double duration_s = 600.0;
  bool load_off = true;
};

struct PeriodicRests {
  double every_walking_s = 3000.0;  ///< a rest after each this much walking
  double duration_s = 600.0;
  bool load_off = true;
};

/// The limits that end a march. Defaults, with their sources:
/// - core temperature 39.5 C: the upper end of the Physiological Strain Index's scale (Moran,
///   Shitzer & Pandolf 1998, Am J Physiol 275:R129), the core temperature at which exertional heat
///   illness becomes likely and work in the heat is stopped;
/// - body-mass loss 2 %: the dehydration beyond which aerobic performance degrades and which
///   fluid replacement aims to prevent (Sawka et al. 2007, ACSM position stand, Med Sci Sports
///   Exerc 39:377);
/// - heart rate within 1 bpm of its maximum (Tanaka et al. 2001 unless the person gives it) for
///   2 min: a pace the heart cannot supply;
/// - the oxygen demand above VO2max for 2 min (PhysiologyOptions::vo2max_overload_limit_s);
/// - strength: no gait at the asked pace (a fixed-pace segment) or at min_speed_m_s (self-paced)
///   within the fatigued strength, or a joint group's mean load above its residual capacity.
struct MarchLimits {
  double core_temp_C = 39.5;
  double body_mass_loss_pct = 2.0;
  double heart_rate_margin_bpm = 1.0;
  double heart_rate_hold_s = 120.0;
  double min_speed_m_s = 0.6;
};

struct MarchScenario {
  std::string source;
  std::string name = "march";
  physiology::Person person;
  /// The person's unfatigued strength, x the built-in dynamic strength model.
  double strength_scale = 1.0;
  double load_kg = 0.0;
  std::string load_placement = "backpack";
  std::vector<MarchSegment> route;
  std::optional<PeriodicRests> periodic_rests;
  std::vector<MarchRest> rests;
  std::vector<physiology::Drink> drinks;  ///< at march times
  std::optional<physiology::AdLibitumDrinking> replace_losses;
  physiology::Environment environment;
  std::vector<physiology::EnvironmentChange> environment_changes;  ///< at march times
  MarchLimits limits;
  /// The gait predictor's settings: the base scenario of every gait solve (its person, speed,
  /// grade, terrain, load and strength are the march's).
  GaitScenario gait;
  /// A gait is solved again when a joint group's residual capacity has fallen by more than this
  /// since the last solve (fraction of unfatigued strength).
  double resolve_capacity_drop = 0.05;
  /// Self-paced speeds are multiples of this, m/s (so that gaits are reused).
  double speed_step_m_s = 0.05;
};

/// Reads a march scenario file, or a built-in one by name ("hot-march", "road-march"). Throws
/// ScenarioError naming the file, the field and the value.
MarchScenario loadMarchScenario(const std::string& path_or_name);

/// Checks a scenario as a whole (after command-line overrides): a route of at least one segment,
/// rests in time order without overlap, a FinishTime pace only on a segment with a distance.
/// Throws ScenarioError naming `source` and the field.
void checkMarchScenario(const MarchScenario& sc);

/// The documented ranges of the scenario's numbers.
const models::FieldRanges& marchScenarioRanges();

}  // namespace dhsim::studies
