# Level walking on hard ground: the 50th-percentile male at 1.34 m/s (3 mi/h, the usual reference
# walking speed), no load. The gait is predicted: nothing but the speed and the periodicity of the
# stride is imposed. Format: studies/gait/gait_scenario.h.
name: walk
avatar: {sex: male, percentile: 50}
speed: 1.34
grade: 0
terrain: hard
load: {mass: 0}
model: full
# The neck and wrists carry no load in walking and would only add iterations.
held: [neck_lower_flexion, neck_lower_bending, neck_lower_rotation, neck_upper_flexion,
       neck_upper_rotation, wrist_flexion_r, wrist_deviation_r, wrist_flexion_l, wrist_deviation_l]
mesh: {intervals: 20, half_stride: true}
stride: {min_duration: 0.7, max_duration: 1.6}
goal:
  metabolic_weight: 1
  torque_rate_weight: 1.0e-3
  maintenance_heat: 1.0
  age: 30
  smooth_abs_epsilon: 0.05
  max_joint_speed: 15
  max_joint_acceleration: 300
solver:
  max_iterations: 3000
  tolerance: 1.0e-4
  constraint_tolerance: 1.0e-4
  threads: 0
  scaling: physical
  # The limited-memory Hessian (the exact one needs a fixed duration) reaches the optimum's
  # objective long before Ipopt's full tolerance: the acceptable level stops the solve once the
  # objective has changed by less than 1e-4 (relative) over 10 iterations, feasible to 1e-4.
  ipopt: {mu_strategy: adaptive, acceptable_tol: 1, acceptable_iter: 10,
          acceptable_obj_change_tol: 1.0e-4, acceptable_constr_viol_tol: 1.0e-4}
