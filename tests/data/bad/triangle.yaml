name: bad
convention: modified
notes: principal moments 0.01, 0.01, 0.05 are positive but violate the triangle inequality
joints:
  - type: revolute
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.05}}
