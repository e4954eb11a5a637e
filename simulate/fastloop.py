"""The closed loop of :func:`simulate.arm.loop.simulate`, run in C for long concurrent runs.

:func:`run` integrates N control periods entirely in compiled code (``fastloop.c`` next to this
module, built on first use with the compiler helpers of :mod:`runtime.build`): the generated
concurrent controller of a robot's package (``<robot>_concurrent_step`` on the state struct
of a ``ConcurrentController`` of that package, so exactly the generated controller with the
gains it was constructed with), the zero-order-hold command, the RK4 plant with ``substeps``
steps per period on the package's ``<robot>_forward_dynamics`` at the true parameters, and
failure events. The timing model is that of :mod:`simulate.loop`, step for step:

- the controller reads the state (plus noise) at ``t_k = k dt``; its command is held on
  ``[t_k, t_{k+1})``;
- a failure instant strictly inside a sub-step splits it, so each event takes effect at its
  own time, not rounded to the grid (events within 1e-12 s of a segment start act on that
  segment); modes ``stuck``, ``lock``, ``float``, ``weak`` and failure profiles
  (evaluated at each RK4 stage) as :class:`~simulate.failures.FailureInjector`;
- measurement noise: the additive draws of :class:`~simulate.noise.MeasurementNoise`
  (:meth:`~simulate.noise.MeasurementNoise.draws`, the same random sequence as its
  ``measure``) are made in numpy in chunks of ``chunk`` periods and added, and quantised to
  its ``quantum``, in C;
- the reference is sampled at the ticks in numpy, chunk by chunk (``trajectory.sample`` when
  the trajectory has it, else one call per tick).

Nothing is logged per tick unless asked (``log=True``): the loop returns, per block of ticks,
``max |e_i|`` per joint (true state at the ticks), the largest ``|theta_hat|`` entry and
``||theta_hat_ij||`` and ``|p_hat_ij|`` (its norm with a failure basis; estimates each
command was computed with, as
``SimResult.theta_abs``, ``theta_norm`` and ``p_hat``) and the peak ``|u|`` commanded, plus the
final state; memory stays at a few chunks of inputs whatever the duration. With the same
inputs the states agree with :func:`simulate.arm.loop.simulate` (with the same package's
controller) to rounding (tests/simulate/test_fastloop.py). A run that leaves the finite
numbers stops at that tick (``finite`` false; peak figures cover the ticks before).
See docs/controller_defaults.md (noise benchmark).
"""

from __future__ import annotations

import atexit
import ctypes
import dataclasses
import hashlib
import os
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional, Sequence

import numpy as np

from .failures import FAILURE_MODES, FailureInjector, actuator_index

__all__ = ["c_available", "library", "package_for", "make_controller", "sample_reference",
           "FastResult", "run", "MAX_JOINTS", "MAX_ACTUATORS", "MAX_EVENTS"]

SOURCE = Path(__file__).resolve().with_name("fastloop.c")
#: Sizes of the fixed arrays of the C struct (``FL_MAXJ``, ``FL_MAXA``, ``FL_MAXEV``).
MAX_JOINTS, MAX_ACTUATORS, MAX_EVENTS = 16, 64, 64
#: Most frequencies of a failure ``profile`` (``FL_MAXPROF``).
MAX_PROFILE = 8
_EXTRA_FLAGS = ("-ffp-contract=off",)  # no fused multiply-add: the operations of numpy
_LIB = None
_PACKAGES: dict = {}


