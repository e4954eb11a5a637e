# dual_planar3_default on MuJoCo (simulate/system/mujoco_plant.py): the two arms and the bar in
# one MuJoCo model, the bar a free body, the grasps weld equalities. Same failures, model error
# (the bar 30 % heavier with its COM moved, MuJoCo's free body) and target as the default.
name: dual_planar3_mujoco
robot: dual_planar3
description: >
  20 s at 1 kHz on MuJoCo. Arm 1 joint 2 sticks at +4 N m from 3 s, arm 2 joint 1 at -6 N m
  from 6 s, arm 2 joint 3 at +1.5 N m from 9 s. Target: max |e| < 1e-3 (m and rad) on every
  object coordinate over the last 2 s. The plant's bar is 30 % heavier than the description's
  (2.6 kg) with its centre of mass 5 cm along and 2 cm across it.
duration: 20.0
control_rate: 1000      # Hz
substeps: 1             # one RK4 step per control period
plant: mujoco
controller:
  max_failures: 3
  cond_max: 1000.0
true_parameters:
  object: {mass_factor: 1.3, com_offset: [0.05, 0.02, 0.0]}   # m, in the bar's frame
initial_estimate: {scale: 1.0}
trajectory:
  type: sines
  offsets: [0.9, 1.1, 0.0]
  amplitudes:  [[0.04, 0.02], [0.03, 0.02], [0.08, 0.04]]
  frequencies: [[0.23, 0.61], [0.31, 0.73], [0.19, 0.53]]   # Hz
initial_error: [0.02, -0.015, 0.03]   # m, m, rad
failures:
  - {arm: 1, joint: 2, time: 3.0, mode: stuck, value: 4.0}     # N m
  - {arm: 2, joint: 1, time: 6.0, mode: stuck, value: -6.0}    # N m
  - {arm: 2, joint: 3, time: 9.0, mode: stuck, value: 1.5}     # N m
metrics:
  threshold: 1.0e-3
  final_window: 2.0
  target: 1.0e-3
comparison: true
