"""Robustness sweep and long noisy runs of the default concurrent controller.

:func:`sweep` (can the sampled loop run away?): for one robot, default gains at
the control period, ``theta0 = 0.7 theta``, random references inside the joint ranges (within
:data:`REFERENCE_SPEED_SHARE` of the description's velocity limits), random failure draws
(stuck actuators on distinct joints, stuck torque up to ``stuck_fraction`` of the joint's peak
gravity torque over its range, at random times), each judged by the campaign's feasibility
rule (:mod:`simulate.feasibility`; infeasible draws are run and marked, and
:func:`summarize` counts them apart), initial offsets per joint from rest (:data:`OFFSETS`),
and a model-error axis: a point payload on the last link of the plant (``payloads``: shares
of a stated mass, by default the last link's own, or :func:`payload_capacity`, what the arm
can hold; 5 cm out along its frame's z axis, the flange axis of a DH arm), which the
controller's model and ``theta0`` do not have. Each row carries the start-up figures of
:func:`motion_figures` (peak speed over the velocity limit, peak error over the offset).
:func:`long_run` (do the estimates drift under noise?): long runs with measurement noise, the
estimates' sizes per window. Both return plain rows; :func:`format_rows` prints them.
``python -m benchmarks.robustness`` (``make sweep``, ``make noise``) runs the full versions;
tests/simulate/test_sweep.py a short one. See docs/controller_defaults.md.

Backends: ``backend="python"`` runs :func:`simulate.arm.loop.simulate` with the numpy
controller (:func:`default_controller`, or ``make_controller``); ``backend="c"`` runs the same
loop in C (:mod:`simulate.fastloop`) with the robot's generated controller given the same
options (:func:`simulate.fastloop.make_controller`) and the generated forward dynamics as the
plant, 100 times faster or more. ``"auto"`` (the default) takes ``"c"`` when a C compiler is
there, the robot's plant is the generated one and no ``make_controller`` is given. Both give
the same figures (the two controllers agree to rounding, tests/simulate/test_fastloop.py).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Callable, Optional, Sequence

import numpy as np

from . import fastloop
from .controllers import concurrent_controller
from .failures import FailureEvent
from .feasibility import infeasible_joints, model_torques
from .gains import controller_options, robot_limits, robot_velocity_limits
from .arm.loop import simulate
from .arm.plant import Plant
from .noise import MeasurementNoise
from .trajectories import SumOfSines

__all__ = ["random_reference", "peak_gravity", "random_failures", "draw_infeasible",
           "controller_limits", "feasible_stuck", "sweep", "long_run", "summarize",
           "format_rows", "default_controller", "payload_theta", "payload_capacity",
           "motion_figures", "PAYLOAD_COM", "OFFSETS", "REFERENCE_SPEED_SHARE"]

#: Where the sweep's payload sits in the last link's frame (m): on its z axis, 5 cm out.
PAYLOAD_COM = (0.0, 0.0, 0.05)
#: The sweep's initial offsets per joint from rest (rad or m): none, and 0.02 to 0.2.
OFFSETS = (0.0, 0.02, 0.05, 0.1, 0.2)
#: Share of a joint's velocity limit that the sweep's references may take.
REFERENCE_SPEED_SHARE = 0.7
#: Reference samples of the feasibility rule over a sweep run (as the campaign's).
FEASIBILITY_SAMPLES = 400


def payload_theta(robot, mass: Optional[float], share: float, com=PAYLOAD_COM):
    """``(theta_true (p,), kg)``: the nominal parameters with a point payload of ``share``
    times ``mass`` (kg; ``None``: the last link's nominal mass) at ``com`` (m, last link's
    frame) added to the last link (:func:`simulate.model_error.add_payload`)."""
    from .model_error import add_payload
    names = list(robot.param_names)
    if mass is None:
        mass = float(robot.theta_nominal[names.index(f"m_{robot.n}")])
    kg = float(share) * float(mass)
    if kg == 0.0:
        return np.asarray(robot.theta_nominal, dtype=float), 0.0
    return add_payload(robot.theta_nominal, names, {"mass": kg, "com": list(com)},
                       robot.n), kg


def _ranges(robot):
    lower, upper, _ = robot_limits(robot.name, robot.n)
    lo = np.where(np.isfinite(lower), lower, -np.pi)
    hi = np.where(np.isfinite(upper), upper, np.pi)
    return lo, hi


def random_reference(robot, rng, amplitude: float = 0.5, v_max=None,
                     speed_share: float = REFERENCE_SPEED_SHARE) -> SumOfSines:
    """Three sines per joint around the middle of its range, within 30 % of its half-span
    (at most ``amplitude`` rad or m in all), frequencies 0.15-1.2 Hz, random phases.

    Parameters
    ----------
    robot : RobotModel
    rng : numpy.random.Generator
        Draws ``3 n`` frequencies then ``3 n`` phases (the same draws whatever ``v_max``).
    amplitude : float
        rad or m.
    v_max : (n,) array_like, optional
        Velocity limits (rad/s or m/s, ``nan``: none). Where given, a joint's amplitudes are
        scaled down so that its speed bound ``sum_k 2 pi f_k a_k`` stays within
        ``speed_share`` of the limit (an executable reference; the rest of the limit is for
        the approach, cf. the rule's ``e_limit = 0.3 v_max / lambda``).
    speed_share : float
        Share of the velocity limit the reference may take.
    """
    lo, hi = _ranges(robot)
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    amp = np.minimum(0.3 * half, amplitude)[:, None] * np.array([0.55, 0.3, 0.15])
    freq = rng.uniform(0.15, 1.2, amp.shape)
    phase = rng.uniform(0, 2 * np.pi, amp.shape)
    if v_max is not None:
        bound = np.sum(2 * np.pi * freq * amp, axis=1)
        cap = speed_share * np.asarray(v_max, dtype=float)
        scale = np.where(np.isfinite(cap) & (bound > cap), cap / np.maximum(bound, 1e-300), 1.0)
        amp = amp * scale[:, None]
    return SumOfSines(mid, amp, freq, phase)


def peak_gravity(robot, samples: int = 200, seed: int = 0) -> np.ndarray:
    """Per-joint ``max |g_i(q)|`` over configurations drawn in the joint ranges (N m or N)."""
    lo, hi = _ranges(robot)
    z = np.zeros(robot.n)
    Q = np.random.default_rng(seed).uniform(lo, hi, (samples, robot.n))
    return np.max([np.abs(robot.regressor(q, z, z, z) @ robot.theta_nominal) for q in Q],
                  axis=0)


def payload_capacity(robot, actuators=None, dt: float = 1e-3) -> Optional[float]:
    """What the arm can hold (kg): the gain rule's payload bound ``M``
    (``robot_defaults(...)["rule"]["payload"]["mass_max"]``: stated by the description, else
    derived from its effort limits, :func:`runtime.concurrent_gains.payload_bound`); ``None``
    when the description states neither."""
    from .gains import robot_defaults
    mass = robot_defaults(robot, dt, actuators)["rule"]["payload"]["mass_max"]
    return None if mass is None else float(mass)


def random_failures(robot, actuators, rng, count: int, t_range, stuck_fraction: float = 0.5,
                    g_peak=None) -> list:
    """``count`` stuck actuators on distinct joints with at least two actuators.

    Drawn without regard to the effort limits; :func:`draw_infeasible` applies the
    feasibility rule (:mod:`simulate.feasibility`) to a draw, and :func:`sweep` counts the
    infeasible ones apart."""
    g_peak = peak_gravity(robot) if g_peak is None else g_peak
    joints = [i for i, m in enumerate(actuators) if m >= 2]
    chosen = rng.choice(joints, size=min(count, len(joints)), replace=False)
    return [FailureEvent(joint=int(i) + 1, actuator=int(rng.integers(1, actuators[i] + 1)),
                         time=float(rng.uniform(*t_range)), mode="stuck",
                         value=float(rng.uniform(-stuck_fraction, stuck_fraction) * g_peak[i]))
            for i in sorted(chosen)]


def controller_limits(robot, actuators, dt: float, options: Optional[dict] = None):
    """``(M,)`` per-actuator limits of the controller the sweep builds (N m or N; the rule's
    ``u_max``, or that of ``options``), ``None`` when it does not saturate."""
    u_max = controller_options(robot, dt, actuators, None, options).get("u_max")
    if u_max is None:
        return None
    return np.broadcast_to(np.asarray(u_max, dtype=float), (int(sum(actuators)),)).copy()


def draw_infeasible(robot, actuators, events, trajectory, theta_true, duration: float,
                    u_max, samples: int = FEASIBILITY_SAMPLES) -> list:
    """Joints (1-based) where a failure draw is infeasible by the campaign's rule.

    Parameters
    ----------
    robot : RobotModel
    actuators : sequence of int
    events : list of FailureEvent
    trajectory : callable
        The run's reference, ``t -> (q, qd, qdd)``.
    theta_true : (p,) array_like
        The plant's parameters (with the payload), for the model torques.
    duration : float
        Run length (s); the rule samples the reference at ``samples`` times over it.
    u_max : (M,) array_like or None
        Per-actuator limits (N m or N), :func:`controller_limits`.

    Returns
    -------
    list of int
        :func:`simulate.feasibility.infeasible_joints` (empty: feasible).
    """
    if not events or u_max is None:
        return []
    times = np.linspace(0.0, duration, samples)
    tau = model_torques(robot.regressor, theta_true, trajectory, times)
    return infeasible_joints([e.as_dict() for e in events], times, tau, actuators, u_max)


def motion_figures(speed, peak_error: float, offset: float, v_max) -> dict:
    """Start-up figures of one run.

    Parameters
    ----------
    speed : (n,) array_like
        Peak ``|q_dot_i|`` over the run (rad/s or m/s).
    peak_error : float
        Largest ``|e_i|`` over the run and the joints (rad or m).
    offset : float
        Initial offset (rad or m).
    v_max : (n,) array_like
        Velocity limits (``nan``: none).

    Returns
    -------
    dict
        ``peak_speed`` (max over joints), ``speed_ratio`` (max ``speed_i / v_max,i`` over the
        joints with a limit; ``nan`` without), ``peak_error``, ``error_ratio``
        (``peak_error / offset``; ``nan`` at offset 0).
    """
    speed = np.asarray(speed, dtype=float)
    ratio = speed / np.asarray(v_max, dtype=float)
    has = np.isfinite(np.asarray(v_max, dtype=float))
    return {"peak_speed": float(np.max(speed)),
            "speed_ratio": float(np.max(ratio[has])) if has.any() else float("nan"),
            "peak_error": float(peak_error),
            "error_ratio": float(peak_error / offset) if offset > 0 else float("nan")}


def default_controller(robot, actuators, theta0, dt, rule=None, **over):
    """:class:`NumpyConcurrentController` with the robot's defaults (``over`` overrides;
    ``rule`` overrides constants of the gain rule, e.g. ``{"velocity_noise": 1e-2}``)."""
    opts = controller_options(robot, dt, actuators, rule, over)
    robot = dataclasses.replace(robot, actuators=tuple(int(m) for m in actuators))
    return concurrent_controller("oracle", robot, theta0, dt, opts)


def _backend(backend: str, robot, make_controller) -> str:
    """``"c"`` or ``"python"`` for the requested ``backend`` (see the module docstring)."""
    if backend == "auto":
        ok = (make_controller is None and robot.plant_backend == "generated"
              and fastloop.c_available())
        return "c" if ok else "python"
    if backend not in ("c", "python"):
        raise ValueError(f"backend must be 'auto', 'c' or 'python', got {backend!r}")
    if backend == "c" and make_controller is not None:
        raise ValueError("make_controller is for the python backend; pass options instead")
    return backend


def _one_c(robot, package, actuators, options, traj, events, duration, dt, substeps, offset,
           window, theta_true=None, v_max=None):
    ctrl = fastloop.make_controller(package, robot, actuators, 0.7 * robot.theta_nominal, dt,
                                    **options)
    q0, _, _ = traj(0.0)
    x0 = np.concatenate([q0 + offset, np.zeros(robot.n)])
    N = int(round(duration / dt))
    tail = min(N, int(round(window / dt)))
    blocks = [N - tail, N] if tail < N else [N]
    with np.errstate(all="ignore"):
        res = fastloop.run(package, ctrl, traj, events, duration, dt, substeps, x0=x0,
                           theta_true=robot.theta_nominal if theta_true is None else theta_true,
                           blocks=blocks, log=True)
    finite = res.finite and bool(np.all(np.isfinite(res.theta_hat_final)))
    err = res.e_max[-1] if finite else np.full(robot.n, np.inf)
    v_max = np.full(robot.n, np.nan) if v_max is None else v_max
    speed = np.nanmax(np.abs(res.x_log[:, robot.n:]), axis=0) if finite else \
        np.full(robot.n, np.inf)
    peak = float(np.nanmax(res.e_max)) if finite else float("inf")
    return res, {**motion_figures(speed, peak, offset, v_max),
                 "final_max": float(err.max()), "worst_joint": int(np.argmax(err)) + 1,
                 "finite": finite, "peak_u": float(np.nanmax(res.u_abs)),
                 "theta_abs_max": float(np.nanmax(np.abs(res.theta_hat_final))),
                 "theta_norm_max": float(np.nanmax(res.theta_norm)),
                 "p_abs_max": float(np.nanmax(res.p_abs)), "seconds": res.seconds}


def _one(robot, plant, actuators, make_controller, traj, events, duration, dt, substeps,
         offset, window, noise=None, v_max=None):
    ctrl = make_controller(robot, actuators, 0.7 * robot.theta_nominal, dt)
    q0, _, _ = traj(0.0)
    x0 = np.concatenate([q0 + offset, np.zeros(robot.n)])
    t0 = time.perf_counter()
    with np.errstate(all="ignore"):
        res = simulate(plant, ctrl, traj, events, duration, dt, substeps, x0=x0, noise=noise)
    last = res.t >= res.t[-1] + dt - window - 1e-12
    finite = bool(np.all(np.isfinite(res.e)) and np.all(np.isfinite(res.theta_hat_final)))
    err = np.abs(res.e[last]).max(axis=0) if finite else np.full(robot.n, np.inf)
    v_max = np.full(robot.n, np.nan) if v_max is None else v_max
    speed = np.abs(res.qd).max(axis=0) if finite else np.full(robot.n, np.inf)
    peak = float(np.abs(res.e).max()) if finite else float("inf")
    return res, {**motion_figures(speed, peak, offset, v_max),
                 "final_max": float(err.max()), "worst_joint": int(np.argmax(err)) + 1,
                 "finite": finite, "peak_u": float(np.nanmax(np.abs(res.u_cmd))),
                 "theta_abs_max": float(np.nanmax(np.abs(res.theta_hat_final))),
                 "theta_norm_max": float(np.nanmax(res.theta_norm)),
                 "p_abs_max": float(np.nanmax(np.abs(res.p_hat))),
                 "seconds": time.perf_counter() - t0}


def sweep(robot, dt: float = 1e-3, duration: float = 30.0, references: int = 2,
          draws: int = 2, offsets: Sequence[float] = OFFSETS,
          failures: int = 3, stuck_fraction: float = 0.5, actuators=None, substeps: int = 2,
          seed: int = 0, window: float = 2.0, make_controller: Optional[Callable] = None,
          progress: Optional[Callable] = None, options: Optional[dict] = None,
          backend: str = "auto", package=None, payloads: Sequence[float] = (0.0,),
          payload_mass: Optional[float] = None) -> list:
    """Rows of the sweep, one per (payload, reference, failure draw or none, offset).

    Parameters
    ----------
    robot : RobotModel
    dt, duration : float
        Control period and run length (s).
    references, draws : int
        Random references, and random failure draws per reference (plus one run without).
    offsets : sequence of float
        Initial offset added to every joint (rad or m), from rest; default :data:`OFFSETS`.
    failures : int
        Stuck actuators per draw, on distinct joints; at random times in the first half of
        the run (``[1, duration / 2]`` s), so that the last ``window`` seconds measure the
        state after re-convergence. Every draw is run; one the feasibility rule rejects
        (:func:`draw_infeasible`, the campaign's rule against the controller's limits and
        the plant's torques along the reference) is marked ``feasible = False``.
    actuators : sequence of int, optional
        Overrides the description's actuator counts (a simulation assumption).
    make_controller : callable, optional
        ``(robot, actuators, theta0, dt) -> controller``; default :func:`default_controller`
        (python backend only).
    progress : callable, optional
        Called with each finished row.
    options : dict, optional
        Overrides of the default options (``None`` turns one off), for either backend.
    backend : {"auto", "c", "python"}
        See the module docstring.
    package : module, optional
        Generated package for the C backend; default :func:`simulate.fastloop.package_for`.
    payloads : sequence of float
        Shares of ``payload_mass`` on the plant's last link (:func:`payload_theta`); the
        controller keeps ``theta0 = 0.7 theta_nominal`` and its nominal-model defaults.
    payload_mass : float, optional
        kg; default the last link's nominal mass (:func:`payload_capacity`: what the arm
        can hold).

    Returns
    -------
    list of dict
        ``robot, payload (kg), payload_share, reference, failures (list), feasible,
        infeasible_joints, offset, final_max, worst_joint, finite, peak_u, theta_abs_max,
        theta_norm_max, p_abs_max, seconds`` and the figures of :func:`motion_figures`
        (``peak_speed, speed_ratio, peak_error, error_ratio``).
    """
    acts = tuple(robot.actuators if actuators is None else actuators)
    robot = dataclasses.replace(robot, actuators=acts)
    options = dict(options or {})
    backend = _backend(backend, robot, make_controller)
    v_max = robot_velocity_limits(robot.name, robot.n)
    if backend == "c":
        package = package or fastloop.package_for(robot.name, acts)
    else:
        make_controller = make_controller or (
            lambda rb, a, th0, dt_: default_controller(rb, a, th0, dt_, **options))
    u_max = controller_limits(robot, acts, dt, options)   # a make_controller's: the defaults'
    rows = []
    for share in payloads:
        theta_true, kg = payload_theta(robot, payload_mass, share)
        plant = Plant(robot.make_dynamics(theta_true), acts) if backend != "c" else None
        run = (lambda *a, th=theta_true: _one_c(robot, package, acts, options, *a, th, v_max)) \
            if backend == "c" else \
            (lambda *a, pl=plant: _one(robot, pl, acts, make_controller, *a, v_max=v_max))
        case = {"theta_true": theta_true, "u_max": u_max, "kg": kg, "share": float(share),
                "v_max": v_max}
        rows += _sweep_references(robot, acts, run, references, draws, offsets, failures,
                                  stuck_fraction, duration, dt, substeps, window, seed,
                                  progress, case)
    return rows


def _sweep_references(robot, acts, run, references, draws, offsets, failures, stuck_fraction,
                      duration, dt, substeps, window, seed, progress, case) -> list:
    """The rows of one payload (``case``: its ``theta_true``, ``u_max``, ``kg``, ``share``,
    ``v_max``, the velocity limits the references keep within :data:`REFERENCE_SPEED_SHARE`):
    the same references and failure draws for every payload (the generator restarts from
    ``seed``); each draw checked by the feasibility rule on that payload's plant."""
    rng = np.random.default_rng(seed)
    g_peak = peak_gravity(robot)
    rows = []
    for k in range(references):
        traj = random_reference(robot, rng, v_max=case["v_max"])
        sets = [[]] + [random_failures(robot, acts, rng, failures,
                                       (1.0, 0.5 * duration), stuck_fraction, g_peak)
                       for _ in range(draws)]
        for events in sets:
            bad = draw_infeasible(robot, acts, events, traj, case["theta_true"], duration,
                                  case["u_max"])
            for off in offsets:
                _, row = run(traj, events, duration, dt, substeps, off, window)
                row.update(robot=robot.name, payload=case["kg"], payload_share=case["share"],
                           reference=k, offset=float(off), feasible=not bad,
                           infeasible_joints=bad,
                           failures=[(e.joint, e.actuator, round(e.time, 2), round(e.value, 3))
                                     for e in events])
                rows.append(row)
                if progress is not None:
                    progress(row)
    return rows


