"""Model -> generated package directory, in one deterministic pass.

:func:`generate` runs the stages in order, each timed through an optional ``progress``
callback: ``specs`` (collect every function spec and the metadata, check them), ``casadi``
(convert all of them), ``C`` (emit one CasADi source and the serialized fallback), ``latex``
(the model's equations), ``render`` (templates), ``compile check`` (build the shared library
once). Everything is written into a
temporary directory next to the output and swapped in at the end, so a failure at any stage
leaves the previous output untouched.

Files of a package for robot ``r``::

    r.h  r.c  r_api.c  Makefile  CMakeLists.txt  example.c      C library and build files
    __init__.py  _runtime/                                      Python package
    r_functions.casadi                                          CasADi fallback (no compiler)
    params.json  model.tex  model.md  README.md                 data and documentation

plus, for each controller the model lists (``model.controller_laws()``), the files of its
:class:`codegen.controllers.ControllerSpec` (C controller with the law's kernels printed into
it). ``_runtime/`` is the project's ``runtime/`` folder copied whole (:func:`runtime_files`):
library loading, the build helpers, the controllers' Python classes and what they use. The
model is anything satisfying :class:`codegen.model.GeneratableModel`.
"""

from __future__ import annotations

import json
import os
import pprint
import shutil
import tempfile
import textwrap
import time
from contextlib import contextmanager
from pathlib import Path

from runtime import build

from . import emit, errors, render
from .controllers import controller_spec
from .model import GeneratableModel, check_metadata

__all__ = ["generate", "check_metadata", "package_files", "c_sources", "runtime_files",
           "RESERVED_NAMES", "RUNTIME_DIR", "RUNTIME_PACKAGE"]

_TEMPLATES = (  # (template, output name pattern)
    ("c/robot.h.j2", "{robot}.h"),
    ("c/robot_api.c.j2", "{robot}_api.c"),
    ("c/example.c.j2", "example.c"),
    ("c/Makefile.j2", "Makefile"),
    ("c/CMakeLists.txt.j2", "CMakeLists.txt"),
    ("python/__init__.py.j2", "__init__.py"),
    ("docs/README.md.j2", "README.md"),
)
#: The project's ``runtime/`` folder, copied whole into every package as :data:`RUNTIME_PACKAGE`.
RUNTIME_DIR = Path(build.__file__).resolve().parent
#: Name of the runtime subpackage inside a generated package.
RUNTIME_PACKAGE = "_runtime"
#: Module-level names of the generated ``__init__.py`` that a function may not take (the
#: controllers' class names are reserved as well).
RESERVED_NAMES = frozenset({"ROBOT", "N_JOINTS", "JOINT_NAMES", "ACTUATORS", "PARAM_NAMES",
                            "THETA", "BASE_PARAM_NAMES", "BASE_MAP", "base_params", "backend",
                            "EFFORT_LIMITS", "VELOCITY_LIMITS", "POSITION_LIMITS"})
_THETA = "theta"


def c_sources(robot: str, controllers=()) -> list:
    """File names of a package's C sources, in compile order.

    Parameters
    ----------
    robot : str
    controllers : sequence of ControllerSpec
        The package's controllers, in the model's order.
    """
    return [f"{robot}.c", f"{robot}_api.c"] + [
        pattern.format(robot=robot) for c in controllers for pattern in c.c_sources]


def runtime_files() -> list:
    """The files of :data:`RUNTIME_DIR` a package carries (Python modules and C headers).

    Returns
    -------
    list of pathlib.Path
        Sorted by name.
    """
    return sorted(f for f in RUNTIME_DIR.iterdir() if f.is_file() and f.suffix in (".py", ".h"))


def _check_functions(functions, p: int, reserved) -> None:
    for ef in functions:
        if ef.name in reserved:
            raise ValueError(f"function name {ef.name!r} is reserved in the generated package")
        for a in ef.inputs:
            if a.name == _THETA and a.shape[0] != p:
                raise ValueError(f"{ef.c_name}: input theta has {a.shape[0]} entries but the "
                                 f"metadata lists {p} parameters")


