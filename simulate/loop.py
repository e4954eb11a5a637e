"""The sampled closed loop of both model kinds: RK4 plant, sampled controller, failure events.

:func:`sampled_loop` is the one loop skeleton (measure, controller step, inject failures, log,
hold the period); a per-kind *recorder* supplies what differs: :class:`simulate.arm.loop.
ArmRecorder` (joint space, one arm) and :class:`simulate.system.loop.SystemRecorder` (task
space, a cooperating system).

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
  A failure ``profile`` makes a failed torque a known function of time, evaluated at every
  RK4 stage (not held over the period).
- With a :class:`~simulate.noise.MeasurementNoise` the controller reads the noisy measurement
  of ``(q, qd)`` drawn at each tick; the logged state and errors are the true ones.
- Samples are logged at the control ticks, ``t_k`` for ``k = 0 .. N - 1`` with
  ``N = round(duration / dt)``; the logged applied torque is the one applied right after
  ``t_k``; ``V`` and estimate norms use the estimates the command at ``t_k`` was computed with.
"""

from __future__ import annotations

from typing import Callable, Optional

import numpy as np

__all__ = ["rk4_step", "integrate_fixed", "hold_period", "sampled_loop"]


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
            if getattr(injector, "time_varying", False):  # a failure profile: tau(t)
                x = rk4_step(lambda t_, y: rhs(y, injector.apply(u, t_) if torque is None
                                               else torque(injector.apply(u, t_))),
                             a, x, stop - a)
                applied = injector.apply(u, stop)
            else:
                x = rk4_step(lambda _t, y: rhs(y, tau), a, x, stop - a)
            prev = applied
            if stop >= b - 1e-15:
                break
            a = stop
    return x, prev




def sampled_loop(recorder, controller, injector, x, n_ticks: int, dt: float, substeps: int,
                 progress: bool = False, label: str = ""):
    """Run ``n_ticks`` control periods of the sampled closed loop (the module docstring).

    At every tick ``t_k = k dt``: ``x = recorder.settle(x)``; ``(readings, ref) =
    recorder.observe(k, t, x, controller)`` (what the controller reads, the reference, and
    whatever the recorder logs before the step); ``u = controller.step(*readings, *ref)``;
    ``injector.activate(t, prev, u)``; ``recorder.record(k, t, x, ref, u, injector)`` (a false
    return ends the run, e.g. on non-finite values); then :func:`hold_period` on
    ``recorder.rhs`` and ``recorder.torque``.

    Parameters
    ----------
    recorder : object
        ``settle``, ``observe``, ``record``, ``rhs(x, tau)`` and ``torque`` (callable or
        ``None``), see above.
    controller : object
        ``step(*readings, *ref) -> (M,)`` actuator commands (N m).
    injector : FailureInjector or CoopInjector
    x : ndarray
        State at ``t = 0``.
    n_ticks : int
        Control periods to run.
    dt : float
        Control period (s).
    substeps : int
        RK4 steps per period (>= 1).
    progress : bool
        A tqdm bar.
    label : str
        The bar's name.

    Returns
    -------
    x : ndarray
        State at the end (after the last completed period; at the stopping tick otherwise).
    """
    substeps = max(1, int(substeps))
    h = dt / substeps
    prev = None
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=n_ticks, desc=label or "simulate", unit="step", mininterval=0.5,
                   leave=False)
    for k in range(n_ticks):
        t = k * dt
        x = recorder.settle(x)
        readings, ref = recorder.observe(k, t, x, controller)
        u = np.asarray(controller.step(*readings, *ref), dtype=float)
        injector.activate(t, prev, u)
        if not recorder.record(k, t, x, ref, u, injector):
            break
        x, prev = hold_period(recorder.rhs, injector, u, x, t, h, substeps, prev,
                              recorder.torque)
        if bar is not None and (k + 1) % 200 == 0:
            bar.update(200)
    if bar is not None:
        bar.update(n_ticks - bar.n)
        bar.close()
    return x
