"""Command line: ``python -m identify design|fit|validate ROBOT ...``.

Any input error (a missing column, a wrong joint count, NaN rows, time going back, too few
samples, positions outside the joint limits, an unknown robot, bad options) prints one
paragraph naming the file and the column and exits with status 2, without a traceback;
results are written through :func:`identify.output.staged`, so a failing run leaves earlier
output as it was.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from derive.description import InputError

from .excitation import DEFAULTS

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m identify``."""
    p = argparse.ArgumentParser(prog="python -m identify",
                                description="Excitation design, parameter identification "
                                            "and validation on a generated package.")
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("design", help="design an excitation trajectory")
    d.add_argument("robot", help="robot name (e.g. planar3) or generated package directory")
    d.add_argument("--duration", type=float, help="s, whole periods [one period]")
    d.add_argument("--harmonics", type=int, default=DEFAULTS["harmonics"],
                   help=f"harmonics per joint [{DEFAULTS['harmonics']}]")
    d.add_argument("--base-frequency", type=float, default=DEFAULTS["base_frequency"],
                   help=f"Hz [{DEFAULTS['base_frequency']}]")
    d.add_argument("--rate", type=float, default=DEFAULTS["rate"],
                   help=f"output sample rate, Hz [{DEFAULTS['rate']:g}]")
    d.add_argument("--seed", type=int, default=DEFAULTS["seed"],
                   help=f"seed of the random start [{DEFAULTS['seed']}]")
    d.add_argument("--acceleration", type=float, help="acceleration limit, rad/s^2 [none]")
    d.add_argument("--max-iter", type=int, default=DEFAULTS["max_iter"],
                   help=f"IPOPT iterations at most [{DEFAULTS['max_iter']}]")
    d.add_argument("--out", help="output directory [identify_out/<robot>]")
    f = sub.add_parser("fit", help="identify parameters from a measurement CSV")
    f.add_argument("robot")
    f.add_argument("data", help="CSV with t, q1..qn, tau1..taun (optional qd.., qdd..)")
    f.add_argument("--out", help="output directory [identify_out/<robot>]")
    f.add_argument("--friction", action="store_true",
                   help="add viscous and Coulomb friction columns for the joints whose "
                        "description has none")
    f.add_argument("--cutoff", type=float, help="filter cut-off, Hz [sample rate / 20]")
    f.add_argument("--write-urdf", action="store_true",
                   help="also write the URDF with identified inertials (URDF robots)")
    v = sub.add_parser("validate", help="torque prediction error of an identification")
    v.add_argument("robot")
    v.add_argument("identified", help="identified.json of `fit`")
    v.add_argument("data", help="validation CSV")
    v.add_argument("--cutoff", type=float, help="filter cut-off, Hz [sample rate / 20]")
    for sp in (d, f):
        sp.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def _nlp_outcome(nlp: dict, option: str) -> str:
    """One phrase for how IPOPT ended: converged, or stopped at the iteration limit (the
    result is still brought within the limits before it is written) and how to give it more."""
    head = f"{nlp['iterations']} IPOPT iterations, {nlp['seconds']:.2f} s"
    if nlp["status"] == "Maximum_Iterations_Exceeded":
        return f"{head}: stopped at the iteration limit, not converged ({option} N gives more)"
    if nlp["status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
        return f"{head}: converged"
    return f"{head}: IPOPT status {nlp['status']}"


def _out(args) -> Path:
    return Path(args.out) if args.out else Path("identify_out") / Path(str(args.robot)).name


def _design(args) -> int:
    from .excitation import design
    from .output import staged
    from .report import write_excitation

    exc = design(args.robot, duration=args.duration, harmonics=args.harmonics,
                 base_frequency=args.base_frequency, rate=args.rate, seed=args.seed,
                 acceleration=args.acceleration, max_iter=args.max_iter,
                 progress=not args.no_progress)
    out = _out(args)
    with staged(out) as tmp:
        write_excitation(tmp, exc)
    print(f"{exc.robot}: {exc.t.size} samples over {exc.options['duration']:g} s, condition "
          f"number {exc.condition_number:.4g} (columns scaled to unit norm) against "
          f"{exc.random_condition_number:.4g} for a random Fourier trajectory of the same "
          f"size; {_nlp_outcome(exc.nlp, '--max-iter')}")
    if exc.limits.defaulted:
        print(f"default limits (±π rad, 2 rad/s) for: {', '.join(exc.limits.defaulted)}")
    print(f"wrote {out}/excitation.csv, excitation.json, excitation.png")
    return 0


def _fit(args) -> int:
    from .identification import fit, predict
    from .output import staged
    from .report import write_identification
    from .robot import load_package

    pkg = load_package(args.robot)
    ident = fit(pkg, args.data, friction=args.friction, cutoff=args.cutoff,
                progress=not args.no_progress)
    pr = ident.prepared
    tau_pred = predict(pkg, ident.as_dict(), pr.q, pr.qd, pr.qdd, prepared=pr)
    out = _out(args)
    with staged(out) as tmp:
        files = write_identification(tmp, ident, tau_pred)
        if args.write_urdf:
            from .urdf import write_urdf
            files.append(write_urdf(tmp, pkg, ident.theta))
    rms = ", ".join(f"{x:.4g}" for x in ident.residual_rms)
    rel = ident.theta_base_rel_std
    worst = int(np.argmax(np.where(np.isfinite(rel), rel, -1.0)))
    print(f"{ident.robot}: {ident.samples} samples, condition number "
          f"{ident.condition_number:.4g}, WLS residual RMS per joint {rms} (N m | N); "
          f"largest relative std {rel[worst]:.3g} % ({ident.base_param_names[worst]})")
    print(f"wrote {out}/{', '.join(files)}")
    return 0


def _validate(args) -> int:
    from .identification import validate

    val = validate(args.robot, args.identified, args.data, cutoff=args.cutoff)
    print(f"{val.samples} samples")
    print("joint  rms error   rms measured  ratio")
    for i, (e, m, r) in enumerate(zip(val.rms_error, val.rms_measured, val.ratio)):
        print(f"{i + 1:5d}  {e:10.4g}  {m:12.4g}  {r:6.3g}")
    return 0


def main(argv=None) -> int:
    """Entry point; returns the exit status."""
    args = build_parser().parse_args(argv)
    run = {"design": _design, "fit": _fit, "validate": _validate}[args.command]
    try:
        return run(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
