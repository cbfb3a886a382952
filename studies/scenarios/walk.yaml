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
# The guess (README, "Walking"): the compass guess solved first with the arms held hanging, then
# everything free from there (starting at that gait with a small barrier), on 10 Hermite-Simpson
# intervals over the half stride. From the
# compass guess directly the arms ended raised above the shoulders (a balanced but unnatural
# posture, a poorer local optimum); the sagittal guess and 20 intervals reached a 0.7 s stride
# without double support.
guess: arms-held
mesh: {intervals: 10, half_stride: true}
stride: {min_duration: 0.7, max_duration: 1.6}
goal:
  metabolic_weight: 1
  torque_rate_weight: 1.0e-3
  maintenance_heat: 1.0
  age: 30
  smooth_abs_epsilon: 0.05
  max_joint_speed: 15
  max_joint_acceleration: 300
# The replay in the forward simulator: the stride three times, PD feedback at 5 Hz on the actuated
# DOFs (the pelvis is not driven).
verification: {strides: 3, feedback_frequency: 5, damping_ratio: 1}
solver:
  max_iterations: 6000
  tolerance: 1.0e-4
  constraint_tolerance: 1.0e-4
  threads: 0
  scaling: physical
  # The limited-memory Hessian (the exact one took more iterations, README "Walking") reaches the
  # optimum's objective long before Ipopt's full tolerance: the acceptable level stops the solve
  # once the objective has changed by less than 1e-4 (relative) over 10 iterations, feasible to
  # 1e-4. The barrier parameter follows LOQO's rule: from the same guesses Ipopt's default
  # quality function took the loaded walk to a 0.83 s stride in 6,182 iterations (README).
  ipopt: {mu_strategy: adaptive, mu_oracle: loqo, acceptable_tol: 1, acceptable_iter: 10,
          acceptable_obj_change_tol: 1.0e-4, acceptable_constr_viol_tol: 1.0e-4}
