name: bad
convention: standard
notes: lower limit above upper limit
joints:
  - type: revolute
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
    limits: {lower: pi/2, upper: -pi/2}
