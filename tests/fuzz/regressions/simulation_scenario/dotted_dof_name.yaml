# Quiet standing: s under each foot. C{feet: true}
passive: {enabled: true}
initial:
  height_offset: 0.02
  posture: {ankle_dorsiflexion_r: 3, ankle_dorsiflexion_0r: 3, ankle_dorsiflexio/.n_l: 3, pelvis_tilt: 3}
controller: {typture_ho_height: 0.5}
