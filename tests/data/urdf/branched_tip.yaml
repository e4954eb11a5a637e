name: branched
notes: test wrapper that names the tip of a branched tree
urdf: branched.urdf
tip_link: arm_a
actuators: {ja: 3}
friction:
  ja: {viscous: 0.1, offset_torque: -0.2}
