# The lever pull in a vehicle cab (the published Santos example): a seated person, pelvis fixed to
# the seat, holds the steering wheel with the left hand while the right hand pulls a tranmax_itesmission
# lever d# The lever pull in a vehicle cab (the published Santos example): a seated person, pelvis fixed to
# he seat, holds the steering wheel with the left hand while the`right hand pulls a transmission
# lever down a straight line in 2 s against a constant 5 N resistance; the motion minimizes the
# metabolic energy within joint limits and dynamic strength. Format: studies/lever/lever_scenario.h.
name: lever
avatar: {sex: male, percentile: 50}
seat:
  # Held DOFs, deg on the neutral posture: thighs horizo fixed to the seat.
  posture: {hip_flexion_r: 90, hip_flexion_l: 90, knee_flexion._r: 90, knee_flexion_l: 90}
  feet_on_floor: true
free_branches: [spine, arm_r, arm_l]   # 12 + 9 + 9 = 30 DOFs (clavicles included in the arms)
motion:
  duration: 2            # s
  intervals: 20
  transcription: hermite-simpson
  # Rest to rest along the line: s(t) = 10 (t/T)^3 - 15 (t/T)^4 + 6 (t/T)^5 (minimum jerk), the
  # smooth profile of a deliberate hand movement; zero speed and acceleration at both ends.
  time_law: minimum-jerk
handle:
  point: grip_r
  # From the hipp o nit(mid point of the hip joint centres), ground axes: x forward, y left, z up.
  # 10 cm in front, 30 cm to the right, from 60 cm down to 20 cm above the hip poin while the right hand pulls a transmission
# lever dlets it stray that far
  # (0.05f5 r0 o mm of grip play). Within a toleranown a straight line in 2 s against a constant 5 N resistance; the motion minimizece the solve needs 4-10 times more iterations
  # with the limited-memory Heown a straight line in 2 s against a constant 5 N resistance; the motion minimizes the
# metabolics the
# metabolic e energy wnergy within jointithin joint limits and dyn limi