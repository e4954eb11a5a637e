"""The cooperative-controller kind: every admissible pattern of a cooperating system.

The patterns are the cooperative controller's own (``build_coop(sc).adaptive().patterns``:
at most ``max_failures`` failed actuators, rank-tested and within ``cond_max`` along the
reference), the empty one left out; each is labelled by its actuators, ``"A1J2+A2J1"`` (arm,
joint, 1-based). Run ``(pattern, sample)`` draws from its own seed
(:func:`~simulate.campaign.spec.run_seed`):

- one failure mode for the run, uniformly from ``modes`` (``stuck`` by default);
- per failed actuator ``j`` a failure time uniform in ``[t_lo, t_hi]`` (s) and, for ``stuck``,
  a value uniform in ``±fraction · max_t |u*_j(t)|``, with ``u* = E (EᵀE)⁻¹ Y_x θ`` the
  failure-free minimum-norm joint torques along the reference (true parameters).

The adaptive controller is the system's generated ``CooperativeController`` (compiled C) unless
the scenario's ``implementation`` or ``impl`` asks for the numpy oracle; the generated package
is shipped to the workers as for the concurrent kind (:mod:`simulate.campaign.shipping`).

A run **re-converged** when its estimates stayed finite, the error returned below the
threshold after the last failure (failures closer together than the re-convergence time need
not each be followed by one), and every object coordinate's ``max |e_l|`` over the final
window is below the scenario's ``metrics.target`` (``final_window_ok`` of
:func:`simulate.system.metrics.coop_metrics`). The default gains of the controller cost seconds
to compute and are the same for every run, so each worker process computes them once
(:func:`prepare`) and passes them to every run's controller. See ``docs/campaigns.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional, Sequence

import numpy as np

from ..errors import ScenarioError
from ..metrics import to_jsonable
from ..system.loop import simulate_coop
from ..system.metrics import coop_metrics
from ..system.plant import CoopFailure
from ..system.scenario import CoopScenario
from ..system.setup import build_coop
from .shipping import Package
from .spec import Campaign, make_specs, pattern_subset

__all__ = ["CoopContext", "coop_pattern_label", "coop_peak_torque", "cooperative_campaign",
           "draw_failures", "run_failures", "prepare", "pattern_events", "prepared",
           "run_pattern"]


def coop_pattern_label(pattern, arm_joints) -> str:
    """``"A1J2+A2J1"`` for 0-based arm-major actuator indices (``"none"`` when empty)."""
    cuts = np.cumsum((0,) + tuple(arm_joints))
    parts = []
    for j in pattern:
        arm = int(np.searchsorted(cuts, j, side="right"))
        parts.append(f"A{arm}J{int(j - cuts[arm - 1] + 1)}")
    return "+".join(parts) or "none"


def coop_peak_torque(setup, samples: int = 200) -> np.ndarray:
    """``max_t |E (EᵀE)⁻¹ Y_x(x_ref, ẋ_ref, q, ẋ_ref, ẍ_ref) θ|`` per actuator (N m), ``(nm,)``."""
    m = setup.model
    peak = np.zeros(setup.system.n_joints)
    q = None
    for t in np.linspace(0.0, setup.scenario.duration, samples):
        x, xd, xdd = setup.trajectory(t)
        q = np.asarray(m.ik(x, q), dtype=float)
        E = np.asarray(m.E(x, q), dtype=float)
        Y = np.asarray(m.task_regressor(x, xd, q, xd, xdd), dtype=float)
        peak = np.maximum(peak, np.abs(E @ np.linalg.solve(E.T @ E, Y @ setup.theta_true)))
    return peak


def pattern_events(pattern, times, values, arm_joints, mode: str = "stuck") -> list:
    """Failure events of one pattern (0-based arm-major indices), one time and value each."""
    cuts = np.cumsum((0,) + tuple(arm_joints))
    out = []
    for j, t, v in zip(pattern, times, values):
        arm = int(np.searchsorted(cuts, j, side="right"))
        out.append(CoopFailure(arm, int(j - cuts[arm - 1] + 1), int(j), float(t), mode,
                               None if mode != "stuck" else float(v)))
    return sorted(out, key=lambda e: e.time)


_PREPARED: dict = {}


def prepared(sc: CoopScenario, impl: Optional[str] = None, package_dir=None):
    """``(setup, controller)`` for ``sc`` without failures, built once per process.

    Building the controller selects its patterns and computes its default gains along the
    reference (seconds); campaign runs share one and :meth:`reset` it before each run.
    """
    key = repr((replace(sc, failures_spec=[], raw={}), impl, package_dir))
    if key not in _PREPARED:
        setup = build_coop(replace(sc, failures_spec=[]), events=[], impl=impl,
                           package_dir=package_dir)
        _PREPARED[key] = (setup, setup.adaptive())
    return _PREPARED[key]


def run_pattern(sc: CoopScenario, pattern, times, values, mode: str = "stuck",
                impl: Optional[str] = None, package_dir=None) -> dict:
    """One campaign run: the scenario with the failures of ``pattern`` instead of its own.

    Returns the adaptive run's :func:`coop_metrics` (no figures, no comparison run; on
    MuJoCo with the grasp residuals, ``closure``); the
    patterns a campaign should draw from are ``prepared(sc)[1].patterns``. The controller of
    :func:`prepared` is reset and reused.
    """
    setup, ctrl = prepared(sc, impl, package_dir)
    setup = replace(setup, events=pattern_events(pattern, times, values,
                                                 setup.system.arm_joints, mode))
    ctrl.reset()
    res = simulate_coop(setup, ctrl, "adaptive", lyapunov=False)
    mc = sc.metrics
    out = coop_metrics(res, float(mc.get("threshold", 1e-3)),
                       float(mc.get("final_window", 2.0)), float(mc.get("target", 1e-3)))
    if res.closure is not None:  # plant: mujoco, the welds' largest grasp residuals
        out["closure"] = res.closure
    return out


@dataclass(frozen=True)
class CoopContext:
    """What every run of a cooperative campaign shares (shipped once to each worker).

    Attributes
    ----------
    scenario : CoopScenario
        Base scenario (its failures are replaced by each run's).
    arm_joints : tuple of int
    peak : tuple of float
        Failure-free peak torque per actuator (N m), :func:`coop_peak_torque`.
    t_range : (float, float)
        Failure-time window (s).
    fraction : float
    modes : tuple of str
    impl : str
        ``"generated"`` or ``"oracle"``.
    package : str or None
        Name of the shipped generated package (``None`` for the oracle).
    """

    scenario: object
    arm_joints: tuple
    peak: tuple
    t_range: tuple
    fraction: float
    modes: tuple
    impl: str = "generated"
    package: Optional[str] = None


def _prepared(ctx: CoopContext, packages: dict):
    pdir = packages.get(ctx.package) if ctx.package else None
    return prepared(ctx.scenario, ctx.impl, pdir)


def prepare(ctx: CoopContext, packages: dict) -> None:
    """Build the run's setup and controller once in this worker process (the shipped package's
    C library compiles here)."""
    _prepared(ctx, packages)


def draw_failures(ctx: CoopContext, spec) -> list:
    """The run's failures as plain dicts (arm, joint, actuator, time, mode, value), by time."""
    rng = np.random.default_rng(spec.seed)
    mode = str(rng.choice(list(ctx.modes)))
    times = [float(rng.uniform(*ctx.t_range)) for _ in spec.pattern]
    values = [float(rng.uniform(-1, 1) * ctx.fraction * ctx.peak[j]) for j in spec.pattern]
    events = pattern_events(spec.pattern, times, values, ctx.arm_joints, mode)
    return [{"arm": e.arm, "joint": e.joint, "actuator": e.index + 1, "time": e.time,
             "mode": e.mode, "value": e.value} for e in events]


