# The lever pull in a vehicle cab (the published Santos example): a seated person, pelvis fixed to
# the seat, holds the steering wheel with the left hand while the right hand pulls a transmission
# lever down a straight line in 2 s against a constant 5 N resistance; the motion minimizes the
# metabolic energy within joint limits and dynamic strength. Format: studies/lever/lever_scenario.h.
name: lever
avatar: {sex: male, percentile: 50}
seat:
  # Held DOFs, deg on the neutral posture: thighs horizontal, shanks vertical, upright torso.
  # The legs, neck and pelvis do not move; the pelvis is fixed to the seat.
  posture: {hip_flexion_r: 90, hip_flexion_l: 90, knee_flexion_r: 90, knee_flexion_l: 90}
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
  # From the hip point (mid point of the hip joint centres), ground axes: x forward, y left, z up.
  # 10 cm in front, 30 cm to the right, from 60 cm down to 20 cm above the hip point.
  start: [0.10, -0.30, 0.60]
  end: [0.10, -0.30, 0.20]
  # m: 0 holds the grip point on the moving handle exactly; a positive value lets it stray that far
  # (0.005 for 5 mm of grip play). Within a tolerance the solve needs 4-10 times more iterations
  # with the limited-memory Hessian (one squared-distance row per point, with a zero gradient at
  # the centre), so the default is the exact grip.
  tolerance: 0
  resistance: 5          # N, opposing the motion along the line (+z) for the whole 2 s
wheel:
  point: grip_l
  # The left hand at about "10 o'clock" on a 38 cm steering wheel whose centre is 40 cm in front of
  # and 55 cm above the hip point, with a steering column inclined toward the driver: a passenger
  # car or light-truck layout, within reach of the 5th to 95th percentile seated male.
  position: [0.40, 0.16, 0.62]
  tolerance: 0           # held exactly
goal:
  metabolic_weight: 1
  effort_weight: 0
  # Maintenance heat h per N m of joint torque, W/(N m): holding a 15 N m shoulder moment
  # isometrically costs some 15 W above rest, the order reported for static arm holds.
  maintenance_heat: 1.0
  # basal_rate absent: Mifflin-St Jeor for the avatar's sex, mass, stature and this age.
  age: 30
  smooth_abs_epsilon: 0.05    # W for |tau qdot|, N m for |tau|
  strength_limits: true
# Constraint tolerance 1e-4: N m for the dynamics defects, m for the wheel, and a relative 1e-4 of
# the squared tolerance for the handle (so within 5 mm + 0.25 um). With the limited-memory Hessian
# the dual infeasibility stalls at 1e-2..1 while the objective stops changing, so the solve also
# ends at Ipopt's acceptable level: 3 iterates in a row feasible to 1e-4, complementarity below
# 1e-2 and the objective changing by less than 1e-4 (relative); summary.json reports which.
# Six limited-memory pairs (Ipopt's default): the 6-interval lever took 251 iterations and 27 s
# with 6, 441 iterations and 124 s with 50.
# The Hessian of the Lagrangian (hessian: exact) reaches Ipopt's full tolerance instead (6
# intervals: Solve_Succeeded at 212.6 J after 195 iterations and 85 s, against 214.4 J, 251
# iterations and 12.5 s): the dynamics' curvature comes from second differences of the inverse
# dynamics, nearly 9 times the cost of an iteration, and the problem's negative curvature has Ipopt
# regularize it at nearly every iteration.
solver:
  max_iterations: 3000
  hessian: limited-memory
  threads: 0             # one collocation worker per core (6 intervals: 20 s instead of 26 s)
  tolerance: 1.0e-4
  constraint_tolerance: 1.0e-4
  ipopt: {acceptable_tol: 1.0e-1, acceptable_constr_viol_tol: 1.0e-4, acceptable_iter: 3,
          acceptable_obj_change_tol: 1.0e-4, limited_memory_max_history: 6}