class _Loop(ctypes.Structure):
    """Field for field the ``fl_loop`` struct of fastloop.c."""

    _fields_ = [("n", ctypes.c_int), ("n_act", ctypes.c_int), ("substeps", ctypes.c_int),
                ("n_events", ctypes.c_int), ("np_used", ctypes.c_int),
                ("np_stride", ctypes.c_int), ("nb_used", ctypes.c_int),
                ("nb_stride", ctypes.c_int), ("dt", ctypes.c_double),
                ("quantum", ctypes.c_double), ("joint_of", ctypes.c_int * MAX_ACTUATORS),
                ("ev_time", ctypes.c_double * MAX_EVENTS),
                ("ev_index", ctypes.c_int * MAX_EVENTS), ("ev_mode", ctypes.c_int * MAX_EVENTS),
                ("ev_value", ctypes.c_double * MAX_EVENTS),
                ("ev_nprof", ctypes.c_int * MAX_EVENTS),
                ("ev_omega", ctypes.c_double * MAX_PROFILE * MAX_EVENTS),
                ("ev_sin", ctypes.c_double * MAX_PROFILE * MAX_EVENTS),
                ("ev_cos", ctypes.c_double * MAX_PROFILE * MAX_EVENTS),
                ("theta", ctypes.c_void_p),
                ("fd", ctypes.c_void_p), ("step", ctypes.c_void_p), ("ctrl", ctypes.c_void_p),
                ("theta_hat", ctypes.c_void_p), ("p_hat", ctypes.c_void_p),
                ("k", ctypes.c_long), ("next_event", ctypes.c_int),
                ("have_prev", ctypes.c_int), ("status", ctypes.c_int),
                ("x", ctypes.c_double * (2 * MAX_JOINTS)),
                ("failed", ctypes.c_int * MAX_ACTUATORS),
                ("stuck", ctypes.c_double * MAX_ACTUATORS),
                ("prev_applied", ctypes.c_double * MAX_ACTUATORS),
                ("gain", ctypes.c_double * MAX_ACTUATORS),
                ("profile_of", ctypes.c_int * MAX_ACTUATORS), ("n_profiles", ctypes.c_int)]


def c_available() -> bool:
    """Whether a C compiler is there to build the loop (``$CC`` or ``cc``)."""
    from runtime import build
    try:
        build.find_compiler()
    except build.CompilerNotFound:
        return False
    return True


def _cache_root() -> Path:
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(root) / "failsafe-dyn"


def library() -> ctypes.CDLL:
    """The compiled loop (built once per source digest into the per-user cache).

    Raises
    ------
    runtime.build.CompilerNotFound, runtime.build.CompileError
    """
    global _LIB
    if _LIB is not None:
        return _LIB
    from runtime import build
    flags = list(build.CFLAGS) + list(_EXTRA_FLAGS)
    digest = hashlib.sha256(SOURCE.read_bytes() + "\0".join(flags).encode()).hexdigest()
    out_dir = _cache_root() / f"fastloop-{digest[:16]}"
    target = out_dir / "libfastloop.so"
    if not target.is_file():
        compiler = build.find_compiler()
        out_dir.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".libfastloop.", suffix=".tmp", dir=out_dir)
        os.close(fd)
        cmd = (compiler + flags + list(build.LDFLAGS) + [str(SOURCE), "-o", tmp]
               + list(build.LIBS))
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
            if proc.returncode != 0:
                raise build.CompileError(cmd, proc.stderr)
            os.replace(tmp, target)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    lib = ctypes.CDLL(str(target))
    lib.fl_loop_size.restype = ctypes.c_long
    if lib.fl_loop_size() != ctypes.sizeof(_Loop):
        raise RuntimeError("fastloop: struct layout differs from the compiled library")
    lib.fl_run.restype = ctypes.c_long
    lib.fl_run.argtypes = [ctypes.c_void_p, ctypes.c_long] + [ctypes.c_void_p] * 6
    _LIB = lib
    return lib


