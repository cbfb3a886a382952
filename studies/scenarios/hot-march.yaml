# A hot march: 4 h at 1.34 m/s (3 mi/h) carrying 30 kg in 32 C and 40 % relative humidity on
# level, hard ground, drinking 0.25 L every 30 min, no rests. The person is the physiology
# model's default (a 25-year-old man of average fitness), 50th-percentile body. The gait is
# predicted for the person and the load and solved again as fatigue lowers their strength.
# Format: studies/march/march_scenario.h.
name: hot-march
person: {sex: male, percentile: 50, age_years: 25, fitness: average}
load: {mass: 30, placement: backpack}
route:
  - {duration_min: 240, grade_pct: 0, terrain: hard}
pace: {speed_m_s: 1.34}
drinking: {every_min: 30, volume_L: 0.25}
environment: {air_temp_C: 32, relative_humidity_pct: 40, wind_m_s: 0.5}
