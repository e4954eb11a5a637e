"""Failure campaign: every admissible failure pattern, random stuck values and times.

A pattern picks, per joint ``i``, a subset of at most ``m_i - 1`` of its actuators (all
combinations, the empty pattern excluded); with two actuators per joint that is
``3^n - 1`` patterns. Each pattern is run ``samples`` times with fresh random draws:

- failure times uniform in ``[t_lo, t_hi]`` (s), independently per failed actuator;
- stuck values uniform in ``+-fraction * max_t |tau_i(t)|``, the peak joint torque of the
  failure-free model torque ``Y(q_d, qd_d, qd_d, qdd_d) theta`` along the reference (so a
  stuck actuator can push or brake with up to ``fraction`` of what the joint needs);
- mode ``stuck`` by default; ``modes`` may add ``lock`` and ``float`` (drawn uniformly).

A run **re-converged** when its estimates stayed finite and, after its last failure, the
tracking error fell below the scenario's threshold and stayed there: every joint's maximum
``|e_i|`` over the final window (``metrics.final_window``, default the last 2 s) is below the
threshold. ``reconverge_after_last_s`` reports when that started (metrics ``reconverge_s`` of
the last segment). The campaign reports the share of runs that re-converged.
"""

from __future__ import annotations

import itertools
import json
import os
import time
from dataclasses import replace
from typing import Optional, Sequence

import numpy as np

from .errors import ScenarioError
from .failures import FailureEvent
from .metrics import compute_metrics, to_jsonable
from .robots import load_robot
from .runner import DEFAULT_THRESHOLD, build, run_once
from .scenario import Scenario

__all__ = ["admissible_patterns", "draw_events", "run_campaign", "campaign_table"]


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


def peak_joint_torque(setup, samples: int = 400) -> np.ndarray:
    """``max_t |Y(q_d, qd_d, qd_d, qdd_d) theta_true|`` per joint along the reference."""
    peak = np.zeros(setup.robot.n)
    for t in np.linspace(0.0, setup.scenario.duration, samples):
        q, qd, qdd = setup.trajectory(t)
        tau = setup.robot.regressor(q, qd, qd, qdd) @ setup.theta_true
        peak = np.maximum(peak, np.abs(tau))
    return peak


def draw_events(pattern, rng, peak, t_range, fraction: float = 0.5,
                modes: Sequence[str] = ("stuck",)) -> list:
    """Random :class:`FailureEvent` list for one pattern (see the module docstring)."""
    events = []
    for joint, act in pattern:
        mode = str(rng.choice(list(modes)))
        value = float(rng.uniform(-1, 1) * fraction * peak[joint - 1]) if mode == "stuck" \
            else None
        events.append(FailureEvent(joint, act, float(rng.uniform(*t_range)), mode, value))
    return sorted(events, key=lambda e: e.time)


def _one(args):
    sc, pattern_id, sample, events, impl, robot = args
    setup = build(sc, robot, events)
    res = run_once(setup, setup.adaptive(impl), lyapunov=False)
    thr = float(sc.metrics.get("threshold", DEFAULT_THRESHOLD))
    m = compute_metrics(res, thr, float(sc.metrics.get("final_window", 2.0)))
    last = m["segments"][-1]["reconverge_s"]
    ok = (last is not None and m["estimates"]["finite"]
          and m["final_window"]["max_all"] is not None and m["final_window"]["max_all"] < thr)
    return {"pattern": pattern_id, "sample": sample,
            "failures": [e.as_dict() for e in events],
            "reconverged": bool(ok),
            "reconverge_after_last_s": last,
            "final_window_max": m["final_window"]["max_all"],
            "max_abs_error": max(m["overall"]["max"]),
            "theta_norm_max": max(m["estimates"]["theta_norm_max"])}


_WORKER = {}


def _worker_init(robot_name, backends):
    _WORKER["robot"] = load_robot(robot_name, **backends)


def _worker_run(args):
    return _one((*args, _WORKER["robot"]))


