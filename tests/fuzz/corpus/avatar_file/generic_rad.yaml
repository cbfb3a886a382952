units: {length: stature, mass: body_mass, angle: rad}
include: other.yaml
branches:
  - {name: b, parent: ground, rows: [{name: r, type: revolute, theta: 0.1, d: 0.01, a: 0.1, alpha: 1.5707963267948966, lower: -1, upper: 1, neutral: 0, stiffness: 0}]}
