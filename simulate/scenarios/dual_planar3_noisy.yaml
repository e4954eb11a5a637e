# Noisy variant of the default scenario of the two planar3 arms holding a bar
# (robots/dual_planar3.yaml).
# Three actuators fail on both arms at different times, stuck at torques the controller is not
# told; the bar is heavier than described with its centre of mass off its frame, the controller
# starts from the description's values and the bar starts off its reference.
name: dual_planar3_noisy
robot: dual_planar3
description: >
  The default scenario with measurement noise on x_c, its rate and q, and encoder
  quantisation of q.
  20 s at 1 kHz on the closed-chain plant (each arm's joint-space dynamics, the bar's
  Newton-Euler equations, grasp constraints). Arm 1 joint 2 sticks at +4 N m from 3 s, arm 2
  joint 1 at -6 N m from 6 s, arm 2 joint 3 at +1.5 N m from 9 s. Target: max |e| < 1e-3
  (m and rad) on every object coordinate over the last 2 s.
duration: 20.0
control_rate: 1000      # Hz
substeps: 1             # one RK4 step per control period
plant: closed_chain
controller:
  # Gains left out are computed from the system (docs/cooperative.md, "Default gains").
  max_failures: 3
  cond_max: 1000.0
true_parameters:
  scale: 1.0
  object: {mass_factor: 1.3, com_offset: [0.05, 0.02, 0.0]}   # m, in the bar's frame
initial_estimate: {scale: 1.0}        # theta0 = the description's values
trajectory:
  type: sines
  offsets: [0.9, 1.1, 0.0]            # m, m, rad: the nominal pose of the bar
  amplitudes:  [[0.04, 0.02], [0.03, 0.02], [0.08, 0.04]]
  frequencies: [[0.23, 0.61], [0.31, 0.73], [0.19, 0.53]]   # Hz
initial_error: [0.02, -0.015, 0.03]   # m, m, rad
failures:
  - {arm: 1, joint: 2, time: 3.0, mode: stuck, value: 4.0}     # N m
  - {arm: 2, joint: 1, time: 6.0, mode: stuck, value: -6.0}    # N m
  - {arm: 2, joint: 3, time: 9.0, mode: stuck, value: 1.5}     # N m
metrics:
  threshold: 1.0e-3     # m and rad, re-convergence
  final_window: 2.0     # s
  target: 1.0e-3
comparison: true
noise:                  # what the controller reads (docs/cooperative.md, "Bounded estimates
                        # under noise"): x_c + n_q, its rate + n_qd, q + n_q rounded
  q: 1.0e-5             # m and rad, standard deviation on x_c and q
  qd: 1.0e-3            # m/s and rad/s, on the rate of x_c
  quantum: 6.0e-6       # rad, a 2^20-count encoder on q
  seed: 1
