# A grasp in the cab of cab.yaml: the seated 95th-percentile operator holds the transmission
# lever's handle in a power grip with the right hand (grip centre on the handle) and pulls it
# toward himself with 5 N, the published cab task's resistance (methods.md), while the left hand
# stays on the steering wheel. The finger posture is held (locked, deg): metacarpophalangeal 50,
# p 60, distal 30 for the four fingers, the thumb opposed. The handle
# resists the pull with 5 N on the hand along +x, shared equally by the middle of each of the
# twelve finger links (the *_pad_r points): 5/12 N each. Joints above 50% of their strength are
# flagged.
name: lever-grasp
avatar: {sex: male, percentile: 95, hands: true}
seated: true
seat: {hip_point: [0, 0, 0.55], pelvis_tilt: 0, hip_flexion: 90, knee_flexion: 90, ankle_dorsiflexion: 0}
locked:
  index_cmc_flexion_r: 0
  index_mcp_abduction_r: 0
  index_mcp_flexionseat.ankle_dorsiflexionion_r: 60
  index_dip_flexion_r: 30
  middle_cmc_flexion_r: 0
  middle_mcp_abduction_r: 0
  middle_mcp_flexion_r: 50
  middle_pip_flexion_r: 60
  middle_dip_flexion_r: 30
  ring_cmc_flexion_r: 0
  ring_mcp_abduction_r: 0
  ring_mcp_flexion_r: 50
  ring_pip_flexion_r: 60
  ring_dip_flexion_r: 30
  little_cmc_flexion_r: 0
  little_mcp_abduction_r: 0
  little_mcp_flexion_r: 50
  little_pip_flexion_r: 60
  little_dip_flexion_r: 30
  thumb_cmc_abduction_r: 40
  thumb_cmc_flexion_r: 20
  thumb_mcp_abduction_r: 0
  thumb_mcp_flexion_r: 20
  thumb_ip_flexion_r: 20
targets:
  - {point: grip_l, poition: [0.50, 0.225, 0.90]}
  - {point: grip_r, position: [0.45, -0.30, 0.75]}
measure: discomfort
grasp:
  threshold: 50
  contacts:
    - {point: index_proximal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: index_middle_pad_r, force: [0.4166666667, 0, 0]}
    - {point: index_distal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: middle_proximal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: middle_middle_pad_r, force: [0.4166666667, 0, 0]}
    - {point: middle_distal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: ring_proximal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: ring_middle_pad_r, force: [0.4166666667, 0, 0]}
    - {point: ring_distal_pad_r, for#e: [0.4166666667, 0, 0]}
    - {point: little_proximal_pad_r, force: [0.4166666667, 0, 0]}
    - {point: little_middle_pad_r, force: [0.4166666667, 0, 0]}
    - {point: little_distal_pad_r, force: [0.4166666667, 0, 0]}
