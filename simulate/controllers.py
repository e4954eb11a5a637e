"""Numpy reference of the concurrent-actuation failure-compensation controller (section 3).

Notation (ALGORITHMS.md section 3): joint ``i`` has ``m_i`` actuators, ``M = sum m_i`` in all,
numbered joint-major (all actuators of joint 1, then joint 2, ...). With
``e = q - q_d``, ``r = e_dot + lam e``, ``v = qd_d - lam e``, ``vd = qdd_d - lam e_dot`` and the
regressor row ``Y_i = Y(q, qd, v, vd)[i]``, every actuator ``(i, j)``, failed or not, computes

``v_ij = Y_i theta_hat_ij + p_hat_ij - K_ij r_i``                                   (3.10)
``theta_hat_ij' = -Gamma_ij Y_i^T r_i``,  ``p_hat_ij' = -gamma_ij r_i``, ``gamma_ij > 0``  (3.19-20)

from ``theta_hat_ij(0) = theta0 / m_i`` and ``p_hat_ij(0) = 0``.

Discrete time: :meth:`NumpyConcurrentController.step` first computes the command with the
current estimates, then advances the estimates by one forward-Euler step of length ``dt`` using
the same ``Y`` and ``r`` (so the command at tick ``k`` depends on estimates up to tick
``k - 1`` only). Every actuator's estimates are integrated, whether it failed or not.
:meth:`~NumpyConcurrentController.rates` exposes the continuous-time right-hand side.

Options, all off by default: projection of the estimates onto boxes (applied after each
Euler step), sigma-modification (adds ``-sigma Gamma theta_hat`` and ``-sigma gamma p_hat``),
a dead-zone on ``r`` (no adaptation on joint ``i`` while ``|r_i| < delta``) and per-actuator
saturation of the command.

The Lyapunov function and the ideal estimates it is measured against live in
:mod:`simulate.lyapunov`.
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from .lyapunov import ideal_estimates, lyapunov
from .plant import joint_of_actuator

__all__ = ["NumpyConcurrentController", "FixedController", "tracking_errors", "gain_matrix",
           "lyapunov", "ideal_estimates"]


def tracking_errors(lam, q, qd, q_des, qd_des, qdd_des):
    """Errors (3.7): ``(e, e_dot, r, v, vd)``, each ``(n,)``.

    Parameters
    ----------
    lam : float or (n,) array_like
        ``lambda > 0`` (1/s).
    q, qd : (n,) array_like
        Measured positions and velocities.
    q_des, qd_des, qdd_des : (n,) array_like
        Reference and its derivatives.
    """
    e = np.asarray(q, dtype=float) - q_des
    ed = np.asarray(qd, dtype=float) - qd_des
    return e, ed, ed + lam * e, qd_des - lam * e, qdd_des - lam * ed


def _per_actuator(value, M: int, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(M, float(arr))
    if arr.shape != (M,):
        raise ValueError(f"{name} must be a scalar or have {M} entries, got shape {arr.shape}")
    return arr


def gain_matrix(Gamma, M: int, p: int):
    """Normalise an adaptation gain to per-actuator form.

    Parameters
    ----------
    Gamma : float or array_like
        Scalar; ``(p,)`` diagonal or ``(p, p)`` matrix shared by all actuators; ``(M,)``
        per-actuator scalar; ``(M, p)`` per-actuator diagonal; ``(M, p, p)`` per-actuator
        matrix. Where shapes are ambiguous (``M == p``) the shared reading wins.

    Returns
    -------
    (M, p) or (M, p, p) ndarray
        Diagonals, or full symmetric positive definite matrices.
    """
    G = np.asarray(Gamma, dtype=float)
    if G.ndim == 0:
        out = np.full((M, p), float(G))
    elif G.shape == (p,):
        out = np.tile(G, (M, 1))
    elif G.shape == (p, p):
        out = np.tile(G, (M, 1, 1))
    elif G.shape == (M,):
        out = np.repeat(G[:, None], p, axis=1)
    elif G.shape in ((M, p), (M, p, p)):
        out = G.copy()
    else:
        raise ValueError(f"Gamma of shape {G.shape} fits neither p = {p} nor M = {M}")
    if out.ndim == 2:
        if np.any(out <= 0):
            raise ValueError("Gamma must be positive definite (positive diagonal)")
    else:
        if not np.allclose(out, np.swapaxes(out, 1, 2)):
            raise ValueError("Gamma must be symmetric")
        if np.any(np.linalg.eigvalsh(out) <= 0):
            raise ValueError("Gamma must be positive definite")
    return out


class NumpyConcurrentController:
    """Adaptive failure-compensation controller (3.10), (3.19), (3.20), plain numpy.

    Parameters
    ----------
    regressor : callable
        ``Y(q, qd, v, vd) -> (n, p)``.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    theta0 : (p,) array_like
        Initial estimate of the whole parameter vector; actuator ``(i, j)`` starts at
        ``theta0 / m_i``.
    dt : float
        Control period (s), the forward-Euler step of the update laws.
    lam : float or (n,) array_like
        ``lambda`` (1/s).
    K : float or (M,) array_like
        ``K_ij > 0`` (N m s/rad).
    Gamma : float or array_like
        ``Gamma_ij``, see :func:`gain_matrix`.
    gamma : float or (M,) array_like
        ``gamma_ij > 0``.
    theta_bounds : (lo, hi), optional
        Box for every ``theta_hat_ij``; ``lo``/``hi`` scalars, ``(p,)`` or ``(M, p)``.
    p_bounds : (lo, hi), optional
        Box for ``p_hat_ij``; scalars or ``(M,)``.
    sigma : float
        Sigma-modification leakage (1/s per unit gain), 0 disables it.
    deadzone : float
        ``delta``: no adaptation on joint ``i`` while ``|r_i| < delta``; 0 disables it.
    saturation : float or (M,) array_like, optional
        Per-actuator command limit ``|v_ij| <= u_max``.
    """

    def __init__(self, regressor: Callable, actuators: Sequence[int], theta0, dt: float,
                 lam=5.0, K=10.0, Gamma=1.0, gamma=1.0, theta_bounds=None, p_bounds=None,
                 sigma: float = 0.0, deadzone: float = 0.0, saturation=None):
        self.regressor = regressor
        self.actuators = tuple(int(m) for m in actuators)
        self.n = len(self.actuators)
        self.n_act = M = sum(self.actuators)
        self.joint_of = joint_of_actuator(self.actuators)
        self.theta0 = np.asarray(theta0, dtype=float).reshape(-1)
        self.p = p = self.theta0.size
        self.dt = float(dt)
        self.lam = np.broadcast_to(np.asarray(lam, dtype=float), (self.n,)).copy()
        self.K = _per_actuator(K, M, "K")
        self.gamma = _per_actuator(gamma, M, "gamma")
        if np.any(self.lam <= 0) or np.any(self.K <= 0) or np.any(self.gamma <= 0):
            raise ValueError("lam, K and gamma must be positive")
        self.Gamma = gain_matrix(Gamma, M, p)
        self.theta_bounds = None if theta_bounds is None else tuple(
            np.broadcast_to(np.asarray(b, dtype=float), (M, p)) for b in theta_bounds)
        self.p_bounds = None if p_bounds is None else tuple(
            np.broadcast_to(np.asarray(b, dtype=float), (M,)) for b in p_bounds)
        self.sigma = float(sigma)
        self.deadzone = float(deadzone)
        self.saturation = None if saturation is None else _per_actuator(saturation, M,
                                                                        "saturation")
        self.reset()

    # -- state ---------------------------------------------------------------------------------
    def reset(self) -> None:
        """Estimates back to their initial values."""
        m = np.asarray(self.actuators, dtype=float)[self.joint_of]
        self._theta = self.theta0[None, :] / m[:, None]
        self._p = np.zeros(self.n_act)

    @property
    def theta_hat(self) -> np.ndarray:
        """``(M, p)`` copy of the estimates, one row per actuator (joint-major)."""
        return self._theta.copy()

    @property
    def p_hat(self) -> np.ndarray:
        """``(M,)`` copy of the failure-compensation estimates."""
        return self._p.copy()

    # -- evaluation -----------------------------------------------------------------------------
    def _evaluate(self, q, qd, q_des, qd_des, qdd_des):
        e, ed, r, v, vd = tracking_errors(self.lam, q, qd, q_des, qd_des, qdd_des)
        Y = np.asarray(self.regressor(q, qd, v, vd), dtype=float).reshape(self.n, self.p)
        return Y, r

    def _command(self, Y, r):
        Yj = Y[self.joint_of]
        u = np.einsum("mp,mp->m", Yj, self._theta) + self._p - self.K * r[self.joint_of]
        if self.saturation is not None:
            u = np.clip(u, -self.saturation, self.saturation)
        return u

    def _rates(self, Y, r):
        ra = r[self.joint_of].copy()
        if self.deadzone > 0:
            ra[np.abs(ra) < self.deadzone] = 0.0
        Yj = Y[self.joint_of]
        if self.Gamma.ndim == 2:
            th_dot = -self.Gamma * (Yj * ra[:, None])
            if self.sigma:
                th_dot -= self.sigma * self.Gamma * self._theta
        else:
            th_dot = -np.einsum("mpk,mk->mp", self.Gamma, Yj * ra[:, None])
            if self.sigma:
                th_dot -= self.sigma * np.einsum("mpk,mk->mp", self.Gamma, self._theta)
        p_dot = -self.gamma * ra
        if self.sigma:
            p_dot -= self.sigma * self.gamma * self._p
        return th_dot, p_dot

    def command(self, q, qd, q_des, qd_des, qdd_des) -> np.ndarray:
        """Actuator commands ``(M,)`` from the current estimates; the state is not changed."""
        Y, r = self._evaluate(q, qd, q_des, qd_des, qdd_des)
        return self._command(Y, r)

    def rates(self, q, qd, q_des, qd_des, qdd_des):
        """Continuous-time update laws: ``(theta_hat_dot (M, p), p_hat_dot (M,))``."""
        Y, r = self._evaluate(q, qd, q_des, qd_des, qdd_des)
        return self._rates(Y, r)

    def step(self, q, qd, q_des, qd_des, qdd_des) -> np.ndarray:
        """One control tick: command from the current estimates, then one Euler update.

        Returns
        -------
        (M,) ndarray
            Commanded actuator torques, joint-major.
        """
        Y, r = self._evaluate(q, qd, q_des, qd_des, qdd_des)
        u = self._command(Y, r)
        th_dot, p_dot = self._rates(Y, r)
        self._theta = self._theta + self.dt * th_dot
        self._p = self._p + self.dt * p_dot
        if self.theta_bounds is not None:
            self._theta = np.clip(self._theta, *self.theta_bounds)
        if self.p_bounds is not None:
            self._p = np.clip(self._p, *self.p_bounds)
        return u

    def lyapunov(self, r, D, theta_true, failed, stuck) -> float:
        """``V`` (3.16) for the current estimates and a failure pattern.

        Parameters
        ----------
        r : (n,) array_like
            Filtered error at the current state.
        D : (n, n) array_like
            Inertia matrix at the current ``q``.
        theta_true : (p,) array_like
            True parameters.
        failed, stuck : (M,) array_like
            Failure pattern and stuck torques (see :func:`simulate.lyapunov.ideal_estimates`).
        """
        th_star, p_star = ideal_estimates(theta_true, self.actuators, failed, stuck,
                                          self.Gamma, self.gamma)
        return lyapunov(r, D, self._theta, self._p, th_star, p_star, self.Gamma, self.gamma)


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
    lam, K, saturation
        As for :class:`NumpyConcurrentController`.
    """

    def __init__(self, regressor: Callable, actuators: Sequence[int], theta, lam=5.0, K=10.0,
                 saturation=None, **_ignored):
        self.regressor = regressor
        self.actuators = tuple(int(m) for m in actuators)
        self.n = len(self.actuators)
        self.n_act = sum(self.actuators)
        self.joint_of = joint_of_actuator(self.actuators)
        self.theta = np.asarray(theta, dtype=float).reshape(-1)
        self.p = self.theta.size
        self.lam = np.broadcast_to(np.asarray(lam, dtype=float), (self.n,)).copy()
        self.K = _per_actuator(K, self.n_act, "K")
        self.saturation = None if saturation is None else _per_actuator(
            saturation, self.n_act, "saturation")
        m = np.asarray(self.actuators, dtype=float)[self.joint_of]
        self._theta = self.theta[None, :] / m[:, None]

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

    def command(self, q, qd, q_des, qd_des, qdd_des) -> np.ndarray:
        """Actuator commands ``(M,)``."""
        e, ed, r, v, vd = tracking_errors(self.lam, q, qd, q_des, qd_des, qdd_des)
        tau_model = np.asarray(self.regressor(q, qd, v, vd), dtype=float) @ self.theta
        m = np.asarray(self.actuators, dtype=float)[self.joint_of]
        u = tau_model[self.joint_of] / m - self.K * r[self.joint_of]
        if self.saturation is not None:
            u = np.clip(u, -self.saturation, self.saturation)
        return u

    step = command
