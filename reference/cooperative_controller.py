"""Numpy oracle of the cooperative failure-compensation controller (docs/cooperative.md).

Notation: ``m`` arms of ``n = n_c`` joints, one actuator per joint, ``nm`` actuators numbered
arm-major; ``N`` failure patterns (:mod:`runtime.patterns`), the no-failure one first, with
projections ``P_k`` ``(nm, n_c)``; ``E`` ``(nm, n_c)``; ``Y_x`` the ``(n_c, p)`` task-space
regressor.
With ``e = x_c - xc_ref``, ``r = ė + λ e``, ``v_x = xcd_ref - λ e``, ``v̇_x = xcdd_ref - λ ė`` and
``s = E r`` (``s_j = E_(j) r``), actuator ``j`` commands

``u_j = Σ_k P_k[j,:] (Y_x θ̂_jk - Eᵀ ρ̂_jk - K̂_jk ∘ r)``

and adapts, for every pattern block ``k``,

``θ̂̇_jk = -Γ_j Y_xᵀ P_k[j,:]ᵀ s_j``,  ``ρ̂̇_jk = +Γρ_j E P_k[j,:]ᵀ s_j``,
``K̂̇_jkl = +γ_jl P_k[j,l] r_l s_j``,

from ``θ̂_j1 = θ̂_0``, ``K̂_j1 = diag(K_D)``, every other block and every ``ρ̂`` zero. The sums over
``k`` are evaluated block by block; the ``nm × N p`` matrix of stacked ``P_k Y_x`` is never formed.

State shapes: ``theta_hat (nm, N, p)``, ``rho_hat (nm, N, nm)``, ``K_hat (nm, N, n_c)``.
Options: projection of ``θ̂`` (``theta_bounds``) and ``ρ̂`` (``p_bounds``) onto boxes after
each Euler step and leakages (``-theta_leak (θ̂ - θ̂(0))``, ``-σ Γρ ρ̂``,
``-K_leak (K̂ - K̂(0))``, ``θ̂(0)`` and ``K̂(0)`` the initial estimates: zero but in the
no-failure block), on by default with the sizes of
:func:`runtime.cooperative_gains.default_robustness` (``theta_bounds=None``,
``p_bounds=None``, ``sigma=0``, ``theta_leak=0``, ``K_leak=0`` turn them off); the box
``|K̂_jkl| <= K_max K_D,l``, on by default; off by default: a dead-zone (no adaptation while
``max |r_l| < deadzone``, the leakage still acts). The saturation ``|u_j| <= u_max`` is on by
default at the arms' effort limits (the protective rule where a description gives none,
:func:`runtime.cooperative_gains.default_u_max`; ``u_max=None``: off), with anti-windup: while
the unsaturated command of the last :meth:`step` (0 before the first) is at or beyond
``±u_max_j`` and ``s_j`` has the sign that pushes it further out, actuator ``j``'s gradient
terms are held (every one of them moves ``u_j`` along ``−s_j``; leakages and boxes still act).
Velocity-limited error (``e_limit``, on by default: from the arms' velocity limits, 2 rad/s
per joint where none is stated):
``e`` clipped at ``±e_limit`` in ``r``, ``v_x`` and (its rate, ``ė`` inside the cap, 0
outside) ``v̇_x``. Delayed velocity error in ``v̇_x`` (``vd_delay``, on by default at 1): the regressor's
``v̇_x = xcdd_ref - λ (ė + w (ė_last - ė))`` takes the velocity error ``ė_last`` of the last
:meth:`step` (0 before the first), whose measurement noise is independent of the current ``r``
(docs/cooperative.md, "Bounded estimates under noise"); ``w = 0`` is the law as written.
Discrete time (:meth:`step`): command from the current estimates, then one
forward-Euler step of the update laws with the same ``E``, ``Y_x`` and ``r``; :meth:`rhs` is the
continuous-time right-hand side.

Base parameters (docs/cooperative.md, "Base parameters"): given the independent columns of
``Y_x`` and the map ``K`` of ``θ_b = K θ`` (``base_columns``, ``base_map``: data, e.g. from a
package's ``params.json`` and controller configuration or from ``derive``), the oracle runs the
same law with ``Y_b = Y_x[:, base_columns]`` in place of ``Y_x``, on estimates of ``θ_b``
(``theta_hat (nm, N, p_b)``); its own ``Y_x`` supplies the columns.

The model is any object with ``E(xc, q)``, ``task_regressor(xc, xcd, q, vx, vxd)``,
``task_inertia(xc, q, theta)``, ``ik(xc, q0=None)``, ``THETA``, ``N_TASK`` and ``N_JOINTS``:
a generated system package, or :class:`ReferenceSystemModel` (reference/cooperative.py).
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from runtime import patterns as _pat
from runtime.cooperative_options import resolve_options

__all__ = ["NumpyCooperativeController", "ReferenceSystemModel", "task_errors",
           "DEFAULT_COND_MAX"]

#: Default bound on ``cond(Ē_kᵀ Ē_k)`` along the reference and online.
DEFAULT_COND_MAX = 1e3

#: Default box of every ``K̂`` block, ``|K̂_jkl| <= K_max K_D,l``.
DEFAULT_K_MAX = 4.0


class ReferenceSystemModel:
    """The numeric reference functions of a system bound to it (the generated package's API).

    ``E``, ``E_dot`` and ``task_regressor`` are evaluated by
    :class:`reference.cooperative_fast.FastSystem` (equal to the functions of
    :mod:`reference.cooperative` to rounding, and much faster); the others are those functions.

    Parameters
    ----------
    system : SystemDescription
    """

    def __init__(self, system):
        from . import cooperative as _coop
        from .cooperative_fast import FastSystem
        self.system = system
        self._c = _coop
        self._fast = FastSystem(system)
        self.N_TASK = int(system.n_c)
        self.N_JOINTS = int(system.n_joints)
        self.N_ARMS = int(system.n_arms)
        self.THETA = np.asarray(system.theta, dtype=float)
        joints = [j for arm in system.arms for j in arm.description.joints]
        #: Joint effort and velocity limits of the arms, arm-major (inf: none stated).
        self.EFFORT_LIMITS = np.array([float(j.limits.get("effort", np.inf)) for j in joints])
        self.VELOCITY_LIMITS = np.array([float(j.limits.get("velocity", np.inf))
                                         for j in joints])
        #: Per joint the stated limit of its one actuator, or None (a joint of an arm with
        #: several actuators per joint is one actuator of the system, limited by its effort).
        self.ACTUATOR_EFFORT = [[float(j.actuator_effort[0])]
                                if j.actuators == 1 and j.actuator_effort else None
                                for j in joints]

    def E(self, xc, q):
        n_c = self.N_TASK
        return self._fast.E_and_rate(xc, np.zeros(n_c), q)[0]

    def E_dot(self, xc, xcd, q):
        return self._fast.E_and_rate(xc, xcd, q)[1]

    def task_regressor(self, xc, xcd, q, vx, vxd):
        return self._fast.task_regressor(xc, xcd, q, vx, vxd)

    def task_inertia(self, xc, q, theta=None):
        return self._c.task_inertia(self.system, xc, q, self.THETA if theta is None else theta)

    def task_coriolis(self, xc, xcd, q, theta=None):
        return self._c.task_coriolis(self.system, xc, xcd, q,
                                     self.THETA if theta is None else theta)

    def task_gravity(self, xc, q, theta=None):
        return self._c.task_gravity(self.system, xc, q, self.THETA if theta is None else theta)

    def task_forward_dynamics(self, xc, xcd, q, tau, theta=None):
        return self._c.task_forward_dynamics(self.system, xc, xcd, q, tau,
                                             self.THETA if theta is None else theta)

    def ik(self, xc, q0=None):
        return self._c.ik(self.system, xc, q0)


def task_errors(lam, xc, xcd, xc_ref, xcd_ref, xcdd_ref, e_limit=None):
    """Task-space errors: ``(e, e_dot, r, v_x, vd_x)``, each ``(n_c,)`` (m, rad; per s).

    With ``e_limit`` ``(n_c,)`` (m, rad) the velocity-limited error: ``e`` clipped at
    ``±e_limit`` in ``r``, ``v_x`` and, through its rate (``ė`` inside, 0 outside), ``vd_x``.
    """
    e = np.asarray(xc, dtype=float) - xc_ref
    ed = np.asarray(xcd, dtype=float) - xcd_ref
    if e_limit is None:
        return e, ed, ed + lam * e, xcd_ref - lam * e, xcdd_ref - lam * ed
    es = np.clip(e, -e_limit, e_limit)
    inside = np.abs(e) < e_limit
    return e, ed, ed + lam * es, xcd_ref - lam * es, xcdd_ref - lam * np.where(inside, ed, 0.0)


class NumpyCooperativeController:
    """Adaptive failure compensation for arms holding one object (plain numpy oracle).

    Parameters
    ----------
    model : object
        See the module docstring.
    theta0 : (p,) array_like, optional
        Initial estimate of ``θ_x``; default the model's ``THETA``. With base parameters the
        standard ``(p,)`` vector (mapped by ``base_map``) or the base one ``(p_b,)``.
    dt : float
        Control period (s).
    lam : float or (n_c,) array_like, optional
        ``λ`` (1/s).
    K : float or (n_c,) array_like, optional
        ``K_D``, the initial feedback gain of the no-failure block (N s/m, N m s/rad).
    Gamma : float, (p,), (nm,) or (nm, p) array_like, optional
        Diagonal ``Γ_j`` of the ``θ̂`` laws (stored per block, ``(nm, N, p)``, times the
        pattern weights; likewise ``Gamma_rho`` ``(nm, N, nm)`` and ``gamma`` ``(nm, N, n_c)``).
    Gamma_rho : float, (nm,) or (nm, nm) array_like, optional
        Diagonal ``Γρ_j`` of the ``ρ̂`` laws.
    gamma : float, (n_c,), (nm,) or (nm, n_c) array_like, optional
        ``γ_jl`` of the ``K̂`` laws.
    pattern_weights : (N,) array_like, optional
        Positive factor ``w_k`` on all three gains in the blocks of pattern ``k`` (a block-diagonal
        ``Γ_j`` is as good for the Lyapunov argument as a uniform one). Given gains default to
        ``w = 1``; with default gains ``w_k`` evens out the patterns' loop speeds (see
        :func:`runtime.cooperative_gains.default_gains`). Every gain left out comes from that
        function.
    max_failures : int, optional
        Default the system's (``nm - n_c``).
    patterns : sequence of tuple, optional
        Explicit pattern list instead of the enumeration (must contain ``()``).
    reference : (S, n_c) array_like or callable, optional
        Samples of ``x_c`` or ``ref(t) -> xc`` or ``-> (xc, xcd, xcdd)``, sampled over
        ``reference_duration``; default the nominal pose ``xc0``. Patterns are checked, and the
        default gains computed, along it.
    reference_duration : float
        Length of a callable reference (s).
    xc0, q0 : array_like, optional
        Nominal pose and the inverse-kinematics start along the reference.
    cond_max : float
        Exclusion bound along the reference and online guard (:mod:`runtime.patterns`).
    theta_bounds, p_bounds : (lo, hi), "auto" or None
        Projection boxes of ``θ̂`` (scalars or ``(p,)``) and of the failure-torque estimates
        ``ρ̂`` (scalars or ``(nm,)``; the project's name for the box of the offset-like
        estimates, ``p̂`` in the concurrent controller), applied to every block; ``"auto"``
        (default): the boxes of :func:`~runtime.cooperative_gains.default_robustness`;
        ``None``: off.
    K_max : float or None
        Projection of every ``K̂`` entry onto ``[-K_max K_D,l, K_max K_D,l]`` (the ideal values
        ``0`` and ``K_D`` lie inside for ``K_max >= 1``); the ``K̂`` laws are quadratic in ``r``,
        so without it a large initial error can drive the gains past what the sampled loop
        tolerates. ``None`` disables it.
    sigma : float or "auto"
        σ-modification of ``ρ̂`` (towards 0); ``"auto"`` (default): the size of
        :func:`~runtime.cooperative_gains.default_robustness`; 0: off.
    theta_leak : float or "auto"
        Leak rate of ``θ̂`` (1/s, not scaled by ``Γ``) towards ``theta0`` in the no-failure
        block and towards 0 in the others; ``"auto"`` (default): the rule's ``1 / T_θ``; 0: off.
    K_leak : float or "auto"
        Leak rate of ``K̂`` (1/s, times the pattern weight, not scaled by ``γ``) towards
        ``K̂(0)``; ``"auto"`` (default): the rule's ``1 / T_K``; 0: off.
    deadzone : float
    u_max : float, (nm,) array_like, "auto" or None
        Command saturation (N m), with anti-windup; ``"auto"`` (default): the arms' effort
        limits (the model's ``EFFORT_LIMITS`` and ``ACTUATOR_EFFORT``), five torque scales
        where none is stated (:func:`~runtime.cooperative_gains.default_u_max`); ``None``: off.
    vd_delay : float
        Weight ``w >= 0`` of the last step's velocity error in ``v̇_x`` (1, the default: the
        last step's ``ė``; 0: off).
    e_limit : float, (n_c,) array_like, "auto" or None
        Velocity-limited error (m, rad): ``e`` clipped at ``±e_limit`` in ``r``, ``v_x`` and
        ``v̇_x``, so that the loop asks for a task-space error rate of at most
        ``λ e_limit``; ``"auto"`` (default): from the arms' velocity limits, the concurrent
        rule's ``v_default`` (2 rad/s) where the description states none
        (:func:`~runtime.cooperative_gains.default_e_limit`); ``None``: off.
    base_columns : sequence of int, optional
        Run on the base parameters: the independent columns of ``Y_x`` (with ``base_map``).
        ``Gamma`` and ``theta_bounds`` are then in base coordinates (``p_b``), the default box
        the image of the standard one (:func:`~runtime.cooperative_gains.base_box`).
    base_map : (p_b, p) array_like, optional
        ``K`` of ``θ_b = K θ`` (identity on ``base_columns``).
    """

    def __init__(self, model, theta0=None, dt: float = 1e-3, lam=None, K=None, Gamma=None,
                 Gamma_rho=None, gamma=None, max_failures: Optional[int] = None,
                 patterns: Optional[Sequence] = None, pattern_weights=None, reference=None,
                 reference_duration: float = 10.0, xc0=None, q0=None,
                 cond_max: float = DEFAULT_COND_MAX, theta_bounds="auto", p_bounds="auto",
                 K_max: Optional[float] = DEFAULT_K_MAX,
                 sigma="auto", deadzone: float = 0.0, u_max="auto", vd_delay: float = 1.0,
                 base_columns=None, base_map=None, theta_leak="auto", K_leak="auto",
                 e_limit="auto"):
        self.model = model
        self.n_c = n_c = int(model.N_TASK)
        self.nm = nm = int(model.N_JOINTS)
        theta0 = np.asarray(model.THETA if theta0 is None else theta0, dtype=float).reshape(-1)
        if (base_columns is None) != (base_map is None):
            raise ValueError("base parameters need both base_columns and base_map")
        self.base_columns = None if base_columns is None else [int(c) for c in base_columns]
        self.base_map = None if base_map is None else np.asarray(base_map, dtype=float)
        theta_std = theta0
        if self.base_map is not None:
            pb, p_std = self.base_map.shape
            if len(self.base_columns) != pb:
                raise ValueError(f"{len(self.base_columns)} base columns for {pb} base "
                                 f"parameters")
            if theta0.size == p_std:
                theta0 = self.base_map @ theta_std
            elif theta0.size == pb:     # a standard vector with these base parameters
                theta_std = np.zeros(p_std)
                theta_std[self.base_columns] = theta0
            else:
                raise ValueError(f"theta0 has {theta0.size} entries, not {p_std} or {pb}")
        self.theta0 = theta0
        self.p = p = self.theta0.size
        o = resolve_options(
            model, theta_std, self.base_map, self.base_columns, p, dt=dt, cond_max=cond_max,
            max_failures=max_failures, patterns=patterns, pattern_weights=pattern_weights,
            reference=reference, reference_duration=reference_duration, xc0=xc0, q0=q0,
            lam=lam, K=K, Gamma=Gamma, Gamma_rho=Gamma_rho, gamma=gamma,
            theta_bounds=theta_bounds, p_bounds=p_bounds, sigma=sigma, theta_leak=theta_leak,
            K_leak=K_leak, K_max=K_max, deadzone=deadzone, u_max=u_max, vd_delay=vd_delay,
            e_limit=e_limit)
        for name in ("dt", "cond_max", "max_failures", "patterns", "excluded_patterns", "masks",
                     "N", "default_gains", "pattern_weights", "lam", "K", "default_robustness",
                     "theta_bounds", "p_bounds", "sigma", "theta_leak", "K_leak", "deadzone",
                     "vd_delay", "u_max", "e_limit"):
            setattr(self, name, o[name])
        self.reference_xc = o["xs"][:, :, 0]
        N = self.N
        w = self.pattern_weights[None, :, None]
        self.Gamma = o["Gamma"][:, None, :] * w                              # (nm, N, p)
        self.Gamma_rho = o["Gamma_rho"][:, None, :] * w
        self.gamma = o["gamma"][:, None, :] * w
        self.K_max = None if o["K_max"] is None else o["K_max"] * self.K
        self.guarded = np.zeros(N, dtype=bool)
        self.reset()

    # -- state ---------------------------------------------------------------------------------
    def reset(self) -> None:
        """Estimates back to their initial values (no-failure block, see the module docstring)."""
        nm, N, p, n_c = self.nm, self.N, self.p, self.n_c
        self._theta = np.zeros((nm, N, p))
        self._theta[:, 0, :] = self.theta0
        self._theta0 = self._theta.copy()
        self._rho = np.zeros((nm, N, nm))
        self._K = np.zeros((nm, N, n_c))
        self._K[:, 0, :] = self.K
        self._K0 = self._K.copy()
        self._ed_last = np.zeros(n_c)
        self._u_last = np.zeros(nm)

    @property
    def theta_hat(self) -> np.ndarray:
        """``(nm, N, p)`` copy."""
        return self._theta.copy()

    @property
    def rho_hat(self) -> np.ndarray:
        """``(nm, N, nm)`` copy."""
        return self._rho.copy()

    @property
    def K_hat(self) -> np.ndarray:
        """``(nm, N, n_c)`` copy."""
        return self._K.copy()

    @property
    def state_size(self) -> int:
        """Number of adapted values, ``nm N (p + nm + n_c)``."""
        return self._theta.size + self._rho.size + self._K.size

    def set_state(self, theta_hat, rho_hat, K_hat) -> None:
        """Overwrite the estimates (shapes as the properties)."""
        self._theta = np.array(theta_hat, dtype=float).reshape(self._theta.shape)
        self._rho = np.array(rho_hat, dtype=float).reshape(self._rho.shape)
        self._K = np.array(K_hat, dtype=float).reshape(self._K.shape)

    # -- evaluation -----------------------------------------------------------------------------
    def _evaluate(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref):
        e, ed, r, vx, vxd = task_errors(self.lam, xc, xcd, xc_ref, xcd_ref, xcdd_ref,
                                        self.e_limit)
        if self.vd_delay:
            inside = 1.0 if self.e_limit is None else (np.abs(e) < self.e_limit)
            vxd = vxd - self.lam * self.vd_delay * (self._ed_last - ed) * inside
        self._ed = ed
        E = np.asarray(self.model.E(xc, q), dtype=float).reshape(self.nm, self.n_c)
        Y = np.asarray(self.model.task_regressor(xc, xcd, q, vx, vxd), dtype=float)
        if self.base_columns is not None:
            Y = Y[:, self.base_columns]                       # Y_b, Y_b θ_b = Y_x θ
        Y = Y.reshape(self.n_c, self.p)
        P, cond, guarded = _pat.projections(E, self.masks, self.cond_max)
        self.guarded = guarded
        self.last_cond = cond
        return E, Y, np.swapaxes(P, 0, 1), r     # P as (nm, N, n_c): row j of every P_k

    def _unsaturated(self, E, Y, Pj, r):
        """The command before the saturation, ``(nm,)`` (N m)."""
        z = np.einsum("jkp,cp->jkc", self._theta, Y)          # Y_x θ̂_jk
        z -= np.einsum("jki,ic->jkc", self._rho, E)           # Eᵀ ρ̂_jk
        z -= self._K * r                                      # K̂_jk ∘ r
        return np.einsum("jkc,jkc->j", Pj, z)

    def _command(self, E, Y, Pj, r):
        u = self._unsaturated(E, Y, Pj, r)
        if self.u_max is not None:
            u = np.clip(u, -self.u_max, self.u_max)
        return u

    def _rates(self, E, Y, Pj, r):
        s = E @ r
        if self.deadzone > 0 and np.max(np.abs(r)) < self.deadzone:
            s = np.zeros_like(s)
        if self.u_max is not None:
            # anti-windup: every gradient term moves u_j along -s_j; hold actuator j's while
            # its last unsaturated command is at a limit and s_j would push it further out
            out = ((self._u_last >= self.u_max) & (s < 0)) | \
                  ((self._u_last <= -self.u_max) & (s > 0))
            s = np.where(out, 0.0, s)
        a = Pj * s[:, None, None]                             # P_k[j,:] s_j, (nm, N, n_c)
        th = -self.Gamma * np.einsum("jkc,cp->jkp", a, Y)
        rh = self.Gamma_rho * np.einsum("jkc,ic->jki", a, E)
        kd = self.gamma * a * r
        if self.theta_leak:
            th -= self.theta_leak * (self._theta - self._theta0)
        if self.sigma:
            rh -= self.sigma * self.Gamma_rho * self._rho
        if self.K_leak:      # scaled by the pattern weights, as the gradient term
            kd -= self.K_leak * self.pattern_weights[None, :, None] * (self._K - self._K0)
        return th, rh, kd

    def command(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref) -> np.ndarray:
        """Commands ``(nm,)`` from the current estimates; the state is not changed."""
        E, Y, Pj, r = self._evaluate(xc, xcd, q, xc_ref, xcd_ref, xcdd_ref)
        return self._command(E, Y, Pj, r)

    def rhs(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref):
        """Continuous-time update laws ``(theta_hat_dot, rho_hat_dot, K_hat_dot)``."""
        E, Y, Pj, r = self._evaluate(xc, xcd, q, xc_ref, xcd_ref, xcdd_ref)
        return self._rates(E, Y, Pj, r)

    def step(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref) -> np.ndarray:
        """One control tick: command from the current estimates, then one Euler update.

        Parameters
        ----------
        xc, xcd : (n_c,) array_like
            Measured object pose and its rate (m, rad; per s).
        q : (nm,) array_like
            Measured joint positions, arm-major (rad).
        xc_ref, xcd_ref, xcdd_ref : (n_c,) array_like
            Reference and its derivatives.

        Returns
        -------
        (nm,) ndarray
            Joint torque commands, arm-major (N m).
        """
        E, Y, Pj, r = self._evaluate(xc, xcd, q, xc_ref, xcd_ref, xcdd_ref)
        u_free = self._unsaturated(E, Y, Pj, r)
        u = u_free if self.u_max is None else np.clip(u_free, -self.u_max, self.u_max)
        th, rh, kd = self._rates(E, Y, Pj, r)
        self._theta += self.dt * th
        self._rho += self.dt * rh
        self._K += self.dt * kd
        self._ed_last = self._ed
        self._u_last = u_free
        if self.theta_bounds is not None:
            np.clip(self._theta, *self.theta_bounds, out=self._theta)
        if self.p_bounds is not None:
            np.clip(self._rho, *self.p_bounds, out=self._rho)
        if self.K_max is not None:
            np.clip(self._K, -self.K_max, self.K_max, out=self._K)
        return u

    # -- analysis -------------------------------------------------------------------------------
    def pattern_index(self, failed) -> int:
        """Index in :attr:`patterns` of a set of failed actuators (``LookupError`` if absent)."""
        key = tuple(sorted(int(i) for i in failed))
        try:
            return self.patterns.index(key)
        except ValueError:
            raise LookupError(f"pattern {key} is not among the controller's patterns")

    def ideal_estimates(self, theta_true, failed=(), stuck=None, K_D=None):
        """Ideal estimates for the active pattern ``failed`` with stuck torques ``stuck``.

        ``θ*_jk = θ`` (``K θ`` with base parameters; a standard ``theta_true`` is mapped)
        and ``ρ*_jk = σ τ̄`` in the active block ``k``, zero elsewhere;
        ``K*_jk = K_D`` in the active block (default the initial ``K``), zero elsewhere.

        Returns
        -------
        theta_star (nm, N, p), rho_star (nm, N, nm), K_star (nm, N, n_c) : ndarray
        """
        k = self.pattern_index(failed)
        th = np.zeros_like(self._theta)
        theta_true = np.asarray(theta_true, dtype=float).reshape(-1)
        if self.base_map is not None and theta_true.size == self.base_map.shape[1]:
            theta_true = self.base_map @ theta_true
        th[:, k, :] = theta_true
        rho = np.zeros_like(self._rho)
        tb = np.zeros(self.nm)
        if len(failed):
            tb[list(failed)] = np.asarray(stuck, dtype=float)[list(failed)]
        rho[:, k, :] = tb
        Ks = np.zeros_like(self._K)
        Ks[:, k, :] = self.K if K_D is None else K_D
        return th, rho, Ks

    def lyapunov(self, r, D, theta_true, failed=(), stuck=None, K_D=None) -> float:
        """``V = ½ rᵀ D r + ½ Σ_{healthy j} (θ̃ᵀΓ⁻¹θ̃ + ρ̃ᵀΓρ⁻¹ρ̃ + Σ K̃²/γ)``.

        Parameters
        ----------
        r : (n_c,) array_like
        D : (n_c, n_c) array_like
            Task-space inertia at the current state.
        theta_true : (p,) array_like
        failed : sequence of int
            The active pattern.
        stuck : (nm,) array_like, optional
            Stuck torques (read at ``failed``).
        """
        th, rho, Ks = self.ideal_estimates(theta_true, failed, stuck, K_D)
        h = np.ones(self.nm, dtype=bool)
        h[list(failed)] = False
        r = np.asarray(r, dtype=float)
        dth, drh, dK = self._theta - th, self._rho - rho, self._K - Ks
        adapt = (np.sum(dth[h] ** 2 / self.Gamma[h]) + np.sum(drh[h] ** 2 / self.Gamma_rho[h])
                 + np.sum(dK[h] ** 2 / self.gamma[h]))
        return float(0.5 * r @ np.asarray(D, dtype=float) @ r + 0.5 * adapt)