def run_failures(ctx: CoopContext, spec, failures: list, packages: dict) -> dict:
    """Simulate one run; the result fields of :data:`~simulate.campaign.spec.RESULT_FIELDS`.

    ``failed_coordinates`` is empty: an actuator's failure does not belong to one object
    coordinate.
    """
    sc = ctx.scenario
    pattern = [f["actuator"] - 1 for f in failures]
    modes = {f["mode"] for f in failures}
    m = run_pattern(sc, pattern, [f["time"] for f in failures],
                    [f["value"] for f in failures], modes.pop() if modes else "stuck",
                    ctx.impl, packages.get(ctx.package) if ctx.package else None)
    last = m["segments"][-1]["reconverge_s"] if failures else m["initial_convergence_s"]
    ok = bool(m.get("final_window_ok")) and m["finite"] and last is not None
    return {"reconverged": ok, "reconverge_s": last,
            "final_window_max": m["final_window"]["max_all"],
            "error_max": list(m["final_window"]["max"]), "failed_coordinates": [],
            "metrics": m}


def _definition(sc) -> dict:
    keys = ("name", "robot", "duration", "dt", "substeps", "plant", "controller",
            "true_parameters", "initial_estimate", "trajectory", "initial_error", "metrics")
    out = {k: getattr(sc, k) for k in keys}
    out["noise"] = sc.raw.get("noise")
    return to_jsonable(out)


