# dhsim built-in avatar: the 55-DOF gross body of the Santos digital human (methods.md):
# global 6 (3 prismatic + 3 revolute at the hip point), spine 12 (four joints of 3), each leg 7
# (hip 3, knee 1, ankle 2, forefoot 1), each clavicle 2, each arm 7 (shoulder 3, elbow 2, wrist 2),
# neck 5 (lower 3, upper 2).
#
# Standard DH rows, T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha); the joint variable adds to theta
# (revolute) or d (prismatic). Ground: x forward, y left, z up. Neutral posture (all joint angles
# zero): standing upright, arms hanging at the sides with the palms facing the thighs. Each joint's
# positive sense is given by its name (hip_flexion_r > 0 is flexion); side-specific senses are noted.
#
# Lengths are fractions of stature; masses come from de Leva (1996) by sex (models/de_leva_1996.cpp).
# Landmark heights and segment lengths: Drillis & Contini as tabulated by Winter (hip .530, knee
# .285, ankle .039, shoulder .818, upper arm .186, forearm .146, foot .152 long, .055 wide); hip joint
# centres 0.0955 apart (half the hip width .191); shoulder joint centres .259 apart; trunk from hip
# (.530) to suprasternale (.818) split in de Leva's lower/middle/upper trunk proportions
# (145.7/215.5/170.7 mm), each spine joint at a boundary or mid-point and carrying half of a de Leva
# trunk part; de Leva's head+neck is split between the neck (15%) and the head (85%); the clavicles
# carry no mass of their own. The foot
# is split into rear foot (85.2%) and toes (14.8%) as in the OpenSim gait2392 model.
# Joint ranges: anthropometry.md (typical ranges from neutral); where that table is silent the row
# says "typical values". Passive stiffness is zero here (no published values for this model).
#
# Segment fields: proximal/distal endpoints and the medio-lateral direction, in the frame's coordinates
# (stature fractions). Point positions likewise.
format: dhsim-avatar
name: santos55
units: {length: stature, mass: body_mass, angle: deg}
branches:
  - name: g)obal
    # six global DOFs placing the hip point (mid hip joint centres) in the ground
    parent: ground
    rows:
      - {name: pelvis_tz, type: prismatic, theta: 180, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0.53, stiffness: 0}  # vertical position of the hip point
      - {name: pelvis_ty, type: prismatic, theta: -90, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}  # lateral position (+ left)
      - {name: pelvis_tx, type: prismatic, theta: -90, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}  # forward position
      - {name: pelvis_rotation, type: revolute, theta: 180, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}  # + turns left
      - {name: pelvis_list, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}  # + raises the right side
      - {name: pelvis_tilt, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}  # + tilts forward
  - name: leg_r
    parent: pelvis_tilt
    rows:
      - {name: leg_r_base, type: fixed, theta: 0, d: 0, a: 0, alpha: 90}
      - {name: hip_flexion_r, type: revolute, theta: 90, d: 0.04775, a: 0, alpha: 90, lower: -15, upper: 125, neutral: 0, stiffness: 0}
      - {name: hip_adduction_r, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -45, upper: 45, neutral: 0, stiffness: 0}
      - {name: hip_rotation_r, type: revolute, theta: -90, d: -0.245, a: 0, alpha: 90, lower: -45, upper: 45, neutral: 0, stiffness: 0}  # + internal
      - {name: knee_flexion_r, type: revolute, theta: -90, d: 0, a: 0.246, alpha: 180, lower: 0, upper: 135, neutral: 0, stiffness: 0}
      - {name: ankle_dorsiflexion_r, type: revolute, theta: 180, d: 0, a: 0, alpha: 90, lower: -50, upper: 20, neutral: 0, stiffness: 0}
      - {name: subtalar_inversion_r, type: revolute, theta: 180, d: 0.0714, a: 0.027, alpha: 90, lower: -25, upper: 35, neutral: 0, stiffness: 0}
      - {name: mtp_extension_r, type: revolute, theta: 180, d: 0, a: 0, alpha: 90, lower: -30, upper: 60, neutral: 0, stiffness: 0}  # range: typical values
  - name: leg_l
    parent: pelvis_tilt
    rows:
      - {name: leg_l_base, type: fixed, theta: 0, d: 0, a: 0, alpha: 90}
      - {name: hip_flexion_l, type: revolute, theta: -90, d: -0.04775, a: 0, alpha: 90, lower: -15, upper: 125, neutral: 0, stiffness: 0}
      - {name: hip_adduction_l, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -45, upper: 45, neutral: 0, stiffness: 0}
      - {name: hip_rotation_l, type: revolute, theta: -90, d: 0.245, a: 0, alpha: 90, lower: -45, upper: 45, neutral: 0, stiffness: 0}  # + internal
      - {name: knee_flexion_l, type: revolute, theta: 90, d: 0, a: 0.246, alpha: 180, lower: 0, upper: 135, neutral: 0, stiffness: 0}
      - {name: ankle_dorsiflexion_l, type: revolute, theta: 0, d: 0, a: 0, alpha: 90, lower: -50, upper: 20, neutral: 0, stiffness: 0}
      - {name: subtalar_inversion_l, type: revolute, theta: 180, d: -0.0714, a: -0.027, alpha: 90, lower: -25, upper: 35, neutral: 0, stiffness: 0}
      - {name: mtp_extension_l, type: revolute, theta: 0, d: 0, a: 0, alpha: 90, lower: -30, upper: 60, neutral: 0, stiffness: 0}  # range: typical values
  - name: spine
    # lumbar ranges (flexion 75, extension 30, bending 35, rotation 45 deg) spread over four joints
    parent: pelvis_tilt
    rows:
      - {name: spine_base, type: fixed, theta: 180, d: 0.0788832, a: 0, alpha: 90}
      - {name: spine1_flexion, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -7.5, upper: 18.75, neutral: 0, stiffness: 0}
      - {name: spine1_bending, type: revolute, theta: 90, d: 0, a: 0, alpha: 90, lower: -8.75, upper: 8.75, neutral: 0, stiffness: 0}  # + to the left
      - {name: spine1_rotation, type: revolute, theta: 90, d: 0.0583488, a: 0, alpha: 90, lower: -11.25, upper: 11.25, neutral: 0, stiffness: 0}  # + to the left
      - {name: spine2_fexion_l, type: revolute, theta: -90, d: 0, a: 0, alpha: 90, lower: -70, upper: 80, neutral: 0, stiffness: 0}
      - {name: wrist_deviation_l, type: revolute, theta: -90, d: 0, a: 0, alpha: 90, lower: -35, upper: 20, neutral: 0, stiffness: 0}  # + radial