def feasible_stuck(robot, acts, traj, horizon: float, u_max=None) -> FailureEvent:
    """One actuator stuck at 0.3 times its joint's peak gravity torque from 2 s, on the joint
    of largest gravity torque among those where that failure is feasible by the campaign's
    rule (:func:`simulate.feasibility.infeasible_joints`: the other actuators carry the
    reference's nominal torque less the stuck one within 90 % of their limits, sampled every
    50 ms over ``horizon`` s); every joint with two or more actuators when none is.

    Parameters
    ----------
    robot : RobotModel
    acts : sequence of int
    traj : callable
        Reference, ``t -> (q, qd, qdd)``.
    horizon : float
        s.
    u_max : (M,) array_like, optional
        Per-actuator limits (N m or N); default the controller's (:func:`controller_limits`
        at 1 ms with the default options).
    """
    g = peak_gravity(robot)
    u_max = controller_limits(robot, acts, 1e-3) if u_max is None else u_max
    times = np.arange(0.0, horizon, 0.05)
    tau = model_torques(robot.regressor, robot.theta_nominal, traj, times)
    m = np.asarray(acts)

    def event(i):
        return FailureEvent(joint=i + 1, actuator=1, time=2.0, mode="stuck",
                            value=float(0.3 * g[i]))
    ok = np.array([m[i] >= 2 and not infeasible_joints([event(i).as_dict()], times, tau,
                                                       acts, u_max)
                   for i in range(robot.n)])
    if not ok.any():
        ok = m >= 2
    return event(int(np.argmax(np.where(ok, g, -1.0))))


