# The published cab example (methods.md, posture prediction): a seated 95th-percentile male
# operator with the left hand on the steering wheel and the right index fingertip on a panel
# button, minimizing Marler's discomfort. The 105-DOF avatar (25-DOF hands) carries index_tip_r.
#
# Cab geometry (dhsim's choice; the published example gives no coordinates). Ground origin on the
# cab floor directly below the seat reference point, x forward, y left, z up, m:
#   - seat: hip point (mid hip joint centres, about SAE J1100's H-point) 0.55 m above the floor,
#     pelvis upright, hips flexed 90 deg (thighs level), knees 90 deg (shanks vertical), ankles
#     neutral; for the 95th-percentile man the heels then sit 2 cm above the floor. Pelvis and legs
#     are held: the seat and the floor carry them.
#   - steering wheel: centre 0.50 m ahead of the hip point at 0.90 m, diameter 0.45 m; the left
#     hand's grip centre on the rim at its 9 o'clock position (0.50, 0.225, 0.90).
#   - panel button: on the dashboard to the right of the wheel, (0.60, -0.40, 0.85).
# These are typical of a heavy-vehicle cab (H-point to wheel centre 0.4-0.6 m forward and
# 0.3-0.4 m up).
name: cab
avatar: {sex: male, percentile: 95, hands: true}
seated: true
seat: {hip_point: [0, 0, 0.55], pelvis_tilt: 0, hip_flexion: 90, knee_flexion: 90, ankle_dorsiflexion: 0}
targets:
  - {point: grip_l, position: [0.50, 0.225, 0.90]}
  - {point: index_tip_r, position: [0.60, -0.40, 0.85]}
measure: discomfort
