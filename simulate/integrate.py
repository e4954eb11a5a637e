"""Fixed-step integration of the closed loop: RK4 plant, sampled controller, failure events.

Timing model
------------
- The controller runs every ``dt`` (the control period): at tick ``t_k = k dt`` it reads the
  state and the reference and returns the actuator commands, which are held constant until
  ``t_{k+1}`` (zero-order hold).
- The plant is integrated with classical RK4 on ``substeps`` equal sub-steps per period. A
  failure instant falling strictly inside a sub-step splits it, so each actuator's torque is
  constant on every RK4 step and the event takes effect exactly at its time (no rounding to
  the grid). Events at or before a segment start (within 1e-12 s) are active on that segment.
- Applied actuator torques are the commands of healthy actuators and the stuck values of failed
  ones (:class:`~simulate.failures.FailureInjector`); joint torques are their per-joint sums.
- With a :class:`~simulate.noise.MeasurementNoise` the controller reads the noisy measurement
  of ``(q, qd)`` drawn at each tick; the logged state and errors are the true ones.
- Samples are logged at the control ticks, ``t_k`` for ``k = 0 .. N - 1`` with
  ``N = round(duration / dt)``; the logged applied torque is the one applied right after
  ``t_k``; ``V`` and estimate norms use the estimates the command at ``t_k`` was computed with.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from .failures import FailureInjector
from .lyapunov import ideal_estimates, lyapunov
from .plant import Plant

__all__ = ["rk4_step", "integrate_fixed", "hold_period", "SimResult", "simulate"]


def rk4_step(f: Callable, t: float, x: np.ndarray, h: float) -> np.ndarray:
    """One classical Runge-Kutta step of ``x' = f(t, x)`` from ``t`` to ``t + h``."""
    k1 = f(t, x)
    k2 = f(t + 0.5 * h, x + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, x + 0.5 * h * k2)
    k4 = f(t + h, x + h * k3)
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def integrate_fixed(f: Callable, x0, t0: float, t1: float, steps: int) -> np.ndarray:
    """Integrate ``x' = f(t, x)`` over ``[t0, t1]`` with ``steps`` RK4 steps; final state."""
    x = np.asarray(x0, dtype=float)
    h = (t1 - t0) / steps
    for k in range(steps):
        x = rk4_step(f, t0 + k * h, x, h)
    return x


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
    V : (N,) ndarray or None
        Lyapunov function (4.7) of docs/algorithms.md, when requested.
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


def hold_period(rhs: Callable, injector, u, x, t: float, h: float, substeps: int, prev,
                torque: Optional[Callable] = None):
    """One control period of the zero-order hold: ``substeps`` RK4 steps of length ``h`` from
    ``t``, each split at the failure instants inside it (docs/algorithms.md, section 7).

    Parameters
    ----------
    rhs : callable
        ``rhs(x, tau) -> dx/dt``.
    injector : FailureInjector or CoopInjector
        Turns the held command ``u`` into the applied actuator torques (``activate``,
        ``apply``, ``next_time``).
    u : (M,) ndarray
        Held command.
    x : ndarray
        State at ``t``.
    prev : (M,) ndarray or None
        Torques applied before ``t`` (what a ``lock`` failure keeps).
    torque : callable, optional
        Applied actuator torques to the ``tau`` of ``rhs`` (e.g. summed per joint); identity
        when left out.

    Returns
    -------
    (x, prev)
        State at ``t + substeps h`` and the torques applied last.
    """
    for s in range(substeps):
        a, b = t + s * h, t + (s + 1) * h
        while True:
            injector.activate(a, prev, u)
            applied = injector.apply(u)
            tau = applied if torque is None else torque(applied)
            stop = min(b, injector.next_time(a))
            x = rk4_step(lambda _t, y: rhs(y, tau), a, x, stop - a)
            prev = applied
            if stop >= b - 1e-15:
                break
            a = stop
    return x, prev


def simulate(plant: Plant, controller, trajectory: Callable, events, duration: float,
             dt: float, substeps: int = 4, x0: Optional[np.ndarray] = None,
             theta_true: Optional[np.ndarray] = None, progress: bool = False,
             label: str = "", noise=None) -> SimResult:
    """Run the sampled closed loop.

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
    n, M = plant.n, plant.n_act
    N = int(round(duration / dt))
    substeps = max(1, int(substeps))
    h = dt / substeps
    injector = FailureInjector(events, plant.actuators)
    if noise is not None:
        noise.reset()
    if x0 is None:
        q_start, qd_start, _ = trajectory(0.0)
        x0 = np.concatenate([q_start, qd_start])
    x = np.asarray(x0, dtype=float).copy()
    want_V = theta_true is not None and hasattr(controller, "Gamma")
    logs = {k: np.empty((N, n)) for k in ("q", "qd", "q_ref", "qd_ref", "e", "r")}
    u_cmd_log, u_act_log = np.empty((N, M)), np.empty((N, M))
    failed_log = np.zeros((N, M), dtype=bool)
    th_norm, th_abs, p_log = np.empty((N, M)), np.empty((N, M)), np.empty((N, M))
    V = np.empty(N) if want_V else None
    lam = np.asarray(controller.lam, dtype=float)
    prev_applied = None
    ideal_key = None
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=N, desc=label or "simulate", unit="step", mininterval=0.5,
                   leave=False)
    for k in range(N):
        t = k * dt
        q, qd = x[:n], x[n:]
        q_ref, qd_ref, qdd_ref = trajectory(t)
        theta_before, p_before = controller.theta_hat, controller.p_hat
        q_meas, qd_meas = (q, qd) if noise is None else noise.measure(q, qd)
        u = np.asarray(controller.step(q_meas, qd_meas, q_ref, qd_ref, qdd_ref), dtype=float)
        injector.activate(t, prev_applied, u)
        e = q - q_ref
        r = (qd - qd_ref) + lam * e
        if want_V:
            key = (injector.failed.tobytes(), injector.stuck.tobytes())
            if key != ideal_key:  # the ideal estimates change only with the failure pattern
                ts, ps = ideal_estimates(theta_true, plant.actuators, injector.failed,
                                         injector.stuck, controller.Gamma, controller.gamma)
                ideal_key = key
            V[k] = lyapunov(r, plant.mass_matrix(q), theta_before, p_before, ts, ps,
                            controller.Gamma, controller.gamma)
        for name, val in (("q", q), ("qd", qd), ("q_ref", q_ref), ("qd_ref", qd_ref), ("e", e),
                          ("r", r)):
            logs[name][k] = val
        u_cmd_log[k] = u
        u_act_log[k] = injector.apply(u)
        failed_log[k] = injector.failed
        th_norm[k] = np.linalg.norm(theta_before, axis=1)
        th_abs[k] = np.abs(theta_before).max(axis=1)
        p_log[k] = p_before
        x, prev_applied = hold_period(plant.rhs, injector, u, x, t, h, substeps, prev_applied,
                                      plant.joint_torque)
        if bar is not None and (k + 1) % 200 == 0:
            bar.update(200)
    if bar is not None:
        bar.update(N - bar.n)
        bar.close()
    return SimResult(t=np.arange(N) * dt, u_cmd=u_cmd_log, u_act=u_act_log, failed=failed_log,
                     theta_norm=th_norm, p_hat=p_log, V=V,
                     theta_hat_final=controller.theta_hat, p_hat_final=controller.p_hat,
                     actuators=plant.actuators, events=list(injector.events), dt=dt,
                     label=label, theta_abs=th_abs, x_final=x, **logs)
