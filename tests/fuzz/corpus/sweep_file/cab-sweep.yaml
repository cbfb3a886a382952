# A small population sweep: the cab's operator (cab.yaml) predicted for the 5th, 50th and 95th
# percentiles of both sexes, with the panel button at two heights. Twelve posture predictions, a few
# seconds in all:
#   dhsim sweep --scenario studies/scenarios/cab-sweep.yaml --out results/cab-sweep
name: cab-sweep
study: posture
scenario: cab
axes:
  - name: avatar
    avatars:
      - {sex: male, percentile: 5}
      - {sex: male, percentile: 50}
      - {sex: male, percentile: 95}
      - {sex: female, percentile: 5}
      - {sex: female, percentile: 50}
      - {sex: female, percentile: 95}
  - {name: button_z_m, path: targets.1.position.2, values: [0.85, 1.00]}
metrics:
  button_residual_m: /residual_m/index_tip_r
  wheel_residual_m: /residual_m/grip_l
plots:
  - {metric: discomfort, against: button_z_m}
  - {metric: joint_displacement, against: avatar}
