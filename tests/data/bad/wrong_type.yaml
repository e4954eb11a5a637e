name: bad
convention: standard
notes: a string where a number is required
joints:
  - type: revolute
    inertial: {mass: heavy, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
