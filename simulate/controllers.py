"""Controllers of the simulator: the numpy adaptive controller and the fixed comparison.

The adaptive controller in numpy is :class:`reference.concurrent.NumpyConcurrentController`,
the independent implementation that also serves as the generated controller's test oracle
(docs/algorithms.md §4-6); it is re-exported here. :class:`FixedController` is the
non-adaptive comparison. The Lyapunov function and the ideal estimates it is measured against
live in :mod:`simulate.lyapunov`.
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from derive.description import actuator_table
from reference.concurrent import (NumpyConcurrentController, _per_actuator, gain_matrix,
                                  joint_of_actuator, tracking_errors)

__all__ = ["NumpyConcurrentController", "FixedController", "tracking_errors", "gain_matrix"]


class FixedController:
    """Non-adaptive comparison: ``v_ij = Y_i theta_fixed / m_i - K_ij r_i``.

    Each actuator takes an equal share of a fixed model-based term; there is no ``p_hat``, so a
    stuck actuator's torque is rejected by the feedback ``K r`` alone and leaves an error.

    Parameters
    ----------
    regressor : callable
        ``Y(q, qd, v, vd) -> (n, p)``.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    theta : (p,) array_like
        Fixed estimate (the same initial estimate the adaptive controller starts from).
    lam, K, u_max
        As for :class:`NumpyConcurrentController`.
    """

    def __init__(self, regressor: Callable, actuators: Sequence[int], theta, lam=5.0, K=10.0,
                 u_max=None):
        self.regressor = regressor
        self.actuators = tuple(int(m) for m in actuators)
        self.n = len(self.actuators)
        self.n_act = sum(self.actuators)
        self.joint_of = joint_of_actuator(self.actuators)
        self.theta = np.asarray(theta, dtype=float).reshape(-1)
        self.p = self.theta.size
        self.lam = np.broadcast_to(np.asarray(lam, dtype=float), (self.n,)).copy()
        self.K = _per_actuator(K, self.n_act, "K")
        self.u_max = None if u_max is None else _per_actuator(u_max, self.n_act, "u_max")
        self._m = np.asarray(actuator_table(self.actuators)[1], dtype=float)
        self._theta = self.theta[None, :] / self._m[:, None]

    def reset(self) -> None:
        """Nothing to reset (no state)."""

    @property
    def theta_hat(self) -> np.ndarray:
        """``(M, p)``: the fixed shares ``theta / m_i``."""
        return self._theta.copy()

    @property
    def p_hat(self) -> np.ndarray:
        """``(M,)`` zeros (no failure estimate)."""
        return np.zeros(self.n_act)

    def command(self, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        """Actuator commands ``(M,)``."""
        e, ed, r, v, vd = tracking_errors(self.lam, q, qd, q_ref, qd_ref, qdd_ref)
        tau_model = np.asarray(self.regressor(q, qd, v, vd), dtype=float) @ self.theta
        u = tau_model[self.joint_of] / self._m - self.K * r[self.joint_of]
        if self.u_max is not None:
            u = np.clip(u, -self.u_max, self.u_max)
        return u

    step = command
