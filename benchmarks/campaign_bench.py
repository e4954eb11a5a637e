"""Failure campaigns on Dask: runs per second, scheduling overhead per task, PUMA 560 wall time.

Overhead per task is measured two ways: a campaign of no-op runs through the same engine
(scheduler round trip, result transfer, one SQLite commit, progress bookkeeping), and, on a real
campaign, ``(elapsed * workers - sum of the runs' own wall times) / runs``. Both are given as a
share of the mean planar3 run.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from dataclasses import replace

from simulate.arm.scenario import default_scenario_path, load_scenario
from simulate.campaign import Campaign, make_specs, run_campaign
from simulate.campaign.concurrent import concurrent_campaign
from simulate.campaign.engine import open_client

from .table import print_table

__all__ = ["bench_campaign", "noop_draw", "noop_run"]


def noop_draw(ctx, spec):
    """No failures."""
    return []


def noop_run(ctx, spec, failures, packages):
    """An empty run (the result fields only)."""
    return {"reconverged": True, "reconverge_s": 0.0, "final_window_max": 0.0,
            "error_max": [0.0], "failed_coordinates": [], "metrics": {}}


def _noop_campaign(n: int) -> Campaign:
    pats = [((k,),) for k in range(n)]
    return Campaign("noop", {"robot": "noop", "runs": n}, make_specs(pats, [str(k) for k in
                                                                        range(n)], 1, 0),
                    noop_draw, noop_run, None, coordinates=("x",))


def _timed(camp, out, workers):
    client, cluster = open_client(workers=workers)
    try:
        t0 = time.perf_counter()
        doc = run_campaign(camp, out, client=client, progress=False, report=False)
        doc["total_s"] = time.perf_counter() - t0
    finally:
        client.close()
        cluster.close()
    return doc


def bench_campaign(duration: float = 5.0, puma_patterns: int = 24, quick: bool = False):
    """Print the campaign figures; returns them as a dict.

    Parameters
    ----------
    duration : float
        Horizon of the planar3 runs (s).
    puma_patterns : int
        Size of the fixed PUMA 560 subset (seed 0), 0 to skip.
    quick : bool
        Fewer planar3 runs, no PUMA 560.
    """
    out = {}
    sc = load_scenario(default_scenario_path("planar3"))
    sc = replace(sc, metrics={**sc.metrics, "final_window": min(2.0, duration / 3)})
    camp = concurrent_campaign(sc, duration=duration, max_patterns=8 if quick else None)
    n = len(camp.specs)
    print(f"== Campaign engine (Dask, local cluster), planar3: {n} runs of {duration:g} s")
    print("   target: scheduling overhead <= 5 % of a run\n")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-campaign-") as tmp:
        for w in (1, 2):
            doc = _timed(camp, os.path.join(tmp, f"p{w}"), w)
            e = doc["engine"]
            mean_run = e["task_s"] / n
            over = (e["elapsed_s"] * w - e["task_s"]) / n
            out[f"planar3_{w}"] = {"runs_per_s": n / e["elapsed_s"], "mean_run_s": mean_run,
                                   "overhead_s": over, "total_s": doc["total_s"]}
            rows.append([w, f"{n / e['elapsed_s']:.2f}", f"{mean_run * 1e3:.0f}",
                         f"{over * 1e3:.1f}", f"{100 * over / mean_run:.1f}",
                         f"{doc['total_s']:.1f}"])
        m = 200 if quick else 1000
        doc = _timed(_noop_campaign(m), os.path.join(tmp, "noop"), 2)
        per = doc["engine"]["elapsed_s"] / m * 2
        mean_run = out["planar3_1"]["mean_run_s"]
        out["noop_per_task_s"] = per
    print_table(rows, ["workers", "runs/s", "mean run (ms)", "overhead/task (ms)", "overhead (%)",
                  "wall incl. start (s)"])
    print(f"no-op tasks, 2 workers: {per * 1e3:.2f} ms of worker time per task = "
          f"{100 * per / mean_run:.2f} % of a mean planar3 run\n")
    if quick or not puma_patterns:
        return out
    with tempfile.TemporaryDirectory(prefix="bench-campaign-puma-") as tmp:
        pkg = os.path.join(tmp, "puma560")
        subprocess.run([sys.executable, "-m", "codegen", "gen", "puma560", "--out", pkg],
                       check=True, capture_output=True)
        sc = load_scenario(default_scenario_path("puma560"))
        camp = concurrent_campaign(sc, max_patterns=puma_patterns, package_dir=pkg)
        doc = _timed(camp, os.path.join(tmp, "out"), 2)
    per_run = doc["total_s"] / puma_patterns
    out["puma560"] = {"patterns": puma_patterns, "total_s": doc["total_s"],
                      "extrapolated_728_s": per_run * 728}
    print(f"== PUMA 560, fixed subset of {puma_patterns} of 728 patterns (seed 0), 2 workers,"
          f" {sc.duration:g} s runs")
    print(f"   {doc['total_s']:.1f} s including cluster start -> 728 patterns about "
          f"{per_run * 728 / 60:.1f} min (multiprocessing before: 51.6 s for the same subset, "
          f"about 26 min for 728, see docs/campaigns.md)\n")
    return out
