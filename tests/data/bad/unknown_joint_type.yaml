name: bad
convention: standard
notes: joint type spherical is not supported
joints:
  - type: spherical
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
