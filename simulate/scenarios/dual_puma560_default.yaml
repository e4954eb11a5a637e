# Default scenario of the two PUMA 560 arms holding a box (robots/dual_puma560.yaml).
# Two actuators fail, one on each arm, stuck at torques the controller is not told; the box is
# heavier than described with its centre of mass off its frame, and the controller starts from
# the description's values.
name: dual_puma560_default
robot: dual_puma560
description: >
  8 s at 1 kHz on the closed-chain plant, max_failures = 2 (79 patterns). Arm 1 joint 2 sticks
  at +10 N m from 2 s, arm 2 joint 5 at -1 N m from 4 s. The box starts off its reference,
  the estimates at the description (the plant's box 30 % heavier, its COM 4 cm off its frame).
  Target: max |e| < 1e-3 (m and rad) over the last 2 s.
duration: 8.0
control_rate: 1000
substeps: 1
plant: closed_chain
controller:
  max_failures: 2
  cond_max: 1000.0
true_parameters:
  scale: 1.0
  object: {mass_factor: 1.3, com_offset: [0.03, 0.02, -0.02]}   # 3.9 kg; m, box frame
initial_estimate: {scale: 1.0}        # theta0 = the description's values
trajectory:
  type: sines
  offsets: [0.59, -0.3, -0.28, 0.0, 0.0, 0.0]        # m, rad: the nominal pose of the box
  amplitudes:  [[0.02, 0.01], [0.02, 0.01], [0.02, 0.01], [0.04, 0.02], [0.04, 0.02], [0.04, 0.02]]
  frequencies: [[0.23, 0.61], [0.31, 0.73], [0.19, 0.53], [0.27, 0.67], [0.21, 0.59], [0.33, 0.71]]
initial_error: [0.01, -0.01, 0.01, 0.02, -0.02, 0.02]
failures:
  - {arm: 1, joint: 2, time: 2.0, mode: stuck, value: 10.0}
  - {arm: 2, joint: 5, time: 4.0, mode: stuck, value: -1.0}
metrics: {threshold: 1.0e-3, final_window: 2.0, target: 1.0e-3}
comparison: true
