# The Army Fitness Test on a hot afternoon: the 50th-percentile man, 25, of average fitness
# (VO2max 45 mL/(kg min)), in 32 C air at 60 % relative humidity with the sun out. The weather
# acts on the 2-mile run (heat balance, core temperature). Format: studies/fitness_test/fitness_test_scenario.h.
name: fitness-test-heat
person: {sex: male, percentile: 50, age_years: 25, vo2max_ml_kg_min: 45, strength_scale: 1}
version: aft
standard: general
environment: {air_temp_C: 32, relative_humidity_pct: 60, wind_m_s: 1, solar_load_W_m2: 300}
run: {core_temp_limit_C: 39.5, fatigue_limits_pace: false}
