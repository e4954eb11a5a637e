"""Figures of merit of one closed-loop run, as plain data for ``metrics.json``.

Definitions (all from the samples at the control ticks of a :class:`~simulate.arm.loop.SimResult`)
--------------------------------------------------------------------------------------------------
Segments
    The run is cut at the distinct failure instants ``t_1 < ... < t_N`` into
    ``[0, t_1), [t_1, t_2), ..., [t_N, T)``; per segment and joint the RMS and the maximum of
    ``|e_i|`` (rad or m). "Before" a failure is the segment that ends at its instant, "after" the
    one that starts there.
Re-convergence time
    For the segment starting at ``t_k`` (``t_0 = 0`` for the initial transient), the delay
    ``t* - t_k`` where ``t*`` is the first sample time from which ``max_i |e_i|`` stays below
    ``threshold`` until the end of the segment. It is 0 when the error never reaches the
    threshold in the segment and ``None`` (not re-converged) when the last sample of the segment
    is still at or above it.
Final window
    ``max |e_i|`` over the last ``final_window`` seconds of the run, per joint.
Torques
    ``max |u|`` per actuator, commanded and applied.
Estimates
    ``||theta_hat_ij||`` and ``|p_hat_ij|`` per actuator: maximum over the run and final value.
"""

from __future__ import annotations

import json
import math
import os
from typing import Optional

import numpy as np

__all__ = ["write_metrics", "metric_settings", "write_run", "compute_metrics", "segment_bounds", "reconvergence_delay", "actuator_labels",
           "to_jsonable"]


def actuator_labels(actuators) -> list:
    """``["J1A1", "J1A2", "J2A1", ...]`` in joint-major order."""
    return [f"J{i + 1}A{j + 1}" for i, m in enumerate(actuators) for j in range(m)]


def segment_bounds(t: np.ndarray, dt: float, failure_times) -> list:
    """``[(start, end), ...]`` of the segments between distinct failure instants (s)."""
    end = float(t[-1] + dt) if len(t) else 0.0
    cuts = sorted({float(x) for x in failure_times if 0.0 < x < end})
    edges = [0.0] + cuts + [end]
    return list(zip(edges[:-1], edges[1:]))


def reconvergence_delay(t: np.ndarray, err: np.ndarray, start: float, end: float,
                        threshold: float) -> Optional[float]:
    """Delay after ``start`` from which ``err`` stays below ``threshold`` until ``end``.

    Parameters
    ----------
    t : (N,) ndarray
        Sample times (s).
    err : (N,) ndarray
        Non-negative error measure (here ``max_i |e_i|``).
    start, end : float
        Segment ``[start, end)`` (s).
    threshold : float

    Returns
    -------
    float or None
        0 if never at/above the threshold in the segment, ``None`` if still at/above it at the
        last sample of the segment (or the segment has no samples).
    """
    mask = (t >= start - 1e-12) & (t < end - 1e-12)
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return None
    above = np.flatnonzero(err[idx] >= threshold)
    if above.size == 0:
        return 0.0
    last = above[-1]
    if last == idx.size - 1:
        return None
    return float(t[idx[last + 1]] - start)


def _stats(e: np.ndarray) -> dict:
    if e.shape[0] == 0:
        return {"rms": None, "max": None, "samples": 0}
    return {"rms": np.sqrt(np.mean(e ** 2, axis=0)).tolist(),
            "max": np.max(np.abs(e), axis=0).tolist(), "samples": int(e.shape[0])}


