"""Python side of the generated concurrent-actuation controller (docs/conventions.md).

Copied verbatim into every generated package as ``_concurrent.py``; it depends on numpy and the
package's ``_runtime`` only. :class:`ConcurrentController` owns a C state struct (laid out here
from the same sizes the header was rendered with) and calls ``<robot>_concurrent_step`` of the
compiled library; without a C compiler it runs the same update laws in numpy.
"""

from __future__ import annotations

import ctypes

import numpy as np

__all__ = ["ConcurrentController", "make_controller_class"]


def _struct_types(n: int, na: int, npmax: int):
    d = ctypes.c_double

    class Gains(ctypes.Structure):
        _fields_ = [("use_base", ctypes.c_int), ("dt", d), ("lam", d * n), ("K", d * na),
                    ("Gamma", (d * npmax) * na), ("gamma", d * na), ("sigma", d),
                    ("deadzone", d), ("projection", ctypes.c_int), ("theta_min", d * npmax),
                    ("theta_max", d * npmax), ("p_min", d), ("p_max", d),
                    ("saturate", ctypes.c_int), ("u_max", d * na)]

    class State(ctypes.Structure):
        _fields_ = [("g", Gains), ("theta_hat", (d * npmax) * na), ("p_hat", d * na),
                    ("r", d * n)]

    return Gains, State


def _broadcast(value, shape, name):
    a = np.asarray(value, dtype=float)
    try:
        return np.broadcast_to(a, shape).copy()
    except ValueError:
        raise ValueError(f"{name} must be a scalar or have shape {shape}, got {a.shape}") \
            from None


