name: everything
avatar: {sex: female, stature: 1.65, mass: 60}
equipment:
  - {name: pack, segment: thorax_upper, mass: 20, point: suprasternale, offset: [-0.2, 0, -0.15],
     size: [0.3, 0.35, 0.5]}
loads:
  - {point: grip_r, force: [0, 0, -50], moment: [0, 0, 1]}
  - {point: hip_point, time: [0, 1], force: [[0, 0, 0], [-80, 0, 0]]}
contact: {feet: true, hands: true, sphere_radius: 0.03, stiffness: 1e6, dissipation: 2,
          static_friction: 0.8, dynamic_friction: 0.7, viscous_friction: 0.5,
          transition_velocity: 0.2}
passive: {enabled: true, stop_frequency: 8, stop_width: 0.05, damping_frequency: 2,
          damping_ratio: 0.5, stiffness: true}
initial: {height_offset: 0.02, posture: {knee_flexion_r: 10}, speeds: {pelvis_tx: 1.0},
          beyond_limits: false}
controller: {type: tracking, file: motion.sto, frequency: 2, damping_ratio: 1, support_gain: 1}
simulation: {duration: 5, integrator: semi-explicit-euler, accuracy: 1e-3, fixed_step: 1e-3,
             max_step: 0.01, report_interval: 0.01, fall_height: 0.5, saturation_limit: 1}
