"""Command line: ``python -m simulate run ROBOT ...`` and ``python -m simulate campaign ROBOT``.

Errors in a scenario (or an unknown robot) print one line naming the file and the field and
exit with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace

from .errors import ScenarioError

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m simulate``."""
    p = argparse.ArgumentParser(prog="python -m simulate",
                                description="Closed-loop simulation of the adaptive "
                                            "actuator-failure-compensation controller.")
    sub = p.add_subparsers(dest="command", required=True)
    backends = ("auto", "generated", "model", "reference")

    def common(sp):
        sp.add_argument("robot", help="robot name, e.g. planar3")
        sp.add_argument("--scenario", help="scenario YAML (default "
                                           "simulate/scenarios/<robot>_default.yaml)")
        sp.add_argument("--out", help="output directory")
        sp.add_argument("--plant", choices=backends, help="plant dynamics backend")
        sp.add_argument("--regressor", choices=backends, help="controller regressor backend")
        sp.add_argument("--duration", type=float, help="override the duration (s)")
        sp.add_argument("--no-progress", action="store_true", help="no progress bar")
        sp.add_argument("--controller", choices=("auto", "numpy", "oracle", "generated"),
                        default="auto",
                        help="adaptive controller: the generated C one (auto: when the "
                             "package exists; a cooperating system's scenario "
                             "`implementation`) or the numpy reference (numpy, oracle)")

    run = sub.add_parser("run", help="run one scenario (adaptive and fixed controller)")
    common(run)
    run.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    camp = sub.add_parser("campaign", help="every admissible failure pattern, on Dask")
    common(camp)
    camp.add_argument("--samples", type=int, default=1, help="random draws per pattern [1]")
    camp.add_argument("--seed", type=int, default=0, help="campaign seed [0]")
    camp.add_argument("--workers", type=int,
                      help="worker processes of the local Dask cluster [number of cores]")
    camp.add_argument("--scheduler", help="run on an existing Dask cluster, e.g. "
                                          "tcp://HOST:8786 (no local cluster)")
    camp.add_argument("--resume", action="store_true",
                      help="continue the campaign stored in the output directory")
    camp.add_argument("--package", help="generated package directory shipped to the workers "
                                        "[generated/<robot>]")
    camp.add_argument("--max-patterns", type=int, help="random subset of the patterns")
    camp.add_argument("--modes", default="stuck",
                      help="comma-separated failure modes to draw from [stuck]")
    camp.add_argument("--fraction", type=float, default=0.5,
                      help="stuck values within +-fraction of the peak joint torque [0.5]")
    camp.add_argument("--parquet", action="store_true",
                      help="also export the runs to results.parquet")
    return p


def _scenario(args):
    from .scenario import default_scenario_path, load_scenario

    path = args.scenario or default_scenario_path(args.robot)
    sc = load_scenario(path)
    if sc.robot != args.robot:
        raise ScenarioError(path, "robot", f"the scenario is for {sc.robot!r}, not "
                                           f"{args.robot!r}")
    backends = dict(sc.backends)
    for key in ("plant", "regressor"):
        if getattr(args, key):
            backends[key] = getattr(args, key)
    sc = replace(sc, backends=backends)
    if args.duration:
        sc = replace(sc, duration=args.duration)
    return sc


def campaign_modes(args) -> tuple:
    """The ``--modes`` of a campaign command, checked with ``--workers``."""
    from .failures import FAILURE_MODES

    modes = tuple(m.strip() for m in args.modes.split(",") if m.strip())
    bad = [m for m in modes if m not in FAILURE_MODES]
    if bad or not modes:
        raise ScenarioError("<command line>", "--modes", f"unknown mode(s) {bad or modes}")
    if args.workers is not None and args.workers < 1:
        raise ScenarioError("<command line>", "--workers", f"{args.workers} is not >= 1")
    return modes


def run_and_report(camp, robot: str, args) -> int:
    """Run a built campaign of either kind, print its table, return the exit status."""
    import os

    from .campaign import ResultStore, campaign_table, run_campaign

    out = args.out or os.path.join("sim_out", robot, "campaign")
    try:
        doc = run_campaign(camp, out, scheduler=args.scheduler, workers=args.workers,
                           resume=args.resume, progress=not args.no_progress)
    except (RuntimeError, OSError) as exc:   # cluster or worker set-up, not a run
        print(f"error: campaign in {out}: {exc}", file=sys.stderr)
        return 2
    print(campaign_table(doc))
    if args.parquet:
        with ResultStore(doc["store"], camp.kind, camp.definition, resume=True) as st:
            st.to_parquet(os.path.join(out, "results.parquet"))
    print(f"wrote {doc['store']}, {os.path.join(out, 'report.md')}")
    lost = doc.get("engine", {}).get("not_stored", 0)
    if lost:
        print(f"{lost} run(s) not stored ({doc['engine']['first_problem']}); rerun with "
              f"--resume to run them", file=sys.stderr)
    # every run stored, and every feasible one re-converged (infeasible runs: docs/campaigns.md)
    return 0 if doc["reconverged"] == doc["feasible"] and doc["runs"] == len(camp.specs) else 1


def _campaign(args, sc) -> int:
    from .campaign import concurrent_campaign

    modes = campaign_modes(args)
    camp = concurrent_campaign(sc, samples=args.samples, seed=args.seed,
                               max_patterns=args.max_patterns, modes=modes,
                               fraction=args.fraction,
                               impl="numpy" if args.controller == "oracle" else args.controller,
                               package_dir=args.package)
    return run_and_report(camp, sc.robot, args)


def main(argv=None) -> int:
    """Entry point; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        from .cooperative import is_system, run_cli
        if is_system(args.robot):   # a cooperating system: its own scenario schema and loop
            return run_cli(args)
        sc = _scenario(args)
        if args.command == "run":
            from .runner import run_scenario, summary_table

            doc = run_scenario(sc, args.out, progress=not args.no_progress,
                               plots=not args.no_plots,
                               impl="numpy" if args.controller == "oracle" else args.controller)
            print(summary_table(doc))
            print(f"wrote {', '.join(doc['files'])}")
            return 0 if doc["adaptive"].get("final_window_ok", True) else 1
        return _campaign(args, sc)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
