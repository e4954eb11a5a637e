# Two planar3 arms holding a bar in the vertical plane (a cooperating system).
name: dual_planar3
notes: >
  Made up for this project (no physical set-up). Two planar3 arms (robots/planar3.yaml) with
  their bases 1.8 m apart on the world x axis hold the ends of a 0.6 m bar of 2 kg, a uniform
  rod (inertia m L^2 / 12 = 0.06 kg m^2 across the rod, a thin-rod value along it) whose frame
  is at its centre of mass. Each tool grips the bar at 0.5 rad to the bar axis, and the IK
  seeds pick the branch with both elbows pointing outwards. Geometry chosen by a search over base
  distance, height, bar length and grip angle for the smallest worst cond(E_k^T E_k) over all
  42 failure patterns: about 2.8e2 while the bar stays within 0.1 m and 0.2 rad of the nominal
  pose (docs/cooperative.md). Gravity -9.81 m/s^2 along world y, which is vertical.
task: planar
gravity: [0, -9.81, 0]
object:
  inertial: {mass: 2.0, com: [0, 0, 0], inertia: {ixx: 0.0001, iyy: 0.06, izz: 0.06}}
  pose: [0.9, 1.1, 0.0]
arms:
  - robot: planar3
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    grasp: {xyz: [-0.3, 0, 0], rpy: [0, 0, -0.5]}
    q0: [2.12, -1.39, -1.23]
  - robot: planar3
    base: {xyz: [1.8, 0, 0], rpy: [0, 0, 0]}
    grasp: {xyz: [0.3, 0, 0], rpy: [0, 0, "pi + 0.5"]}
    q0: [1.02, 1.39, 1.23]
