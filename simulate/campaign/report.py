"""The campaign report: ``report.md``, its figures and ``summary.json``, from the results store.

Figures (PNG, next to ``report.md``)
------------------------------------
``share_by_failures.png``
    share of runs re-converged against the number of failed actuators;
``share_by_joint.png``
    per tracked coordinate, the share re-converged among the runs with a failure on it;
``reconvergence_times.png``
    histogram of the re-convergence time after the last failure (re-converged runs);
``heatmap.png``
    pattern x coordinate, the largest final-window ``max |e_i|`` over the pattern's samples
    (log scale; error rows left blank).

Works from the stored rows alone, so it serves every controller kind. See
``docs/campaigns.md``.
"""

from __future__ import annotations

import json
import math
import os
from collections import defaultdict

import numpy as np

__all__ = ["summarize", "write_report", "campaign_table"]


def summarize(rows: list, coordinates=()) -> dict:
    """Aggregates of the stored rows (plain data).

    Runs the kind's sampler marked infeasible (``feasible`` false: the remaining actuators
    cannot carry the load within their limits, ``docs/campaigns.md``) are counted apart: the
    share and every breakdown are over the feasible runs.

    Returns
    -------
    dict
        ``runs`` (all), ``feasible``, ``infeasible``, ``infeasible_reconverged``,
        ``reconverged`` (feasible runs that re-converged), ``errors``, ``share``
        (``reconverged / feasible``); ``by_failures``
        (``{n_failed: [runs, re-converged]}``), ``by_coordinate`` (list of ``[runs,
        re-converged]`` per coordinate, runs with a failure on it), ``by_failed`` (``{label:
        [runs, re-converged]}`` per failed joint, or per failed actuator ``A<arm>J<joint>`` of a
        cooperating system) with ``failed_kind`` (``"joint"`` or ``"actuator"``), ``reconverge_s``
        (min/median/max over re-converged runs), ``worst`` (up to 10 rows: errors first, then
        by decreasing ``final_window_max``).
    """
    n_coord = len(coordinates) or max((len(r["error_max"]) for r in rows), default=0)
    infeasible = [r for r in rows if not r.get("feasible", True)]
    every, rows = rows, [r for r in rows if r.get("feasible", True)]
    by_n = defaultdict(lambda: [0, 0])
    by_c = [[0, 0] for _ in range(n_coord)]
    for r in rows:
        by_n[r["n_failed"]][0] += 1
        by_n[r["n_failed"]][1] += int(r["reconverged"])
        for c in r["failed_coordinates"] or sorted({f.get("joint") for f in r["failures"]
                                                   if f.get("joint") and "arm" not in f}):
            if 1 <= c <= n_coord:
                by_c[c - 1][0] += 1
                by_c[c - 1][1] += int(r["reconverged"])
    times = [r["reconverge_s"] for r in rows if r["reconverged"] and r["reconverge_s"] is not None]
    # cooperating systems fail actuators (arm, joint), not task coordinates: count those
    coop = any("arm" in f for r in rows for f in r["failures"])
    if coop:
        by_a = defaultdict(lambda: [0, 0])
        for r in rows:
            for a in sorted({(f["arm"], f["joint"]) for f in r["failures"] if "arm" in f}):
                by_a[a][0] += 1
                by_a[a][1] += int(r["reconverged"])
        by_failed = {f"A{a}J{j}": v for (a, j), v in sorted(by_a.items())}
    else:
        by_failed = {str(c): v for c, v in zip(coordinates or range(1, n_coord + 1), by_c)}

    def badness(r):
        return (r["status"] != "error", -(r["final_window_max"]
                                          if r["final_window_max"] is not None else math.inf))

    worst = sorted(every, key=badness)[:10]
    ok = sum(r["reconverged"] for r in rows)
    return {"runs": len(every), "feasible": len(rows), "infeasible": len(infeasible),
            "infeasible_reconverged": sum(r["reconverged"] for r in infeasible),
            "reconverged": ok, "errors": sum(r["status"] == "error" for r in every),
            "share": ok / len(rows) if rows else None,
            "by_failures": {int(k): v for k, v in sorted(by_n.items())},
            "by_coordinate": by_c,
            "by_failed": by_failed, "failed_kind": "actuator" if coop else "joint",
            "reconverge_s": ({"min": min(times), "median": float(np.median(times)),
                              "max": max(times)} if times else None),
            "worst": [{**{k: r[k] for k in ("pattern", "sample", "seed", "status", "error",
                                            "final_window_max", "reconverge_s", "failures")},
                       "feasible": r.get("feasible", True)} for r in worst]}


