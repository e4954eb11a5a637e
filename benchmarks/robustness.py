"""``make sweep`` and ``make noise``: the default concurrent controller on every shipped robot.

``python -m benchmarks.robustness sweep [--robots ...] [--references 2] [--draws 2]
[--duration 30] [--options defaults] [--payloads 0 0.5 1] [--payload-of link] [--rows FILE]``
prints, per robot and payload (a point mass on the plant's last link, 5 cm out along its z
axis, shares of that link's nominal mass or, ``--payload-of capacity``, of what the arm can
hold, the gain rule's payload bound :func:`simulate.sweep.payload_capacity`; the controller's
model has none), the worst final error without and with failures (over the feasible draws:
the draws the campaign's feasibility rule rejects are run but counted apart, column
``infeasible``), the number of diverged runs, the largest peak joint speed over the
description's velocity limit (``speed_ratio``, ``-`` without limits) and peak error over the
initial offset (``error_ratio``; starts 0.02-0.2 rad off at rest), the peak torque and the
largest estimates of the sweep of :func:`simulate.sweep.sweep` (``--rows``: every run's row
as JSON); ``python -m benchmarks.robustness noise [--duration
3600] [--window 600] [--levels 1e-5 1e-4] [--options defaults unstated off]`` prints the
per-window estimate sizes of :func:`simulate.sweep.long_run` at two noise levels for the
option sets of :data:`OPTIONS` (``no-delay`` also available). Figures only, never pass/fail.
Robots with one actuator per joint (panda, scara_mdh) are simulated with two per joint, a
stated simulation assumption (docs/controller_defaults.md). The closed loop runs in C
(:mod:`simulate.fastloop`, ``--backend c``, the default when a compiler is there) or in
Python (``--backend python``, 100 times slower or more); the noise run ends with the table of
docs/controller_defaults.md and the time per simulated step. Run times: the sweep about a
minute per robot in C; the noise benchmark about 10 minutes.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile

from simulate.noise import MeasurementNoise
from simulate.sweep import OFFSETS, format_rows, long_run, payload_capacity, summarize, sweep

__all__ = ["run_sweep", "run_noise", "noise_table", "main", "ROBOTS", "NOISE_LEVELS"]

ROBOTS = ("planar3", "puma560", "arm6", "panda", "scara_mdh")
NOISE_LEVELS = ((1e-5, 1e-3), (1e-4, 1e-2))   # (rad on q, rad/s on q_dot)
#: ``make noise`` option sets: ``(controller options, whether the rule is told the rate
#: noise)``. ``defaults``: the defaults with the run's rate noise stated to the gain rule
#: (``velocity_noise``, which picks the slower constants at 1e-2 rad/s); ``unstated``: the
#: defaults without it (the faster constants at every level); ``no-delay``: the defaults
#: without the delayed velocity error in ``vd``; ``no-leak``: the defaults, unstated, without
#: the leak towards the initial estimates; ``off``: plain gradient adaptation (no sigma, no
#: leak, no projection, no delay) with the noise stated (docs/controller_defaults.md).
OPTIONS = {"defaults": ({}, True), "unstated": ({}, False),
           "no-delay": ({"vd_delay": 0.0}, True), "no-leak": ({"leak": 0.0}, False),
           "off": ({"sigma": 0.0, "leak": 0.0, "theta_bounds": None, "p_bounds": None, "vd_delay": 0.0},
                   True)}


def _robot(name: str, tmp: str):
    """The robot on its generated package with the simulated actuator counts (generated
    under ``tmp`` unless ``generated/<name>`` has them): ``(robot, actuators, package)``."""
    from derive.arm import load_description
    from simulate import fastloop, robots

    acts = tuple(max(2, m) for m in load_description(name).actuators)
    package = fastloop.package_for(name, acts, root=tmp)
    robot = robots.load_robot(name, plant="generated", regressor="generated", package=package)
    return robot, acts, package


def run_sweep(args) -> None:
    cols = ["robot", "payload", "payload_share", "failures", "runs", "diverged", "infeasible",
            "worst_final", "worst_joint", "worst_offset", "speed_ratio", "error_ratio",
            "peak_speed", "peak_u", "theta_abs_max", "p_abs_max"]
    rows = []
    with tempfile.TemporaryDirectory(prefix="sweep-") as tmp:
        for name in args.robots:
            robot, acts, package = _robot(name, tmp)
            mass = payload_capacity(robot, acts) if args.payload_of == "capacity" else None
            if args.payload_of == "capacity" and mass is None:
                print(f"{name}: no payload bound (no effort limits), skipped", flush=True)
                continue
            for label in args.options:
                got = sweep(robot, duration=args.duration, references=args.references,
                            draws=args.draws, actuators=acts, seed=args.seed,
                            backend=args.backend, package=package, options=OPTIONS[label][0],
                            payloads=args.payloads, payload_mass=mass)
                for r in got:
                    r["options"] = label
                rows += got
                print(f"options {label}:\n" + format_rows(summarize(got), cols), flush=True)
    of = "what the arm can hold" if args.payload_of == "capacity" else "its mass"
    print("\n== sweep summary: default gains, 1 kHz, theta0 = 0.7 theta, offsets "
          f"{', '.join(f'{o:g}' for o in OFFSETS)} rad from rest; payload (kg) on the plant's "
          f"last link, shares {args.payloads} of {of}, not in the model; infeasible draws "
          "counted apart; targets (feasible runs): final error <= 3e-4 rad without failures, "
          "<= 1e-3 rad with; speed_ratio <= 1, error_ratio <= 2\n")
    for label in args.options:
        if len(args.options) > 1:
            print(f"options {label}:")
        print(format_rows(summarize([r for r in rows if r["options"] == label]), cols))
    if args.rows:
        with open(args.rows, "w") as fh:
            json.dump(rows, fh, indent=1, default=float)


def _series(values) -> str:
    return ", ".join(f"{v:.3g}" for v in values)


def noise_table(results, window: float) -> str:
    """The markdown table of docs/controller_defaults.md from the runs of :func:`run_noise`."""
    lines = [f"| robot | noise q, q̇ | options | max \\|θ̂\\| per {window:g} s window | "
             f"max \\|p̂\\| | max \\|e\\| (rad or m) | µs per step |",
             "|---|---|---|---|---|---|---|"]
    for r in results:
        out = r["out"]
        us = 1e6 * out["seconds"] / max(out["steps"], 1)
        lines.append(f"| {r['robot']} | {r['q']:.0e} rad, {r['qd']:.0e} rad/s | {r['options']} "
                     f"| {_series(out['theta'])} | {_series(out['p'])} | {_series(out['e'])} "
                     f"| {us:.3g} |")
    return "\n".join(lines)


def run_noise(args) -> None:
    results = []
    with tempfile.TemporaryDirectory(prefix="noise-") as tmp:
        for name in args.robots:
            robot, acts, package = _robot(name, tmp)
            for sq, sv in NOISE_LEVELS:
                if args.levels and sq not in args.levels:
                    continue
                for label in args.options:
                    def show(w, th, p, e, name=name, sq=sq, label=label):
                        print(f"  {name} {sq:.0e} {label} window {w + 1}: max |theta| {th:.3g}"
                              f"  max |p| {p:.3g}  max |e| {e:.3g}", flush=True)
                    out = long_run(robot, MeasurementNoise(q=sq, qd=sv, seed=1),
                                   duration=args.duration, window=args.window,
                                   actuators=acts, options=OPTIONS[label][0], progress=show,
                                   backend=args.backend, package=package,
                                   rule={"velocity_noise": sv} if OPTIONS[label][1] else None)
                    us = 1e6 * out["seconds"] / max(out["steps"], 1)
                    print(f"{name:8s} noise q {sq:.0e} qd {sv:.0e} options {label:8s} "
                          f"failure {out['failures']} ({out['backend']}, {us:.3g} us/step)")
                    for key in ("theta", "p", "e"):
                        print(f"    max |{key}| per {args.window:g} s window: "
                              + " ".join(f"{v:.3g}" for v in out[key]), flush=True)
                    results.append({"robot": name, "q": sq, "qd": sv, "options": label,
                                    "out": out})
    print(f"\n== noise: default gains, 1 kHz, theta0 = 0.7 theta, one stuck actuator, "
          f"{args.duration:g} s; actuators per joint as simulated (panda, scara_mdh: 2)\n")
    print(noise_table(results, args.window), flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.robustness", description=__doc__)
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("sweep")
    s.add_argument("--robots", nargs="*", default=list(ROBOTS))
    s.add_argument("--references", type=int, default=2)
    s.add_argument("--draws", type=int, default=2)
    s.add_argument("--duration", type=float, default=30.0)
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--options", nargs="*", choices=list(OPTIONS), default=["defaults"])
    s.add_argument("--payloads", nargs="*", type=float, default=[0.0, 0.5, 1.0],
                   help="payload on the plant's last link, shares of that link's nominal "
                        "mass (model error: the controller's model has none) [0 0.5 1]")
    s.add_argument("--payload-of", choices=("link", "capacity"), default="link",
                   help="the payload shares are of the last link's nominal mass (link) or of "
                        "what the arm can hold, the rule's payload bound (capacity) [link]")
    s.add_argument("--backend", choices=("auto", "c", "python"), default="auto",
                   help="closed loop in C (simulate/fastloop.py) or Python; auto: C if "
                        "a compiler is there")
    s.add_argument("--rows", help="also write every run's row (JSON) to this file")
    n = sub.add_parser("noise")
    n.add_argument("--robots", nargs="*", default=list(ROBOTS))
    n.add_argument("--duration", type=float, default=3600.0)
    n.add_argument("--window", type=float, default=600.0)
    n.add_argument("--levels", nargs="*", type=float, default=[],
                   help="position noise levels to run (default both: 1e-5 1e-4)")
    n.add_argument("--options", nargs="*", choices=list(OPTIONS),
                   default=["defaults", "unstated", "off"])
    n.add_argument("--backend", choices=("auto", "c", "python"), default="auto")
    args = ap.parse_args(argv)
    (run_sweep if args.what == "sweep" else run_noise)(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
