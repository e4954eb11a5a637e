# UR5 as a standard DH table: the same arm as tests/data/urdf_ros/ur5_style.urdf, for the
# benchmark of URDF-generated code against DH-generated code (make bench).
name: ur5_dh
convention: standard
notes: >
  Universal Robots' published UR5 DH parameters (d1 = 0.089159, a2 = -0.425, a3 = -0.39225,
  d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m) and link masses; the inertial data are those of
  tests/data/urdf_ros/ur5_style.urdf expressed in the DH link frames (each DH frame is rigidly
  offset from the URDF link frame by a constant rotation by multiples of pi/2 and a
  translation). The base yaw of pi is the ROS base_link -> base frame of the URDF.
base: {xyz: [0, 0, 0], rpy: [0, 0, pi]}
joints:
  - name: shoulder_pan_joint
    type: revolute
    d: 0.089159
    alpha: pi/2
    inertial: {mass: 3.7, com: [0, 0, 0],
               inertia: {ixx: 0.010267495893, iyy: 0.00666, izz: 0.010267495893, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.15, effort: 150.0}
  - name: shoulder_lift_joint
    type: revolute
    a: -0.425
    inertial: {mass: 8.393, com: [0.145, 0, 0.13585],
               inertia: {ixx: 0.0151074, iyy: 0.22689067591, izz: 0.22689067591, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.15, effort: 150.0}
  - name: elbow_joint
    type: revolute
    a: -0.39225
    inertial: {mass: 2.275, com: [0.14225, 0, 0.01615],
               inertia: {ixx: 0.004095, iyy: 0.049443313556, izz: 0.049443313556, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -3.14159265359, upper: 3.14159265359, velocity: 3.15, effort: 150.0}
  - name: wrist_1_joint
    type: revolute
    d: 0.10915
    alpha: pi/2
    inertial: {mass: 1.219, com: [0, 0, 0],
               inertia: {ixx: 0.111172755531, iyy: 0.111172755531, izz: 0.21942, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.2, effort: 28.0}
  - name: wrist_2_joint
    type: revolute
    d: 0.09465
    alpha: -pi/2
    inertial: {mass: 1.219, com: [0, 0, 0],
               inertia: {ixx: 0.111172755531, iyy: 0.21942, izz: 0.111172755531, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.2, effort: 28.0}
  - name: wrist_3_joint
    type: revolute
    d: 0.0823
    inertial: {mass: 0.1879, com: [0, 0, -0.0823],
               inertia: {ixx: 0.0171364731454, iyy: 0.0171364731454, izz: 0.033822, ixy: 0, ixz: 0, iyz: 0}}
    limits: {lower: -6.28318530718, upper: 6.28318530718, velocity: 3.2, effort: 28.0}
