#pragma once
// Reads a physiology Scenario from YAML. Top-level keys (all optional but duration_s):
//   person: {sex, age_years, mass_kg, stature_m, vo2max_ml_kg_min, fitness: low|average|high|elite,
//            resting_hr_bpm, max_hr_bpm, heat_acclimatized, start_water_deficit_L,
//            start_core_temp_C, start_skin_temp_C}
//   environment: {air_temp_C, relative_humidity_pct, wind_m_s, mean_radiant_temp_C,
//                 solar_load_W_m2, altitude_m, terrain_factor, grade_pct, carried_load_kg,
//                 clothing: {insulation_clo, evaporative_resistance_m2kPa_W}}
//   environment_changes: [{time_s, environment: {...fields that change...}}]
//   demand: [{time_s, kind: rest|metabolic_rate|walking, metabolic_rate_W, speed_m_s,
//             external_work_W, target_load: {ankle, knee, hip, trunk, shoulder, elbow, hand},
//             ramp: true|false (default false: held until the next sample; true: linear into it)}]
//   drinks: [{time_s, volume_L}]   or   drink_every: {interval_s, volume_L}
//   ad_libitum: {interval_s, tolerated_deficit_L, max_volume_L}
//   duration_s
//   solver: {relative_tolerance, absolute_tolerance, max_step_s, max_steps}   # CVODE's settings
//   motion: {file, start_s, repeat, maintenance_W_Nm, max_torque_Nm,
//            dofs: {<dof>: {group, maintenance_W_Nm, max_torque_Nm}}}
//     A Trajectory .sto (q/<dof>, u/<dof>, tau/<dof> columns; a relative path is taken from the
//     scenario file's folder by loadScenario) whose demand, by the Santos estimate |tau qdot| +
//     h|tau| + basal, replaces `demand` from start_s (default 0) for the motion's length, or back
//     to back until duration_s with repeat: true (default false). maintenance_W_Nm is h of every
//     DOF (W per N m, default 0: no published per-joint value), max_torque_Nm the strength that is
//     a target load of 1 (default: the dynamic strength tau_max(q, u) of the joint-strength model
//     on the built-in avatar scaled to the person); `dofs` overrides them per DOF, and sets the
//     joint group of a DOF whose name does not say it (ankle, knee, hip, spine/lumbar/neck ->
//     trunk, shoulder/clavicle, elbow, wrist/hand).
//     See MotionReference; `dhsim physiology` reads the file.
// Field names carry their units; see the Person, Environment and DemandSample structs. Every number
// has a documented range (physiologyScenarioRanges(), listed in docs/input-ranges.md).

#include <yaml-cpp/yaml.h>

#include <string>

#include "physiology/scenario.h"

namespace dhsim::physiology {

/// Builds a Scenario from a parsed YAML document; `source` names it in error messages. Throws
/// std::invalid_argument naming the source, the field path and the value (unknown or misspelt
/// keys, wrong types, values failing validateScenario()).
Scenario parseScenario(const YAML::Node& root, const std::string& source);

/// The `person` and `environment` sections of the format above on their own, for other formats
/// that describe a person or the surroundings the same way (fields of an environment that `node`
/// does not give keep the values of `base`). `field` is the section's path in error messages.
/// Throws std::invalid_argument as parseScenario.
Person parsePerson(const YAML::Node& node, const std::string& source, const std::string& field);
Environment parseEnvironment(const YAML::Node& node, const std::string& source,
                             const std::string& field, const Environment& base);

/// Loads and parses a scenario file. Throws std::invalid_argument as parseScenario, and when the
/// file cannot be read or is not YAML.
Scenario loadScenario(const std::string& path);

}  // namespace dhsim::physiology
