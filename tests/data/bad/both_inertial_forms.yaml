name: bad
convention: standard
notes: inertial and params both given
joints:
  - type: revolute
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
    params: [1, 0, 0, 0, 0.1, 0, 0.1, 0, 0, 0.1]
