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

__all__ = ["NumpyConcurrentController", "FixedController", "tracking_errors", "gain_matrix",
           "CONCURRENT_IMPLEMENTATIONS", "concurrent_controller", "controller_settings"]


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


#: Adaptive controller implementations of a single-arm run: the generated package's
#: ``ConcurrentController`` (compiled C) and the independent numpy oracle.
CONCURRENT_IMPLEMENTATIONS = ("generated", "oracle")


def concurrent_controller(impl: str, robot, theta0, dt: float, options: dict, package=None):
    """The adaptive controller of a single-arm run, built from resolved options.

    Every path that closes a single-arm loop (``simulate run``, the campaign on either
    implementation, the sweep, the C loop, the noise benchmarks) builds its controller here,
    from the options of :func:`simulate.gains.controller_options`; nothing else is filled in.

    Parameters
    ----------
    impl : {"generated", "oracle"}
        The generated package's ``ConcurrentController`` (with ``defaults="law"``: only the
        given options) or :class:`NumpyConcurrentController`.
    robot : RobotModel
        Its ``regressor``, ``actuators`` and ``name`` (the package when none is given).
    theta0 : (p,) array_like
        Initial estimate (standard parameters).
    dt : float
        Control period (s).
    options : dict
        Controller keywords (``lam``, ``K``, ``Gamma``, ``gamma``, ``sigma``, ``leak``, ``step_limit``,
        ``vd_delay``, ``u_max``, ``theta_bounds``, ``p_bounds``, ...); ``None`` values turn an
        option off.
    package : module, optional
        The generated package (``"generated"`` only; default ``generated.<robot.name>``).

    Raises
    ------
    LookupError
        ``"generated"`` and no package with a ``ConcurrentController``.
    ValueError
        Options the implementation cannot take (a full ``Gamma`` matrix for the generated one)
        or an unknown ``impl``.
    """
    theta0 = np.asarray(theta0, dtype=float)
    if impl == "oracle":
        return NumpyConcurrentController(robot.regressor, robot.actuators, theta0, dt,
                                         **options)
    if impl != "generated":
        raise ValueError(f"controller implementation {impl!r} is not one of "
                         f"{CONCURRENT_IMPLEMENTATIONS}")
    if package is None:
        from .robots import load_generated
        package = load_generated(robot.name)
    cls = getattr(package, "ConcurrentController", None) if package is not None else None
    if cls is None:
        raise LookupError(f"no generated package with a ConcurrentController for "
                          f"{robot.name!r}")
    kw = {k: v for k, v in options.items() if v is not None}
    if "Gamma" in kw:
        G = gain_matrix(kw["Gamma"], sum(robot.actuators), theta0.size)
        if G.ndim != 2:
            raise ValueError("the generated controller takes diagonal Gamma only")
        kw["Gamma"] = G
    return cls(theta0=theta0, dt=dt, defaults="law", **kw)


def _bounds(b, shape):
    if b is None:
        return np.full(shape, -np.inf), np.full(shape, np.inf)
    return tuple(np.broadcast_to(np.asarray(x, dtype=float), shape).copy() for x in b)


def controller_settings(ctrl) -> dict:
    """The gains, options and law settings of a concurrent controller of either implementation.

    One normal form, so that controllers built by different paths can be compared: ``lam``
    (n,), ``K``, ``gamma``, ``u_max`` (M,), ``Gamma`` (M, p) diagonal, ``theta_min``,
    ``theta_max`` (M, p), ``p_min``, ``p_max`` (M,), ``sigma``, ``leak``, ``deadzone``, ``step_limit``,
    ``vd_delay``, ``dt`` (floats), ``e_limit``, ``adapt_limit`` (n,); an option that is off
    reads as its neutral value (``inf`` limits, infinite boxes). Also ``theta_hat``, ``p_hat``: the current estimates.
    """
    M = int(np.asarray(ctrl.K).size)
    theta_hat = np.asarray(ctrl.theta_hat, dtype=float)
    p = theta_hat.shape[1]
    out = {k: np.asarray(getattr(ctrl, k), dtype=float).copy() for k in ("lam", "K", "gamma")}
    if isinstance(ctrl, NumpyConcurrentController):
        G = np.asarray(ctrl.Gamma, dtype=float)
        out["Gamma"] = G if G.ndim == 2 else np.einsum("kii->ki", G)
        out["u_max"] = np.full(M, np.inf) if ctrl.u_max is None else ctrl.u_max.copy()
        out["theta_min"], out["theta_max"] = _bounds(ctrl.theta_bounds, (M, p))
        out["p_min"], out["p_max"] = _bounds(ctrl.p_bounds, (M, ctrl.nb))
        if ctrl.failure_basis.is_constant:
            out["p_min"], out["p_max"] = out["p_min"][:, 0], out["p_max"][:, 0]
        step_limit = np.inf if ctrl.step_limit is None else ctrl.step_limit
        n = out["lam"].size
        for k in ("e_limit", "adapt_limit"):
            x = getattr(ctrl, k)
            out[k] = np.full(n, np.inf) if x is None else np.asarray(x, dtype=float).copy()
    else:
        on = dict(ctrl._on)
        out["Gamma"] = np.asarray(ctrl.Gamma, dtype=float).reshape(M, p).copy()
        out["u_max"] = (np.asarray(ctrl.u_max, dtype=float).copy() if on["saturate"]
                        else np.full(M, np.inf))
        out["theta_min"], out["theta_max"] = _bounds(
            (ctrl.theta_min, ctrl.theta_max) if on["project_theta"] else None, (M, p))
        out["p_min"], out["p_max"] = _bounds(
            (ctrl.p_min, ctrl.p_max) if on["project_p"] else None, np.shape(ctrl.p_hat))
        step_limit = ctrl.step_limit if on["limit_step"] else np.inf
        for k, switch in (("e_limit", "limit_error"), ("adapt_limit", "limit_adaptation")):
            out[k] = (np.asarray(getattr(ctrl, k), dtype=float).copy() if on[switch]
                      else np.full(out["lam"].size, np.inf))
    out.update(sigma=float(ctrl.sigma), leak=float(ctrl.leak or 0.0),
               deadzone=float(ctrl.deadzone),
               step_limit=float(step_limit), vd_delay=float(ctrl.vd_delay or 0.0),
               dt=float(ctrl.dt), theta_hat=theta_hat, p_hat=np.asarray(ctrl.p_hat, float))
    return out
