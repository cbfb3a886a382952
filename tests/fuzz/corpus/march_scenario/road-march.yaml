# A road march: 19.3 km (12 miles) with 15.9 kg (35 lb) of load plus the uniform, in 20 C, as
# fast as the person can sustain: the fastest speed whose predicted gait costs at most 45 % of
# their VO2max, the intensity soldiers self-select on long loaded marches (about 40-50 %, Knapik
# et al. 2004, Mil Med 169:45). A 10-minute rest with the load off after every 50 minutes of
# walking (US Army FM 21-18, Foot Marches), and a drink of 0.25 L every 20 minutes.
# Format: studies/march/march_scenario.h.
name: road-march
person: {sex: male, percentile: 50, age_years: 25, fitness: average}
load: {mass: 15.9, placement: backpack}
route:
  - {distance_km: 19.3, grade_pct: 0, terrain: hard}
pace: {vo2max_pct: 45}
rests: {every_min: 50, duration_min: 10, load_off: true}
drinking: {every_min: 20, volume_L: 0.25}
environment: {air_temp_C: 20, relative_humidity_pct: 50, wind_m_s: 1.0,
              clothing: {insulation_clo: 1.0, evaporative_resistance_m2kPa_W: 0.025}}