def package_for(name: str, actuators: Sequence[int], root=None):
    """The generated package of robot ``name`` with ``actuators`` per joint.

    ``generated/<name>`` when its actuator counts are these; otherwise the robot's description
    with the counts replaced (a simulation assumption, e.g. panda with two actuators per joint),
    generated once per process into ``root`` (default a temporary directory removed at exit).
    """
    from . import robots

    acts = tuple(int(m) for m in actuators)
    gen = robots.load_generated(name)
    if gen is not None and tuple(int(m) for m in gen.ACTUATORS) == acts:
        return gen
    key = (name, acts, None if root is None else str(root))
    if key not in _PACKAGES:
        import codegen
        from codegen.pipeline import generate
        from derive.arm import load_description
        from derive.arm.model import Model

        if root is None:
            root = tempfile.mkdtemp(prefix="fastloop-packages-")
            atexit.register(shutil.rmtree, root, True)
        desc = load_description(name)
        if len(acts) != desc.n:
            raise ValueError(f"{name}: {len(acts)} actuator counts for {desc.n} joints")
        desc = dataclasses.replace(desc, joints=tuple(
            dataclasses.replace(j, actuators=m) for j, m in zip(desc.joints, acts)))
        path = Path(root) / f"{name}_m{'_'.join(map(str, acts))}"
        generate(Model(desc), path, compile_check=False)
        _PACKAGES[key] = codegen.load(path)
    return _PACKAGES[key]


def make_controller(package, robot, actuators, theta0, dt: float, rule=None, **over):
    """The package's generated ``ConcurrentController`` with the simulator's defaults.

    :func:`simulate.gains.controller_options` at ``dt`` (``over`` replacing entries, ``None``
    turning an option off; ``rule`` overriding constants of the gain rule), built by
    :func:`simulate.controllers.concurrent_controller`: the options and builder of every other
    single-arm path.
    """
    from .controllers import concurrent_controller
    from .gains import controller_options

    opts = controller_options(robot, dt, actuators, rule, over)
    if tuple(int(m) for m in actuators) != tuple(robot.actuators):
        robot = dataclasses.replace(robot, actuators=tuple(int(m) for m in actuators))
    return concurrent_controller("generated", robot, theta0, dt, opts, package)


def sample_reference(trajectory: Callable, times: np.ndarray):
    """``(q_ref, qd_ref, qdd_ref)`` at ``times`` (N,), stacked ``(N, 3n)``."""
    sample = getattr(trajectory, "sample", None)
    if sample is not None:
        parts = sample(times)
    else:
        vals = [trajectory(float(t)) for t in times]
        parts = [np.array([v[j] for v in vals], dtype=float) for j in range(3)]
    return np.ascontiguousarray(np.concatenate(parts, axis=1), dtype=float)


@dataclass
class FastResult:
    """What :func:`run` returns.

    Attributes
    ----------
    edges : (B,) ndarray of int
        Tick at which each block ends (exclusive); blocks cover ``[0, N)``.
    e_max : (B, n) ndarray
        ``max |q_i - q_ref,i|`` over the ticks of each block (rad or m).
    theta_abs, theta_norm, p_abs, u_abs : (B,) ndarray
        Largest ``|theta_hat_ij,k|``, ``||theta_hat_ij||``, ``|p_hat_ij|`` (the estimates the
        commands were computed with) and ``|u_ij|`` commanded, per block.
    x_final : (2n,) ndarray
        State at the end (``t = steps dt``).
    theta_hat_final, p_hat_final : ndarray
        Estimates at the end.
    steps : int
        Ticks done (``N`` unless the state left the finite numbers).
    finite : bool
    seconds : float
        Wall-clock time of the run.
    x_log : (N, 2n) ndarray or None
        State at the ticks (``log=True``).
    u_log : (N, n_act) ndarray or None
        Commands at the ticks (``log=True``).
    """

    edges: np.ndarray
    e_max: np.ndarray
    theta_abs: np.ndarray
    theta_norm: np.ndarray
    p_abs: np.ndarray
    u_abs: np.ndarray
    x_final: np.ndarray
    theta_hat_final: np.ndarray
    p_hat_final: np.ndarray
    steps: int
    finite: bool
    seconds: float
    x_log: Optional[np.ndarray] = None
    u_log: Optional[np.ndarray] = None


