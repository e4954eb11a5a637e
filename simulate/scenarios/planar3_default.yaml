# Default scenario for the 3-link planar arm (vertical plane, two actuators per joint).
# Two stuck-actuator failures on different joints; the plant carries a payload the description
# does not have, and the controller starts from the description's values.
name: planar3_default
robot: planar3
description: >
  15 s at 1 kHz. Joint 1 actuator 1 sticks at +20 N m from 2 s, joint 3 actuator 2 sticks at
  -5 N m from 4.5 s. The plant's last link carries a 0.15 kg payload off its axes (15 % of the
  link's mass) that the description and the controller's start do not know. Target: max |e|
  < 1e-3 rad on every joint over the last 2 s.
duration: 15.0
control_rate: 1000      # Hz
substeps: 4             # RK4 steps per control period (4 kHz plant)
controller: {}          # every gain and option from the robot's default rule at this rate
                        # (simulate.gains.robot_defaults, docs/controller_defaults.md); a key
                        # given here overrides it, e.g. lam: 60.0 or sigma: 0.0
true_parameters:                      # the description's parameters plus a payload on link 3:
  scale: 1.0
  payload: {mass: 0.15, com: [0.05, 0.04, 0.02], inertia: [1.0e-4, 1.5e-4, 1.5e-4]}
                                      # kg, m in link 3's frame (at the tip), kg m^2 about it
initial_estimate: {scale: 1.0}        # theta0 = the description's values (no payload)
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
