"""Command line: ``python -m codegen gen ROBOT [--out DIR] [--no-compile] [URDF options]``.

``ROBOT`` is a robot name under ``robots/`` or a description file (``.yaml``, ``.urdf``,
``.xacro``, ``.xml`` MJCF), whatever ``derive.load`` accepts. Options for URDF and MJCF input
(docs/urdf.md, docs/mjcf.md):
``--name NAME``, ``--base LINK``, ``--tip LINK``, ``--no-urdf-friction``, ``--keep-angles``,
``--package-path DIR`` (repeatable). Stages, their timings and the loader's notices go to
stderr. Any failure, at any stage, prints one paragraph (:mod:`codegen.errors`) and exits with
status 2; the previous output is left as it was.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import errors

__all__ = ["main"]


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
    g.add_argument("--name", default=None,
                   help="robot name to use instead of the file's (letters, digits, single "
                        "underscores, a letter first)")
    g.add_argument("--base", default=None, metavar="LINK",
                   help="URDF: base link of the chain; MJCF: base body")
    g.add_argument("--tip", default=None, metavar="LINK",
                   help="URDF: tip link of the chain; MJCF: tip body or site")
    g.add_argument("--no-urdf-friction", action="store_true",
                   help="URDF: leave <dynamics damping friction> out of the model (MJCF: "
                        "damping and frictionloss)")
    g.add_argument("--keep-angles", action="store_true",
                   help="keep angles near a multiple of pi/2 as written (default: exact)")
    g.add_argument("--package-path", action="append", default=[], metavar="DIR",
                   help="xacro: directory holding ROS packages for $(find pkg) and "
                        "package:// (repeatable)")
    return p


def _report(stage: str, seconds) -> None:
    if seconds is None:
        print(f"codegen: {stage}", file=sys.stderr)
    else:
        print(f"codegen: {stage:<14s} {seconds:8.2f} s", file=sys.stderr)


def _fail(robot: str, stage: str, exc: BaseException) -> int:
    print(errors.paragraph(robot, stage, exc), file=sys.stderr)
    return errors.EXIT_FAILURE


def _options(args):
    from derive.sources import LoadOptions

    return LoadOptions(name=args.name, base=args.base, tip=args.tip,
                       urdf_friction=not args.no_urdf_friction, keep_angles=args.keep_angles,
                       package_paths=tuple(args.package_path))


def _gen(args) -> int:
    robot = args.robot
    t0 = time.perf_counter()
    try:
        import derive
        from runtime import build

        from . import pipeline

        model = derive.load(args.robot, _options(args))
    except Exception as exc:  # DescriptionError and anything else met while reading
        return _fail(robot, "description", exc)
    robot = model.name
    for notice in model.desc.notices:
        _report(f"note: {notice}", None)
    if not args.no_compile:
        try:
            build.find_compiler()
        except build.CompilerNotFound as exc:
            return _fail(robot, "compilation", exc)
    try:
        model.function_specs()  # the derivation itself (the model caches it)
    except Exception as exc:
        return _fail(robot, "derivation", exc)
    _report("derive", time.perf_counter() - t0)
    out = args.out if args.out is not None else Path("generated") / model.name
    try:
        files = pipeline.generate(model, out, compile_check=not args.no_compile,
                                  progress=_report)
    except Exception as exc:
        return _fail(robot, errors.stage_of(exc, "writing the output"), exc)
    _report(f"wrote {len(files)} files to {out}", None)
    return 0


def main(argv=None) -> int:
    """Run the command line; returns the exit status."""
    args = _parser().parse_args(argv)
    if args.command == "gen":
        return _gen(args)
    raise AssertionError(args.command)  # argparse rejects unknown commands
