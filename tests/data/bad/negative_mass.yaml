name: bad
convention: standard
notes: third link has a negative mass
joints:
  - {type: revolute, a: 1, inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}}
  - {type: revolute, a: 1, inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}}
  - type: revolute
    a: 1
    inertial:
      mass: -1.0
      com: [0, 0, 0]
      inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}
