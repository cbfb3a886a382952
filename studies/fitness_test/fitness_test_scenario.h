#pragma once
// The fitness test's scenario (YAML) for `dhsim fitness-test --scenario FILE`: who takes the test,
// which test and standard, which events, and the weather of the outdoor events. Every number has
// a documented range (fitnessTestScenarioRanges(), docs/input-ranges.md); the command line's
// flags override the file.
//
//   name: hot-test
//   person: {sex: male, percentile: 50,      # or stature_m and mass_kg (then no percentile)
//            age_years: 25, vo2max_ml_kg_min: 48,   # VO2max: the physiology's estimate if absent
//            strength_scale: 1}               # x the built-in dynamic strength
//   version: aft                              # aft | acft-2020
//   standard: general                         # general | combat (aft)
//   events: [plank, two_mile_run]             # every event dhsim predicts when absent
//   environment: {air_temp_C: 32, relative_humidity_pct: 60, wind_m_s: 1, solar_load_W_m2: 300}
//                                             # as the physiology scenario's (the 2-mile run)
//   run: {core_temp_limit_C: 39.5, fatigue_limits_pace: false,   # TwoMileRunOptions
//        check_fatigue: true, replay_strides: 3}
//
// Every field is optional; the defaults are the ones shown (environment: the physiology's).

#include <optional>
#include <string>
#include <vector>

#include "models/field_range.h"
#include "physiology/environment.h"
#include "studies/fitness_test/fitness_person.h"

namespace dhsim::studies {

struct FitnessTestScenario {
  std::string source;
  std::string name = "fitness-test";
  FitnessPerson person;
  std::string version = "aft";
  std::string standard = "general";
  std::optional<std::vector<std::string>> events;
  physiology::Environment environment;
  double core_temp_limit_C = 39.5;
  bool fatigue_limits_pace = false;
  bool check_fatigue = true;
  int replay_strides = 3;
};

/// Reads a fitness-test scenario file. Throws ScenarioError naming the file, the field and the
/// value (an unknown key, a key given twice, a number outside its range, a percentile other than
/// 5, 50 or 95 or given with stature_m or mass_kg, stature_m without mass_kg).
FitnessTestScenario loadFitnessTestScenario(const std::string& path);

/// The documented range of every number of the format.
const models::FieldRanges& fitnessTestScenarioRanges();

}  // namespace dhsim::studies
