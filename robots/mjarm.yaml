# MJCF wrapper for mjarm.xml: provenance and the chain's tip.
name: mjarm
notes: >
  Four-joint arm (R R R P) with a two-finger gripper, written for this project to exercise the
  MJCF path (not a model of a product). Links are capsules and boxes of density 1000 kg/m^3
  whose inertia MuJoCo computes from the geoms; the elbow housing is a jointless body with an
  explicit <inertial>. Damping, armature, frictionloss and the force ranges are plausible
  round numbers, not measurements. The fingers, coupled by a tendon and a joint equality, are
  off the chain (locked at their reference positions and merged into the hand); the chain
  ends at the site tcp.
mjcf: mjarm.xml
tip_link: tcp
