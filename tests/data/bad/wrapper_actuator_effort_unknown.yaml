name: bad
notes: per-actuator limits for a joint the chain does not have
urdf: ../urdf/merged_fixed.urdf
actuators: 2
actuator_effort: {shoulder: [5, 5]}