#: The former name of :func:`feasible_stuck`.
_feasible_stuck = feasible_stuck


def long_run(robot, noise: MeasurementNoise, duration: float = 3600.0, window: float = 600.0,
             dt: float = 1e-3, failures=None, actuators=None, substeps: int = 1,
             make_controller: Optional[Callable] = None, seed: int = 0,
             progress: Optional[Callable] = None, options: Optional[dict] = None,
             backend: str = "auto", package=None, rule: Optional[dict] = None) -> dict:
    """One long noisy run: per window, ``max |theta_hat|``, ``max |p_hat|`` and ``max |e|``.

    Parameters
    ----------
    robot : RobotModel
    noise : MeasurementNoise
    duration, window : float
        Run length and window length (s).
    failures : list of FailureEvent, optional
        Default: one stuck actuator at 2 s, stuck at 0.3 times its joint's peak gravity
        torque, on the joint of largest gravity torque whose other actuators can carry the
        reference's torque with it within their effort limits (:func:`feasible_stuck`).
    make_controller, options, backend, package
        As for :func:`sweep`.
    progress : callable, optional
        Called after each window with ``(index, theta, p, e)``, that window's figures.
    rule : dict, optional
        Constants of the gain rule, e.g. ``{"velocity_noise": noise.qd}`` to state the rate
        noise to the rule (docs/controller_defaults.md).

    Returns
    -------
    dict
        ``theta`` (max abs entry of any theta_hat_ij), ``p`` (max abs p_hat_ij), ``e`` (max
        abs tracking error), each a list with one value per window, plus ``failures``,
        ``backend`` (the one used), ``seconds`` (wall clock) and ``steps`` (control periods).
    """
    acts = tuple(robot.actuators if actuators is None else actuators)
    robot = dataclasses.replace(robot, actuators=acts)
    options = dict(options or {})
    backend = _backend(backend, robot, make_controller)
    traj = random_reference(robot, np.random.default_rng(seed))
    if failures is None:
        failures = [feasible_stuck(robot, acts, traj, min(duration, 600.0),
                                   controller_limits(robot, acts, dt, options))]
    theta0 = 0.7 * robot.theta_nominal
    if backend == "c":
        package = package or fastloop.package_for(robot.name, acts)
        ctrl = fastloop.make_controller(package, robot, acts, theta0, dt, rule=rule, **options)
    else:
        plant = Plant(robot.make_dynamics(robot.theta_nominal), acts)
        ctrl = (make_controller(robot, acts, theta0, dt) if make_controller else
                default_controller(robot, acts, theta0, dt, rule=rule, **options))
    out = {"theta": [], "p": [], "e": [], "failures": [e.as_dict() for e in failures],
           "backend": backend, "seconds": 0.0}
    q0, qd0, _ = traj(0.0)
    x = np.concatenate([q0, qd0])
    wall = time.perf_counter()
    for w in range(int(round(duration / window))):
        t0 = w * window
        evs = [dataclasses.replace(e, time=max(e.time - t0, 0.0)) for e in failures]
        wnoise = dataclasses.replace(noise, seed=noise.seed + w)
        with np.errstate(all="ignore"):
            if backend == "c":
                res = fastloop.run(package, ctrl, traj, evs, window, dt, substeps, x0=x,
                                   noise=wnoise, theta_true=robot.theta_nominal, t0=t0)
                figures = (res.theta_abs, res.p_abs, res.e_max)
            else:
                res = simulate(plant, ctrl, lambda t, t0=t0: traj(t + t0), evs, window, dt,
                               substeps, x0=x, noise=wnoise)
                figures = (res.theta_abs, np.abs(res.p_hat), np.abs(res.e))
        for key, val in zip(("theta", "p", "e"), figures):
            out[key].append(float(np.nanmax(val)))
        if progress is not None:
            progress(w, out["theta"][-1], out["p"][-1], out["e"][-1])
        x = res.x_final
        if not np.all(np.isfinite(x)):
            break
    out["seconds"] = time.perf_counter() - wall
    out["steps"] = int(round(len(out["theta"]) * window / dt))
    return out


