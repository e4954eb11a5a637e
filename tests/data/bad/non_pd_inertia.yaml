name: bad
convention: standard
notes: inertia about the COM with a negative principal moment
joints:
  - type: revolute
    inertial:
      mass: 1.0
      com: [0, 0, 0]
      inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01, ixy: 0.05}
