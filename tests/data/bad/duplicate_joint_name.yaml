name: bad
convention: standard
notes: two joints with the same name
joints:
  - {name: j1, type: revolute, inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}}
  - {name: j1, type: revolute, inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}}
