name: sys
notes: test system
task: spatial
object:
  inertial: {mass: 3.0, com: [0, 0, 0], inertia: {ixx: 0.02, iyy: 0.0325, izz: 0.0325}}
  pose: [0.5, 0.0, 0.1, 0, 1.5707963267948966, 0]
arms:
  - {robot: puma560, grasp: {xyz: [-0.15, 0, 0]}}
  - {robot: puma560, base: {xyz: [1.0, 0, 0]}, grasp: {xyz: [0.15, 0, 0]}}
