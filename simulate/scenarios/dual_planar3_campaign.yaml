# Campaign scenario of the two planar3 arms holding a bar (robots/dual_planar3.yaml), used by
# `make campaign ROBOT=dual_planar3`: each run replaces `failures` by its pattern's draws.
# Shorter than dual_planar3_default.yaml (6 s instead of 20 s) and started on the reference so
# that 41 runs on the closed-chain plant fit on two cores; failures fall in the first 2 s.
name: dual_planar3_campaign
robot: dual_planar3
description: >
  6 s at 1 kHz on the closed-chain plant, estimates 30 % off, the bar started on its reference.
  Failure times and stuck torques are drawn per run (docs/campaigns.md). Re-converged: max |e|
  < 1e-3 (m and rad) on every object coordinate over the last 2 s.
duration: 6.0
control_rate: 1000      # Hz
substeps: 1             # one RK4 step per control period
plant: closed_chain
controller:
  max_failures: 3
  cond_max: 1000.0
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
