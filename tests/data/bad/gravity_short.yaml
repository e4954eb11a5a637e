name: bad
convention: standard
notes: gravity needs three components
gravity: [0, -9.81]
joints:
  - type: revolute
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
