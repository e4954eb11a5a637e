name: bad
convention: standard
notes: misspelt field masss
joints:
  - type: revolute
    inertial: {masss: 1.0, mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
