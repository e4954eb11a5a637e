name: bad
convention: standard
notes: a link length must be finite
joints:
  - type: revolute
    a: .inf
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
