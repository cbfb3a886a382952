#include "physiology/scenario_ranges.h"

#include "physiology/person.h"

namespace dhsim::physiology {

const models::FieldRanges& physiologyScenarioRanges() {
  static const models::FieldRanges ranges(
      "physiology scenario (dhsim physiology --scenario)",
      {
          {"person.age_years", "years", 10.0, 100.0, "age"},
          {"person.mass_kg", "kg", 20.0, 250.0, "body mass"},
          {"person.stature_m", "m", 1.0, 2.3, "stature"},
          {"person.vo2max_ml_kg_min", "ml/(kg min)", 2.0 * kRestingVo2_ml_kg_min, 95.0,
           "maximal oxygen uptake (at least twice the resting 3.5)"},
          {"person.resting_hr_bpm", "bpm", 25.0, 120.0, "resting heart rate"},
          {"person.max_hr_bpm", "bpm", 100.0, 230.0, "maximal heart rate"},
          {"person.start_water_deficit_L", "L", -5.0, 20.0,
           "body water deficit at the start (negative: hyperhydrated)"},
          {"person.start_core_temp_C", "C", 30.0, 42.0, "core temperature at the start"},
          {"person.start_skin_temp_C", "C", 10.0, 42.0, "mean skin temperature at the start"},
          {"environment.air_temp_C", "C", -60.0, 60.0, "dry-bulb air temperature"},
          {"environment.relative_humidity_pct", "%", 0.0, 100.0, "relative humidity"},
          {"environment.wind_m_s", "m/s", 0.0, 40.0, "air speed past the body"},
          {"environment.mean_radiant_temp_C", "C", -80.0, 150.0, "mean radiant temperature"},
          {"environment.solar_load_W_m2", "W/m^2", 0.0, 1500.0, "solar radiation on the body"},
          {"environment.altitude_m", "m", -500.0, 9000.0, "altitude above sea level"},
          {"environment.terrain_factor", "1", 1.0, 5.0, "Pandolf terrain factor (1 paved road)"},
          {"environment.grade_pct", "%", -50.0, 50.0, "slope of the ground"},
          {"environment.clothing.insulation_clo", "clo", 0.0, 5.0, "clothing insulation"},
          {"environment.clothing.evaporative_resistance_m2kPa_W", "m^2 kPa/W", 0.0, 1.0,
           "clothing evaporative resistance"},
          {"environment.carried_load_kg", "kg", 0.0, 200.0, "load carried"},
          {"environment_changes[].time_s", "s", 0.0, kMaxDuration_s,
           "time the environment changes (its fields: as environment)"},
          {"demand[].time_s", "s", 0.0, kMaxDuration_s, "time the demand sample starts"},
          {"demand[].metabolic_rate_W", "W", 0.0, 5000.0, "metabolic rate (kind metabolic_rate)"},
          {"demand[].speed_m_s", "m/s", 0.0, 10.0, "walking speed (kind walking)"},
          {"demand[].external_work_W", "W", 0.0, 2000.0, "external mechanical power"},
          {"demand[].target_load.*", "1", 0.0, 1.0,
           "target load of a joint group, fraction of its strength"},
          {"duration_s", "s", 0.0, kMaxDuration_s,
           "length of the timeline, at most 30 days (0: the starting state only)"},
          {"drinks[].time_s", "s", 0.0, kMaxDuration_s, "time of a drink"},
          {"drinks[].volume_L", "L", 0.0, 5.0, "volume drunk"},
          {"drink_every.interval_s", "s", 60.0, 86400.0, "time between drinks"},
          {"drink_every.volume_L", "L", 0.0, 5.0, "volume of each drink"},
          {"ad_libitum.interval_s", "s", 60.0, 1e6, "time between checks of thirst"},
          {"ad_libitum.tolerated_deficit_L", "L", 0.0, 10.0, "water deficit that prompts a drink"},
          {"ad_libitum.max_volume_L", "L", 0.0, 5.0, "largest drink"},
          {"motion.start_s", "s", 0.0, kMaxDuration_s, "time the motion starts"},
          {"motion.maintenance_W_Nm", "W/(N m)", 0.0, 1e3,
           "maintenance heat per unit of joint torque (Santos estimate's h)"},
          {"motion.max_torque_Nm", "N m", 1e-3, 1e4, "strength of every DOF of the motion"},
          {"motion.dofs.*.maintenance_W_Nm", "W/(N m)", 0.0, 1e3, "h of one DOF"},
          {"motion.dofs.*.max_torque_Nm", "N m", 1e-3, 1e4, "strength of one DOF"},
          {"solver.relative_tolerance", "1", 1e-12, 1e-2, "CVODE's relative error tolerance"},
          {"solver.absolute_tolerance", "state units", 1e-14, 1e-2,
           "CVODE's absolute error tolerance"},
          {"solver.max_step_s", "s", 0.0, 86400.0, "CVODE's largest step (0: unlimited)"},
          {"solver.max_steps", "1", 1, 100000000, "CVODE's steps between two outputs"},
      });
  return ranges;
}

}  // namespace dhsim::physiology
