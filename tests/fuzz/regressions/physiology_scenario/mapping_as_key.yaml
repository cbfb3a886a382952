person: {sex: female, age_years: 30, mass_kg: 62, stature_m: 1.65, vo2max_ml_kg_min: 45,
      {insulation_clo: 0.6, evaporative_resistance_m2kPa_W: 0.015},
              carried_load_kg: 20}
environment_changes:
  - {time_s: 600, environment: {air_temp_C: 25, clothing: {insulation_clo: 0.8}}}
demand:
  - {time_s: 0, kind: walking, speed_m_s: 1.3, external_work_W: 0,
     target_load: {knee: 0.1, shoulder: 0.05}}
  - {time_s: 900, kind: metabolic_rate, metabolic_rate_W: 300, ramp: true}
  - {time_s: 1200, kind: rest}
drink_every: {interval_s: 150, volume_L: 0.2}
ad_libitum: {interval_s: 900, tolerated_deficit_L: 1, max_volume_L: 0.5}
duration_s: 1800
