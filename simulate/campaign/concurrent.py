"""The concurrent-controller kind: every admissible failure pattern, random stuck values and times.

A pattern picks, per joint ``i``, a subset of at most ``m_i - 1`` of its actuators (all
combinations, the empty pattern excluded); with two actuators per joint that is ``3^n - 1``
patterns. Each pattern is run ``samples`` times; run ``(pattern, sample)`` draws, from its own
seed (:func:`~simulate.campaign.spec.run_seed`):

- failure times uniform in ``[t_lo, t_hi]`` (s), independently per failed actuator;
- stuck values uniform in ``+-fraction * max_t |tau_i(t)|``, the peak joint torque of the
  failure-free model torque ``Y(q_ref, qd_ref, qd_ref, qdd_ref) theta`` along the reference;
- the mode uniformly from ``modes`` (``stuck`` by default; ``lock``, ``float``, ``weak``);
- a ``weak`` actuator's factor uniform in :data:`WEAK_FACTORS` (``[0.2, 0.8]``).

A run is **feasible** when, at every sample of the reference after each of its failures, the
actuators of each joint that are still working can carry what the failed ones leave, within
:data:`FEASIBLE_HEADROOM` of their limits: ``|tau_i(t) - d_i(t)| <= headroom * sum_j u_max,ij``
over the working actuators, with ``tau_i`` the failure-free model torque along the reference
(true parameters) and ``d_i`` what the failed actuators deliver (the stuck value; 0 when
floating; for ``lock``, the healthy share ``tau_i(t_f) / m_i`` at the failure time, an
estimate). A ``weak`` actuator keeps working at a share ``kappa`` of its command: it is not
counted as failed, and its capacity is ``kappa * u_max,ij`` (so it delivers ``kappa`` of the
share its command asks). A controller without a saturation makes every run feasible. The rest
of the limit is headroom for the feedback. Infeasible runs are simulated and stored like the
others, but the report counts them apart (:func:`infeasible_joints`; the rule lives in
:mod:`simulate.feasibility`, shared with :func:`simulate.sweep.sweep`).

A run **re-converged** when its estimates stayed finite and, after its last failure, the
tracking error fell below the scenario's threshold and stayed there: every joint's maximum
``|e_i|`` over the final window (``metrics.final_window``, default the last 2 s) is below the
threshold. ``reconverge_s`` is when that started, after the last failure. A run whose plant
state becomes non-finite raises (and is stored as an error row). See ``docs/campaigns.md``.
"""

from __future__ import annotations

import hashlib
import itertools
import os
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from ..errors import ScenarioError
from ..failures import FailureEvent
from ..feasibility import FEASIBLE_HEADROOM, infeasible_joints, model_torques
from ..metrics import compute_metrics, to_jsonable
from ..arm.run import DEFAULT_THRESHOLD, build, run_once
from ..arm.scenario import Scenario
from .shipping import Package, package_cache_root
from .spec import Campaign, make_specs, pattern_subset

__all__ = ["admissible_patterns", "pattern_label", "draw_events", "peak_joint_torque",
           "reference_torques", "infeasible_joints", "FEASIBLE_HEADROOM", "WEAK_FACTORS",
           "run_controller", "run_setup",
           "concurrent_campaign", "default_package_dir", "ConcurrentContext"]

#: Range of the effectiveness factor of a drawn ``weak`` failure.
WEAK_FACTORS = (0.2, 0.8)


def admissible_patterns(actuators: Sequence[int], include_empty: bool = False) -> list:
    """All failure patterns with at most ``m_i - 1`` failed actuators per joint.

    Returns
    -------
    list of tuple of (int, int)
        Each pattern is a tuple of 1-based ``(joint, actuator)`` pairs, joint-major.
    """
    per_joint = []
    for i, m in enumerate(actuators, start=1):
        subsets = [c for k in range(m) for c in itertools.combinations(range(1, m + 1), k)]
        per_joint.append([tuple((i, j) for j in s) for s in subsets])
    pats = [tuple(x for part in combo for x in part) for combo in itertools.product(*per_joint)]
    return [p for p in pats if p or include_empty]


def pattern_label(pattern) -> str:
    """``"J1A1+J3A2"`` (``"none"`` for the empty pattern)."""
    return "+".join(f"J{j}A{a}" for j, a in pattern) or "none"


