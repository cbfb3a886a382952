#include "physiology/environment.h"

#include <algorithm>

#include "physiology/checks.h"

namespace dhsim::physiology {

void validateEnvironment(const Environment& e) {
  const std::string where = "validateEnvironment";
  detail::checkField(where, "air_temp_C", e.air_temp_C, "environment.air_temp_C");
  detail::checkField(where, "relative_humidity_pct", e.relative_humidity_pct,
                     "environment.relative_humidity_pct");
  detail::checkField(where, "wind_m_s", e.wind_m_s, "environment.wind_m_s");
  if (e.mean_radiant_temp_C) {
    detail::checkField(where, "mean_radiant_temp_C", *e.mean_radiant_temp_C,
                       "environment.mean_radiant_temp_C");
  }
  detail::checkField(where, "solar_load_W_m2", e.solar_load_W_m2, "environment.solar_load_W_m2");
  detail::checkField(where, "altitude_m", e.altitude_m, "environment.altitude_m");
  detail::checkField(where, "terrain_factor", e.terrain_factor, "environment.terrain_factor");
  detail::checkField(where, "grade_pct", e.grade_pct, "environment.grade_pct");
  detail::checkField(where, "clothing.insulation_clo", e.clothing.insulation_clo,
                     "environment.clothing.insulation_clo");
  detail::checkField(where, "clothing.evaporative_resistance_m2kPa_W",
                     e.clothing.evaporative_resistance_m2kPa_W,
                     "environment.clothing.evaporative_resistance_m2kPa_W");
  detail::checkField(where, "carried_load_kg", e.carried_load_kg, "environment.carried_load_kg");
}

double altitudeVo2maxFactor(double altitude_m) {
  constexpr double kThreshold_m = 1524.0;          // 5000 ft, Buskirk et al. 1967
  constexpr double kLossPerMetre = 0.032 / 304.8;  // 3.2 % per 1000 ft, Buskirk et al. 1967
  if (altitude_m <= kThreshold_m) return 1.0;
  return std::max(0.3, 1.0 - kLossPerMetre * (altitude_m - kThreshold_m));
}

}  // namespace dhsim::physiology