@contextmanager
def _stage(progress, name: str):
    t0 = time.perf_counter()
    try:
        yield
    except BaseException as exc:
        errors.mark_stage(exc, name)  # for the command line's error paragraph
        raise
    if progress is not None:
        progress(name, time.perf_counter() - t0)


def generate(model: GeneratableModel, out_dir, *, compile_check: bool = True,
             progress=None) -> list:
    """Generate the package of ``model`` into ``out_dir``.

    Parameters
    ----------
    model : codegen.model.GeneratableModel
        ``name``, ``function_specs()``, ``controller_laws()``, ``metadata()``,
        ``latex_tex()``, ``latex_markdown()`` (e.g. what ``derive.load`` returns).
    out_dir : path-like
        Package directory; replaced as a whole if it exists and holds a generated package.
    compile_check : bool
        Build the shared library (into ``out_dir/build``) before swapping the output in;
        skipped with a note when no C compiler is found.
    progress : callable, optional
        ``progress(stage, seconds)`` after each stage; ``seconds`` is ``None`` for a note.

    Returns
    -------
    list of pathlib.Path
        The files written, sorted by name.
    """
    robot = emit.check_identifier(model.name, "robot name")
    out_dir = Path(out_dir)
    _check_replaceable(out_dir)
    with _stage(progress, "specs"):
        specs = list(model.function_specs())
        laws = list(model.controller_laws())
        controllers = [controller_spec(law.name) for law in laws]
        meta = check_metadata(model.metadata(), robot)
    with _stage(progress, "casadi"):
        functions = emit.casadi_functions(robot, specs)
        reserved = RESERVED_NAMES | {c.class_name for c in controllers if c.runtime}
        _check_functions(functions, len(meta["param_names"]), reserved)
    with _stage(progress, "C"):
        files = {f"{robot}.c": emit.emit_c(robot, functions).encode(),
                 f"{robot}_functions.casadi": emit.serialize_functions(functions)}
    with _stage(progress, "latex"):
        latex = {"model.tex": model.latex_tex(), "model.md": model.latex_markdown()}
    with _stage(progress, "render"):
        files.update(package_files(robot, functions, meta, latex, laws))
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.tmp-", dir=out_dir.parent))
    try:
        os.chmod(tmp, 0o755)  # mkdtemp makes it private
        for name in sorted(files):
            (tmp / name).parent.mkdir(parents=True, exist_ok=True)
            (tmp / name).write_bytes(files[name])
        if compile_check:
            with _stage(progress, "compile check"):
                skipped = _compile_check(tmp, robot, functions, c_sources(robot, controllers))
            if skipped and progress is not None:
                progress(f"compile check skipped: {skipped}", None)
        _swap_in(tmp, out_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return [out_dir / name for name in sorted(files)]


def package_files(robot: str, functions, meta: dict, latex: dict, laws=()) -> dict:
    """Rendered files of the package, ``{file name: bytes}`` (everything except the CasADi C).

    ``latex`` maps ``model.tex`` and ``model.md`` to the model's equations; ``laws`` are the
    model's :class:`~derive.contract.ControllerLaw` records.
    """
    controllers = [(controller_spec(law.name), law) for law in laws]
    ctx = _context(robot, functions, meta, controllers)
    out = {}
    for template, pattern in _TEMPLATES:
        name = pattern.format(robot=robot)
        out[name] = render.render(template, name, **ctx).encode()
    for (spec, _), ctl in zip(controllers, ctx["controllers"]):
        for template, pattern in spec.templates:
            name = pattern.format(robot=robot)
            out[name] = render.render(template, name, **ctx, ctl=ctl["ctl"]).encode()
    for f in runtime_files():
        name = f"{RUNTIME_PACKAGE}/{f.name}"
        out[name] = (render.header_comment(name, f"runtime/{f.name}")
                     + f.read_text(encoding="utf-8")).encode()
    out["params.json"] = (json.dumps(meta, sort_keys=True, indent=2) + "\n").encode()
    for name, text in sorted(latex.items()):
        source = f"the symbolic model of {robot} (derive)"
        out[name] = (render.header_comment(name, source) + text.rstrip("\n") + "\n").encode()
    return out


# -- template context -------------------------------------------------------------------------
def _arg(a, role: str) -> dict:
    rows, cols = int(a.shape[0]), int(a.shape[1])
    vector = cols == 1
    return {
        "name": a.name, "rows": rows, "cols": cols, "size": rows * cols,
        "dims": f"[{rows}]" if vector else f"[{rows}x{cols}]",
        "doc": a.doc, "units": a.units,
        "label": a.doc + (f" ({a.units})" if a.units else ""),
        "py_label": a.doc + (f" [{a.units}]" if a.units else ""),
        "c_decl": f"const double *{a.name}" if role == "in" else f"double *{a.name}",
        "storage": "" if vector else f"column-major: {a.name}(i, j) = {a.name}[i + {rows}*j]",
        "py_shape": f"({rows},)" if vector else f"({rows}, {cols})",
        "py_batch_shape": f"(N, {rows})" if vector else f"(N, {rows}, {cols})",
    }


def _function(ef) -> dict:
    ins = [_arg(a, "in") for a in ef.inputs]
    outs = [_arg(a, "out") for a in ef.outputs]
    # theta gets the nominal default only where Python allows a default (last argument)
    defaults = [None] * len(ins)
    if ins and ins[-1]["name"] == _THETA:
        defaults[-1] = "THETA"
    for a, d in zip(ins, defaults):
        a["default"] = d
    sizes = {k: max(1, getattr(ef, k)) for k in ("sz_arg", "sz_res", "sz_iw", "sz_w")}
    ptr, real, cint = 8, 8, 8
    stack = (sizes["sz_arg"] + sizes["sz_res"]) * ptr + sizes["sz_iw"] * cint + sizes["sz_w"] * real
    return {
        "name": ef.name, "c_name": ef.c_name, "batch_name": f"{ef.c_name}_batch",
        "casadi_name": ef.casadi_name, "macro": ef.c_name.upper(),
        "doc": " ".join(ef.doc.split()), "doc_lines": textwrap.wrap(ef.doc, 88) or [ef.name],
        "inputs": ins, "outputs": outs, "args": ins + outs,
        "c_params": ", ".join(a["c_decl"] for a in ins + outs),
        "py_params": ", ".join(a["name"] + (f"={a['default']}" if a["default"] else "")
                               for a in ins),
        "py_call": ", ".join(a["name"] for a in ins),
        "stack_bytes": stack, **sizes,
    }


def _example(robot: str, functions) -> dict:
    """The call example.c makes: inverse dynamics if there is one, else the first function.

    theta is the nominal parameter vector; every other input gets fixed sample values.
    """
    by_name = {f["name"]: f for f in functions}
    f = by_name.get("inverse_dynamics", functions[0])
    arrays, call = [], []
    for k, a in enumerate(f["inputs"]):
        if a["name"] == _THETA:
            call.append(f"{robot}_nominal_theta")
        else:
            arrays.append({"name": a["name"], "size": a["size"],
                           "init": [round((j + 1) / 10 + k / 20, 6) for j in range(a["size"])]})
            call.append(a["name"])
    call += [a["name"] for a in f["outputs"]]
    return {"c_name": f["c_name"], "arrays": arrays, "outputs": f["outputs"],
            "call_args": ", ".join(call), "nominal": len(arrays) < len(f["inputs"])}


def _context(robot: str, functions, meta: dict, controllers=()) -> dict:
    fns = [_function(ef) for ef in functions]
    ctls = []
    for spec, law in controllers:
        ctl = spec.context(law, robot)
        ctls.append({"name": spec.name, "module": spec.module, "class_name": spec.class_name,
                     "python": bool(spec.runtime),
                     "doc_lines": textwrap.wrap(spec.doc.format(robot=robot), 86),
                     "readme": spec.readme, "ctl": ctl,
                     "config": pprint.pformat(ctl.get("py_config"), width=92,
                                              sort_dicts=False),
                     "summary": spec.summary,
                     "c_files": ", ".join(f"`{pattern.format(robot=robot)}`"
                                          for _, pattern in spec.templates)})
    return {
        "robot": robot, "ROBOT": robot.upper(), "meta": meta, "functions": fns,
        "n": meta["n"], "p": len(meta["param_names"]), "pb": len(meta["base_param_names"]),
        "params": [{"index": i, "name": nm, "latex": lx, "nominal": v} for i, (nm, lx, v) in
                   enumerate(zip(meta["param_names"], meta["param_latex"], meta["theta"]))],
        "base_params": [{"index": i, "name": nm, "expression": ex} for i, (nm, ex) in
                        enumerate(zip(meta["base_param_names"],
                                      meta["base_param_expressions"]))],
        "example": _example(robot, fns),
        "joint_names_py": _py_tuple(meta["joint_names"]),
        "actuators_py": repr(tuple(meta["actuators"])),
        "cflags": " ".join(build.CFLAGS), "ldflags": " ".join(build.LDFLAGS),
        "libs": " ".join(build.LIBS),
        "fallback_file": f"{robot}_functions.casadi",
        "sources": c_sources(robot, [spec for spec, _ in controllers]),
        "controllers": ctls,
        "joint_limits": _joint_limits(meta),
    }


def _joint_limits(meta: dict) -> list:
    """Per joint ``{"name", "effort", "velocity", "lower", "upper", "actuator_effort"}`` from
    the metadata: 0.0 (``[]`` for the per-actuator limits, ``None`` for the position limits)
    where not given.

    ``meta["limits"]`` is one dict per joint (``derive.arm.specs.build_metadata``); anything else
    gives no limits.
    """
    per_joint = meta["limits"]
    if not (isinstance(per_joint, list) and len(per_joint) == len(meta["joint_names"])
            and all(isinstance(lim, dict) for lim in per_joint)):
        per_joint = [{}] * len(meta["joint_names"])
    return [{"name": nm, "effort": float(lim.get("effort", 0.0)),
             "velocity": float(lim.get("velocity", 0.0)),
             "lower": float(lim["lower"]) if "lower" in lim else None,
             "upper": float(lim["upper"]) if "upper" in lim else None,
             "actuator_effort": [float(v) for v in lim.get("actuator_effort", [])]}
            for nm, lim in zip(meta["joint_names"], per_joint)]


def _py_tuple(items) -> str:
    """Python tuple literal of strings, double-quoted."""
    inner = ", ".join(json.dumps(str(x)) for x in items)
    return f"({inner},)" if len(items) == 1 else f"({inner})"


# -- output directory -------------------------------------------------------------------------
def _check_replaceable(out_dir: Path) -> None:
    """Refuse to replace anything but a missing or empty directory or a generated package."""
    if not out_dir.exists():
        return
    if not out_dir.is_dir():
        raise ValueError(f"output {out_dir} exists and is not a directory")
    entries = [e for e in os.listdir(out_dir) if e != "build"]
    if entries and not (out_dir / "params.json").is_file():
        raise ValueError(f"output directory {out_dir} is not empty and holds no generated "
                         f"package (no params.json); refusing to replace it")


def _compile_check(pkg: Path, robot: str, functions, sources):
    """Build the library in ``pkg/build`` and check its symbols; a reason string if skipped."""
    try:
        build.find_compiler()
    except build.CompilerNotFound as exc:
        return str(exc)
    lib = build.build_shared(pkg, robot, sources)
    import ctypes

    cdll = ctypes.CDLL(str(lib))
    missing = [s for ef in functions for s in (ef.c_name, f"{ef.c_name}_batch", ef.casadi_name)
               if not hasattr(cdll, s)]
    if missing:
        raise RuntimeError(f"{lib} lacks the symbols {missing}")
    return None


def _swap_in(tmp: Path, out_dir: Path) -> None:
    """Replace ``out_dir`` by ``tmp`` with two renames (rolled back if the second fails)."""
    old = None
    if out_dir.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.old-", dir=out_dir.parent))
        os.rmdir(old)
        os.rename(out_dir, old)
    try:
        os.rename(tmp, out_dir)
    except BaseException:
        if old is not None:
            os.rename(old, out_dir)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
