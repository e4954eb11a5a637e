"""Function specs -> CasADi functions -> one C99 source file.

Two stages, both deterministic:

1. :func:`casadi_functions` checks every :class:`~derive.program.FunctionSpec` early (names,
   shapes, program groups), converts its program with :mod:`codegen.sympy_to_casadi` into a
   ``casadi.Function`` called ``<robot>_<fn>_casadi`` with dense outputs, and records the work
   sizes the flat C wrappers need.
2. :func:`emit_c` adds all of them to a single ``casadi.CodeGenerator`` and post-processes the
   dump: the CasADi banner (version line) is replaced by a fixed one, and unused parameters of
   the emitted functions get ``(void)`` casts so the file compiles with
   ``-std=c99 -Wall -Wextra -Werror -pedantic``.

Naming: the flat wrappers of ``<robot>_api.c`` own the public names ``<robot>_<fn>`` and
``<robot>_<fn>_batch``; the CasADi entry points are ``<robot>_<fn>_casadi`` (with CasADi's usual
``_work``, ``_sparsity_in``, ... companions). The code generator is named after the robot, so
CasADi's internal helpers become ``<robot>_sq``, ``<robot>_casadi_version``, ...: every global
symbol of the library carries the robot prefix.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import casadi

from derive import names as _names

__all__ = ["EmittedFunction", "casadi_functions", "emit_c", "serialize_functions",
           "check_identifier", "exported_symbols"]

_BANNER = ("/* generated from the function specs of {robot} by codegen/emit.py with the CasADi "
           "{version} code generator, do not edit */\n")


@dataclass(frozen=True)
class EmittedFunction:
    """One function of the generated library.

    Attributes
    ----------
    name : str
        Function name without robot prefix (``"inverse_dynamics"``).
    c_name : str
        Flat wrapper name, ``<robot>_<name>``.
    casadi_name : str
        CasADi entry point, ``<robot>_<name>_casadi``.
    doc : str
        Paragraph from the spec.
    inputs, outputs : tuple of derive.program.Arg
        In call order.
    sz_arg, sz_res, sz_iw, sz_w : int
        CasADi work sizes (``casadi.Function.sz_*``).
    function : casadi.Function
        The function itself (dense inputs and outputs).
    """

    name: str
    c_name: str
    casadi_name: str
    doc: str
    inputs: tuple
    outputs: tuple
    sz_arg: int
    sz_res: int
    sz_iw: int
    sz_w: int
    function: casadi.Function = field(repr=False, compare=False)


def check_identifier(name: str, what: str) -> str:
    """Raise ``ValueError`` unless ``name`` obeys the identifier rule (:mod:`derive.names`)."""
    return _names.check_identifier(name, what)


def _check_spec(robot: str, spec) -> None:
    where = f"function spec {spec.name!r} of robot {robot!r}"
    check_identifier(spec.name, "function name")
    prog = spec.program
    if prog is None:
        raise ValueError(f"{where} has no program")
    names = [a.name for a in list(spec.inputs) + list(spec.outputs)]
    for n in names:
        check_identifier(n, f"argument name in {where}:")
    if len(set(names)) != len(names):
        raise ValueError(f"{where}: argument names {names} are not distinct")
    groups = [(g, len(syms)) for g, syms in prog.inputs]
    expected = [(a.name, _size(a, where)) for a in spec.inputs]
    if groups != expected:
        raise ValueError(f"{where}: inputs {expected} (name, size) do not match the program's "
                         f"input groups {groups}")
    prog_outs = [(n, tuple(M.shape)) for n, M in prog.outputs]
    spec_outs = [(a.name, tuple(a.shape)) for a in spec.outputs]
    if prog_outs != spec_outs:
        raise ValueError(f"{where}: outputs {spec_outs} (name, shape) do not match the "
                         f"program's outputs {prog_outs}")
    if not spec.outputs:
        raise ValueError(f"{where} has no outputs")


def _size(arg, where: str) -> int:
    shape = tuple(arg.shape)
    if len(shape) != 2 or shape[1] != 1 or shape[0] < 1:
        raise ValueError(f"{where}: input {arg.name!r} has shape {shape}; inputs must be "
                         f"column vectors (k, 1)")
    return shape[0]


def _dense(f: casadi.Function) -> casadi.Function:
    """``f`` itself if all its outputs are dense, else an SX copy with densified outputs."""
    if all(f.sparsity_out(i).is_dense() for i in range(f.n_out())):
        return f
    if not f.is_a("SXFunction"):
        f = f.expand()
    ins = f.sx_in()
    outs = [casadi.densify(o) for o in f.call(ins)]
    return casadi.Function(f.name(), ins, outs, f.name_in(), f.name_out())


def casadi_functions(robot: str, specs) -> list:
    """Check the specs and convert them to CasADi functions.

    Parameters
    ----------
    robot : str
        Robot name, the C prefix of every symbol.
    specs : sequence of derive.program.FunctionSpec
        Function specs in the order they should appear in the generated files.

    Returns
    -------
    list of EmittedFunction

    Raises
    ------
    ValueError
        On an invalid robot or function name, mismatching shapes, or colliding symbols.
    """
    from .sympy_to_casadi import program_to_function

    check_identifier(robot, "robot name")
    specs = list(specs)
    if not specs:
        raise ValueError(f"robot {robot!r} has no function specs")
    seen = set()
    for spec in specs:
        _check_spec(robot, spec)
        if spec.name in seen:
            raise ValueError(f"robot {robot!r}: function {spec.name!r} is defined twice")
        seen.add(spec.name)
    symbols = [f"{robot}_{n}{sfx}" for n in sorted(seen) for sfx in ("", "_batch", "_casadi")]
    if len(set(symbols)) != len(symbols):
        dup = sorted({s for s in symbols if symbols.count(s) > 1})
        raise ValueError(f"robot {robot!r}: function names give colliding C symbols {dup}")
    out = []
    for spec in specs:
        cname = f"{robot}_{spec.name}_casadi"
        f = program_to_function(cname, spec.program,
                                input_names=[a.name for a in spec.inputs],
                                output_names=[a.name for a in spec.outputs])
        f = _dense(f)
        for i, a in enumerate(spec.inputs):
            if f.sparsity_in(i).shape != tuple(a.shape) or not f.sparsity_in(i).is_dense():
                raise ValueError(f"{cname}: input {a.name!r} converted to sparsity "
                                 f"{f.sparsity_in(i).dim()} instead of dense {a.shape}")
        out.append(EmittedFunction(
            name=spec.name, c_name=f"{robot}_{spec.name}", casadi_name=cname, doc=spec.doc,
            inputs=tuple(spec.inputs), outputs=tuple(spec.outputs), sz_arg=int(f.sz_arg()),
            sz_res=int(f.sz_res()), sz_iw=int(f.sz_iw()), sz_w=int(f.sz_w()), function=f))
    return out


def emit_c(robot: str, functions) -> str:
    """C99 source of all CasADi functions of one robot, byte-identical on every run.

    Parameters
    ----------
    robot : str
        Robot name; also the CodeGenerator name (prefix of CasADi's helpers).
    functions : sequence of EmittedFunction

    Returns
    -------
    str
        Contents of ``<robot>.c``.
    """
    cg = casadi.CodeGenerator(f"{robot}.c", {"with_header": False, "casadi_real": "double",
                                             "casadi_int": "long long int"})
    for ef in functions:
        cg.add(ef.function)
    code = _strip_banner(cg.dump())
    code = _void_unused_parameters(code)
    flat = {ef.c_name for ef in functions} | {ef.c_name + "_batch" for ef in functions}
    clash = sorted(set(exported_symbols(code)) & flat)
    if clash:
        raise ValueError(f"robot {robot!r}: CasADi symbols {clash} collide with the flat API")
    banner = _BANNER.format(robot=robot, version=casadi.__version__)
    return banner + code.rstrip("\n") + "\n"


def serialize_functions(functions) -> bytes:
    """All CasADi functions in one deterministic serialized blob (for the Python fallback).

    The blob is what ``casadi.Function.serialize`` writes, for a list of functions; read it back
    with ``casadi.Function.deserialize`` or the runtime's fallback loader.
    """
    ss = casadi.StringSerializer()
    ss.pack([ef.function for ef in functions])
    return ss.encode().encode("ascii")


def exported_symbols(code: str) -> list:
    """Names of the global functions a CasADi-generated C file defines (sorted).

    CasADi writes its helpers as ``casadi_sq`` and renames them by macro to ``<prefix>sq``; the
    names returned are the ones the linker sees.
    """
    renamed = dict(re.findall(r"^#define (casadi_\w+) CASADI_PREFIX\((\w+)\)$", code, re.M))
    m = re.search(r"#define CASADI_PREFIX\(ID\) (\w+) ## ID", code)
    prefix = m.group(1) if m else ""
    names = set()
    for d in _DEF.finditer(code):
        if not d.group("static"):
            n = d.group("name")
            names.add(prefix + renamed[n] if n in renamed else n)
    return sorted(names)


_DEF = re.compile(r"^(?P<static>static )?(?:CASADI_SYMBOL_EXPORT )?(?:const )?[A-Za-z_][\w ]*?"
                  r"[\s*]+(?P<name>[A-Za-z_]\w*)\((?P<params>[^()]*)\)\s*\{", re.M)


def _strip_banner(code: str) -> str:
    """Drop CasADi's leading comment (it names the CasADi version) if the dump has one."""
    if code.startswith("/* This file was automatically generated by CasADi"):
        end = code.index("*/") + 2
        code = code[end:].lstrip("\n")
    lines = [ln for ln in code.splitlines(keepends=True)
             if "automatically generated by CasADi" not in ln]
    return "".join(lines)


def _void_unused_parameters(code: str) -> str:
    """Insert ``(void)p;`` for each parameter a function definition never uses.

    CasADi emits ``int f(const casadi_real** arg, casadi_real** res, casadi_int* iw,
    casadi_real* w, int mem)`` for every function whether or not it needs ``iw``, ``w`` and
    ``mem``; ``-Wextra`` then reports unused parameters.
    """
    lines = code.splitlines(keepends=True)
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        m = _DEF.match(line)
        if not m or line.rstrip().endswith("}"):
            out.append(line)
            i += 1
            continue
        j = i + 1
        while j < len(lines) and lines[j].rstrip("\n") != "}":
            j += 1
        body = "".join(lines[i + 1:j]) + line[m.end():]
        voids = []
        for p in m.group("params").split(","):
            p = p.strip()
            if not p or p == "void":
                continue
            pname = re.findall(r"[A-Za-z_]\w*", p)[-1]
            if not re.search(rf"\b{pname}\b", body):
                voids.append(f"  (void){pname};\n")
        out.append(line)
        out.extend(voids)
        i += 1
    return "".join(out)