def _ptr(a: np.ndarray):
    return None if a is None else a.ctypes.data


def _configure(package, controller, actuators, events, dt, substeps, theta_true, quantum):
    lib = package._LIB
    lib.load()
    if lib.backend() != "c" or controller.backend() != "c":
        raise RuntimeError(f"{lib.robot}: the fast loop needs the compiled library")
    cfg = controller._cfg
    n, n_act = int(cfg["n"]), int(cfg["n_act"])
    if tuple(int(m) for m in cfg["actuators"]) != tuple(int(m) for m in actuators):
        raise ValueError(f"{lib.robot}: the package's controller has actuators "
                         f"{tuple(cfg['actuators'])}, the run {tuple(actuators)}")
    if n > MAX_JOINTS or n_act > MAX_ACTUATORS:
        raise ValueError(f"fastloop: at most {MAX_JOINTS} joints and {MAX_ACTUATORS} actuators")
    injector = FailureInjector(events, actuators)  # validates and sorts (stably) by time
    evs = injector.events
    if len(evs) > MAX_EVENTS:
        raise ValueError(f"fastloop: at most {MAX_EVENTS} failure events")
    L = _Loop()
    L.n, L.n_act, L.substeps, L.n_events = n, n_act, max(1, int(substeps)), len(evs)
    L.np_used, L.np_stride = int(controller.np), int(cfg["n_max"])
    L.nb_used, L.nb_stride = int(controller.nb), int(cfg["n_basis"])
    L.dt, L.quantum = float(dt), float(quantum)
    for a, i in enumerate(cfg["joint_of"]):
        L.joint_of[a] = int(i)
    for k, ev in enumerate(evs):
        L.ev_time[k] = float(ev.time)
        L.ev_index[k] = actuator_index(actuators, ev.joint, ev.actuator)
        L.ev_mode[k] = FAILURE_MODES.index(ev.mode)
        L.ev_value[k] = (float(ev.value) if ev.mode == "stuck" else
                         float(ev.factor) if ev.mode == "weak" else 0.0)
        prof = ev.profile or ()
        if len(prof) > MAX_PROFILE:
            raise ValueError(f"fastloop: at most {MAX_PROFILE} frequencies in a failure profile")
        L.ev_nprof[k] = len(prof)
        for j, (w, a_, b_) in enumerate(prof):
            L.ev_omega[k][j], L.ev_sin[k][j], L.ev_cos[k][j] = float(w), float(a_), float(b_)
    for a in range(n_act):
        L.gain[a] = 1.0
        L.profile_of[a] = -1
    theta = np.ascontiguousarray(theta_true, dtype=float).copy()
    if theta.shape != (len(package.THETA),):
        raise ValueError(f"theta_true must have {len(package.THETA)} entries")
    cd = lib._cdll
    L.theta = theta.ctypes.data
    L.fd = ctypes.cast(getattr(cd, f"{lib.robot}_forward_dynamics"), ctypes.c_void_p).value
    L.step = ctypes.cast(getattr(cd, f"{lib.robot}_concurrent_step"), ctypes.c_void_p).value
    state = controller._state
    base = ctypes.addressof(state)
    L.ctrl = base
    L.theta_hat = base + type(state).theta_hat.offset
    L.p_hat = base + type(state).p_hat.offset
    return L, theta, n, n_act


