"""Figures of merit of a cooperating system's run (``metrics.json``), per task coordinate.

Definitions as :mod:`simulate.metrics` (segments between failures, re-convergence delays, the
final window), on the object pose error ``e = x_c - xc_ref`` (m, rad).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from ..metrics import reconvergence_delay, segment_bounds, to_jsonable
from .loop import CoopResult

__all__ = ["coop_labels", "coop_metrics"]


def coop_labels(res) -> list:
    """Task coordinate names: ``x, y, phi`` or ``x, y, z, roll, pitch, yaw``."""
    return ["x", "y", "phi"] if res.task == "planar" else ["x", "y", "z", "roll", "pitch",
                                                          "yaw"]


def coop_metrics(res: CoopResult, threshold: float = 1e-3, final_window: float = 2.0,
                 target: Optional[float] = None) -> dict:
    """Figures of merit, JSON-ready (definitions as :mod:`simulate.metrics`, per task coordinate).

    A run that produced non-finite values has ``finite = false`` and never meets the target.
    """
    t, e = res.t, res.e
    err = np.max(np.abs(e), axis=1)
    err = np.where(np.isfinite(err), err, np.inf)
    bounds = segment_bounds(t, res.dt, [ev.time for ev in res.events])
    segments = []
    for a, b in bounds:
        m = (t >= a - 1e-12) & (t < b - 1e-12)
        seg = {"start": a, "end": b, "max": np.max(np.abs(e[m]), axis=0).tolist(),
               "rms": np.sqrt(np.mean(e[m] ** 2, axis=0)).tolist(),
               "reconverge_s": reconvergence_delay(t, err, a, b, threshold)}
        segments.append(seg)
    failures = []
    for ev in res.events:
        d = ev.as_dict()
        k = next((s for s, (a, _) in enumerate(bounds) if abs(a - ev.time) < 1e-9), None)
        d["reconverge_s"] = None if k is None else segments[k]["reconverge_s"]
        d["reconverged"] = d["reconverge_s"] is not None
        failures.append(d)
    T = float(t[-1] + res.dt)
    fw = t >= T - final_window - 1e-12
    final = np.max(np.abs(e[fw]), axis=0)
    out = {"label": res.label, "duration_s": T, "dt_s": res.dt, "threshold": threshold,
           "coordinates": coop_labels(res), "segments": segments, "failures": failures,
           "initial_convergence_s": segments[0]["reconverge_s"],
           "final_window": {"seconds": final_window, "max": final.tolist(),
                            "max_all": float(np.max(final))},
           "torque": {"max_abs_cmd": np.nanmax(np.abs(res.u_cmd), axis=0).tolist(),
                      "max_abs_applied": np.nanmax(np.abs(res.u_act), axis=0).tolist()},
           "joint_speed": {"max_abs": (None if res.qd is None else
                                       np.nanmax(np.abs(res.qd), axis=0).tolist())},
           "finite": bool(res.finite)}
    if np.any(np.isfinite(res.theta_norm)):
        out["estimates"] = {"theta_norm_max": np.nanmax(res.theta_norm, axis=0).tolist(),
                            "rho_norm_max": np.nanmax(res.rho_norm, axis=0).tolist(),
                            "K_norm_max": np.nanmax(res.K_norm, axis=0).tolist(),
                            "finite": bool(res.finite)}
        out["guard_active_ticks"] = int(np.count_nonzero(res.guarded))
    if res.V is not None and np.any(np.isfinite(res.V)):
        rises = []
        for a, b in bounds:
            m = (t > a + 1e-12) & (t < b - 1e-12) & np.isfinite(res.V)
            dv = np.diff(res.V[m])
            rises.append(float(dv.max()) if dv.size else 0.0)
        out["lyapunov"] = {"start": float(res.V[0]), "end": float(np.nanmax(res.V[-1:])),
                           "max_rise_within_segments": rises}
    if res.internal_force is not None and np.any(np.isfinite(res.internal_force)):
        out["internal_force"] = {"max": float(np.nanmax(res.internal_force)),
                                 "final": float(res.internal_force[np.isfinite(
                                     res.internal_force)][-1])}
    if target is not None:
        out["final_window"]["target"] = target
        out["final_window_ok"] = bool(res.finite and np.all(final < target))
    return to_jsonable(out)