def _campaign_patterns(ctrl, patterns=None) -> list:
    """The controller's non-empty patterns, or the asked ones (sorted 0-based arm-major
    indices), each checked to be among the controller's."""
    admissible = [tuple(p) for p in ctrl.patterns if p]
    if patterns is None:
        return admissible
    want = [tuple(sorted(int(j) for j in p)) for p in patterns]
    bad = [p for p in want if p not in admissible]
    if bad:
        raise ScenarioError("<command line>", "patterns",
                            f"{bad} not among the controller's admissible patterns")
    return want


def _controller_definition(setup, ctrl) -> dict:
    return {"controller_patterns": len(ctrl.patterns),
            "excluded_patterns": [list(p) for p, _ in ctrl.excluded_patterns],
            "controller_impl": setup.impl, "controller_model": setup.model_backend}


def cooperative_campaign(sc, samples: int = 1, seed: int = 0, duration: Optional[float] = None,
                         t_range=None, fraction: float = 0.5, modes: Sequence[str] = ("stuck",),
                         max_patterns: Optional[int] = None,
                         patterns: Optional[Sequence] = None,
                         impl: Optional[str] = None, package_dir=None) -> Campaign:
    """The campaign of the cooperative controller on a scenario (built on the client).

    Parameters
    ----------
    sc : CoopScenario
        Base scenario (gains, trajectory, estimates, plant); its failures are replaced.
    samples : int
        Runs per pattern.
    seed : int
        Campaign seed.
    duration : float, optional
        Overrides the scenario's duration (s).
    t_range : (float, float), optional
        Failure-time window (s); default ``[0.1, 0.3] * duration``, which leaves the final
        window and at least as long again for re-convergence.
    fraction : float
        Stuck values within ``±fraction`` of each actuator's failure-free peak torque.
    modes : sequence of str
        Failure modes drawn from (one per run).
    max_patterns : int, optional
        A subset of the patterns drawn with ``seed``.
    patterns : sequence of tuple, optional
        Explicit patterns (0-based arm-major actuator indices) instead of all admissible ones;
        each must be among the controller's.
    impl : {"generated", "oracle"}, optional
        Overrides the scenario's ``implementation``.
    package_dir : path-like, optional
        The system's generated package (default: found or generated by
        :func:`simulate.system.package.system_package`); shipped to the workers.

    Raises
    ------
    ScenarioError
        Bad options or a pattern the controller does not carry.
    """
    if duration is not None:
        sc = replace(sc, duration=float(duration))
    sc = replace(sc, failures_spec=[])
    if samples < 1:
        raise ScenarioError("<command line>", "--samples", f"{samples} is not >= 1")
    if not 0 < fraction:
        raise ScenarioError("<command line>", "--fraction", f"{fraction} is not > 0")
    setup = build_coop(sc, events=[], impl=impl, package_dir=package_dir)
    ctrl = setup.adaptive()
    package = Package.from_dir(setup.package_dir) if setup.package_dir else None
    admissible = pattern_subset(_campaign_patterns(ctrl, patterns), max_patterns, seed)
    peak = coop_peak_torque(setup)
    t_range = tuple(float(x) for x in t_range) if t_range else (0.1 * sc.duration,
                                                                 0.3 * sc.duration)
    if not 0 <= t_range[0] <= t_range[1] < sc.duration:
        raise ScenarioError("<command line>", "t_range",
                            f"{t_range} is not a window inside [0, {sc.duration}) s")
    arm_joints = tuple(int(n) for n in setup.system.arm_joints)
    labels = [coop_pattern_label(p, arm_joints) for p in admissible]
    ctx = CoopContext(sc, arm_joints, tuple(float(x) for x in peak), t_range, float(fraction),
                      tuple(modes), setup.impl, package.name if package else None)
    definition = {"kind": "cooperative", "robot": sc.robot, "scenario": _definition(sc),
                  "arm_joints": list(arm_joints), "samples": int(samples), "seed": int(seed),
                  "failure_time_range_s": list(t_range), "stuck_fraction_of_peak": float(fraction),
                  "modes": list(modes), "max_patterns": max_patterns,
                  "patterns": len(admissible), **_controller_definition(setup, ctrl),
                  "package_digest": package.digest if package else None,
                  "plant": sc.plant, "peak_actuator_torque": list(ctx.peak),
                  "threshold": float(sc.metrics.get("target", 1e-3))}
    coords = ("x", "y", "phi") if setup.system.task == "planar" else (
        "x", "y", "z", "roll", "pitch", "yaw")
    return Campaign("cooperative", definition, make_specs(admissible, labels, samples, seed),
                    draw_failures, run_failures, ctx,
                    packages=(package,) if package else (), coordinates=coords,
                    prepare=prepare)
