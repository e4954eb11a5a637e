# Two PUMA 560 arms holding a box (a spatial cooperating system).
name: dual_puma560
notes: >
  Two PUMA 560 arms (robots/puma560.yaml: Armstrong, Khatib, Burdick 1986 via P. Corke's
  Robotics Toolbox) facing each other, bases 1.18 m apart on the world x axis; the world origin
  is at the shoulder of arm 1 (frame 0 of its DH table), z up. They hold a 3 kg box of
  0.3 x 0.2 x 0.2 m (uniform: inertia m (b^2 + c^2) / 12 about its centre, the object frame) at
  two points 0.15 m either side of the centre and 0.05 m above it, each tool axis tilted 0.43
  rad downwards from the box's x axis so that the two wrist-roll axes are not collinear (with
  collinear axes, the two wrist-roll joints alone turn the box and the pattern losing both is
  singular). Made up for this project; the placement was chosen by a search over base distance,
  box position, tilt and IK branches (within the toolbox's joint limits) for the smallest worst
  cond(E_k^T E_k) over every pattern of at most 2 failures: about 1.2e2 while the box stays
  within 0.05 m and 0.1 rad of the nominal pose (docs/cooperative.md).
task: spatial
gravity: [0, 0, -9.81]
object:
  inertial: {mass: 3.0, com: [0, 0, 0], inertia: {ixx: 0.02, iyy: 0.0325, izz: 0.0325}}
  pose: [0.59, -0.3, -0.28, 0, 0, 0]
arms:
  - robot: puma560
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    grasp: {xyz: [-0.15, 0, 0.05], rpy: [0, "pi/2 + 0.43", 0]}
    q0: [2.26, 2.69, 0.22, -0.99, -1.0, -2.93]
  - robot: puma560
    base: {xyz: [1.18, 0, 0], rpy: [0, 0, pi]}
    grasp: {xyz: [0.15, 0, 0.05], rpy: [0, "-pi/2 - 0.43", 0]}
    q0: [0.88, 0.45, -3.27, 1.04, 0.95, -3.45]
max_failures: 2