def run(package, controller, trajectory: Callable, events, duration: float, dt: float,
        substeps: int = 1, x0=None, noise=None, theta_true=None, t0: float = 0.0,
        blocks: Optional[Sequence[int]] = None, chunk: int = 20000,
        log: bool = False) -> FastResult:
    """Run the sampled closed loop in C.

    Parameters
    ----------
    package : module
        A generated package (:func:`package_for`) with the compiled library.
    controller : package.ConcurrentController
        Stepped in place (its estimates continue from where they are and end where the run
        ends), e.g. from :func:`make_controller`.
    trajectory : callable
        ``traj(t) -> (q_ref, qd_ref, qdd_ref)``; sampled at ``t0 + k dt``.
    events : sequence of FailureEvent
        Failure times on the run's own clock (``t = k dt``, from 0).
    duration, dt : float
        Simulated time and control period (s); ``N = round(duration / dt)`` ticks.
    substeps : int
        RK4 steps per control period.
    x0 : (2n,) array_like, optional
        Initial ``[q, qd]``; default the reference at the first tick.
    noise : MeasurementNoise, optional
        Restarted from its seed, as in :func:`simulate.arm.loop.simulate`.
    theta_true : (p,) array_like, optional
        Parameters of the plant; default the package's nominal ``THETA``.
    t0 : float
        Time of the first tick on the reference's clock (s).
    blocks : sequence of int, optional
        Increasing ticks ending the reduction blocks, the last ``N``; default one block.
    chunk : int
        Ticks of reference and noise prepared per call into C.
    log : bool
        Also return the state and the commands at every tick.

    Returns
    -------
    FastResult
    """
    wall = time.perf_counter()
    lib = library()
    actuators = tuple(int(m) for m in controller._cfg["actuators"])
    theta_true = package.THETA if theta_true is None else theta_true
    quantum = 0.0 if noise is None else noise.quantum
    L, theta_keep, n, n_act = _configure(package, controller, actuators, events, dt,
                                         substeps, theta_true, quantum)
    N = int(round(duration / dt))
    edges = np.asarray([N] if blocks is None else list(blocks), dtype=int)
    if edges.size == 0 or edges[-1] != N or np.any(np.diff(edges) <= 0) or edges[0] <= 0:
        raise ValueError(f"blocks must increase to N = {N}, got {list(edges)}")
    if noise is not None:
        noise.reset()
    if x0 is None:
        x0 = sample_reference(trajectory, np.array([t0]))[0, :2 * n]
    x0 = np.asarray(x0, dtype=float).reshape(2 * n)
    for i in range(2 * n):
        L.x[i] = x0[i]
    red = np.zeros((edges.size, n + 4))
    x_log = np.empty((N, 2 * n)) if log else None
    u_log = np.empty((N, n_act)) if log else None
    ticks = np.arange(N, dtype=np.int64)
    done, b, finite = 0, 0, True
    while done < N:
        count = int(min(chunk, edges[b] - done))
        times = ticks[done:done + count] * dt + t0
        ref = sample_reference(trajectory, times)
        dq = dqd = None
        if noise is not None:
            dq, dqd = noise.draws(count, n)
            dq = None if dq is None else np.ascontiguousarray(dq)
            dqd = None if dqd is None else np.ascontiguousarray(dqd)
        row = red[b]
        got = lib.fl_run(ctypes.addressof(L), count, _ptr(ref), _ptr(dq), _ptr(dqd),
                         row.ctypes.data, None if x_log is None else x_log[done:].ctypes.data,
                         None if u_log is None else u_log[done:].ctypes.data)
        if L.status != 0:
            raise RuntimeError(f"{package.ROBOT}: a generated function returned status "
                               f"{L.status} at tick {done + got}")
        done += int(got)
        if got < count:
            finite = False
            break
        if done == edges[b]:
            b += 1
    if not finite:
        red[b + 1:] = np.nan
    del theta_keep
    x_final = np.array(L.x[:2 * n])
    return FastResult(edges=edges, e_max=red[:, :n].copy(), theta_abs=red[:, n].copy(),
                      theta_norm=red[:, n + 1].copy(), p_abs=red[:, n + 2].copy(),
                      u_abs=red[:, n + 3].copy(), x_final=x_final,
                      theta_hat_final=controller.theta_hat, p_hat_final=controller.p_hat,
                      steps=done, finite=finite and bool(np.all(np.isfinite(x_final))),
                      seconds=time.perf_counter() - wall,
                      x_log=None if x_log is None else x_log[:done],
                      u_log=None if u_log is None else u_log[:done])
