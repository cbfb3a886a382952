# A passive fall: no muscle torque, only passive joint moments, gravity and foot contact. The
# avatar starts standing 2 cm above the ground and collapses; the run ends when the hip point is
# below 0.3 m or after 3 s.
name: drop
avatar: {sex: male, percentile: 50}
contact: {feet: true, hands: true, knees: true, elbows: true}
passive: {enabled: true}
initial: {height_offset: 0.02}
controller: {type: none}
simulation: {duration: 3.0, integrator: cpodes, accuracy: 1.0e-3, report_interval: 0.01, fall_height: 0.3}
