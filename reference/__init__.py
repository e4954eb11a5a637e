"""Independent numeric reference (numpy only) for checking the symbolic derivation.

- :mod:`reference.spatial`: kinematics and dynamics of a description (RNEA, CRBA,
  Christoffel Coriolis matrix, energies, tool Jacobian).
- :mod:`reference.kinematics`: world-frame link poses, tool pose and tool Jacobian.
- :mod:`reference.chain`: numeric view of a description and 6D spatial algebra.
- :mod:`reference.finite_diff`: the finite-difference stencil and its accuracy.
- :mod:`reference.concurrent`: the numpy oracle of the concurrent-actuation controller.
- :mod:`reference.cooperative`: the task-space model and closed-chain dynamics of a
  cooperating system (its inverse kinematics runs :mod:`runtime.kinematics`).
- :mod:`reference.cooperative_controller`: the numpy oracle of the cooperative controller;
  its keywords are resolved by :mod:`runtime.cooperative_options` (patterns, default gains,
  robustness options), the control law's arithmetic is its own.
- :mod:`reference.cooperative_fast`, :mod:`reference.fast_chain`: faster evaluations of the
  cooperative model for the simulation.
"""
