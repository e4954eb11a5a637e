name: bad
convention: standard
notes: expression uses a symbol that is not declared
symbols: {l1: 1.0}
joints:
  - type: revolute
    a: l1 + l9
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
