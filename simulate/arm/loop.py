"""The single arm's sampled closed loop: :class:`SimResult` and :func:`simulate`.

The loop is :func:`simulate.loop.sampled_loop` (timing model in :mod:`simulate.loop`) with the
joint-space :class:`ArmRecorder`: the controller reads ``(q, qd)`` (or their noisy measurement,
:class:`~simulate.noise.MeasurementNoise`, drawn at each tick); the logged state and errors
are the true ones; ``V`` and estimate norms use the estimates the command at ``t_k`` was
computed with; the logged applied torque is the one applied right after ``t_k``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from ..failures import FailureInjector
from ..loop import sampled_loop
from ..lyapunov import ideal_estimates, lyapunov
from .plant import Plant

__all__ = ["SimResult", "ArmRecorder", "simulate"]


@dataclass
class SimResult:
    """Logged closed-loop signals at the control ticks.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times (s).
    q, qd, q_ref, qd_ref, e, r : (N, n) ndarray
        State, reference, tracking error ``q - q_ref`` and filtered error.
    u_cmd, u_act : (N, M) ndarray
        Commanded and applied actuator torques (joint-major).
    failed : (N, M) ndarray of bool
        Failure state right after each tick.
    theta_norm : (N, M) ndarray
        ``||theta_hat_ij||`` per actuator.
    theta_abs : (N, M) ndarray
        ``max_k |theta_hat_ij,k|`` per actuator.
    p_hat : (N, M) ndarray
        ``p_hat_ij``; with a failure basis the norm of actuator ij's coefficients.
    V : (N,) ndarray or None
        Lyapunov function (4.7) of docs/algorithms.md, when requested (NaN under a failure
        profile, ``None`` with a failure basis: it is the constant model's).
    theta_hat_final, p_hat_final : ndarray
        Estimates at the end of the run.
    actuators : tuple of int
    events : list of FailureEvent
    dt : float
    label : str
    x_final : (2n,) ndarray
        State at the end of the run (``t = N dt``), to continue from.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    e: np.ndarray
    r: np.ndarray
    u_cmd: np.ndarray
    u_act: np.ndarray
    failed: np.ndarray
    theta_norm: np.ndarray
    p_hat: np.ndarray
    V: Optional[np.ndarray]
    theta_hat_final: np.ndarray
    p_hat_final: np.ndarray
    actuators: tuple
    events: list = field(default_factory=list)
    dt: float = 0.0
    label: str = ""
    theta_abs: Optional[np.ndarray] = None
    x_final: Optional[np.ndarray] = None


class ArmRecorder:
    """Joint-space recorder of :func:`simulate.loop.sampled_loop` for one arm.

    Parameters
    ----------
    plant : Plant
        ``n`` joints, ``n_act`` = M actuators.
    controller : object
        ``theta_hat`` (M, p), ``p_hat`` (M,) or (M, nb) (a failure basis: its norm per
        actuator is logged, no ``V``), ``lam``; ``Gamma``, ``gamma`` for ``V``.
    trajectory : callable
        ``traj(t) -> (q_ref, qd_ref, qdd_ref)``, each (n,).
    n_ticks : int
    theta_true : (p,) ndarray, optional
        Logs ``V`` when given and the controller has ``Gamma``.
    noise : MeasurementNoise, optional
    """

    def __init__(self, plant: Plant, controller, trajectory: Callable, n_ticks: int,
                 theta_true=None, noise=None):
        n, M, N = plant.n, plant.n_act, n_ticks
        self.plant, self.trajectory, self.noise, self.theta_true = plant, trajectory, noise, \
            theta_true
        self.rhs, self.torque = plant.rhs, plant.joint_torque
        # V (docs/algorithms.md 4.5) is the constant model's: not with a failure basis
        self.want_V = (theta_true is not None and hasattr(controller, "Gamma")
                       and np.ndim(controller.p_hat) == 1)
        self.logs = {k: np.empty((N, n)) for k in ("q", "qd", "q_ref", "qd_ref", "e", "r")}
        self.u_cmd, self.u_act = np.empty((N, M)), np.empty((N, M))
        self.failed = np.zeros((N, M), dtype=bool)
        self.th_norm, self.th_abs, self.p = np.empty((N, M)), np.empty((N, M)), np.empty((N, M))
        self.V = np.empty(N) if self.want_V else None
        self.lam = np.asarray(controller.lam, dtype=float)
        self.controller = controller
        self._ideal_key = self._ideal = None
        self._before = None

    def settle(self, x):
        """The state as it is (a single arm has no constraint to restore)."""
        return x

    def observe(self, k, t, x, controller):
        """``((q_meas, qd_meas), (q_ref, qd_ref, qdd_ref))``; keeps the estimates before the
        step."""
        n = self.plant.n
        q, qd = x[:n], x[n:]
        ref = self.trajectory(t)
        self._before = controller.theta_hat, controller.p_hat
        meas = (q, qd) if self.noise is None else self.noise.measure(q, qd)
        return meas, ref

    def record(self, k, t, x, ref, u, injector) -> bool:
        """Log tick ``k`` (always continues)."""
        n, c = self.plant.n, self.controller
        q, qd = x[:n], x[n:]
        q_ref, qd_ref, _ = ref
        theta_before, p_before = self._before
        e = q - q_ref
        r = (qd - qd_ref) + self.lam * e
        if self.want_V and getattr(injector, "time_varying", False):
            self.V[k] = np.nan  # no constant ideal estimates under a failure profile
        elif self.want_V:
            key = (injector.failed.tobytes(), injector.stuck.tobytes())
            if key != self._ideal_key:  # the ideal estimates change only with the pattern
                self._ideal = ideal_estimates(self.theta_true, self.plant.actuators,
                                              injector.failed, injector.stuck, c.Gamma, c.gamma)
                self._ideal_key = key
            ts, ps = self._ideal
            self.V[k] = lyapunov(r, self.plant.mass_matrix(q), theta_before, p_before, ts, ps,
                                 c.Gamma, c.gamma)
        for name, val in (("q", q), ("qd", qd), ("q_ref", q_ref), ("qd_ref", qd_ref), ("e", e),
                          ("r", r)):
            self.logs[name][k] = val
        self.u_cmd[k] = u
        self.u_act[k] = injector.apply(u)
        self.failed[k] = injector.failed
        self.th_norm[k] = np.linalg.norm(theta_before, axis=1)
        self.th_abs[k] = np.abs(theta_before).max(axis=1)
        # p_hat_ij, or with a failure basis the norm of actuator ij's coefficients
        self.p[k] = p_before if np.ndim(p_before) == 1 else np.linalg.norm(p_before, axis=1)
        return True


def simulate(plant: Plant, controller, trajectory: Callable, events, duration: float,
             dt: float, substeps: int = 4, x0: Optional[np.ndarray] = None,
             theta_true: Optional[np.ndarray] = None, progress: bool = False,
             label: str = "", noise=None) -> SimResult:
    """Run the sampled closed loop of one arm.

    Parameters
    ----------
    plant : Plant
        Robot with its true parameters.
    controller : object
        Has ``step(q, qd, q_ref, qd_ref, qdd_ref) -> (M,)``, ``theta_hat`` (M, p), ``p_hat``
        (M,) and ``lam``.
    trajectory : callable
        ``traj(t) -> (q_ref, qd_ref, qdd_ref)``.
    events : sequence of FailureEvent
    duration : float
        Simulated time (s).
    dt : float
        Control period (s).
    substeps : int
        RK4 steps per control period (>= 1).
    x0 : (2n,) array_like, optional
        Initial ``[q, qd]``; default the reference at ``t = 0`` (zero initial error).
    theta_true : (p,) array_like, optional
        When given and the controller has ``Gamma``/``gamma``, ``V(t)`` is logged.
    progress : bool
        Show a tqdm progress bar.
    label : str
        Name stored in the result.
    noise : MeasurementNoise, optional
        What the controller reads instead of the true state (restarted from its seed).

    Returns
    -------
    SimResult
    """
    N = int(round(duration / dt))
    injector = FailureInjector(events, plant.actuators)
    if noise is not None:
        noise.reset()
    if x0 is None:
        q_start, qd_start, _ = trajectory(0.0)
        x0 = np.concatenate([q_start, qd_start])
    x = np.asarray(x0, dtype=float).copy()
    rec = ArmRecorder(plant, controller, trajectory, N, theta_true, noise)
    x = sampled_loop(rec, controller, injector, x, N, dt, substeps, progress, label)
    return SimResult(t=np.arange(N) * dt, u_cmd=rec.u_cmd, u_act=rec.u_act, failed=rec.failed,
                     theta_norm=rec.th_norm, p_hat=rec.p, V=rec.V,
                     theta_hat_final=controller.theta_hat, p_hat_final=controller.p_hat,
                     actuators=plant.actuators, events=list(injector.events), dt=dt,
                     label=label, theta_abs=rec.th_abs, x_final=x, **rec.logs)
