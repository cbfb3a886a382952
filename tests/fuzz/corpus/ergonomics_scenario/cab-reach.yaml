# Zone differentiation in the cab of cab.yaml: where can the seated 95th-percentile operator put
# the right index fingertip, and how uncomfortable is each place? A box in front of and to the
# right of the operator (ground as in cab.yaml: origin on the floor below the hip point, x
# forward, y left, z up, m), 6 x 7 x 7 grid points; the left hand stays free (no target).
name: cab-reach
avatar: {sex: male, percentile: 95, hands: true}
seated: true
seat: {hip_point: [0, 0, 0.55], pelvis_tilt: 0, hip_flexion: 90, knee_flexion: 90, ankle_dorsiflexion: 0}
measure: discomfort
reach:
  point: index_tip_r
  lower: [0.2, -0.8, 0.6]
  upper: [1.2, 0.1, 1.5]
  resolution: [6, 7, 7]
  measures: [discomfort, displacement, effort]
  threads: 2