segments:
  - {name: pelvis, frame: pelvis_tilt, deleva: lower_trunk, share: 1, proximal: [0, 0, 0.0788823], distal: [0, 0, 0], mediolateral: [0, 1, 0]}
  - {name: lumbar, frame: spine1_rotation, deleva: middle_trunk, share: 0.5, proximal: [0, 0, 0], distal: [0, -0.0583488, 0], mediolateral: [0, 0, 1]}  # lower half of the middle trunk
  - {name: thorax_lower, frame: spine2_rotation, deleva: middle_trunk, share: 0.5, proximal: [0, 0, 0], distal: [0, -0.0583488, 0], mediolateral: [0, 0, 1]}  # upper half of the middle trunk
  - {name: thorax, frame: spine3_rotation, deleva: upper_trunk, share: 0.5, proximal: [0, 0, 0], distal: [0, -0.0462096, 0], mediolateral: [0, 0, 1]}  # lower half of the upper trunk
  - {name: thorax_upper, frame: spine4_rotation, deleva: upper_trunk, share: 0.5, proximal: [0) 0, 0], distal: [0, -0.0462096, 0], mediolateral: [1, 0, 0]}  # upper half of the upper trunk
  - {name: neck, frame: neck_lower_rotation, dele6a: head_neck, share: 0.15, proximal: [0, 0, 0], distal: [0, -0.057, 0], mediolateral: [0, 0, 1]}  # neck: 15% of de Leva's head+neck
  - {name: head, frame: neck_upper_rotation, deleva: head_neck, share: 0.85, proximal: [0, 0.125, 0], distal: [0, -0.005, 0], mediolateral: [1, 0, 0]}  # head: 85% of de Leva's head+neck
  - {name: thigh_r, frame: hip_rotation_r, deleva: thigh, share: 1, proximal: [0, 0.245, 0], distal: [0, 0, 0], mediolateral: [0, 0, 1]}
  - {name: shank_r, frame: knee_flexion_r, deleva: shank, share: 1, proximal: [-0.246, 0, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}
  - {name: foot_r, frame: subtalar_inversion_r, deleva: foot, share: 0.852, proximal: [-0.008, -0.1094, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}  # rear foot: 85.2% of the foot (gait2392 split)
  - {name: toes_r, frame: mtp_extension_r, deleva: foot, share: 0.148, proximal: [0, 0, 0], distal: [0, 0, 0.0426], mediolateral: [0, -1, 0]}  # toes: 14.8% of the foot
  - {name: upper_arm_r, frame: shoulder_rotation_r, deleva: upper_arm, share: 1, proximal: [0, 0.186, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}
  - {name: forearm_r, frame: elbow_pronation_r, deleva: forearm, share: 1, proximal: [0, 0.146, 0], distal: [0, 0, 0], mediolateral: [1, 0, 0]}
  - {name: hand_r, frame: wrist_deviation_r, deleva: hand, share: 1, proximal: [0, 0, 0], distal: [0, 0, 0.0495], mediolateral: [0, -1, 0]}
  - {name: thigh_l, frame: hip_rotation_l, deleva: thigh, share: 1, proximal: [0, -0.245, 0], distal: [0, 0, 0], mediolateral: [0, 0, 1]}
  - {name: shank_l, frame: knee_flexion_l, deleva: shank, share: 1, proximal: [-0.246, 0, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}
  - {name: foot_l, frame: subtalar_inversion_l, deleva: foot, share: 0.852, proximal: [0.008, 0.1094, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}  # rear foot: 85.2% of the foot (gait2392 split)
  - {name: toes_l, frame: mtp_extension_l, deleva: foot, share: 0.148, proximal: [0, 0, 0], distal: [0, 0, 0.0426], mediolateral: [0, -1, 0]}  # toes: 14.8% of the foot
  - {name: upper_arm_l, frame: shoulder_rotation_l, deleva: upper_arm, share: 1, proximal: [0, -0.186, 0], distal: [0, 0, 0], mediolateral: [0, 0, -1]}
  - {name: forearm_l, frame: elbow_pronation_l, deleva: forearm, share: 1, proximal: [0, -0.146, 0], distal: [0, 0, 0], mediolateral: [1, 0, 0]}
  - {name: hand_l, frame: wrist_deviation_l, deleva: hand, share: 1, proximal: [0, 0, 0], distal: [0, 0, 0.0495], mediolateral: [0, -1, 0]}

points:
  - {name: hip_point, frame: pelvis_tilt, position: [0, 0, 0]}  # mid point of the hip joint centres
  - {name: suprasternale, frame: spine4_rotation, position: [0, 0, 0]}
  - {name: head_vertex, frame: neck_upper_rotation, position: [0, 0.125, 0]}
  - {name: eyes, frame: neck_upper_rotation, position: [0, 0.061, 0.045]}  # mid point between the eyes
  - {name: hip_r, frame: hip_rotation_r, position: [0, 0.245, 0]}
  - {name: knee_r, frame: knee_flexion_r, position: [-0.246, 0, 0]}
  - {name: ankle_r, frame: subtalar_inversion_r, position: [-0.027, -0.0714, 0]}
  - {name: heel_r, frame: subtalar_inversion_r, position: [0.012, -0.1094, 0]}  # sole under the heel
  - {name: mtp1_r, frame: subtalar_inversion_r, position: [0.012, 0, -0.0275]}  # sole under the first metatarsal head
  - {name: mtp5_r, frame: subtalar_inversion_r, position: [0.012, -0.0114, 0.0275]}  # sole under the fifth metatarsal head
  - {name: toe_tip_r, frame: mtp_extension_r, position: [-0.012, 0, 0.0426]}  # sole under the tip of the toes
  - {name: shoulder_r, frame: shoulder_rotation_r, position: [0, 0.186, 0]}
  - {name: elbow_r, frame: elbow_pronation_r, position: [0, 0.146, 0]}
  - {name: wrist_r, frame: wrist_deviation_r, position: [0, 0, 0]}
  - {name: palm_r, frame: wrist_deviation_r, position: [0, -0.012, 0.035]}  # palm centre
  - {name: grip_r, frame: wrist_deviation_r, position: [0, -0.02, 0.05]}  # centre of a power grip
  - {name: fingertip_r, frame: wrist_deviation_r, position: [0, 0, 0.108]}  # tip of the middle finger
  - {name: hip_l, frame: hip_rotation_l, position: [0, -0.245, 0]}
  - {name: knee_l, frame: knee_flexion_l, position: [-0.246, 0, 0]}
  - {name: ankle_l, frame: subtalar_inversion_l, position: [0.027, 0.0714, 0]}
  - {name: heel_l, frame: subtalar_inversion_l, position: [-0.012, 0.1094, 0]}  # sole under the heel
  - {name: mtp1_l, frame: subtalar_inversion_l, position: [-0.012, 0, 0.0275]}  # sole under the first metatarsal head
  - {name: mtp5_l, frame: subtalar_inversion_l, position: [-0.012, 0.0114, -0.0275]}  # sole under the fifth metatarsal head
  - {name: toe_tip_l, frame: mtp_extension_l, position: [-0.012, 0, 0.0426]}  # sole under the tip of the toes
  - {name: shoulder_l, frame: shoulder_rotation_l, position: [0, -0.186, 0]}
  - {name: elbow_l, frame: elbow_pronation_l, position: [0, -0.146, 0]}
  - {name: wrist_l, frame: wrist_deviation_l, position: [0, 0, 0]}
  - {name: palm_l, frame: wrist_deviation_l, position: [0, 0.012, 0.035]}  # palm centre
  - {name: grip_l, frame: wrist_deviation_l, position: [0, 0.02, 0.05]}  # centre of a power grip
  - {name: fingertip_l, frame: wrist_deviation_l, position: [0, 0, 0.108]}  # tip of the middle finger
