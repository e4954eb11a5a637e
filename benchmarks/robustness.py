"""``make sweep`` and ``make noise``: the default concurrent controller on every shipped robot.

``python -m benchmarks.robustness sweep [--robots ...] [--references 2] [--draws 2]
[--duration 30]`` prints, per robot, the worst final error without and with failures, the
number of diverged runs, the peak torque and the largest estimates of the sweep of
:func:`simulate.sweep.sweep`; ``python -m benchmarks.robustness noise [--duration 3600]
[--window 600] [--levels 1e-5 1e-4] [--options defaults no-delay off]`` prints the per-window
estimate sizes of :func:`simulate.sweep.long_run` at two noise levels, with the defaults,
without the delayed velocity error in ``vd`` (``no-delay``) and with every robustness option
off (:data:`OPTIONS`). Figures only, never
pass/fail. Robots with one actuator per joint (panda) are simulated with two per joint, a
stated simulation assumption (docs/controller_defaults.md). Run times on one core: the sweep
about 3-6 min per robot at the defaults (24 runs of 30 s); a 3600 s noisy run about 15 min
(planar3) to 30 min (7 joints), six per robot.
"""

from __future__ import annotations

import argparse
import sys
import tempfile

from simulate.noise import MeasurementNoise
from simulate.sweep import format_rows, long_run, summarize, sweep

ROBOTS = ("planar3", "puma560", "arm6", "panda")
NOISE_LEVELS = ((1e-5, 1e-3), (1e-4, 1e-2))   # (rad on q, rad/s on q_dot)
#: ``make noise`` option sets: the defaults, the defaults without the delayed velocity error
#: in ``vd``, and plain gradient adaptation (no sigma, no projection, no delay).
OPTIONS = {"defaults": {}, "no-delay": {"vd_delay": 0.0},
           "off": {"sigma": 0.0, "theta_bounds": None, "p_bounds": None, "vd_delay": 0.0}}


def _robot(name: str, tmp: str):
    """The robot on its generated package (generated under ``tmp`` when not in generated/)."""
    from pathlib import Path

    import derive
    from codegen.pipeline import generate
    from simulate import robots

    root = robots.GENERATED_DIR
    if not (root / name / "__init__.py").is_file():
        root = Path(tmp)
        generate(derive.load(name), root / name, compile_check=False)
    saved, robots.GENERATED_DIR = robots.GENERATED_DIR, root
    try:
        robot = robots.load_robot(name, plant="generated", regressor="generated")
    finally:
        robots.GENERATED_DIR = saved
    acts = tuple(max(2, m) for m in robot.actuators)
    return robot, acts


def run_sweep(args) -> None:
    cols = ["robot", "failures", "runs", "diverged", "worst_final", "worst_joint",
            "worst_offset", "peak_u", "theta_abs_max", "p_abs_max"]
    rows = []
    with tempfile.TemporaryDirectory(prefix="sweep-") as tmp:
        for name in args.robots:
            robot, acts = _robot(name, tmp)
            rows += sweep(robot, duration=args.duration, references=args.references,
                          draws=args.draws, actuators=acts, seed=args.seed)
            print(format_rows(summarize([r for r in rows if r["robot"] == name]), cols),
                  flush=True)
    print("\n== sweep summary: default gains, 1 kHz, theta0 = 0.7 theta, offsets 0, 0.01, "
          "0.05, 0.1 rad from rest; targets: no failure < 3e-4, failures < 1e-3 rad\n")
    print(format_rows(summarize(rows), cols))


def run_noise(args) -> None:
    with tempfile.TemporaryDirectory(prefix="noise-") as tmp:
        for name in args.robots:
            robot, acts = _robot(name, tmp)
            for sq, sv in NOISE_LEVELS:
                if args.levels and sq not in args.levels:
                    continue
                for label in args.options:
                    over = OPTIONS[label]
                    def make(robot, acts, th0, dt, over=over):
                        from simulate.sweep import default_controller
                        return default_controller(robot, acts, th0, dt, **over)
                    def show(w, th, p, e, name=name, sq=sq, label=label):
                        print(f"  {name} {sq:.0e} {label} window {w + 1}: max |theta| {th:.3g}"
                              f"  max |p| {p:.3g}  max |e| {e:.3g}", flush=True)
                    out = long_run(robot, MeasurementNoise(q=sq, qd=sv, seed=1),
                                   duration=args.duration, window=args.window,
                                   actuators=acts, make_controller=make, progress=show)
                    print(f"{name:8s} noise q {sq:.0e} qd {sv:.0e} options {label:8s} "
                          f"failure {out['failures']}")
                    for key in ("theta", "p", "e"):
                        print(f"    max |{key}| per {args.window:g} s window: "
                              + " ".join(f"{v:.3g}" for v in out[key]), flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.robustness", description=__doc__)
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("sweep")
    s.add_argument("--robots", nargs="*", default=list(ROBOTS))
    s.add_argument("--references", type=int, default=2)
    s.add_argument("--draws", type=int, default=2)
    s.add_argument("--duration", type=float, default=30.0)
    s.add_argument("--seed", type=int, default=0)
    n = sub.add_parser("noise")
    n.add_argument("--robots", nargs="*", default=list(ROBOTS))
    n.add_argument("--duration", type=float, default=3600.0)
    n.add_argument("--window", type=float, default=600.0)
    n.add_argument("--levels", nargs="*", type=float, default=[],
                   help="position noise levels to run (default both: 1e-5 1e-4)")
    n.add_argument("--options", nargs="*", choices=list(OPTIONS), default=list(OPTIONS))
    args = ap.parse_args(argv)
    (run_sweep if args.what == "sweep" else run_noise)(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