def reference_torques(setup, samples: int = 400):
    """Failure-free model torques along the reference: ``(times (S,), tau (S, n))``.

    ``tau(t) = Y(q_ref, qd_ref, qd_ref, qdd_ref) theta_true`` (N m or N) at ``S`` times evenly
    spread over the scenario's duration (s).
    """
    times = np.linspace(0.0, setup.scenario.duration, samples)
    return times, model_torques(setup.robot.regressor, setup.theta_true, setup.trajectory,
                                times)


def peak_joint_torque(setup, samples: int = 400) -> np.ndarray:
    """``max_t |Y(q_ref, qd_ref, qd_ref, qdd_ref) theta_true|`` per joint (N m or N), ``(n,)``."""
    return np.max(np.abs(reference_torques(setup, samples)[1]), axis=0)


def draw_events(pattern, rng, peak, t_range, fraction: float = 0.5,
                modes: Sequence[str] = ("stuck",)) -> list:
    """Random :class:`FailureEvent` list for one pattern, sorted by time (module docstring)."""
    events = []
    for joint, act in pattern:
        mode = str(rng.choice(list(modes)))
        value = float(rng.uniform(-1, 1) * fraction * peak[joint - 1]) if mode == "stuck" \
            else None
        factor = float(rng.uniform(*WEAK_FACTORS)) if mode == "weak" else None
        events.append(FailureEvent(joint, act, float(rng.uniform(*t_range)), mode, value,
                                   factor))
    return sorted(events, key=lambda e: e.time)


@dataclass(frozen=True)
class ConcurrentContext:
    """What every run of a concurrent campaign shares (shipped once to each worker).

    Attributes
    ----------
    scenario : Scenario
        Base scenario (its failures are replaced by each run's).
    package : str or None
        Name of the shipped generated package (``None``: none used).
    impl : {"generated", "oracle"}
        Adaptive controller implementation (resolved on the client).
    peak : tuple of float
        Peak joint torques (N m or N), see :func:`peak_joint_torque`.
    t_range : (float, float)
        Failure-time window (s).
    fraction : float
    modes : tuple of str
    trajectory_csv : bytes or None
        Content of a CSV trajectory file, shipped so that workers need not see the file.
    ref_times : tuple of float
        Reference sample times (s) of the feasibility rule.
    ref_torque : tuple of tuple of float
        Failure-free model torques at ``ref_times`` (N m or N), ``(S, n)``.
    u_max : tuple of float or None
        The controller's per-actuator limits (N m or N), ``None`` when it has none.
    """

    scenario: Scenario
    package: Optional[str]
    impl: str
    peak: tuple
    t_range: tuple
    fraction: float
    modes: tuple
    trajectory_csv: Optional[bytes] = None
    ref_times: tuple = ()
    ref_torque: tuple = ()
    u_max: Optional[tuple] = None


def default_package_dir(robot: str) -> Path:
    """``generated/<robot>`` of the project (beside ``simulate/``), as ``make gen`` writes it."""
    return Path(__file__).resolve().parents[2] / "generated" / robot


_LOADED: dict = {}


def _robot_and_package(sc: Scenario, package_dir: Optional[str]):
    """``(RobotModel, package module or None)`` loaded once per process and package directory."""
    from ..robots import load_robot

    key = (sc.robot, package_dir, tuple(sorted(sc.backends.items())))
    if key not in _LOADED:
        import codegen

        mod = codegen.load(package_dir) if package_dir else None
        try:
            robot = load_robot(sc.robot, package=mod, **sc.backends)
        except LookupError as exc:
            raise ScenarioError(sc.source, "robot", str(exc)) from exc
        _LOADED[key] = (robot, mod)
    return _LOADED[key]


def run_controller(setup, mod, impl: str):
    """The controller of one campaign run: :meth:`simulate.arm.run.RunSetup.adaptive`, the same
    options as ``simulate run`` on the scenario (``mod``: the shipped package)."""
    return setup.adaptive(impl, package=mod)


def _csv_path(sc: Scenario) -> Optional[Path]:
    if sc.trajectory.get("type") != "csv" or not sc.trajectory.get("file"):
        return None
    path = Path(sc.trajectory["file"])
    return path if path.is_absolute() else Path(sc.base_dir) / path


