"""One cooperative scenario end to end: adaptive run, fixed comparison, ``metrics.json``,
figures (:mod:`simulate.system.plots`) into ``sim_out/<system>/<scenario>/``, and the summary
table.
"""

from __future__ import annotations

import os
import sys
import time
from typing import Optional

import numpy as np

from ..metrics import metric_settings, write_run
from .loop import simulate_coop
from .metrics import coop_metrics
from .scenario import CoopScenario
from .setup import build_coop, controller_summary

__all__ = ["run_coop_scenario", "coop_summary", "plant_check"]


def run_coop_scenario(sc: CoopScenario, out_dir: Optional[str] = None, progress: bool = True,
                      plots: bool = True, impl: Optional[str] = None) -> dict:
    """Adaptive run (and the fixed comparison when asked), ``metrics.json`` and figures.

    ``impl`` overrides the scenario's ``implementation`` (``generated`` or ``oracle``).
    """
    out_dir = out_dir or os.path.join("sim_out", sc.robot, sc.name)
    t0 = time.perf_counter()
    setup = build_coop(sc, impl=impl, progress=progress)
    check = plant_check(setup)
    ctrl = setup.adaptive()
    t_setup = time.perf_counter() - t0
    thr, window, target = metric_settings(sc.metrics)
    t1, c1 = time.perf_counter(), time.process_time()
    adaptive = simulate_coop(setup, ctrl, "adaptive", progress=progress)
    cpu = {"adaptive": time.process_time() - c1}
    results = {"adaptive": adaptive}
    doc = _document(sc, setup, ctrl)
    doc["plant_check"] = check
    doc.update(adaptive=coop_metrics(adaptive, thr, window, target),
               runtime_s={"setup": t_setup, "adaptive": time.perf_counter() - t1})
    if sc.comparison:
        t2, c2 = time.perf_counter(), time.process_time()
        fixed = simulate_coop(setup, setup.fixed(ctrl), "fixed", lyapunov=False,
                              progress=progress)
        doc["runtime_s"]["fixed"] = time.perf_counter() - t2
        cpu["fixed"] = time.process_time() - c2
        doc["fixed"] = coop_metrics(fixed, thr, window, target)
        doc["fixed"]["closure"] = fixed.closure
        results["fixed"] = fixed
    doc["adaptive"]["closure"] = adaptive.closure
    doc["ms_per_simulated_s"] = {k: 1e3 * v / sc.duration for k, v in doc["runtime_s"].items()
                                 if k != "setup"}
    doc["cpu_ms_per_simulated_s"] = {k: 1e3 * v / sc.duration for k, v in cpu.items()}

    def figures(out):
        from .plots import plot_coop_all
        return plot_coop_all(adaptive, out, results.get("fixed"), thr)
    return write_run(doc, results, out_dir, figures if plots else None)


def plant_check(setup) -> Optional[dict]:
    """With ``plant: mujoco``, MuJoCo's agreement with the controller's model (the generated
    package, or the numpy reference for the oracle) at five random states
    (:func:`simulate.system.mujoco_plant.system_agreement`), printed to stderr; else ``None``."""
    if setup.scenario.plant != "mujoco":
        return None
    from .mujoco_plant import system_agreement
    check = system_agreement(setup.plant(), setup.model)
    print(f"plant: mujoco; MuJoCo vs the {setup.model_backend} model at {check['states']} "
          f"random states: max |J^T M J - D| = {check['task_inertia']:.2e}, max |J^T (M J' xcd"
          f" + bias) - (C xcd + g)| = {check['task_bias']:.2e}", file=sys.stderr)
    return check


def _document(sc: CoopScenario, setup, ctrl) -> dict:
    """The run's description in ``metrics.json`` (before its metrics and run times)."""
    info = controller_summary(ctrl)
    return {"scenario": sc.name, "scenario_file": sc.source, "robot": sc.robot,
            "kind": "cooperative", "plant": sc.plant, "controller_impl": setup.impl,
            "controller_backend": info.pop("backend"), "controller_model": setup.model_backend,
            "package": setup.package_dir,
            "controller": sc.controller, "duration_s": sc.duration, "dt_s": sc.dt,
            "substeps": sc.substeps, **info,
            "failures": [e.as_dict() for e in setup.events],
            "initial_estimate_rel_error": float(np.linalg.norm(setup.theta0 - setup.theta_true)
                                                / np.linalg.norm(setup.theta_true))}


def coop_summary(doc: dict) -> str:
    """Plain-text summary of :func:`run_coop_scenario`'s result."""
    a, f = doc["adaptive"], doc.get("fixed")
    w = a["final_window"]["seconds"]
    fmt = (lambda x: "-" if x is None else f"{x:.2e}")
    lines = [f"{doc['robot']} / {doc['scenario']}: {doc['duration_s']:g} s at "
             f"{1 / doc['dt_s']:g} Hz, plant={doc['plant']}, {doc['n_patterns']} patterns "
             f"({len(doc['excluded_patterns'])} excluded), state {doc['state_size']} numbers, "
             f"controller: {doc['controller_impl']} ({doc['controller_backend']})",
             f"{'coord':>6}  {'max|e| last %gs adaptive' % w:>26}  {'fixed':>10}"]
    for i, name in enumerate(a["coordinates"]):
        lines.append(f"{name:>6}  {fmt(a['final_window']['max'][i]):>26}  "
                     f"{fmt(f['final_window']['max'][i]) if f else '-':>10}")
    for ev in a["failures"]:
        rc = ev["reconverge_s"]
        what = f"stuck {ev['value']:+.3g}" if ev["mode"] == "stuck" else ev["mode"]
        lines.append(f"failure arm {ev['arm']} joint {ev['joint']} {what} at {ev['time']:g} s"
                     f" -> re-converged after {'NEVER' if rc is None else f'{rc:.3f} s'}")
    if a.get("closure"):
        lines.append(f"grasp closure (MuJoCo welds): max {a['closure']['position']:.2e} m, "
                     f"{a['closure']['rotation']:.2e} rad")
    if "internal_force" in a:
        lines.append(f"internal force: max {a['internal_force']['max']:.3g}")
    lines.append(f"target max|e| < {a['final_window']['target']} in the last {w:g} s: "
                 f"{'met' if a.get('final_window_ok') else 'NOT met'}; estimates "
                 f"{'finite' if a['finite'] else 'NOT finite'}")
    lines.append("runtime: " + ", ".join(f"{k} {v:.1f} s" for k, v in doc["runtime_s"].items())
                 + "; CPU per simulated s: " + ", ".join(
                     f"{k} {v:.0f} ms" for k, v in doc.get("cpu_ms_per_simulated_s", {}).items()))
    return "\n".join(lines)
