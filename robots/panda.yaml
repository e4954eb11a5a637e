# Franka Emika Panda, modified DH (Craig) as published by Franka Emika.
name: panda
convention: modified
notes: >
  Kinematics: the modified (Craig) DH table of the Franka Emika Panda published in Franka
  Emika's robot and interface specifications (a, d, alpha per joint, flange 0.107 m along z7),
  with the joint position, velocity and torque limits from the same documentation. Inertial
  parameters: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca (2019), "Dynamic
  identification of the Franka Emika Panda robot with retrieval of feasible parameters using
  penalty-based optimization", IEEE Robotics and Automation Letters 4(4), pp. 4147-4154:
  masses (kg), centres of mass (m, link frame) and inertia about the COM (kg m^2, axes of the
  link frame) of the retrieved feasible set, as listed in Tables VIII-IX of the paper's
  supplementary material and transcribed in the authors' public repository
  (marcocognetti/FrankaEmikaPandaDynModel, matlab/ConvertDynPars2VREP/DynPars2VREP.m); link 7
  carries whatever end-effector load the identification experiments had (see the paper). The
  paper's sigmoid friction model is not representable as viscous plus Coulomb terms and is
  left out. One actuator per joint, as on the robot.
gravity: [0, 0, -9.81]
symbols: {d1: 0.333, d3: 0.316, a4: 0.0825, a5: -0.0825, d5: 0.384, a7: 0.088, dF: 0.107}
tool: {xyz: [0, 0, dF], rpy: [0, 0, 0]}
joints:
  - name: panda_joint1
    type: revolute
    a: 0
    alpha: 0
    d: d1
    inertial:
      mass: 4.970684
      com: [3.875e-03, 2.081e-03, 0]
      inertia: {ixx: 7.0337e-01, ixy: -1.3900e-04, ixz: 6.7720e-03,
                iyy: 7.0661e-01, iyz: 1.9169e-02, izz: 9.1170e-03}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint2
    type: revolute
    a: 0
    alpha: -pi/2
    d: 0
    inertial:
      mass: 0.646926
      com: [-3.141e-03, -2.872e-02, 3.495e-03]
      inertia: {ixx: 7.9620e-03, ixy: -3.9250e-03, ixz: 1.0254e-02,
                iyy: 2.8110e-02, iyz: 7.0400e-04, izz: 2.5995e-02}
    limits: {lower: -1.7628, upper: 1.7628, velocity: 2.1750, effort: 87}
  - name: panda_joint3
    type: revolute
    a: 0
    alpha: pi/2
    d: d3
    inertial:
      mass: 3.228604
      com: [2.7518e-02, 3.9252e-02, -6.6502e-02]
      inertia: {ixx: 3.7242e-02, ixy: -4.7610e-03, ixz: -1.1396e-02,
                iyy: 3.6155e-02, iyz: -1.2805e-02, izz: 1.0830e-02}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.1750, effort: 87}
  - name: panda_joint4
    type: revolute
    a: a4
    alpha: pi/2
    d: 0
    inertial:
      mass: 3.587895
      com: [-5.317e-02, 1.04419e-01, 2.7454e-02]
      inertia: {ixx: 2.5853e-02, ixy: 7.7960e-03, ixz: -1.3320e-03,
                iyy: 1.9552e-02, iyz: 8.6410e-03, izz: 2.8323e-02}
    limits: {lower: -3.0718, upper: -0.0698, velocity: 2.1750, effort: 87}
  - name: panda_joint5
    type: revolute
    a: a5
    alpha: -pi/2
    d: d5
    inertial:
      mass: 1.225946
      com: [-1.1953e-02, 4.1065e-02, -3.8437e-02]
      inertia: {ixx: 3.5549e-02, ixy: -2.1170e-03, ixz: -4.0370e-03,
                iyy: 2.9474e-02, iyz: 2.2900e-04, izz: 8.6270e-03}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
  - name: panda_joint6
    type: revolute
    a: 0
    alpha: pi/2
    d: 0
    inertial:
      mass: 1.666555
      com: [6.0149e-02, -1.4117e-02, -1.0517e-02]
      inertia: {ixx: 1.9640e-03, ixy: 1.0900e-04, ixz: -1.1580e-03,
                iyy: 4.3540e-03, iyz: 3.4100e-04, izz: 5.4330e-03}
    limits: {lower: -0.0175, upper: 3.7525, velocity: 2.6100, effort: 12}
  - name: panda_joint7
    type: revolute
    a: a7
    alpha: pi/2
    d: 0
    inertial:
      mass: 7.35522e-01
      com: [1.0517e-02, -4.252e-03, 6.1597e-02]
      inertia: {ixx: 1.2516e-02, ixy: -4.2800e-04, ixz: -1.1960e-03,
                iyy: 1.0027e-02, iyz: -7.4100e-04, izz: 4.8150e-03}
    limits: {lower: -2.8973, upper: 2.8973, velocity: 2.6100, effort: 12}
