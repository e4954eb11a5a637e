# planar3_default with a time-varying failure (the general failure model) and the controller's
# failure basis matched to it: docs/algorithms.md 4.7, docs/controller_defaults.md.
name: planar3_sine
robot: planar3
description: >
  15 s at 1 kHz. Joint 1 actuator 1 sticks at +20 N m from 2 s; joint 3 actuator 2 sticks at
  -5 N m plus 5 sin(6 t) N m from 4.5 s. The controller estimates, per actuator, a constant
  and a sine and cosine at 6 rad/s. Plant payload and start as in planar3_default. Without
  failure_basis (the constant alone) joint 3 ends at 1.6e-3 rad; with it at 1.3e-4 rad.
  Target: max |e| < 1e-3 rad on every joint over the last 2 s.
duration: 15.0
control_rate: 1000      # Hz
substeps: 4             # RK4 steps per control period
controller:             # the robot's default rule, plus the basis
  failure_basis: {constant: true, frequencies: [6.0]}   # rad/s
true_parameters:
  scale: 1.0
  payload: {mass: 0.15, com: [0.05, 0.04, 0.02], inertia: [1.0e-4, 1.5e-4, 1.5e-4]}
initial_estimate: {scale: 1.0}
trajectory:
  type: sines
  offsets: [0.4, 0.6, -0.4]           # rad
  amplitudes:  [[0.5, 0.2, 0.1], [0.4, 0.2, 0.1], [0.5, 0.2, 0.1]]   # rad
  frequencies: [[0.21, 0.53, 1.1], [0.29, 0.67, 1.3], [0.37, 0.79, 1.7]]  # Hz
failures:
  - {joint: 1, actuator: 1, time: 2.0, mode: stuck, value: 20.0}    # N m
  - {joint: 3, actuator: 2, time: 4.5, mode: stuck, value: -5.0,    # N m, plus
     profile: {frequencies: [6.0], sin: [5.0], cos: [0.0]}}         # 5 sin(6 t) N m
metrics:
  threshold: 1.0e-3     # rad, re-convergence
  final_window: 2.0     # s
  target: 1.0e-3        # rad
comparison: false
