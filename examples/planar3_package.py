"""The generated planar3 package from Python: dynamics, regressor, the concurrent controller.

The README's "Using the results", as a script. Run from the project root after
``make gen ROBOT=planar3`` (the package ``generated/planar3/`` is committed):

    .venv/bin/python examples/planar3_package.py
"""

import numpy as np

from generated import planar3 as robot

q, qd, qdd = np.zeros(3), np.ones(3), np.zeros(3)
tau = robot.inverse_dynamics(q, qd, qdd)          # theta defaults to robot.THETA
D = robot.inertia(q)                              # (3, 3)
Y = robot.regressor(q, qd, qd, qdd)               # (3, 30); Y @ robot.THETA == tau
assert np.allclose(Y @ robot.THETA, tau)
Q = np.random.default_rng(0).uniform(-1, 1, (1000, 3))
taus = robot.inverse_dynamics(Q, Q, Q)            # batched: (1000, 3)

ctrl = robot.ConcurrentController(theta0=0.7 * robot.THETA, dt=1e-3)  # gains from the model
defaults = robot.ConcurrentController.default_gains(dt=1e-3)   # docs/controller_defaults.md
q_ref, qd_ref, qdd_ref = np.full(3, 0.1), np.zeros(3), np.zeros(3)
u = ctrl.step(q, qd, q_ref, qd_ref, qdd_ref)      # (6,) commands, joint-major
u_rhs, dtheta, dp = ctrl.rhs(q, qd, q_ref, qd_ref, qdd_ref)   # continuous-time, no state change

print(f"tau = {np.array2string(tau, precision=4)} N m; D is {D.shape}, Y is {Y.shape}, "
      f"batched tau {taus.shape}")
print(f"controller: lam = {np.array2string(ctrl.lam, precision=3)} 1/s, u_max = "
      f"{np.array2string(np.asarray(defaults['u_max']), precision=1)} N m")
print(f"u = {np.array2string(u, precision=3)} N m; theta_hat {ctrl.theta_hat.shape}, "
      f"p_hat {ctrl.p_hat.shape}")
