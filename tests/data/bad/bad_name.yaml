name: 3link-arm
convention: standard
notes: the name is not a C identifier
joints:
  - type: revolute
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
