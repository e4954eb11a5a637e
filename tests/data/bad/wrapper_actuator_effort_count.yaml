name: bad
notes: two actuators, one per-actuator limit
urdf: ../urdf/merged_fixed.urdf
actuators: 2
actuator_effort: {j1: [5]}
