name: bad
convention: standard
notes: the actuators together exceed what the joint carries
joints:
  - type: revolute
    actuators: 2
    actuator_effort: [30, 25]
    limits: {effort: 40}
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
