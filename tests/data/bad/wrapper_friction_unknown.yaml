name: bad
notes: friction for a joint that is not in the chain
urdf: ../urdf/merged_fixed.urdf
friction:
  mount: {viscous: 1.0}
