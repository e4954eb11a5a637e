name: bad
convention: standard
notes: mass given twice
joints:
  - type: revolute
    inertial:
      mass: 1.0
      mass: 2.0
      com: [0, 0, 0]
      inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}
