# URDF wrapper for arm6.urdf: provenance, chain ends, actuators and friction.
name: arm6
notes: >
  Six-joint arm written for this project to exercise the URDF path (not a model of a product).
  Lengths of the order of a 1 m-reach industrial arm; each link's inertia is that of a uniform
  box of the dimensions noted in arm6.urdf, about its centre, in a rotated <inertial> frame.
  Joint 4 turns about the skewed axis (0, 0.6, 0.8); joint 5 uses the URDF default axis. The
  tool0 body (0.2 kg) and a camera (0.15 kg) are attached by fixed joints and merged into
  links 6 and 3. The friction values below are plausible round numbers, not measurements.
urdf: arm6.urdf
base_link: world
tip_link: tool0
gravity: [0, 0, -9.81]
actuators: 2
friction:
  joint1: {rotor_inertia: 0.3, viscous: 2.0, coulomb: 3.0}
  joint2: {rotor_inertia: 0.3, viscous: 2.0, coulomb: 3.0}
  joint3: {viscous: 1.0, coulomb: 1.5}
