# A coarse reach zone for the tests of what a reach writes: the cab-reach operator's right index
# fingertip over a 3 x 3 x 3 grid.
name: report-reach
avatar: {sex: male, percentile: 95, hands: true}
seated: true
seat: {hip_point: [0, 0, 0.55], pelvis_tilt: 0, hip_flexion: 90, knee_flexion: 90, ankle_dorsiflexion: 0}
measure: discomfort
reach:
  point: index_tip_r
  lower: [0.2, -0.8, 0.6]
  upper: [1.2, 0.1, 1.5]
  resolution: [3, 3, 3]
  measures: [discomfort, displacement, effort]
  threads: 1