def _worker_scenario(ctx: ConcurrentContext) -> Scenario:
    """The scenario with a shipped CSV trajectory written locally (once, named by digest)."""
    if ctx.trajectory_csv is None:
        return ctx.scenario
    digest = hashlib.sha256(ctx.trajectory_csv).hexdigest()
    path = package_cache_root() / "files" / f"{digest}.csv"
    if not path.is_file():
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_bytes(ctx.trajectory_csv)
        os.replace(tmp, path)
    return replace(ctx.scenario, trajectory={**ctx.scenario.trajectory, "file": str(path)})


def prepare(ctx: ConcurrentContext, packages: dict) -> None:
    """Load the robot and the package (compiling its C library) once in this worker process."""
    _robot_and_package(ctx.scenario, packages.get(ctx.package) if ctx.package else None)


def draw_failures(ctx: ConcurrentContext, spec) -> list:
    """The run's failures as plain dicts (joint, actuator, time, mode, value)."""
    rng = np.random.default_rng(spec.seed)
    events = draw_events(spec.pattern, rng, np.asarray(ctx.peak), ctx.t_range, ctx.fraction,
                         ctx.modes)
    return [e.as_dict() for e in events]


def run_setup(ctx: ConcurrentContext, failures: list, packages: dict):
    """``(RunSetup, controller)`` of one run on a worker: the scenario with the run's failures
    and the controller :func:`run_controller` builds for it."""
    sc = _worker_scenario(ctx)
    robot, mod = _robot_and_package(sc, packages.get(ctx.package) if ctx.package else None)
    setup = build(sc, robot, [FailureEvent(**f) for f in failures])
    return setup, run_controller(setup, mod, ctx.impl)


def run_pattern(ctx: ConcurrentContext, spec, failures: list, packages: dict) -> dict:
    """Simulate one run; the result fields of :data:`~simulate.campaign.spec.RESULT_FIELDS`.

    Raises
    ------
    FloatingPointError
        The plant state became non-finite.
    """
    setup, ctrl = run_setup(ctx, failures, packages)
    sc, robot = setup.scenario, setup.robot
    res = run_once(setup, ctrl, lyapunov=False)
    bad = ~(np.all(np.isfinite(res.q), axis=1) & np.all(np.isfinite(res.qd), axis=1))
    if np.any(bad):
        t_bad = float(res.t[np.flatnonzero(bad)[0]])
        raise FloatingPointError(f"plant state not finite from t = {t_bad:.4g} s")
    thr = float(sc.metrics.get("threshold", DEFAULT_THRESHOLD))
    m = compute_metrics(res, thr, float(sc.metrics.get("final_window", 2.0)))
    last = m["segments"][-1]["reconverge_s"]
    fw = m["final_window"]["max_all"]
    ok = last is not None and m["estimates"]["finite"] and fw is not None and fw < thr
    bad = infeasible_joints(failures, ctx.ref_times, ctx.ref_torque, robot.actuators, ctx.u_max)
    m["infeasible_joints"] = bad
    return {"reconverged": bool(ok), "reconverge_s": last, "final_window_max": fw,
            "error_max": list(m["final_window"]["max"]),
            "failed_coordinates": sorted({f["joint"] for f in failures}),
            "feasible": not bad, "metrics": to_jsonable(m)}


def _definition(sc: Scenario) -> dict:
    keys = ("name", "robot", "duration", "dt", "substeps", "plant", "controller",
            "true_parameters", "initial_estimate", "trajectory", "initial_error", "metrics",
            "backends")
    return to_jsonable({k: getattr(sc, k) for k in keys})


def _resolve_impl(setup, mod, impl: str) -> str:
    """``"generated"`` or ``"oracle"`` for the campaign's ``impl`` (``auto``: generated when
    the package's controller takes the options); the controller is built once here so that bad
    gains raise now, not on every worker."""
    sc = setup.scenario
    if impl in ("auto", "generated"):
        try:
            run_controller(setup, mod, "generated")
            return "generated"
        except (LookupError, ValueError, AttributeError, TypeError) as exc:
            if impl == "generated":
                raise ScenarioError(sc.source, "controller",
                                    f"no generated controller usable ({exc})") from exc
    elif impl != "oracle":
        raise ScenarioError("<command line>", "--controller", f"{impl!r} is not auto, "
                                                              "generated or oracle")
    setup.adaptive("oracle")  # bad gains: ScenarioError now, not on every worker
    return "oracle"


