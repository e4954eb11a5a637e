# Unimation PUMA 560, standard DH.
name: puma560
convention: standard
notes: >
  Kinematics and rigid-body inertial parameters of the Unimation PUMA 560 as collected by
  B. Armstrong, O. Khatib, J. Burdick (1986), "The explicit dynamic model and inertial
  parameters of the PUMA 560 arm", Proc. IEEE ICRA, pp. 510-518, in the standard-DH form
  (and with the 1995 COM corrections) used by P. Corke's Robotics Toolbox, model mdl_puma560
  (P. Corke, B. Armstrong-Helouvry (1994), "A search for consensus among model parameters
  reported for the PUMA 560 robot", Proc. IEEE ICRA, pp. 1608-1613). Masses in kg, COM in m
  in the DH link frame, inertia about the COM in kg m^2. The toolbox's motor data (armature
  inertia, gear ratios, friction) are left out so that the model compares directly with other
  rigid-body packages. Joint limits are the toolbox's qlim (Wang and Chen 1991). Link 1 has
  mass 0 in this data set (only its inertia about the joint-1 axis, Iyy in frame 1, is known),
  so it is checked as positive semidefinite only; link 3's published principal moments
  (0.066, 0.086, 0.0125) violate the triangle inequality and are kept as published, also
  with inertia_check psd. Two actuators drive each joint (actuator-redundancy study).
gravity: [0, 0, -9.81]
symbols: {a2: 0.4318, d3: 0.15005, a3: 0.0203, d4: 0.4318}
joints:
  - {type: revolute, a: 0, alpha: pi/2, d: 0, theta: 0, actuators: 2, inertia_check: psd,
     inertial: {mass: 0, com: [0, 0, 0], inertia: {ixx: 0, iyy: 0.35, izz: 0}},
     limits: {lower: -160*pi/180, upper: 160*pi/180}}
  - {type: revolute, a: a2, alpha: 0, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 17.4, com: [-0.3638, 0.006, 0.2275],
                inertia: {ixx: 0.13, iyy: 0.524, izz: 0.539}},
     limits: {lower: -45*pi/180, upper: 225*pi/180}}
  - {type: revolute, a: a3, alpha: -pi/2, d: d3, theta: 0, actuators: 2, inertia_check: psd,
     inertial: {mass: 4.8, com: [-0.0203, -0.0141, 0.070],
                inertia: {ixx: 0.066, iyy: 0.086, izz: 0.0125}},
     limits: {lower: -225*pi/180, upper: 45*pi/180}}
  - {type: revolute, a: 0, alpha: pi/2, d: d4, theta: 0, actuators: 2,
     inertial: {mass: 0.82, com: [0, 0.019, 0],
                inertia: {ixx: 1.8e-3, iyy: 1.3e-3, izz: 1.8e-3}},
     limits: {lower: -110*pi/180, upper: 170*pi/180}}
  - {type: revolute, a: 0, alpha: -pi/2, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 0.34, com: [0, 0, 0],
                inertia: {ixx: 0.3e-3, iyy: 0.4e-3, izz: 0.3e-3}},
     limits: {lower: -100*pi/180, upper: 100*pi/180}}
  - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 0.09, com: [0, 0, 0.032],
                inertia: {ixx: 0.15e-3, iyy: 0.15e-3, izz: 0.04e-3}},
     limits: {lower: -266*pi/180, upper: 266*pi/180}}
