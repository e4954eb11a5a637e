name: sys
notes: test system
task: planar
gravity: [0, -9.81, 0]
object:
  inertial: {mass: 2.0, com: [0, 0, 0], inertia: {ixx: 0.0001, iyy: 0.06, izz: 0.06}}
  pose: [0.9, 1.1]
arms:
  - robot: planar3
    base: {xyz: [0, 0, 0]}
    grasp: {xyz: [-0.3, 0, 0], rpy: [0, 0, -0.5]}
  - robot: planar3
    base: {xyz: [1.8, 0, 0]}
    grasp: {xyz: [0.3, 0, 0], rpy: [0, 0, "pi + 0.5"]}
