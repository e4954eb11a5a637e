# Three-link planar arm in a vertical plane (standard DH).
name: planar3
convention: standard
notes: >
  Textbook three-link planar arm made up for this project (no physical robot). Links are
  uniform slender rods of lengths 1.0, 0.8, 0.6 m and masses 3, 2, 1 kg with the centre of mass
  at mid-length, i.e. com = [-a/2, 0, 0] in the distal DH link frame. Inertia about the COM:
  m a^2 / 12 about the two axes normal to the rod (iyy, izz) and m r^2 / 2 about the rod axis
  (ixx) for a rod radius r = 0.02 m. The arm moves in the x-y plane of frame 0, which is
  vertical: gravity is -9.81 m/s^2 along y0. Two actuators drive each joint.
gravity: [0, -9.81, 0]
symbols: {l1: 1.0, l2: 0.8, l3: 0.6}
joints:
  - {type: revolute, a: l1, alpha: 0, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 3.0, com: [-0.5, 0, 0],
                inertia: {ixx: 0.0006, iyy: 0.25, izz: 0.25}}}
  - {type: revolute, a: l2, alpha: 0, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 2.0, com: [-0.4, 0, 0],
                inertia: {ixx: 0.0004, iyy: 0.10666666666666667, izz: 0.10666666666666667}}}
  - {type: revolute, a: l3, alpha: 0, d: 0, theta: 0, actuators: 2,
     inertial: {mass: 1.0, com: [-0.3, 0, 0],
                inertia: {ixx: 0.0002, iyy: 0.03, izz: 0.03}}}
