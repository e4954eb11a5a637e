name: bad
convention: standard
notes: a massless link cannot have a COM offset
joints:
  - type: revolute
    inertial: {mass: 0, com: [0.1, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
