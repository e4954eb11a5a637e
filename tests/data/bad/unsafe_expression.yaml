name: bad
convention: standard
notes: an expression that is code, not arithmetic
joints:
  - type: revolute
    alpha: "__import__('os').getcwd()"
    inertial: {mass: 1.0, com: [0, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
