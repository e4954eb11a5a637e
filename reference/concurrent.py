"""Independent numpy implementation of the concurrent-actuation controller (docs/algorithms.md).

This is the test oracle of the generated controller (whose law is defined once, in
:mod:`derive.arm.law`) and the simulator's "numpy" controller. It shares no code with the
symbolic path: plain numpy on any regressor callable ``Y(q, qd, v, vd) -> (n, np)``.

Joint ``i`` has ``m_i`` actuators, ``M = sum m_i`` in all, numbered joint-major. With the errors
of :func:`tracking_errors` and ``Y_i`` the ``i``-th row of ``Y(q, qd, v, vd)``, every actuator
``(i, j)``, failed or not, computes

``u_ij = sat(Y_i theta_hat_ij + p_hat_ij^T f(t) - K_ij r_i)``
(with the velocity-limited error on, ``e`` bent towards ``e_limit`` in ``r``, ``v`` and
``vd``)

``theta_hat_ij' = -Gamma_ij (Y_i^T rho_i + sigma theta_hat_ij) - leak (theta_hat_ij - theta_hat_ij(0))``
``p_hat_ij' = -gamma_ij (f(t) rho_i + sigma p_hat_ij) - leak p_hat_ij``

where ``f(t)`` is the failure basis (``failure_basis``: the constant ``1`` and/or ``sin, cos``
pairs at given frequencies, docs/algorithms.md 4.7) at the controller's clock ``t``, which
starts at ``t0`` (:meth:`~NumpyConcurrentController.reset`) and advances by ``dt`` per step;
``p_hat_ij`` has one entry per basis function (the constant basis alone: one, the model
(3.5)),

with ``rho_i = 0`` while ``|r_i| <= deadzone`` and ``rho_i = r_i`` otherwise (in the
``theta_hat`` rate saturated at ``+-adapt_limit_i`` and in the ``p_hat`` rate at
``+-lam_i e_limit_i`` when those options are on), from
``theta_hat_ij(0) = theta0 / m_i`` and ``p_hat_ij(0) = 0``. With the delayed velocity error
on (``vd_delay = 1``), the regressor's ``vd`` uses the velocity error ``e_dot`` of the last
:meth:`~NumpyConcurrentController.step` (0 before the first) instead of the current one
(docs/controller_defaults.md); a weight between 0 and 1 mixes the two. :meth:`~NumpyConcurrentController.step`
returns the command at the current estimates, then advances them by one forward-Euler step
of length ``h_ij`` and clips them to the projection boxes, with ``h_ij = dt`` unless

- the step-ratio limit is on: ``h_ij = dt min(1, s_max / s_ij)``,
  ``s_ij = dt (Y_i Gamma_ij Y_i^T + gamma_ij |f(t)|^2) / K_ij`` (docs/controller_defaults.md);
- the actuator is saturated outward: ``h_ij = 0`` while the unsaturated command is
  ``>= u_max`` with ``r_i < 0`` or ``<= -u_max`` with ``r_i > 0`` (anti-windup);

 :meth:`~NumpyConcurrentController.rhs` gives
the continuous-time right-hand side without changing them.
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from derive.description import actuator_table
from runtime.failure_basis import coefficient_box, parse_failure_basis

__all__ = ["NumpyConcurrentController", "tracking_errors", "gain_matrix", "joint_of_actuator"]


def joint_of_actuator(actuators: Sequence[int]) -> np.ndarray:
    """Joint index (0-based) of every actuator, joint-major: ``(sum m_i,)`` int array.

    The array form of the one actuator table, :func:`derive.description.actuator_table`
    (bookkeeping of the description, not part of the law this module checks).
    """
    return np.asarray(actuator_table(tuple(int(m) for m in actuators))[0], dtype=int)


def tracking_errors(lam, q, qd, q_ref, qd_ref, qdd_ref):
    """Errors: ``(e, e_dot, r, v, vd)``, each ``(n,)``.

    ``e = q - q_ref``, ``r = e_dot + lam e``, ``v = qd_ref - lam e``, ``vd = qdd_ref - lam e_dot``.

    Parameters
    ----------
    lam : float or (n,) array_like
        ``lambda > 0`` (1/s).
    q, qd : (n,) array_like
        Measured positions and velocities.
    q_ref, qd_ref, qdd_ref : (n,) array_like
        Reference and its derivatives.
    """
    e = np.asarray(q, dtype=float) - q_ref
    ed = np.asarray(qd, dtype=float) - qd_ref
    return e, ed, ed + lam * e, qd_ref - lam * e, qdd_ref - lam * ed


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
    """Adaptive failure-compensation controller, plain numpy.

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
        Box for ``p_hat_ij``; scalars or ``(M,)`` (the constant coefficient's box, each
        ``sin``/``cos`` coefficient within ``+-(hi - lo) / 2``) or ``(M, nb)``; independent
        of ``theta_bounds``.
    sigma : float
        Sigma-modification leakage (1/s per unit gain), 0 disables it.
    leak : float
        Leak rate (1/s, not scaled by the gains) of every ``theta_hat_ij`` towards its initial
        share ``theta0 / m_i`` and of ``p_hat_ij`` towards 0; 0 disables it.
    deadzone : float
        No adaptation on joint ``i`` while ``|r_i| <= deadzone``; 0 disables it.
    u_max : float or (M,) array_like, optional
        Per-actuator command limit ``|u_ij| <= u_max``, with anti-windup.
    step_limit : float, optional
        ``s_max > 0``, the cap of the step ratio of the sampled update; ``None`` disables it.
    e_limit : float or (n,) array_like, optional
        Velocity-limited error (docs/algorithms.md (5.5)): in ``r``, ``v`` and ``vd`` ``e``
        is replaced by ``e`` while ``|e_i| <= e_limit_i / 2`` and by ``sign(e) c - c^2 / (4 e)``
        (``c = e_limit_i``, rad or m) beyond, and ``vd``'s ``e_dot`` term is scaled by that
        function's slope, so that ``r = 0`` asks for ``|e_dot| < lam e_limit``; ``None``
        (default) disables it.
    adapt_limit : float or (n,) array_like, optional
        Adaptation limit: ``theta_hat`` learns from ``rho_i`` saturated at ``+-adapt_limit_i``
        (rad/s or m/s); ``None`` (default) disables it. (``p_hat`` learns from ``rho_i``
        saturated at ``+-lam_i e_limit_i`` while the velocity-limited error is on.)
    vd_delay : float
        Weight ``w >= 0`` of the last step's velocity error in
        ``vd = qdd_ref - lam ((1 - w) e_dot + w e_dot_last)``; 0 or ``None`` (the default
        0) disables it.
    failure_basis : None, "constant" or dict
        ``{"constant": bool, "frequencies": [rad/s, ...]}``: the basis ``f(t) = (1, sin w_1 t,
        cos w_1 t, ...)`` of the general failure model; default the constant alone.
    t0 : float
        The clock (s) at the first step.
    """

    def __init__(self, regressor: Callable, actuators: Sequence[int], theta0, dt: float,
                 lam=5.0, K=10.0, Gamma=1.0, gamma=1.0, theta_bounds=None, p_bounds=None,
                 sigma: float = 0.0, deadzone: float = 0.0, u_max=None, step_limit=None,
                 vd_delay: float = 0.0, leak: float = 0.0, e_limit=None, adapt_limit=None,
                 failure_basis=None, t0: float = 0.0):
        self.regressor = regressor
        self.actuators = tuple(int(m) for m in actuators)
        self.n = len(self.actuators)
        self.joint_of = joint_of_actuator(self.actuators)
        self.n_act = M = self.joint_of.size
        self.theta0 = np.asarray(theta0, dtype=float).reshape(-1)
        self.p = p = self.theta0.size
        if not dt > 0:
            raise ValueError(f"dt must be positive, got {dt}")
        self.dt = float(dt)
        self.lam = np.broadcast_to(np.asarray(lam, dtype=float), (self.n,)).copy()
        self.K = _per_actuator(K, M, "K")
        self.gamma = _per_actuator(gamma, M, "gamma")
        if np.any(self.lam <= 0) or np.any(self.K <= 0) or np.any(self.gamma <= 0):
            raise ValueError("lam, K and gamma must be positive")
        self.Gamma = gain_matrix(Gamma, M, p)
        self.theta_bounds = None if theta_bounds is None else tuple(
            np.broadcast_to(np.asarray(b, dtype=float), (M, p)) for b in theta_bounds)
        self.failure_basis = parse_failure_basis(failure_basis)
        self.nb = self.failure_basis.size
        self.omega = np.asarray(self.failure_basis.frequencies, dtype=float)
        self.p_bounds = None if p_bounds is None else coefficient_box(
            p_bounds[0], p_bounds[1], M, self.failure_basis)
        if sigma < 0 or deadzone < 0:
            raise ValueError("sigma and deadzone must be non-negative")
        self.sigma = float(sigma)
        leak = 0.0 if leak is None else leak
        if not leak >= 0:
            raise ValueError(f"leak must be non-negative, got {leak}")
        self.leak = float(leak)
        self.deadzone = float(deadzone)
        self.u_max = None if u_max is None else _per_actuator(u_max, M, "u_max")
        if step_limit is not None and not step_limit > 0:
            raise ValueError(f"step_limit must be positive (None: off), got {step_limit}")
        self.step_limit = None if step_limit is None else float(step_limit)
        vd_delay = 0.0 if vd_delay is None else vd_delay
        if not vd_delay >= 0:
            raise ValueError(f"vd_delay must be non-negative, got {vd_delay}")
        self.vd_delay = float(vd_delay)
        self.e_limit = None if e_limit is None else np.broadcast_to(
            np.asarray(e_limit, dtype=float), (self.n,)).copy()
        if self.e_limit is not None and np.any(~(self.e_limit > 0)):
            raise ValueError("e_limit must be positive (None: off)")
        self.adapt_limit = None if adapt_limit is None else np.broadcast_to(
            np.asarray(adapt_limit, dtype=float), (self.n,)).copy()
        if self.adapt_limit is not None and np.any(~(self.adapt_limit > 0)):
            raise ValueError("adapt_limit must be positive (None: off)")
        self.reset(t0)

    # -- state ---------------------------------------------------------------------------------
    def reset(self, t0: float = 0.0) -> None:
        """Estimates back to their initial values, the clock to ``t0`` (s)."""
        m = np.asarray(actuator_table(self.actuators)[1], dtype=float)
        self._theta = self.theta0[None, :] / m[:, None]
        self._theta_init = self._theta.copy()
        self._p = np.zeros((self.n_act, self.nb))
        self._ed_last = np.zeros(self.n)
        self.t = float(t0)

    def basis(self, t=None) -> np.ndarray:
        """``f(t)`` ``(nb,)``: ``1`` (when in the basis), then ``sin w t, cos w t`` per
        frequency; ``t`` defaults to the clock (s)."""
        t = self.t if t is None else float(t)
        f = [1.0] if self.failure_basis.constant else []
        for w in self.omega:
            f += [np.sin(w * t), np.cos(w * t)]
        return np.asarray(f, dtype=float)

    @property
    def theta_hat(self) -> np.ndarray:
        """``(M, p)`` copy of the estimates, one row per actuator (joint-major)."""
        return self._theta.copy()

    @property
    def _p(self) -> np.ndarray:
        """The failure estimates ``(M, nb)`` themselves (an ``(M,)`` value set is a column)."""
        return self._p_coef

    @_p.setter
    def _p(self, value) -> None:
        value = np.asarray(value, dtype=float)
        self._p_coef = value.reshape(self.n_act, self.nb) if value.ndim == 1 else value

    @property
    def p_hat_basis(self) -> np.ndarray:
        """``(M, nb)`` copy of the failure-compensation estimates, one per basis function."""
        return self._p.copy()

    @property
    def p_hat(self) -> np.ndarray:
        """Copy of the failure-compensation estimates: ``(M,)`` for the constant basis alone,
        else ``(M, nb)``."""
        return self._p[:, 0].copy() if self.failure_basis.is_constant else self._p.copy()

    # -- evaluation -----------------------------------------------------------------------------
    def _evaluate(self, q, qd, q_ref, qd_ref, qdd_ref):
        e, ed, r, v, vd = tracking_errors(self.lam, q, qd, q_ref, qd_ref, qdd_ref)
        if self.vd_delay:
            vd = vd - self.lam * self.vd_delay * (self._ed_last - ed)
        if self.e_limit is not None:
            c = self.e_limit
            core = np.abs(e) <= c / 2
            with np.errstate(divide="ignore", invalid="ignore"):
                es = np.where(core, e, np.sign(e) * c - c * c / (4 * e))
                w = np.where(core, 1.0, c * c / (4 * e * e))
            r, v = ed + self.lam * es, np.asarray(qd_ref, dtype=float) - self.lam * es
            vd = qdd_ref + (vd - qdd_ref) * w
        self._ed = ed
        Y = np.asarray(self.regressor(q, qd, v, vd), dtype=float).reshape(self.n, self.p)
        return Y, r

    def _unsaturated(self, Y, r):
        Yj = Y[self.joint_of]
        return (np.einsum("mp,mp->m", Yj, self._theta) + self._p @ self.basis()
                - self.K * r[self.joint_of])

    def _command(self, Y, r):
        u = self._unsaturated(Y, r)
        if self.u_max is not None:
            u = np.clip(u, -self.u_max, self.u_max)
        return u

    def step_lengths(self, Y, r) -> np.ndarray:
        """``h_ij`` ``(M,)``: the Euler step of each actuator's estimates (s)."""
        h = np.full(self.n_act, self.dt)
        if self.step_limit is not None:
            Yj = Y[self.joint_of]
            if self.Gamma.ndim == 2:
                ygy = np.einsum("mp,mp->m", self.Gamma, Yj * Yj)
            else:
                ygy = np.einsum("mp,mpk,mk->m", Yj, self.Gamma, Yj)
            f = self.basis()
            s = self.dt * (ygy + self.gamma * (f @ f)) / self.K
            h = np.where(s > self.step_limit, self.dt * self.step_limit / s, h)
        if self.u_max is not None:
            u, ri = self._unsaturated(Y, r), r[self.joint_of]
            out = ((u >= self.u_max) & (ri < 0)) | ((u <= -self.u_max) & (ri > 0))
            h = np.where(out, 0.0, h)
        return h

    def _rates(self, Y, r):
        ra = r[self.joint_of].copy()
        if self.deadzone > 0:
            ra[np.abs(ra) <= self.deadzone] = 0.0
        Yj = Y[self.joint_of]
        rt = ra if self.adapt_limit is None else np.clip(
            ra, -self.adapt_limit[self.joint_of], self.adapt_limit[self.joint_of])
        if self.Gamma.ndim == 2:
            th_dot = -self.Gamma * (Yj * rt[:, None])
            if self.sigma:
                th_dot -= self.sigma * self.Gamma * self._theta
        else:
            th_dot = -np.einsum("mpk,mk->mp", self.Gamma, Yj * rt[:, None])
            if self.sigma:
                th_dot -= self.sigma * np.einsum("mpk,mk->mp", self.Gamma, self._theta)
        # the offsets learn from rho saturated at lam e_limit, the largest error rate the
        # velocity-limited error asks for (rho itself where that option is off)
        if self.e_limit is None:
            rp = ra
        else:
            cap = (self.lam * self.e_limit)[self.joint_of]
            rp = np.clip(ra, -cap, cap)
        p_dot = -self.gamma[:, None] * np.outer(rp, self.basis())
        if self.sigma:
            p_dot -= self.sigma * self.gamma[:, None] * self._p
        if self.leak:
            th_dot = th_dot - self.leak * (self._theta - self._theta_init)
            p_dot = p_dot - self.leak * self._p
        return th_dot, p_dot

    def command(self, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        """Actuator commands ``(M,)`` from the current estimates; the state is not changed."""
        Y, r = self._evaluate(q, qd, q_ref, qd_ref, qdd_ref)
        return self._command(Y, r)

    def rhs(self, q, qd, q_ref, qd_ref, qdd_ref):
        """Continuous-time right-hand side ``(u (M,), dtheta (M, p), dp)`` at the clock, ``dp``
        shaped like :attr:`p_hat`; no state change."""
        Y, r = self._evaluate(q, qd, q_ref, qd_ref, qdd_ref)
        th_dot, p_dot = self._rates(Y, r)
        if self.failure_basis.is_constant:
            p_dot = p_dot[:, 0]
        return self._command(Y, r), th_dot, p_dot

    def step(self, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        """One control tick: command from the current estimates, then one Euler update.

        Returns
        -------
        (M,) ndarray
            Commanded actuator torques, joint-major.
        """
        Y, r = self._evaluate(q, qd, q_ref, qd_ref, qdd_ref)
        u = self._command(Y, r)
        th_dot, p_dot = self._rates(Y, r)
        h = self.step_lengths(Y, r)
        self._theta = self._theta + h[:, None] * th_dot
        self._p = self._p + h[:, None] * p_dot
        if self.theta_bounds is not None:
            self._theta = np.clip(self._theta, *self.theta_bounds)
        if self.p_bounds is not None:
            self._p = np.clip(self._p, *self.p_bounds)
        self._ed_last = self._ed
        self.t = self.t + self.dt
        return u
