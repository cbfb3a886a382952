# dhsim joint strength: the active torque limits of every actuated (non-global) DOF of the built-in
# avatars (santos55: 49 actuated DOFs; santos105_hands: 99). Read by models/joint_strength.cpp.
#
# Each DOF has two capacity curves (N m, >= 0): `positive` (torque in the DOF's positive sense, e.g.
# flexion for hip_flexion_*) and `negative` (e.g. extension). For joint angle q (rad), speed u (rad/s):
#   tau_max(q, u) = +T_pos(q, +u),  tau_min(q, u) = -T_neg(q, -u)
# so a curve's speed omega is positive (concentric) when the joint moves in the torque's direction.
#   T(theta, omega) = T0 a(theta) v(omega)
#   a(theta) = cos(C2 (theta - C3)), never below `angle_floor` (and the floor also once
#              |C2 (theta - C3)| >= pi/2, so the cosine cannot rise again)
#   v(omega) = Anderson, Madigan & Nussbaum 2007 (J Biomech 40:3105), as in strength-and-contact.md:
#     omega >= 0: (2 C4 C5 + omega (C5 - 3 C4)) / (2 C4 C5 + omega (2 C5 - 4 C4))
#     omega <  0: (1 - C6 omega) (2 C4 C5 - omega (C5 - 3 C4)) / (2 C4 C5 - omega (2 C5 - 4 C4))
#   with two guards on extrapolation:
#     - concentric: v = 0 beyond the speed 2 C4 C5 / (3 C4 - C5) where the formula crosses zero
#       (the joint's maximum shortening speed; 6.5 rad/s for hip extension, above 8.8 for the other
#       Anderson rows, 14.5 for the generic shape);
#     - eccentric: the formula is used up to the lengthening speed at which it peaks and held at that
#       peak beyond. As published it falls back toward zero (and below) at fast lengthening, outside
#       the speeds Anderson et al. measured (Millard's RBDL implementation of these curves notes the
#       same and replaces that side); a muscle does not get weaker the faster it is stretched. Peaks:
#       hip extension 1.045 at 1.10 rad/s, hip flexion 1.093 at 1.94, knee flexion 1.296 at 5.08,
#       dorsiflexion 1.313 at 2.56, generic 1.134 at 2.43. For knee extension and plantarflexion
#       the published formula already falls from omega = 0 (C6 is smaller than the concentric
#       slope), so their eccentric factor is 1: voluntary eccentric knee extension torque near the
#       isometric value (Westing et al. 1990) agrees.
#   The angle floor: Anderson's own cosines turn negative inside dhsim's ranges (hip flexion torque
#   beyond 110 deg of hip flexion, knee flexion torque beyond 133 deg of knee flexion,
#   plantarflexion torque beyond 41 deg of plantarflexion). The floor of 0.2 (20% of the peak) keeps
#   every joint able to act over its whole range; it changes Anderson's curves only toward the ends
#   of the ranges (hip flexion above 94 deg, knee flexion above 120, plantarflexion beyond 33 deg
#   of plantarflexion, knee extension within 2.5 deg of full extension). Generic widths C2 are
#   chosen so that the cosine itself stays positive over the joint's range.
#
# Anderson rows (anderson: <row>): T0 = C1 m g h (body mass x 9.80665 x stature), C2, C3, C4..C6 from
# the paper's Table 3, young men (18-25 y); women use the table's women C1 with the men's other
# coefficients. Rows: hip_extension, hip_flexion, knee_extension, knee_flexion,
# ankle_plantarflexion, ankle_dorsiflexion (coefficients in models/joint_strength.cpp).
# Anderson's angles are hip flexion positive (0 = standing), knee flexion positive (0 = full
# extension) and ankle dorsiflexion positive (0 = neutral): exactly dhsim's hip_flexion_*,
# knee_flexion_* and ankle_dorsiflexion_* coordinates, on both sides. The peak angles C3 confirm
# it, each being where the acting muscles are long: knee extension strongest at 65 deg of knee
# flexion, knee flexion at 30 deg, hip extension at 53 deg of hip flexion, hip flexion at 12 deg of
# extension, plantarflexion at 23 deg of dorsiflexion (just past dhsim's 20 deg limit),
# dorsiflexion at 11 deg of plantarflexion. A flipped sign would put plantarflexion strongest in
# full plantarflexion and knee extension strongest past full extension.
#
# Generic curves (generic: {...}): peak_Nm is the isometric peak of the 50th-percentile man of
# `reference_body` (m g h = 76.5 x 9.80665 x 1.715 = 1287 N m); a body's peak is peak_Nm x its
# m g h / 1287 N m, times female_ratio for women (0.62: the reference quotes 55-70% of men's).
# peak_angle_deg is C3, width is C2 (1/rad: the cosine reaches zero pi/(2 C2) rad from the peak).
# Velocity C4, C5, C6: generic_velocity, the mean of Anderson's six young-male rows (1.4807,
# 3.6900, 0.3303), unless the curve gives its own. Every generic curve says where its peak came
# from (author year, the reference file, or "estimate"); the peak angles put the maximum where the
# acting muscles are long, which is the pattern of Anderson's rows.
#
# Spine and neck: each spine joint (spine1..spine4) carries everything above it, so each gets the
# whole trunk's strength (lumbar extension 250, flexion 150 N m), not a quarter of it: the joints act
# in series and the trunk is only as strong as its weakest joint; a quarter each would make the
# trunk four times too weak. Likewise both neck joints hold the whole head. The upper joints carry
# smaller loads, so in practice the lower ones bind.
#
# A curve may set its own `angle_floor` beside `anderson:` or `generic:` ({anderson: knee_flexion,
# angle_floor: 0.1}); without it the file's angle_floor applies.
#
# Entries: `match` is a DOF name or a glob pattern ('*', '?'), or a list of them; an exact name beats
# a pattern, two patterns (or two names) matching one DOF are an error, every actuated DOF must be
# matched, and a pattern that matches nothing is an error unless the entry is `optional` (finger
# joints exist only in santos105_hands).
format: dhsim-joint-strength
name: dhsim_default
reference_body: {mass_kg: 76.5, stature_m: 1.715}
female_ratio: 0.62
angle_floor: 0.2
generic_velocity: {c4: 1.4807, c5: 3.6900, c6: 0.3303}
dofs:
  # --- legs -------------------------------------------------------------------------------------
  - match: hip_flexion_*
    positive: {anderson: hip_flexion}
    negative: {anderson: hip_extension}
  - match: knee_flexion_*
    positive: {anderson: knee_flexion}
    negative: {anderson: knee_extension}
  - match: ankle_dorsiflexion_*
    positive: {anderson: ankle_dorsiflexion}
    negative: {anderson: ankle_plantarflexion}
  - match: hip_adduction_*  # + adduction; adductors long when abducted, abductors when adducted
    positive: {generic: {peak_Nm: 120, peak_angle_deg: -20, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 130, peak_angle_deg: 10, width: 1.2, source: estimate}}
  - match: hip_rotation_*  # + internal
    positive: {generic: {peak_Nm: 55, peak_angle_deg: -10, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 60, peak_angle_deg: 10, width: 1.0, source: estimate}}
  - match: subtalar_inversion_*  # + inversion
    positive: {generic: {peak_Nm: 35, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 30, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: mtp_extension_*  # + toe extension; toe flexors long when the toes are extended
    positive: {generic: {peak_Nm: 6, peak_angle_deg: -10, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 15, peak_angle_deg: 20, width: 1.2, source: estimate}}
  # --- spine: the whole trunk's strength at each of the four joints (see the header) ------------
  - match: spine?_flexion  # extension strongest with the trunk flexed (10 deg per joint = 40 total)
    positive: {generic: {peak_Nm: 150, peak_angle_deg: 0, width: 2.0, source: strength-and-contact.md (lumbar flexion)}}
    negative: {generic: {peak_Nm: 250, peak_angle_deg: 10, width: 2.0, source: strength-and-contact.md (lumbar extension)}}
  - match: spine?_bending  # + to the left
    positive: {generic: {peak_Nm: 150, peak_angle_deg: 0, width: 2.0, source: estimate (as lumbar flexion)}}
    negative: {generic: {peak_Nm: 150, peak_angle_deg: 0, width: 2.0, source: estimate (as lumbar flexion)}}
  - match: spine?_rotation  # + to the left
    positive: {generic: {peak_Nm: 70, peak_angle_deg: 0, width: 2.0, source: estimate}}
    negative: {generic: {peak_Nm: 70, peak_angle_deg: 0, width: 2.0, source: estimate}}
  # --- neck: the whole neck's strength at both joints ---------------------------------------------
  - match: neck_*_flexion
    positive: {generic: {peak_Nm: 30, peak_angle_deg: 0, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 50, peak_angle_deg: 0, width: 1.2, source: estimate}}
  - match: neck_lower_bending
    positive: {generic: {peak_Nm: 35, peak_angle_deg: 0, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 35, peak_angle_deg: 0, width: 1.2, source: estimate}}
  - match: neck_*_rotation
    positive: {generic: {peak_Nm: 15, peak_angle_deg: 0, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 15, peak_angle_deg: 0, width: 1.0, source: estimate}}
  # --- arms -------------------------------------------------------------------------------------
  - match: clavicle_elevation_*  # + elevation (shrug) / depression, about the sternoclavicular joint
    positive: {generic: {peak_Nm: 80, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 50, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: clavicle_protraction_*  # + protraction / retraction
    positive: {generic: {peak_Nm: 60, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 50, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: shoulder_flexion_*  # flexion strongest at 0 deg; extensors long with the arm raised
    positive: {generic: {peak_Nm: 90, peak_angle_deg: 0, width: 0.45, source: strength-and-contact.md (shoulder flexion at 0 deg)}}
    negative: {generic: {peak_Nm: 100, peak_angle_deg: 90, width: 0.55, source: estimate}}
  - match: shoulder_abduction_*  # + abduction; adductors (latissimus, pectoralis) long overhead
    positive: {generic: {peak_Nm: 85, peak_angle_deg: 0, width: 0.45, source: estimate}}
    negative: {generic: {peak_Nm: 100, peak_angle_deg: 90, width: 0.65, source: estimate}}
  - match: shoulder_rotation_*  # + internal
    positive: {generic: {peak_Nm: 55, peak_angle_deg: -30, width: 0.7, source: estimate}}
    negative: {generic: {peak_Nm: 40, peak_angle_deg: 30, width: 0.7, source: estimate}}
  - match: elbow_flexion_*
    positive: {generic: {peak_Nm: 70, peak_angle_deg: 80, width: 0.7, source: strength-and-contact.md (elbow flexion 60-70)}}
    negative: {generic: {peak_Nm: 45, peak_angle_deg: 90, width: 0.7, source: strength-and-contact.md (elbow extension 45)}}
  - match: elbow_pronation_*  # + pronation (forearm); pronators long when supinated
    positive: {generic: {peak_Nm: 7, peak_angle_deg: -30, width: 0.6, source: estimate}}
    negative: {generic: {peak_Nm: 9, peak_angle_deg: 30, width: 0.6, source: estimate}}
  - match: wrist_flexion_*
    positive: {generic: {peak_Nm: 12, peak_angle_deg: 0, width: 0.8, source: Delp et al. 1996 (rounded)}}
    negative: {generic: {peak_Nm: 7, peak_angle_deg: 0, width: 0.8, source: Delp et al. 1996 (rounded)}}
  - match: wrist_deviation_*  # + radial
    positive: {generic: {peak_Nm: 11, peak_angle_deg: 0, width: 1.5, source: Delp et al. 1996 (rounded)}}
    negative: {generic: {peak_Nm: 9, peak_angle_deg: 0, width: 1.5, source: Delp et al. 1996 (rounded)}}
  # --- hands (santos105_hands only): per joint, estimates. Index and middle fingers alike, ring
  # about 0.8 and little about 0.6 of them; fingertip forces of ~50-70 N at ~9 cm from the MCP joint
  # give the MCP flexion peak; extensors are much weaker than flexors.
  - match: [index_cmc_flexion_*, middle_cmc_flexion_*]
    optional: true
    positive: {generic: {peak_Nm: 2.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 1.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: [index_mcp_abduction_*, middle_mcp_abduction_*]  # + toward the thumb
    optional: true
    positive: {generic: {peak_Nm: 1.5, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 1.5, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: [index_mcp_flexion_*, middle_mcp_flexion_*]
    optional: true
    positive: {generic: {peak_Nm: 6.0, peak_angle_deg: 30, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 1.5, peak_angle_deg: 30, width: 1.0, source: estimate}}
  - match: [index_pip_flexion_*, middle_pip_flexion_*]
    optional: true
    positive: {generic: {peak_Nm: 3.0, peak_angle_deg: 45, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 1.0, peak_angle_deg: 45, width: 1.0, source: estimate}}
  - match: [index_dip_flexion_*, middle_dip_flexion_*]
    optional: true
    positive: {generic: {peak_Nm: 1.5, peak_angle_deg: 40, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 0.5, peak_angle_deg: 40, width: 1.2, source: estimate}}
  - match: ring_cmc_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 1.6, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 0.8, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: ring_mcp_abduction_*
    optional: true
    positive: {generic: {peak_Nm: 1.2, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 1.2, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: ring_mcp_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 4.8, peak_angle_deg: 30, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 1.2, peak_angle_deg: 30, width: 1.0, source: estimate}}
  - match: ring_pip_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 2.4, peak_angle_deg: 45, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 0.8, peak_angle_deg: 45, width: 1.0, source: estimate}}
  - match: ring_dip_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 1.2, peak_angle_deg: 40, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 0.4, peak_angle_deg: 40, width: 1.2, source: estimate}}
  - match: little_cmc_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 1.2, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 0.6, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: little_mcp_abduction_*
    optional: true
    positive: {generic: {peak_Nm: 1.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 1.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: little_mcp_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 3.6, peak_angle_deg: 30, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 0.9, peak_angle_deg: 30, width: 1.0, source: estimate}}
  - match: little_pip_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 1.8, peak_angle_deg: 45, width: 1.0, source: estimate}}
    negative: {generic: {peak_Nm: 0.6, peak_angle_deg: 45, width: 1.0, source: estimate}}
  - match: little_dip_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 0.9, peak_angle_deg: 40, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 0.3, peak_angle_deg: 40, width: 1.2, source: estimate}}
  # thumb: adductor pollicis and the thenar flexors are strong (key pinch ~100 N at ~6 cm)
  - match: thumb_cmc_abduction_*  # + palmar abduction / adduction
    optional: true
    positive: {generic: {peak_Nm: 4.0, peak_angle_deg: 20, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 6.0, peak_angle_deg: 20, width: 1.2, source: estimate}}
  - match: thumb_cmc_flexion_*  # + across the palm / extension
    optional: true
    positive: {generic: {peak_Nm: 6.0, peak_angle_deg: 15, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 3.0, peak_angle_deg: 15, width: 1.2, source: estimate}}
  - match: thumb_mcp_abduction_*
    optional: true
    positive: {generic: {peak_Nm: 2.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
    negative: {generic: {peak_Nm: 2.0, peak_angle_deg: 0, width: 1.5, source: estimate}}
  - match: thumb_mcp_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 4.0, peak_angle_deg: 25, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 2.0, peak_angle_deg: 25, width: 1.2, source: estimate}}
  - match: thumb_ip_flexion_*
    optional: true
    positive: {generic: {peak_Nm: 2.5, peak_angle_deg: 30, width: 1.2, source: estimate}}
    negative: {generic: {peak_Nm: 1.0, peak_angle_deg: 30, width: 1.2, source: estimate}}
