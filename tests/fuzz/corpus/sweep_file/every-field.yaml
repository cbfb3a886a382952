name: every-field
study: march
scenario: hot-march
axes:
  - {name: who, avatars: listed}
  - {name: load_kg, path: load.mass}
  - {name: air, path: environment}
design: list
cases:
  - {who: {sex: female, stature_m: 1.62, mass_kg: 61}, load_kg: 20, air: {air_temp_C: 20, relative_humidity_pct: 50, wind_m_s: 1}}
  - {who: {sex: male, percentile: 95}, load_kg: 35, air: {air_temp_C: 35, relative_humidity_pct: 30, wind_m_s: 0.5}}
metrics: {peak_core: /peak_core_temp_C}
plots:
  - {metric: peak_core, against: load_kg}
