"""Independent numeric reference (numpy only) for checking the symbolic derivation.

- :mod:`reference.spatial`: kinematics and dynamics of a description (RNEA, CRBA,
  Christoffel Coriolis matrix, energies, tool Jacobian).
- :mod:`reference.kinematics`: world-frame link poses, tool pose and tool Jacobian.
- :mod:`reference.chain`: numeric view of a description and 6D spatial algebra.
- :mod:`reference.finite_diff`: the finite-difference stencil and its accuracy.
"""
