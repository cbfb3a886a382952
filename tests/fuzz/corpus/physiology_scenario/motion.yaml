person: {sex: male, age_years: 25, mass_kg: 70, stature_m: 1.75}
drinks:
  - {time_s: 10, volume_L: 0.1}
motion:
  file: lever.sto
  start_s: 1
  repeat: true
  maintenance_W_Nm: 0.5
  max_torque_Nm: 200
  dofs: {elbow_flexion_r: {group: elbow, maintenance_W_Nm: 1, max_torque_Nm: 80}}
duration_s: 20
