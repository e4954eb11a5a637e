# Four-axis SCARA (R R P R), modified DH (Craig).
name: scara_mdh
convention: modified
notes: >
  Generic four-axis SCARA written for this project, sized like a 0.65 m-reach industrial
  SCARA; it is not a model of a specific product. Frame 1 sits on the base column at height
  d1, the arms have lengths a1 and a2, the spline shaft (joint 3, prismatic) points down
  (alpha = pi, positive q3 lowers the tool) and joint 4 rolls the tool. Inertias about the
  COM come from simple solids: link 1 a 5 kg box 0.45 x 0.10 x 0.08 m, link 2 a 3 kg box
  0.38 x 0.08 x 0.12 m, link 3 a 1 kg rod 0.30 m long of radius 0.01 m, link 4 a 0.5 kg disc
  of radius 0.04 m and thickness 0.02 m (I = m (b^2 + c^2) / 12 for a box, m L^2 / 12 +
  m r^2 / 4 and m r^2 / 2 for a rod, m (3 r^2 + h^2) / 12 and m r^2 / 2 for a disc). Rotor
  inertias (reflected through the gear, J_m G^2), viscous and Coulomb friction and the
  constant force offset of the vertical axis are plausible round numbers chosen to exercise
  those parameter columns, not measurements.
gravity: [0, 0, -9.81]
symbols: {d1: 0.40, a1: 0.35, a2: 0.30}
tool: {xyz: [0, 0, 0.05], rpy: [0, 0, 0]}
joints:
  - name: shoulder
    type: revolute
    alpha: 0
    a: 0
    d: d1
    inertial:
      mass: 5.0
      com: [0.20, 0, 0.02]
      inertia: {ixx: 0.006833, iyy: 0.087042, izz: 0.088542}
    rotor_inertia: 0.048
    viscous: 0.9
    coulomb: 1.5
    limits: {lower: -2.6, upper: 2.6, velocity: 6.0, effort: 100}
  - name: elbow
    type: revolute
    alpha: 0
    a: a1
    d: 0
    inertial:
      mass: 3.0
      com: [0.15, 0, -0.01]
      inertia: {ixx: 0.0052, iyy: 0.0397, izz: 0.0377}
    rotor_inertia: 0.02
    viscous: 0.5
    coulomb: 0.8
    limits: {lower: -2.5, upper: 2.5, velocity: 6.0, effort: 50}
  - name: quill
    type: prismatic
    alpha: pi
    a: a2
    theta: 0
    d: 0
    inertial:
      mass: 1.0
      com: [0, 0, -0.10]
      inertia: {ixx: 0.007525, iyy: 0.007525, izz: 0.00005}
    viscous: 25.0
    coulomb: 10.0
    offset_torque: 2.0
    limits: {lower: 0, upper: 0.2, velocity: 1.1, effort: 300}
  - name: roll
    type: revolute
    alpha: 0
    a: 0
    d: 0
    inertial:
      mass: 0.5
      com: [0, 0, 0.01]
      inertia: {ixx: 0.00021667, iyy: 0.00021667, izz: 0.0004}
    viscous: 0.05
    coulomb: 0.1
    limits: {lower: -2*pi, upper: 2*pi, velocity: 10.0, effort: 5}
