# Noisy variant of the campaign scenario of dual_planar3 (dual_planar3_campaign.yaml):
# `python -m simulate campaign dual_planar3 --scenario <this file>`.
# As there, each run replaces `failures` by its pattern's draws.
# Started on the reference; failures fall in [1.2, 3.6] s (0.1-0.3 of the duration). 12 s: the
# slowest patterns (both shoulders stuck) need about 5.5 s after their last failure, so every
# run is back within the target before the final 2 s window (docs/campaigns.md). The task-space
# plant, evaluated by the generated package, costs about 0.3 s per simulated second against
# about 5 s for the closed chain (the plant of `make sim`, dual_planar3_default.yaml).
name: dual_planar3_campaign_noisy
robot: dual_planar3
description: >
  The campaign scenario with measurement noise on x_c, its rate and q, and encoder
  quantisation of q.
  12 s at 1 kHz on the task-space plant, estimates 30 % off, the bar started on its reference,
  the generated controller. Failure times and stuck torques are drawn per run
  (docs/campaigns.md). Re-converged: max |e| < 1e-3 (m and rad) on every object coordinate over
  the last 2 s.
duration: 12.0
control_rate: 1000      # Hz
substeps: 1             # one RK4 step per control period
plant: task_space
implementation: generated
controller:
  max_failures: 3
  cond_max: 1000.0
  # as dual_planar3_campaign.yaml: no protective saturation, no default velocity limit
  u_max: null
  e_limit: null
true_parameters: {scale: 1.0}
initial_estimate: {scale: 0.7}        # theta0 = 0.7 theta_true
trajectory:
  type: sines
  offsets: [0.9, 1.1, 0.0]            # m, m, rad: the nominal pose of the bar
  amplitudes:  [[0.04, 0.02], [0.03, 0.02], [0.08, 0.04]]
  frequencies: [[0.23, 0.61], [0.31, 0.73], [0.19, 0.53]]   # Hz
metrics:
  threshold: 1.0e-3     # m and rad, re-convergence
  final_window: 2.0     # s
  target: 1.0e-3
comparison: false
noise:                  # what the controller reads (docs/cooperative.md, "Bounded estimates
                        # under noise"): x_c + n_q, its rate + n_qd, q + n_q rounded
  q: 1.0e-5             # m and rad, standard deviation on x_c and q
  qd: 1.0e-3            # m/s and rad/s, on the rate of x_c
  quantum: 6.0e-6       # rad, a 2^20-count encoder on q
  seed: 1