def run_campaign(sc: Scenario, samples: int = 1, seed: int = 0,
                 duration: Optional[float] = None, t_range=None, fraction: float = 0.5,
                 modes: Sequence[str] = ("stuck",), max_patterns: Optional[int] = None,
                 jobs: int = 1, progress: bool = True, out_dir: Optional[str] = None,
                 impl: str = "auto") -> dict:
    """Run the campaign and write ``campaign.json``.

    Parameters
    ----------
    sc : Scenario
        Base scenario (gains, trajectory, estimates); its failures are replaced.
    samples : int
        Random draws per pattern.
    seed : int
        Seed of the draws.
    duration : float, optional
        Overrides the scenario's duration (s).
    t_range : (float, float), optional
        Failure-time window (s); default ``[0.1, 0.45] * duration``.
    fraction : float
        Stuck values within ``+-fraction`` of each joint's peak torque.
    modes : sequence of str
        Failure modes to draw from.
    max_patterns : int, optional
        Random subset of the patterns (all when ``None``).
    jobs : int
        Worker processes.
    progress : bool
        tqdm bar over runs.
    out_dir : str, optional
        Default ``sim_out/<robot>/campaign/``.
    impl : {"auto", "numpy", "generated"}
        Adaptive controller implementation.

    Returns
    -------
    dict
        Summary (``runs``, ``reconverged``, ``share``, per-run rows under ``rows``).
    """
    if duration is not None:
        sc = replace(sc, duration=float(duration))
    robot = load_robot(sc.robot, **sc.backends)
    setup = build(replace(sc, failures_spec=[]), robot)
    try:
        setup.adaptive(impl)
    except LookupError as exc:
        raise ScenarioError(sc.source, "controller", str(exc)) from exc
    peak = peak_joint_torque(setup)
    t_range = tuple(t_range) if t_range else (0.1 * sc.duration, 0.45 * sc.duration)
    rng = np.random.default_rng(seed)
    patterns = admissible_patterns(robot.actuators)
    if max_patterns is not None and max_patterns < len(patterns):
        keep = sorted(rng.choice(len(patterns), size=max_patterns, replace=False))
        patterns = [patterns[k] for k in keep]
    tasks = [(sc, pid, s, draw_events(pat, rng, peak, t_range, fraction, modes), impl)
             for pid, pat in enumerate(patterns) for s in range(samples)]
    t0 = time.perf_counter()
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(tasks), desc=f"campaign {sc.robot}", unit="run")
    rows = []
    if jobs > 1:
        import multiprocessing as mp
        ctx = mp.get_context("fork")
        with ctx.Pool(jobs, _worker_init, (sc.robot, sc.backends)) as pool:
            for row in pool.imap_unordered(_worker_run, tasks):
                rows.append(row)
                if bar is not None:
                    bar.update(1)
    else:
        for task in tasks:
            rows.append(_one((*task, robot)))
            if bar is not None:
                bar.update(1)
    if bar is not None:
        bar.close()
    rows.sort(key=lambda r: (r["pattern"], r["sample"]))
    ok = sum(r["reconverged"] for r in rows)
    doc = to_jsonable({
        "robot": sc.robot, "scenario": sc.name, "actuators": list(robot.actuators),
        "controller_impl": impl, "plant": robot.plant_backend,
        "patterns": [[list(x) for x in p] for p in patterns], "samples": samples,
        "seed": seed, "duration_s": sc.duration, "failure_time_range_s": list(t_range),
        "stuck_fraction_of_peak": fraction, "peak_joint_torque": peak, "modes": list(modes),
        "threshold": float(sc.metrics.get("threshold", DEFAULT_THRESHOLD)),
        "runs": len(rows), "reconverged": ok, "share": ok / max(len(rows), 1),
        "worst_final_window_max": max((r["final_window_max"] or np.inf) for r in rows),
        "runtime_s": time.perf_counter() - t0, "rows": rows})
    out_dir = out_dir or os.path.join("sim_out", sc.robot, "campaign")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "campaign.json"), "w") as fh:
        json.dump(doc, fh, indent=2, sort_keys=True)
        fh.write("\n")
    doc["out_dir"] = out_dir
    return doc


def campaign_table(doc: dict, limit: int = 40) -> str:
    """Plain-text table of a campaign (one line per run, worst first, then the share)."""
    rows = sorted(doc["rows"], key=lambda r: -(r["final_window_max"] or np.inf))
    lines = [f"{'pattern':<28} {'ok':>3} {'re-conv after last (s)':>22} "
             f"{'max|e| final (rad)':>18}"]
    for r in rows[:limit]:
        pat = " ".join(f"J{f['joint']}A{f['actuator']}" for f in r["failures"])
        rc = r["reconverge_after_last_s"]
        lines.append(f"{pat:<28} {'yes' if r['reconverged'] else 'NO':>3} "
                     f"{'-' if rc is None else format(rc, '.3f'):>22} "
                     f"{(r['final_window_max'] or float('nan')):>18.2e}")
    if len(rows) > limit:
        lines.append(f"... {len(rows) - limit} more runs in campaign.json")
    lines.append(f"{doc['robot']}: {doc['reconverged']}/{doc['runs']} runs re-converged "
                 f"({100 * doc['share']:.1f} %), {len(doc['patterns'])} patterns x "
                 f"{doc['samples']} sample(s), {doc['runtime_s']:.1f} s")
    return "\n".join(lines)