def compute_metrics(res, threshold: float = 1e-3, final_window: float = 2.0,
                    target: Optional[float] = None) -> dict:
    """Metrics of a run, JSON-ready.

    Parameters
    ----------
    res : SimResult
    threshold : float
        Re-convergence threshold on ``max_i |e_i|`` (rad or m).
    final_window : float
        Length of the final window (s).
    target : float, optional
        When given, ``final_window_ok`` says whether every joint's final-window maximum is
        below it.

    Returns
    -------
    dict
        See the module docstring; keys ``segments``, ``failures``, ``initial_convergence_s``,
        ``final_window``, ``torque``, ``estimates`` (and ``lyapunov`` when ``V`` was logged).
    """
    t, e = np.asarray(res.t), np.asarray(res.e)
    err = np.max(np.abs(e), axis=1) if e.size else np.zeros(0)
    labels = actuator_labels(res.actuators)
    times = [ev.time for ev in res.events]
    bounds = segment_bounds(t, res.dt, times)
    segments = []
    for a, b in bounds:
        m = (t >= a - 1e-12) & (t < b - 1e-12)
        seg = {"start": a, "end": b, **_stats(e[m]),
               "reconverge_s": reconvergence_delay(t, err, a, b, threshold)}
        segments.append(seg)
    failures = []
    for ev in res.events:
        k = next((s for s, (a, _) in enumerate(bounds) if abs(a - ev.time) < 1e-9), None)
        d = ev.as_dict()
        if k is None:  # after the end of the run
            d.update(before=None, after=None, reconverge_s=None)
        else:
            d.update(before=None if k == 0 else {x: segments[k - 1][x] for x in ("rms", "max")},
                     after={x: segments[k][x] for x in ("rms", "max")},
                     reconverge_s=segments[k]["reconverge_s"])
        idx = np.flatnonzero(t >= ev.time - 1e-12)
        if idx.size:
            col = sum(res.actuators[: ev.joint - 1]) + ev.actuator - 1
            d["applied_torque"] = float(res.u_act[idx[0], col])
        d["reconverged"] = d["reconverge_s"] is not None
        failures.append(d)
    T = float(t[-1] + res.dt) if t.size else 0.0
    fw = t >= T - final_window - 1e-12
    final = np.max(np.abs(e[fw]), axis=0) if fw.any() else np.full(e.shape[1], np.nan)
    out = {
        "label": res.label,
        "duration_s": T,
        "dt_s": res.dt,
        "threshold": threshold,
        "segments": segments,
        "failures": failures,
        "initial_convergence_s": segments[0]["reconverge_s"] if segments else None,
        "overall": _stats(e),
        "final_window": {"seconds": final_window, "max": final.tolist(),
                         "max_all": float(np.max(final))},
        "torque": {"labels": labels,
                   "max_abs_cmd": np.max(np.abs(res.u_cmd), axis=0).tolist(),
                   "max_abs_applied": np.max(np.abs(res.u_act), axis=0).tolist()},
        "estimates": {"labels": labels,
                      "theta_norm_max": np.max(res.theta_norm, axis=0).tolist(),
                      "theta_norm_final": np.linalg.norm(res.theta_hat_final, axis=1).tolist(),
                      "p_hat_abs_max": np.max(np.abs(res.p_hat), axis=0).tolist(),
                      "p_hat_final": np.asarray(res.p_hat_final).tolist(),
                      "finite": bool(np.all(np.isfinite(res.theta_hat_final))
                                     and np.all(np.isfinite(res.p_hat_final)))},
    }
    if target is not None:
        out["final_window"]["target"] = target
        out["final_window_ok"] = bool(np.all(final < target))
    if res.V is not None:
        rises = []
        for a, b in bounds:
            m = (t > a + 1e-12) & (t < b - 1e-12)
            dv = np.diff(res.V[m])
            rises.append(float(dv.max()) if dv.size else 0.0)
        out["lyapunov"] = {"start": float(res.V[0]), "end": float(res.V[-1]),
                           "max": float(np.max(res.V)),
                           "max_rise_within_segments": rises}
    return to_jsonable(out)


def to_jsonable(obj):
    """Recursively replace numpy scalars/arrays by Python types and non-finite floats by None."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, (np.bool_,)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        f = float(obj)
        return f if math.isfinite(f) else None
    return obj


def write_metrics(doc: dict, out_dir: str) -> str:
    """Write ``doc`` (JSON-able) as ``out_dir/metrics.json``, sorted keys; return the path."""
    path = os.path.join(out_dir, "metrics.json")
    with open(path, "w") as fh:
        json.dump(doc, fh, indent=2, sort_keys=True)
        fh.write("\n")
    return path


def metric_settings(metrics: dict, default_threshold: float = 1e-3) -> tuple:
    """``(threshold, final_window, target)`` of a scenario's ``metrics`` mapping (the
    re-convergence threshold and target in rad or m, the final window in s)."""
    return (float(metrics.get("threshold", default_threshold)),
            float(metrics.get("final_window", 2.0)),
            float(metrics.get("target", default_threshold)))


def write_run(doc: dict, results: dict, out_dir: str, plot=None) -> dict:
    """Write a run's ``metrics.json`` (and its figures) into ``out_dir``.

    Parameters
    ----------
    doc : dict
        The metrics document (made JSON-ready here).
    results : dict
        The logged runs by label (``"adaptive"``, optionally ``"fixed"``), kept in the result.
    out_dir : str
    plot : callable, optional
        ``plot(out_dir) -> list of paths``, the figures; none when left out.

    Returns
    -------
    dict
        ``doc`` with ``results``, ``files`` (``metrics.json`` first) and ``out_dir``.
    """
    os.makedirs(out_dir, exist_ok=True)
    files = plot(out_dir) if plot is not None else []
    doc = to_jsonable(doc)
    files.insert(0, write_metrics(doc, out_dir))
    return {**doc, "results": results, "files": files, "out_dir": out_dir}
