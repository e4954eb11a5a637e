"""A toy controller kind for the campaign engine tests (importable by Dask workers).

Its "run" needs no robot: it sums the drawn stuck values. ``context["actions"]`` maps pattern
labels to misbehaviour: ``"raise"`` (an exception in the run), ``"die_once"`` (the worker
process kills itself on the first attempt, leaving a marker file with its address),
``"die_always"`` (every attempt), ``"sleep"`` (0.3 s).
"""

import os
import signal
import time
from pathlib import Path

import numpy as np

from simulate.campaign import Campaign, make_specs


def draw(ctx, spec):
    rng = np.random.default_rng(spec.seed)
    return [{"joint": j, "actuator": a, "time": float(rng.uniform(0.0, 1.0)), "mode": "stuck",
             "value": float(rng.normal())} for j, a in spec.pattern]


def run(ctx, spec, failures, packages):
    action = ctx["actions"].get(spec.label)
    if action == "raise":
        raise FloatingPointError("plant state not finite from t = 0.5 s")
    if action in ("die_once", "die_always"):
        from distributed import get_worker

        marker = Path(ctx["dir"]) / f"{spec.label}.died"
        if action == "die_always" or not marker.exists():
            marker.write_text(get_worker().address)
            os.kill(os.getpid(), signal.SIGKILL)
    if action == "sleep":
        time.sleep(0.3)
    total = sum(f["value"] for f in failures)
    return {"reconverged": total > 0, "reconverge_s": abs(total) if total > 0 else None,
            "final_window_max": abs(total), "error_max": [abs(total), 2 * abs(total)],
            "failed_coordinates": sorted({f["joint"] for f in failures}),
            "metrics": {"total": total}}


PATTERNS = [((1, 1),), ((2, 1),), ((1, 1), (2, 1)), ((1, 2),), ((2, 2),), ((1, 2), (2, 2))]


def label(p):
    return "+".join(f"J{j}A{a}" for j, a in p)


def toy_campaign(actions=None, workdir=".", samples=2, seed=7) -> Campaign:
    """Six patterns on two joints, ``samples`` each."""
    labels = [label(p) for p in PATTERNS]
    return Campaign("toy", {"robot": "toy", "seed": seed, "samples": samples,
                            "patterns": len(PATTERNS)},
                    make_specs(PATTERNS, labels, samples, seed), draw, run,
                    {"actions": dict(actions or {}), "dir": str(workdir)},
                    coordinates=("joint 1", "joint 2"))
