# Quiet standing: the 50th-percentile male, dropped 2 cm onto the ground, holds a quiet-standing
# posture (body straight, leaning 3 deg forward at the ankles, so the centre of mass is about 5 cm in
# front of the ankles) with inertia-scaled PD control plus an ankle strategy, strength-limited; six
# smooth contact spheres under each foot. CPodes (implicit) is the fastest integrator for this
# stiff, slow task (see dhsim_bench).
name: stand
avatar: {sex: male, percentile: 50}
contact: {feet: true}
passive: {enabled: true}
initial:
  height_offset: 0.02
  posture: {ankle_dorsiflexion_r: 3, ankle_dorsiflexion_l: 3, pelvis_tilt: 3}
controller: {type: posture_hold}
simulation: {duration: 5.0, integrator: cpodes, accuracy: 1.0e-3, report_interval: 0.01, fall_height: 0.5}