class ConcurrentController:
    """Adaptive failure-compensation controller for concurrently actuated joints.

    Parameters
    ----------
    lam : float or (n,) array_like
        ``lambda`` of ``r = de/dt + lambda e`` (1/s), > 0.
    K : float or (n_act,) array_like
        Feedback gains ``K_ij`` > 0, per actuator (joint-major order).
    Gamma : float, (np,) or (n_act, np) array_like
        Diagonal adaptation gains ``Gamma_ij`` > 0 of the parameter estimates.
    gamma : float or (n_act,) array_like
        Adaptation gains ``gamma_ij`` > 0 of the offset estimates ``p_hat``.
    theta0 : (np,) array_like, optional
        Initial estimate of the whole parameter vector (default the nominal ``THETA``, or its
        base parameters when ``use_base``); each actuator starts with ``theta0 / m_i``.
    dt : float
        Control period (s): one :meth:`step` advances the estimates by forward Euler over it.
    use_base : bool
        Estimate the base parameters (``np = pb``) instead of the standard ones (``np = p``).
    sigma : float
        sigma-modification gain (0: off).
    deadzone : float
        No adaptation while ``|r_i| <= deadzone`` (0: off).
    bounds : (lo, hi) of (np,) arrays, optional
        Box projection of each actuator's estimate ``theta_hat_ij`` (off when ``None``).
    p_bounds : (lo, hi) floats, optional
        Bounds of each ``p_hat_ij`` when ``bounds`` is given (default unbounded).
    u_max : "effort", float, (n_act,) array_like or None
        Per-actuator torque saturation: ``"effort"`` (default) saturates every actuator of a
        joint at the joint's effort limit where the description gives one (``EFFORT_LIMITS``
        of the package), no saturation where none does; ``None`` turns saturation off.

    Notes
    -----
    ``step`` returns the commands ``u`` (n_act,) ordered joint-major. Every actuator keeps
    integrating its estimates whether it failed or not.
    """

    # filled in by make_controller_class for one robot
    _n = _na = _p = _pb = 0
    _actuators: tuple = ()
    _library = None
    _theta_nominal = None
    _base_map = None
    _regressors: dict = {}
    _effort_limits = None

    def __init__(self, lam=5.0, K=10.0, Gamma=1.0, gamma=10.0, theta0=None, dt=1e-3,
                 use_base=False, sigma=0.0, deadzone=0.0, bounds=None, p_bounds=None,
                 u_max="effort"):
        n, na = self._n, self._na
        self.use_base = bool(use_base)
        self.np = self._pb if self.use_base else self._p
        npmax = max(self._p, self._pb)
        self._Gains, self._State = _struct_types(n, na, npmax)
        if dt <= 0:
            raise ValueError(f"dt must be positive, got {dt}")
        self.dt = float(dt)
        self.lam = _broadcast(lam, (n,), "lam")
        self.K = _broadcast(K, (na,), "K")
        self.Gamma = _broadcast(Gamma, (na, self.np), "Gamma")
        self.gamma = _broadcast(gamma, (na,), "gamma")
        for name in ("lam", "K", "Gamma", "gamma"):
            if not np.all(getattr(self, name) > 0):
                raise ValueError(f"{name} must be positive")
        if sigma < 0 or deadzone < 0:
            raise ValueError("sigma and deadzone must be non-negative")
        self.sigma, self.deadzone = float(sigma), float(deadzone)
        self.bounds = None if bounds is None else (
            _broadcast(bounds[0], (self.np,), "bounds[0]"),
            _broadcast(bounds[1], (self.np,), "bounds[1]"))
        self.p_bounds = (-np.inf, np.inf) if p_bounds is None else tuple(map(float, p_bounds))
        if isinstance(u_max, str) and u_max == "effort":
            limits = np.asarray(self._effort_limits, dtype=float)[np.repeat(
                np.arange(n), self._actuators)] if self._effort_limits is not None else None
            u_max = limits if limits is not None and np.isfinite(limits).any() else None
        self.u_max = None if u_max is None else _broadcast(u_max, (na,), "u_max")
        self.joint_of = np.repeat(np.arange(n), self._actuators)
        self.m_of = np.asarray(self._actuators, dtype=float)[self.joint_of]
        self._state = self._State()
        self._u = np.zeros(na)
        self._c = None
        self.reset(theta0)

    # -- state -----------------------------------------------------------------------------
    def reset(self, theta0=None):
        """Restart from ``theta0`` (see the class parameters); ``p_hat = 0``."""
        if theta0 is None:
            theta0 = self._theta_nominal
            if self.use_base:
                theta0 = self._base_map @ theta0
        theta0 = np.asarray(theta0, dtype=float)
        if theta0.shape != (self.np,):
            raise ValueError(f"theta0 must have shape ({self.np},), got {theta0.shape}")
        g = self._state.g
        g.use_base, g.dt, g.sigma, g.deadzone = int(self.use_base), self.dt, self.sigma, \
            self.deadzone
        self._view(g.lam)[:] = self.lam
        self._view(g.K)[:] = self.K
        self._view(g.Gamma)[:, :self.np] = self.Gamma
        self._view(g.gamma)[:] = self.gamma
        g.projection = int(self.bounds is not None)
        if self.bounds is not None:
            self._view(g.theta_min)[:self.np] = self.bounds[0]
            self._view(g.theta_max)[:self.np] = self.bounds[1]
        g.p_min, g.p_max = self.p_bounds
        g.saturate = int(self.u_max is not None)
        if self.u_max is not None:
            self._view(g.u_max)[:] = self.u_max
        th = self._view(self._state.theta_hat)
        th[:] = 0.0
        th[:, :self.np] = theta0[None, :] / self.m_of[:, None]
        self._view(self._state.p_hat)[:] = 0.0
        self._view(self._state.r)[:] = 0.0

    @staticmethod
    def _view(carray) -> np.ndarray:
        return np.ctypeslib.as_array(carray)

    @property
    def theta_hat(self) -> np.ndarray:
        """Estimates (n_act, np), one row per actuator (a copy)."""
        return self._view(self._state.theta_hat)[:, :self.np].copy()

    @property
    def p_hat(self) -> np.ndarray:
        """Offset estimates (n_act,) (a copy)."""
        return self._view(self._state.p_hat).copy()

    @property
    def r(self) -> np.ndarray:
        """Filtered tracking error ``r`` (n,) of the last step."""
        return self._view(self._state.r).copy()

    # -- stepping --------------------------------------------------------------------------
    def _bind_c(self):
        lib = self._library
        lib.load()
        if lib.backend != "c":
            self._c = False
            return
        cd = lib._cdll
        robot = lib.robot
        step = getattr(cd, f"{robot}_concurrent_step")
        step.argtypes = [ctypes.c_void_p] * 7
        step.restype = ctypes.c_int
        rhs = getattr(cd, f"{robot}_concurrent_rhs")
        rhs.argtypes = [ctypes.c_void_p] * 9
        rhs.restype = ctypes.c_int
        size = getattr(cd, f"{robot}_concurrent_state_size")
        size.restype = ctypes.c_long
        if size() != ctypes.sizeof(self._State):
            raise RuntimeError(f"{robot}: controller state layout differs from the library")
        self._in = np.zeros((5, self._n))
        self._addr = [self._in[k].ctypes.data for k in range(5)]
        self._c = (step, rhs)

    def _inputs_to_c(self, *signals) -> bool:
        """Copy the five input signals into the C buffers; False on the numpy fallback."""
        if self._c is None:
            self._bind_c()
        if self._c:
            for k, x in enumerate(signals):
                self._in[k] = x
        return bool(self._c)

    def step(self, q, qd, q_ref, qd_ref, qdd_ref) -> np.ndarray:
        """Commands ``u`` (n_act,) at the current estimates, then advance them over ``dt``."""
        if self._inputs_to_c(q, qd, q_ref, qd_ref, qdd_ref):
            self._c[0](ctypes.addressof(self._state), *self._addr, self._u.ctypes.data)
            return self._u.copy()
        u, dth, dp = self._rhs_numpy(q, qd, q_ref, qd_ref, qdd_ref)
        th = self._view(self._state.theta_hat)
        th[:, :self.np] += self.dt * dth
        ph = self._view(self._state.p_hat)
        ph += self.dt * dp
        if self.bounds is not None:
            np.clip(th[:, :self.np], self.bounds[0], self.bounds[1], out=th[:, :self.np])
            np.clip(ph, self.p_bounds[0], self.p_bounds[1], out=ph)
        return u

    def rhs(self, q, qd, q_ref, qd_ref, qdd_ref):
        """Continuous-time right-hand side: ``(u (n_act,), dtheta (n_act, np), dp (n_act,))``.

        The estimates are not changed.
        """
        if self._inputs_to_c(q, qd, q_ref, qd_ref, qdd_ref):
            u = np.zeros(self._na)
            dth = np.zeros((self._na, self._view(self._state.theta_hat).shape[1]))
            dp = np.zeros(self._na)
            self._c[1](ctypes.addressof(self._state), *self._addr, u.ctypes.data,
                       dth.ctypes.data, dp.ctypes.data)
            return u, dth[:, :self.np], dp
        return self._rhs_numpy(q, qd, q_ref, qd_ref, qdd_ref)

    def _rhs_numpy(self, q, qd, q_ref, qd_ref, qdd_ref):
        q, qd, qr, qdr, qddr = (np.asarray(x, dtype=float) for x in
                                (q, qd, q_ref, qd_ref, qdd_ref))
        e, ed = q - qr, qd - qdr
        r = ed + self.lam * e
        v, vd = qdr - self.lam * e, qddr - self.lam * ed
        Y = self._regressors["base" if self.use_base else "standard"](q, qd, v, vd)
        self._view(self._state.r)[:] = r
        th = self._view(self._state.theta_hat)[:, :self.np]
        ph = self._view(self._state.p_hat)
        Yi = Y[self.joint_of]
        ri = r[self.joint_of]
        ra = np.where((self.deadzone > 0) & (np.abs(ri) <= self.deadzone), 0.0, ri)
        u = np.einsum("ak,ak->a", Yi, th) + ph - self.K * ri
        if self.u_max is not None:
            u = np.clip(u, -self.u_max, self.u_max)
        dth = -self.Gamma * (Yi * ra[:, None] + self.sigma * th)
        dp = -self.gamma * (ra + self.sigma * ph)
        return u, dth, dp


def make_controller_class(library, n, actuators, p, pb, theta_nominal, base_map, regressor,
                          base_regressor, effort_limits=None):
    """A :class:`ConcurrentController` subclass bound to one generated package.

    ``effort_limits`` (n,) are the joints' effort limits (inf where none), the default
    ``u_max``.
    """
    attrs = dict(_n=int(n), _na=int(sum(actuators)), _p=int(p), _pb=int(pb),
                 _actuators=tuple(int(m) for m in actuators), _library=library,
                 _theta_nominal=np.asarray(theta_nominal, dtype=float),
                 _base_map=np.asarray(base_map, dtype=float),
                 _regressors={"standard": regressor, "base": base_regressor},
                 _effort_limits=None if effort_limits is None
                 else np.asarray(effort_limits, dtype=float))
    return type("ConcurrentController", (ConcurrentController,), attrs)
