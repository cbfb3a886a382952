#include "physiology/person.h"

#include "physiology/checks.h"

namespace dhsim::physiology {

double tanakaMaxHeartRate_bpm(double age_years) {
  return 208.0 - 0.7 * age_years;
}

double seaLevelVo2max_ml_kg_min(const Person& person) {
  if (person.vo2max_ml_kg_min) return *person.vo2max_ml_kg_min;
  const bool male = person.sex == models::Sex::Male;
  switch (person.fitness) {
    case FitnessClass::Low:
      return male ? 38.0 : 32.0;
    case FitnessClass::Average:
      return male ? 45.0 : 38.0;
    case FitnessClass::High:
      return male ? 52.0 : 45.0;
    case FitnessClass::Elite:
      return male ? 60.0 : 52.0;
  }
  return male ? 45.0 : 38.0;
}

double restingHeartRate_bpm(const Person& person) {
  return person.resting_hr_bpm.value_or(kDefaultRestingHr_bpm);
}

double maxHeartRate_bpm(const Person& person) {
  return person.max_hr_bpm.value_or(tanakaMaxHeartRate_bpm(person.age_years));
}

void validatePerson(const Person& person) {
  const std::string where = "validatePerson";
  detail::checkPositive(where, "mass_kg", person.mass_kg);
  detail::checkField(where, "mass_kg", person.mass_kg, "person.mass_kg");
  detail::checkField(where, "stature_m", person.stature_m, "person.stature_m");
  detail::checkField(where, "age_years", person.age_years, "person.age_years");
  if (person.vo2max_ml_kg_min) {
    detail::checkPositive(where, "vo2max_ml_kg_min", *person.vo2max_ml_kg_min);
    detail::checkField(where, "vo2max_ml_kg_min", *person.vo2max_ml_kg_min,
                       "person.vo2max_ml_kg_min");
  }
  if (person.resting_hr_bpm) {
    detail::checkField(where, "resting_hr_bpm", *person.resting_hr_bpm, "person.resting_hr_bpm");
  }
  if (person.max_hr_bpm)
    detail::checkField(where, "max_hr_bpm", *person.max_hr_bpm, "person.max_hr_bpm");
  if (!(maxHeartRate_bpm(person) > restingHeartRate_bpm(person) + 20.0)) {
    detail::failField(where, "max_hr_bpm", maxHeartRate_bpm(person),
                      "must exceed resting_hr_bpm by more than 20 bpm");
  }
  detail::checkField(where, "start_water_deficit_L", person.start_water_deficit_L,
                     "person.start_water_deficit_L");
  if (person.start_core_temp_C)
    detail::checkField(where, "start_core_temp_C", *person.start_core_temp_C,
                       "person.start_core_temp_C");
  detail::checkField(where, "start_skin_temp_C", person.start_skin_temp_C,
                     "person.start_skin_temp_C");
}

}  // namespace dhsim::physiology
