name: bad
notes: two actuator counts for one moving joint
urdf: ../urdf/merged_fixed.urdf
actuators: [2, 2]