def concurrent_campaign(sc: Scenario, samples: int = 1, seed: int = 0,
                        duration: Optional[float] = None, t_range=None, fraction: float = 0.5,
                        modes: Sequence[str] = ("stuck",), max_patterns: Optional[int] = None,
                        impl: str = "auto", package_dir=None) -> Campaign:
    """The campaign of the concurrent controller on a scenario (built on the client).

    Parameters
    ----------
    sc : Scenario
        Base scenario (gains, trajectory, estimates); its failures are replaced.
    samples : int
        Runs per pattern.
    seed : int
        Campaign seed (each run's seed derives from it, its pattern and its sample).
    duration : float, optional
        Overrides the scenario's duration (s).
    t_range : (float, float), optional
        Failure-time window (s); default ``[0.1, 0.45] * duration``.
    fraction : float
        Stuck values within ``+-fraction`` of each joint's peak torque.
    modes : sequence of str
        Failure modes drawn from.
    max_patterns : int, optional
        A subset of the patterns drawn with ``seed`` (all when ``None``).
    impl : {"auto", "generated", "oracle"}
        Adaptive controller: generated C (``auto``: when the package has one and the gains fit)
        or the numpy reference.
    package_dir : path-like, optional
        The generated package (default :func:`default_package_dir`); shipped to the workers.

    Raises
    ------
    ScenarioError
        Unknown robot, controller unavailable, or bad campaign options.
    """
    if duration is not None:
        sc = replace(sc, duration=float(duration))
    sc = replace(sc, failures_spec=[])
    if samples < 1:
        raise ScenarioError("<command line>", "--samples", f"{samples} is not >= 1")
    pdir = Path(package_dir) if package_dir is not None else default_package_dir(sc.robot)
    package = None
    if (pdir / "__init__.py").is_file():
        package = Package.from_dir(pdir)
    elif package_dir is not None:
        raise ScenarioError(str(pdir), "--package", "is not a generated package")
    robot, mod = _robot_and_package(sc, str(pdir.resolve()) if package else None)
    setup = build(sc, robot)
    impl = _resolve_impl(setup, mod, impl)
    ref_times, ref_torque = reference_torques(setup)
    peak = np.max(np.abs(ref_torque), axis=0)
    u_max = setup.options.get("u_max")
    u_max = None if u_max is None else tuple(
        float(x) for x in np.broadcast_to(np.asarray(u_max, dtype=float), (sum(robot.actuators),)))
    t_range = tuple(float(x) for x in t_range) if t_range else (0.1 * sc.duration,
                                                                 0.45 * sc.duration)
    patterns = pattern_subset(admissible_patterns(robot.actuators), max_patterns, seed)
    labels = [pattern_label(p) for p in patterns]
    csv = _csv_path(sc)
    csv_bytes = csv.read_bytes() if csv is not None else None   # build() has read it already
    ctx = ConcurrentContext(sc, package.name if package else None, impl,
                            tuple(float(x) for x in peak), t_range, float(fraction),
                            tuple(modes), csv_bytes, tuple(float(t) for t in ref_times),
                            tuple(tuple(float(x) for x in row) for row in ref_torque), u_max)
    definition = {"kind": "concurrent", "robot": sc.robot, "scenario": _definition(sc),
                  "actuators": list(robot.actuators), "samples": int(samples),
                  "seed": int(seed), "failure_time_range_s": list(t_range),
                  "stuck_fraction_of_peak": float(fraction), "modes": list(modes),
                  "max_patterns": max_patterns, "patterns": len(patterns),
                  "controller_impl": impl, "plant": robot.plant_backend,
                  "regressor": robot.regressor_backend,
                  "package_digest": package.digest if package else None,
                  "trajectory_csv_digest": (hashlib.sha256(csv_bytes).hexdigest()
                                            if csv_bytes is not None else None),
                  "peak_joint_torque": list(ctx.peak),
                  "feasibility": {"headroom": FEASIBLE_HEADROOM,
                                  "u_max": list(u_max) if u_max is not None else None},
                  "threshold": float(sc.metrics.get("threshold", DEFAULT_THRESHOLD))}
    return Campaign("concurrent", definition, make_specs(patterns, labels, samples, seed),
                    draw_failures, run_pattern, ctx,
                    packages=(package,) if package else (),
                    coordinates=tuple(f"joint {i + 1}" for i in range(robot.n)),
                    prepare=prepare)