def _bar(ax, labels, counts, title, xlabel):
    shares = [100.0 * ok / n if n else 0.0 for n, ok in counts]
    x = np.arange(len(labels))
    ax.bar(x, shares, color="tab:blue")
    ax.set_xticks(x, labels)
    for xi, (n, ok), s in zip(x, counts, shares):
        ax.text(xi, s + 1, f"{ok}/{n}", ha="center", va="bottom", fontsize=8)
    ax.set_ylim(0, 110)
    ax.set_ylabel("re-converged (%)")
    ax.set_xlabel(xlabel)
    ax.set_title(title)


def _figures(rows, summary, coordinates, out_dir) -> list:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []

    def save(fig, name):
        path = os.path.join(out_dir, name)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)

    fig, ax = plt.subplots(figsize=(6, 3.5))
    bf = summary["by_failures"]
    _bar(ax, [str(k) for k in bf], list(bf.values()), "Share re-converged by failed actuators",
         "failed actuators in the pattern")
    save(fig, "share_by_failures.png")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    bf = summary["by_failed"]
    _bar(ax, list(bf), list(bf.values()),
         f"Share re-converged, runs with a failure on the {summary['failed_kind']}", "")
    save(fig, "share_by_joint.png")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    times = [r["reconverge_s"] for r in rows if r["reconverged"] and r["reconverge_s"] is not None]
    if times:
        ax.hist(times, bins=min(40, max(5, len(times) // 5)), color="tab:green")
    ax.set_xlabel("re-convergence time after the last failure (s)")
    ax.set_ylabel("runs")
    ax.set_title(f"Re-convergence times ({len(times)} re-converged runs)")
    save(fig, "reconvergence_times.png")

    pats = sorted({(r["pattern_id"], r["pattern"]) for r in rows})
    index = {p: k for k, p in enumerate(pats)}
    heat = np.full((len(pats), len(coordinates)), np.nan)
    for r in rows:
        if r["status"] != "ok" or not r["error_max"]:
            continue
        k = index[(r["pattern_id"], r["pattern"])]
        e = np.array([np.nan if v is None else v for v in r["error_max"]], dtype=float)
        heat[k] = np.fmax(heat[k], e)
    fig, ax = plt.subplots(figsize=(6, min(12.0, 2.0 + 0.18 * len(pats))))
    with np.errstate(divide="ignore", invalid="ignore"):
        img = ax.imshow(np.log10(np.maximum(heat, 1e-16)), aspect="auto", cmap="viridis",
                        interpolation="nearest")
    fig.colorbar(img, ax=ax, label="log10 max |e| over the final window")
    ax.set_xticks(range(len(coordinates)), coordinates)
    if len(pats) <= 60:
        ax.set_yticks(range(len(pats)), [p[1] for p in pats], fontsize=6)
    else:
        ax.set_ylabel(f"pattern ({len(pats)}, in campaign order)")
    ax.set_title("Pattern x joint: max final-window error")
    save(fig, "heatmap.png")
    return files


def _fmt(x, spec=".2e") -> str:
    return "-" if x is None else format(x, spec)


def write_report(store, out_dir: str, extra: dict = None) -> dict:
    """Write ``report.md``, the figures and ``summary.json`` for the runs in ``store``.

    Parameters
    ----------
    store : ResultStore
    out_dir : str
    extra : dict, optional
        Added to ``summary.json`` (e.g. the engine's timing).

    Returns
    -------
    dict
        The summary, with ``files`` (paths written).
    """
    rows = store.rows()
    coords = store.coordinates
    summary = summarize(rows, coords)
    d = store.definition
    files = _figures(rows, summary, coords, out_dir)
    unit = "m, rad" if summary["failed_kind"] == "actuator" else "rad"
    lines = [f"# Failure campaign: {d.get('robot', store.kind)} ({store.kind} controller)", "",
             f"{summary['reconverged']} of {summary['feasible']} feasible runs re-converged "
             f"({_fmt(100 * summary['share'] if summary['share'] is not None else None, '.1f')}"
             f" %); {summary['errors']} run(s) raised; {_infeasible_text(summary)}. "
             f"{d.get('patterns', '?')} patterns x "
             f"{d.get('samples', '?')} sample(s), seed {d.get('seed')}, threshold "
             f"{d.get('threshold')} {unit}; controller {d.get('controller_impl')}, plant "
             f"{d.get('plant')}.", "",
             "## Share re-converged", "",
             "| failed actuators | runs | re-converged | share |", "|---:|---:|---:|---:|"]
    for k, (n, ok) in summary["by_failures"].items():
        lines.append(f"| {k} | {n} | {ok} | {100 * ok / n:.1f} % |")
    lines += ["", "![share by failed actuators](share_by_failures.png)", "",
              f"| {summary['failed_kind']} with a failure | runs | re-converged | share |",
              "|---|---:|---:|---:|"]
    for c, (n, ok) in summary["by_failed"].items():
        lines.append(f"| {c} | {n} | {ok} | {_fmt(100 * ok / n if n else None, '.1f')} % |")
    rc = summary["reconverge_s"]
    lines += ["", f"![share by {summary['failed_kind']}](share_by_joint.png)", "",
              "## Re-convergence time after the last failure", "",
              (f"min {rc['min']:.3f} s, median {rc['median']:.3f} s, max {rc['max']:.3f} s."
               if rc else "No run re-converged."), "",
              "![re-convergence times](reconvergence_times.png)", "",
              "## Worst runs", "",
              f"| pattern | sample | status | max \\|e\\| final window ({unit}) | re-converged after "
              "(s) | failures (time s, mode, value N m) |", "|---|---:|---|---:|---:|---|"]
    for w in summary["worst"]:
        fl = "; ".join((f"A{f['arm']}J{f['joint']}" if "arm" in f else
                        f"J{f['joint']}A{f['actuator']}") + f" {f['time']:.2f} {f['mode']}"
                       + (f" {f['value']:+.3g}" if f.get("value") is not None else "")
                       for f in w["failures"] if "joint" in f)
        status = w["status"] if w["status"] == "ok" else f"error: {w['error']}"
        status += "" if w.get("feasible", True) else " (infeasible)"
        lines.append(f"| {w['pattern']} | {w['sample']} | {status.replace('|', '/')} | "
                     f"{_fmt(w['final_window_max'])} | {_fmt(w['reconverge_s'], '.3f')} | "
                     f"{fl} |")
    lines += ["", "## Pattern x joint maximum error", "", "![heat map](heatmap.png)", "",
              "Rows and columns of the raw data: `results.sqlite`, table `runs` (one row per "
              "run); `docs/campaigns.md` describes the columns.", ""]
    path = os.path.join(out_dir, "report.md")
    with open(path, "w") as fh:
        fh.write("\n".join(lines))
    files.insert(0, path)
    doc = {**summary, "definition": d, **(extra or {})}
    spath = os.path.join(out_dir, "summary.json")
    with open(spath, "w") as fh:
        json.dump(doc, fh, indent=2, sort_keys=True, default=str)
        fh.write("\n")
    files.insert(1, spath)
    return {**doc, "files": files}


def _infeasible_text(summary: dict) -> str:
    n = summary.get("infeasible", 0)
    if not n:
        return "no run infeasible"
    return (f"{n} run(s) infeasible by the sampler's rule, not counted "
            f"({summary.get('infeasible_reconverged', 0)} of them re-converged anyway)")


def campaign_table(summary: dict) -> str:
    """A few lines for the terminal: the worst runs and the share."""
    lines = [f"{'pattern':<28} {'status':<10} {'max|e| final (rad)':>18} {'re-conv (s)':>11}"]
    for w in summary["worst"]:
        status = w["status"] if w.get("feasible", True) else w["status"] + " (inf.)"
        lines.append(f"{w['pattern']:<28} {status:<10} {_fmt(w['final_window_max']):>18} "
                     f"{_fmt(w['reconverge_s'], '.3f'):>11}")
    d = summary["definition"]
    lines.append(f"{d.get('robot')}: {summary['reconverged']}/{summary['feasible']} feasible runs "
                 f"re-converged ({100 * (summary['share'] or 0):.1f} %), {summary['errors']} "
                 f"error(s), {_infeasible_text(summary)}; {d.get('patterns')} patterns x "
                 f"{d.get('samples')} sample(s)")
    return "\n".join(lines)
