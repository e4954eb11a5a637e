name: bad
convention: standard
notes: a joint needs at least one actuator
joints:
  - type: revolute
    actuators: 0
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
