name: sys
notes: test system
task: spatial
object:
  inertial: {mass: 3.0, com: [0, 0, 0], inertia: {ixx: 0.02, iyy: 0.0325, izz: 0.0325}}
  pose: [0.5, 0.0, 0.3, 0, 0, 0]
arms:
  - {robot: arm6, grasp: {xyz: [-0.15, 0, 0]}}
  - {robot: arm6, base: {xyz: [1.0, 0, 0]}, grasp: {xyz: [0.15, 0, 0]}}
