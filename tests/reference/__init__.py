"""Independent numeric reference (numpy only) for checking the symbolic derivation.

- :mod:`tests.reference.spatial`: kinematics and dynamics of a description (RNEA, CRBA,
  Christoffel Coriolis matrix, energies, tool Jacobian).
- :mod:`tests.reference.kinematics`: world-frame link poses, tool pose and tool Jacobian.
- :mod:`tests.reference.chain`: numeric view of a description and 6D spatial algebra.
- :mod:`tests.reference.finite_diff`: the finite-difference stencil and its accuracy.
- :mod:`tests.reference.random_robots`: hypothesis strategies for random manipulators and
  random states / parameter vectors.
"""