def summarize(rows) -> list:
    """Per robot, payload (kg) and case (no failure / failures): runs, diverged, infeasible
    draws, and over the feasible runs the worst final error with its joint and offset, the
    largest speed over the velocity limit and peak error over the offset (runs with an
    offset), peak torque, largest estimates.

    Returns
    -------
    list of dict
        ``robot, payload, payload_share, failures ("none" or "stuck"), runs, diverged,
        infeasible, worst_final, worst_joint, worst_offset, worst_draw, speed_ratio,
        error_ratio, peak_speed, peak_u, theta_abs_max, p_abs_max`` (``nan`` where no
        feasible run, or no velocity limit, gives a figure).
    """
    out = []
    keys = dict.fromkeys((r["robot"], r.get("payload", 0.0)) for r in rows)
    for name, kg in keys:
        for case, pick in (("none", lambda r: not r["failures"]),
                           ("stuck", lambda r: bool(r["failures"]))):
            sel = [r for r in rows if r["robot"] == name and r.get("payload", 0.0) == kg
                   and pick(r)]
            if sel:
                out.append(_summary(sel, name, kg, case))
    return out


def _nanmax(values) -> float:
    """Largest value, ``nan`` entries left out (``inf`` kept); ``nan`` when none is left."""
    vals = [v for v in values if np.isfinite(v) or v == np.inf]
    return float(max(vals)) if vals else float("nan")


