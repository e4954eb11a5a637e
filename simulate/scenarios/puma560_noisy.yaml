# Noisy variant of the default PUMA 560 scenario (two actuators per joint).
# Three failures on different joints; the plant carries a payload the description does not
# have, and the controller starts from the description's values.
name: puma560_noisy
robot: puma560
description: >
  The default scenario with measurement noise on q and q_dot and encoder quantisation.
  15 s at 1 kHz. Shoulder (joint 2) actuator 1 sticks at +20 N m from 2 s, elbow (joint 3)
  actuator 2 sticks at -5 N m from 4 s, wrist joint 5 actuator 1 locks in place at 6 s.
duration: 15.0
control_rate: 1000      # Hz
substeps: 4             # RK4 steps per control period
controller: {}          # every gain and option from the robot's default rule at this rate
                        # (simulate.gains.robot_defaults, docs/controller_defaults.md); a key
                        # given here overrides it, e.g. lam: 60.0 or sigma: 0.0
true_parameters:                      # as puma560_default.yaml: a payload on the flange axis
  scale: 1.0
  payload: {mass: 0.1, com: [0.0, 0.0, 0.06]}
initial_estimate: {scale: 1.0}        # theta0 = the description's values (no payload)
trajectory:
  type: sines
  offsets: [0.0, -0.6, 0.4, 0.0, 1.0, 0.0]       # rad; q5 stays away from the wrist singularity
  amplitudes: [[0.5, 0.2, 0.1], [0.5, 0.2, 0.1], [0.5, 0.2, 0.1],
               [0.3, 0.15, 0.05], [0.3, 0.15, 0.05], [0.3, 0.15, 0.05]]          # rad
  frequencies: [[0.21, 0.53, 1.1], [0.29, 0.67, 1.3], [0.37, 0.79, 1.7],
                [0.23, 0.59, 1.19], [0.31, 0.71, 1.43], [0.41, 0.83, 1.61]]      # Hz
failures:
  - {joint: 2, actuator: 1, time: 2.0, mode: stuck, value: 20.0}    # N m
  - {joint: 3, actuator: 2, time: 4.0, mode: stuck, value: -5.0}    # N m
  - {joint: 5, actuator: 1, time: 6.0, mode: lock}
metrics:
  threshold: 1.0e-3     # rad
  final_window: 2.0     # s
  target: 1.0e-3        # rad
comparison: true
noise:                  # what an encoder and a velocity estimate give the controller
  q: 1.0e-5             # rad, standard deviation
  qd: 1.0e-3            # rad/s
  quantum: 6.0e-6       # rad, a 2^20-count encoder
  seed: 1
