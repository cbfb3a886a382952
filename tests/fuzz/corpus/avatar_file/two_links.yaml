format: dhsim-avatar
name: two links
units: {length: m, mass: kg, angle: deg}
body: {sex: male, stature: 1.7, mass: 70}
branches:
  - name: arm
    parent: ground
    rows:
      - {name: shoulder, type: revolute, theta: 0, d: 0, a: 0.3, alpha: 90, lower: -90, upper: 180, neutral: 0, stiffness: 0}
      - {name: elbow, type: revolute, theta: 0, d: 0, a: 0.25, alpha: 0, lower: 0, upper: 150, neutral: 10, stiffness: 1}
      - {name: slide, type: prismatic, theta: 0, d: 0, a: 0, alpha: 0, lower: -.inf, upper: .inf, neutral: 0, stiffness: 0}
segments:
  - {name: upper, frame: shoulder, mass: 2, com: [-0.15, 0, 0], inertia: [0.001, 0.02, 0.02, 0, 0, 0], proximal: [-0.3, 0, 0], distal: [0, 0, 0], radius: 0.04}
  - {name: fore, frame: elbow, deleva: forearm, share: 1, proximal: [-0.25, 0, 0], distal: [0, 0, 0], mediolateral: [0, 1, 0]}
  - {name: block, frame: slide, deleva: hand, inertia: cylinder, proximal: [0, 0, 0], distal: [0.1, 0, 0]}
points:
  - {name: tip, frame: elbow, position: [0, 0, 0]}
