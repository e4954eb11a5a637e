name: bad
convention: standard
notes: an effort limit must be positive
joints:
  - type: revolute
    actuators: 2
    actuator_effort: [20, -5]
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