def _summary(sel, name, kg, case) -> dict:
    """One row of :func:`summarize` from its runs ``sel``."""
    ok = [r for r in sel if r.get("feasible", True)]
    worst = max(ok, key=lambda r: r["final_max"]) if ok else {}
    return {"robot": name, "payload": kg, "payload_share": sel[0].get("payload_share", 0.0),
            "failures": case, "runs": len(sel),
            "diverged": sum(not r["finite"] for r in sel),
            "infeasible": len(sel) - len(ok),
            "worst_final": worst.get("final_max", float("nan")),
            "worst_joint": worst.get("worst_joint", "-"),
            "worst_offset": worst.get("offset", "-"), "worst_draw": worst.get("failures"),
            "speed_ratio": _nanmax(r.get("speed_ratio", np.nan) for r in ok),
            "error_ratio": _nanmax(r.get("error_ratio", np.nan) for r in ok),
            "peak_speed": _nanmax(r.get("peak_speed", np.nan) for r in ok),
            "peak_u": max(r["peak_u"] for r in sel),
            "theta_abs_max": max(r["theta_abs_max"] for r in sel),
            "p_abs_max": max(r["p_abs_max"] for r in sel)}


def format_rows(rows, columns: Sequence[str]) -> str:
    """A plain-text table of ``rows`` (dicts) with the given columns."""
    def fmt(v):
        if isinstance(v, float):
            return f"{v:.3g}" if not np.isnan(v) else "-"
        return str(v)
    cells = [[fmt(r.get(c, "")) for c in columns] for r in rows]
    widths = [max(len(c), *(len(x[i]) for x in cells)) if cells else len(c)
              for i, c in enumerate(columns)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(columns, widths))]
    lines.append("-" * len(lines[0]))
    lines += ["  ".join(x.ljust(w) for x, w in zip(row, widths)) for row in cells]
    return "\n".join(lines)
