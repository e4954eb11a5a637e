"""Command line: ``python -m codegen gen ROBOT [--out DIR] [--no-compile]``.

``ROBOT`` is a robot name under ``robots/`` or a description file, whatever ``derive.load``
accepts. Stages and their timings go to stderr. A bad description (``DescriptionError``, any
``ValueError`` or a missing file while loading) prints one paragraph and exits with status 2;
anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import sys
import textwrap
import time
from pathlib import Path

__all__ = ["main"]

EXIT_BAD_INPUT = 2


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m codegen",
                                description="Generate C and Python code for a robot model.")
    sub = p.add_subparsers(dest="command", required=True)
    g = sub.add_parser("gen", help="generate the package of one robot")
    g.add_argument("robot", help="robot name (robots/<name>.*) or path to a description")
    g.add_argument("--out", type=Path, default=None,
                   help="output package directory (default: generated/<name>)")
    g.add_argument("--no-compile", action="store_true",
                   help="skip the compile check (building the shared library)")
    return p


def _report(stage: str, seconds) -> None:
    if seconds is None:
        print(f"codegen: {stage}", file=sys.stderr)
    else:
        print(f"codegen: {stage:<14s} {seconds:8.2f} s", file=sys.stderr)


def _bad_input(robot: str, exc: BaseException) -> int:
    text = (f"error: robot {robot!r} cannot be loaded ({type(exc).__name__}): {exc}. Fix the "
            f"description, or give the name of a robot under robots/ or the path of a "
            f"description file, and run again.")
    print(textwrap.fill(text, 100), file=sys.stderr)
    return EXIT_BAD_INPUT


def _gen(args) -> int:
    import derive
    from derive.description import DescriptionError

    from . import pipeline

    t0 = time.perf_counter()
    try:
        model = derive.load(args.robot)
    except (ValueError, FileNotFoundError) as exc:  # DescriptionError is a ValueError
        return _bad_input(args.robot, exc)
    try:
        model.function_specs()  # the derivation itself (the model caches it)
    except DescriptionError as exc:
        return _bad_input(args.robot, exc)
    _report("derive", time.perf_counter() - t0)
    out = args.out if args.out is not None else Path("generated") / model.name
    try:
        files = pipeline.generate(model, out, compile_check=not args.no_compile,
                                  progress=_report)
    except DescriptionError as exc:  # found while deriving (the model is lazy)
        return _bad_input(args.robot, exc)
    _report(f"wrote {len(files)} files to {out}", None)
    return 0


def main(argv=None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    if args.command == "gen":
        return _gen(args)
    raise AssertionError(args.command)  # argparse rejects unknown commands
