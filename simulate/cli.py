"""Command line: ``python -m simulate run ROBOT ...`` and ``python -m simulate campaign ROBOT``.

All argument parsing of ``python -m simulate`` is here, for both model kinds: ``ROBOT`` names
a single arm (:mod:`simulate.arm`) or a cooperating system (a ``robots/<name>.yaml`` with
``arms:``, :mod:`simulate.system`). ``--controller`` picks the adaptive controller's
implementation: ``generated`` (the generated package, compiled C) or ``oracle`` (the
independent numpy reference); ``auto`` takes the generated one when there is a package (a
system: its scenario's ``implementation``); ``numpy`` is accepted as an alias of ``oracle``.

Errors in a scenario (or an unknown robot) print one line naming the file and the field and
exit with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace

from .errors import ScenarioError

__all__ = ["main", "build_parser", "campaign_modes", "run_and_report", "controller_impl"]

#: ``--controller`` values; ``numpy`` is an alias of ``oracle``.
CONTROLLER_CHOICES = ("auto", "generated", "oracle", "numpy")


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
        sp.add_argument("--plant", choices=backends + ("mujoco",),
                        help="plant dynamics backend, or mujoco: MuJoCo (an arm's MJCF or "
                             "URDF file or DH table; a cooperating system: mujoco only)")
        sp.add_argument("--regressor", choices=backends, help="controller regressor backend")
        sp.add_argument("--duration", type=float, help="override the duration (s)")
        sp.add_argument("--no-progress", action="store_true", help="no progress bar")
        sp.add_argument("--controller", choices=CONTROLLER_CHOICES, default="auto",
                        help="adaptive controller: generated (compiled C) or oracle (the "
                             "numpy reference); auto: generated when the package exists (a "
                             "cooperating system: the scenario's `implementation`)")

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
                      help="comma-separated failure modes to draw from: stuck, lock, float, "
                           "weak (single arms; factor in [0.2, 0.8]) [stuck]")
    camp.add_argument("--fraction", type=float, default=0.5,
                      help="stuck values within +-fraction of the peak joint torque [0.5]")
    camp.add_argument("--parquet", action="store_true",
                      help="also export the runs to results.parquet")
    return p


def controller_impl(args, auto="auto"):
    """``--controller`` as an implementation: ``"generated"``, ``"oracle"`` (also for its
    alias ``numpy``), or ``auto`` for ``auto``."""
    c = getattr(args, "controller", "auto") or "auto"
    return {"auto": auto, "generated": "generated", "numpy": "oracle", "oracle": "oracle"}[c]


def _checked_robot(sc, path, robot):
    if sc.robot != robot:
        raise ScenarioError(path, "robot", f"the scenario is for {sc.robot!r}, not {robot!r}")
    return sc


def _arm_scenario(args):
    from .arm.scenario import default_scenario_path, load_scenario, with_plant

    path = args.scenario or default_scenario_path(args.robot)
    sc = _checked_robot(load_scenario(path), path, args.robot)
    backends = dict(sc.backends)
    if getattr(args, "plant", None):
        sc = _renamed(sc, with_plant(sc, "mujoco" if args.plant == "mujoco" else "model"))
    for key in ("plant", "regressor"):
        if getattr(args, key) and getattr(args, key) != "mujoco":
            backends[key] = getattr(args, key)
    sc = replace(sc, backends=backends)
    if args.duration:
        sc = replace(sc, duration=args.duration)
    return sc


def _system_scenario(args):
    from .system.scenario import default_coop_scenario_path, load_coop_scenario

    path = args.scenario or default_coop_scenario_path(
        args.robot, "campaign" if args.command == "campaign" else "default")
    sc = _checked_robot(load_coop_scenario(path), path, args.robot)
    if getattr(args, "duration", None):
        sc = replace(sc, duration=args.duration)
    plant = getattr(args, "plant", None)
    if plant:
        if plant != "mujoco":
            raise ScenarioError("<command line>", "--plant", "a cooperating system takes "
                                "--plant mujoco only (else the scenario's `plant`)")
        from .system.scenario import with_coop_plant
        sc = _renamed(sc, with_coop_plant(sc, plant))
    return sc


def _renamed(old, new):
    """``new`` (``old`` on the plant the command line asks for), named ``<name>_<plant>``
    when that plant is not the scenario's own, so its output folder is not the scenario's."""
    return new if new.plant == old.plant else replace(new, name=f"{old.name}_{new.plant}")


def campaign_modes(args, system: bool = False) -> tuple:
    """The ``--modes`` of a campaign command, checked with ``--workers`` (a cooperating
    ``system`` has the constant modes only, not ``weak``)."""
    from .failures import CONSTANT_MODES, FAILURE_MODES

    allowed = CONSTANT_MODES if system else FAILURE_MODES
    modes = tuple(m.strip() for m in args.modes.split(",") if m.strip())
    bad = [m for m in modes if m not in allowed]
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


def _arm(args) -> int:
    """``run`` or ``campaign`` of a single arm (the concurrent controller)."""
    sc = _arm_scenario(args)
    if args.command == "run":
        from .arm.run import run_scenario, summary_table

        doc = run_scenario(sc, args.out, progress=not args.no_progress,
                           plots=not args.no_plots, impl=controller_impl(args))
        print(summary_table(doc))
        print(f"wrote {', '.join(doc['files'])}")
        return 0 if doc["adaptive"].get("final_window_ok", True) else 1
    from .campaign.concurrent import concurrent_campaign

    camp = concurrent_campaign(sc, samples=args.samples, seed=args.seed,
                               max_patterns=args.max_patterns, modes=campaign_modes(args),
                               fraction=args.fraction, impl=controller_impl(args),
                               package_dir=args.package)
    return run_and_report(camp, sc.robot, args)


def _system(args) -> int:
    """``run`` or ``campaign`` of a cooperating system (the cooperative controller)."""
    sc = _system_scenario(args)
    impl = controller_impl(args, auto=None)   # None: the scenario's `implementation`
    if args.command == "run":
        from .system.run import coop_summary, run_coop_scenario

        doc = run_coop_scenario(sc, args.out, progress=not args.no_progress,
                                plots=not args.no_plots, impl=impl)
        print(coop_summary(doc))
        print(f"wrote {', '.join(doc['files'])}")
        return 0 if doc["adaptive"].get("final_window_ok", True) else 1
    from .campaign.cooperative import cooperative_campaign

    modes = campaign_modes(args, system=True)
    if getattr(args, "regressor", None):
        raise ScenarioError("<command line>", "--regressor", "not used by the campaign of a "
                            "cooperating system")
    camp = cooperative_campaign(sc, samples=args.samples, seed=args.seed,
                                max_patterns=args.max_patterns, modes=modes,
                                fraction=args.fraction, impl=impl,
                                package_dir=getattr(args, "package", None))
    return run_and_report(camp, sc.robot, args)


def main(argv=None) -> int:
    """Entry point; returns the exit status."""
    from .system.setup import is_system

    args = build_parser().parse_args(argv)
    try:
        return _system(args) if is_system(args.robot) else _arm(args)
    except ScenarioError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
