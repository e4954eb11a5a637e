# Default scenario for mjarm (robots/mjarm.xml, four joints R R R P, two motors on each shoulder
# joint), MuJoCo as the plant. The plant differs from the controller's model where MuJoCo
# differs from it: frictionloss is MuJoCo's constraint (not fc sign(qd)), and MuJoCo enforces
# the joint ranges and actuatorfrcrange; `--plant auto` (make sim ... PLANT=auto) runs the
# generated model as the plant instead.
name: mjarm_default
robot: mjarm
description: >
  10 s at 1 kHz on MuJoCo. Shoulder-yaw motor 1 sticks at +10 N m from 2 s, shoulder-pitch
  motor 2 at +6 N m from 4 s. The controller starts from the description's values. Target:
  max |e| < 1e-3 rad (m for the slide) on every joint over the last 2 s.
plant: mujoco
duration: 10.0
control_rate: 1000      # Hz
substeps: 4             # RK4 steps per control period (4 kHz plant)
controller: {}          # every gain and option from the robot's default rule at this rate
initial_estimate: {scale: 1.0}
trajectory:
  type: sines
  offsets: [0.3, 0.6, -0.7, 0.0]      # rad, rad, rad, m (MuJoCo's qpos)
  amplitudes:  [[0.4, 0.1], [0.3, 0.1], [0.4, 0.1], [0.02, 0.01]]
  frequencies: [[0.23, 0.61], [0.31, 0.73], [0.37, 0.89], [0.29, 0.67]]  # Hz
failures:
  - {joint: 1, actuator: 1, time: 2.0, mode: stuck, value: 10.0}    # N m
  - {joint: 2, actuator: 2, time: 4.0, mode: stuck, value: 6.0}     # N m
metrics:
  threshold: 1.0e-3
  final_window: 2.0
  target: 1.0e-3
comparison: true
