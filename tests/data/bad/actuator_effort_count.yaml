name: bad
convention: standard
notes: two actuators drive the joint, but three per-actuator limits are given
joints:
  - type: revolute
    actuators: 2
    actuator_effort: [10, 10, 10]
    limits: {effort: 40}
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
