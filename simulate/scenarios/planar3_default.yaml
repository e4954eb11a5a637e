# Default scenario for the 3-link planar arm (vertical plane, two actuators per joint).
# Two stuck-actuator failures on different joints; the controller starts 30 % off the truth.
name: planar3_default
robot: planar3
description: >
  15 s at 1 kHz. Joint 1 actuator 1 sticks at +20 N m from 2 s, joint 3 actuator 2 sticks at
  -5 N m from 4.5 s. Target: max |e| < 1e-3 rad on every joint over the last 2 s.
duration: 15.0
control_rate: 1000      # Hz
substeps: 4             # RK4 steps per control period (4 kHz plant)
controller:
  # Per actuator, joint-major [J1A1, J1A2, J2A1, J2A2, J3A1, J3A2], from
  # simulate.gains.suggest_gains with kappa = 300 1/s, beta = 1e5 1/s^2, beta_p = 1e5 1/s^2
  # along this reference: K, Gamma and gamma scale with each joint's effective inertia
  # (1.55, 0.157, 0.036 kg m^2), so that at 1 kHz the sampled loop stays damped
  # (dt * max eig(D^-1 sum_j K_ij) = 0.7) and every joint adapts equally fast.
  lam: 60.0                                    # 1/s
  K: [233, 233, 23.6, 23.6, 5.37, 5.37]        # N m s/rad
  Gamma: [3.61, 3.61, 0.712, 0.712, 0.417, 0.417]
  gamma: [77500, 77500, 7860, 7860, 1790, 1790]
true_parameters: {scale: 1.0}         # the plant uses the nominal parameters
initial_estimate: {scale: 0.7}        # theta0 = 0.7 theta_true
trajectory:
  type: sines
  offsets: [0.4, 0.6, -0.4]           # rad
  amplitudes:  [[0.5, 0.2, 0.1], [0.4, 0.2, 0.1], [0.5, 0.2, 0.1]]   # rad
  frequencies: [[0.21, 0.53, 1.1], [0.29, 0.67, 1.3], [0.37, 0.79, 1.7]]  # Hz
failures:
  - {joint: 1, actuator: 1, time: 2.0, mode: stuck, value: 20.0}    # N m
  - {joint: 3, actuator: 2, time: 4.5, mode: stuck, value: -5.0}    # N m
metrics:
  threshold: 1.0e-3     # rad, re-convergence
  final_window: 2.0     # s
  target: 1.0e-3        # rad
comparison: true
