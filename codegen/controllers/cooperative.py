"""Template context of the cooperative failure-pattern controller (docs/cooperative.md).

The law is defined once, in :mod:`derive.system.law`, as kernels over index letters
(``j`` actuator, ``i`` actuator column, ``k`` pattern, ``c`` task coordinate, ``p`` parameter).
Here each kernel is printed twice: as C loops (``c/cooperative.c.j2`` places them: the task
and actuator kernels first, the block kernels inside its loops over patterns ``k`` and
actuators ``j``, the command last) and as numpy code over whole arrays for the package's
fallback (run by ``runtime/cooperative.py``, which finds each kernel by its name; every package
carries it in its ``_runtime``).
The C layout of every symbol is :data:`_C_ACCESS`; the numpy layout is the symbol's letters.

The C loops are printed for speed (docs/cooperative.md, "The generated controller"): the
regressor is copied once per evaluation into ``Yr`` laid out row by row (``Yr[c * NP + p]``),
so that the parameter loop of a block reads every array contiguously over ``p``; the sums over
the task coordinates are unrolled (``n_c`` is known when the code is printed); the array
elements a loop body reads are loaded first, factors that do not depend on the loop letter are
multiplied before the loop, and the scalar gains and switches are locals (``g_sigma``, read
once per evaluation); and what a block's loop adds to the command goes to partial sums
(``u_raw_p[j * NP + p]`` for the parameter loop, likewise ``u_raw_i``, ``u_raw_c``), added up
once after the pattern loop, so that the loops carry no scalar reduction and compilers
vectorise them. The block of a failed actuator ``j`` in pattern ``k`` (a zero row of ``P_k``)
runs the kernels with ``P = 0`` (only the leakage and the boxes remain).
"""

from __future__ import annotations

import itertools
import re

import sympy as sp

from derive.system.law import LEAKAGES

from .concurrent import _c_number, _sympy_number
from .kernels import _CPrinter, _NumpyPrinter, _one_line

__all__ = ["cooperative_context"]

#: C expression of every symbol; ``b = j * nk + k`` is the block of actuator j, pattern k;
#: ``th``, ``rh``, ``kh`` are the state's estimate arrays (restrict-qualified locals), ``wk``
#: the weight of pattern k.
_C_ACCESS = {
    "xc": "xc[c]", "xcd": "xcd[c]", "xc_ref": "xc_ref[c]", "xcd_ref": "xcd_ref[c]",
    "xcdd_ref": "xcdd_ref[c]",
    "lam": "g->lam[c]", "e_limit": "g->e_limit[c]", "K": "g->K[c]", "Gamma": "g->Gamma[j * NP + p]",
    "Gamma_rho": "g->Gamma_rho[j * NA + i]", "gamma": "g->gamma[j * NC + c]",
    "sigma": "g_sigma", "theta_leak": "g_theta_leak", "theta_ref": "g->theta_ref[p]",
    "K_leak": "g_K_leak",
    "deadzone": "g_deadzone", "theta_min": "g->theta_min[p]",
    "theta_max": "g->theta_max[p]", "p_min": "g->p_min[i]", "p_max": "g->p_max[i]",
    "K_max": "g_K_max", "u_max": "g->u_max[j]", "vd_delay": "g_vd_delay", "dt": "g_dt",
    "theta_hat": "th[b * NP + p]", "rho_hat": "rh[b * NA + i]", "K_hat": "kh[b * NC + c]",
    "ed_last": "s->ed_last[c]", "u_last": "s->u_last[j]",
    "E_j": "E[j + NA * c]", "E_i": "E[i + NA * c]", "Y": "Yr[c * NP + p]", "rmax": "rmax",
    "P": "P[j * NC + c]", "w": "wk", "first": "first",
    "r": "r[c]", "v": "v[c]", "vd": "vd[c]", "sa": "sa[j]", "u_raw": "u_raw[j]",
    "u": "u[j]", "dtheta": "dtheta[b * NP + p]", "drho": "drho[b * NA + i]",
    "dK": "dK[b * NC + c]",
}
_BOUND = {"j": "NA", "i": "NA", "k": "nk", "c": "NC", "p": "NP"}
#: Accumulation targets summed through partial sums, with their letter: a block kernel's loop
#: over ``x`` adds into ``<target>_<x>[j * <bound of x> + x]``, added up after the pattern loop
#: (no scalar reduction in the loop, which compilers can then vectorise).
_PARTIAL = {"u_raw": "j"}
#: The law's kernels by name (derive/cooperative_law.py), as the C template places them.
_KERNELS = ("task", "actuator", "theta", "rho", "gain", "command")
#: Parameter sizes: (C array length, letters of the numpy value).
_SIZES = {"task": ("NC", "c"), "actuator": ("NA", "j"), "act_param": ("NA * NP", "jp"),
          "act_act": ("NA * NA", "ji"), "act_task": ("NA * NC", "jc"), "param": ("NP", "p"),
          "scalar": ("", "")}


def _stores(law, mode: str) -> dict:
    """``{output: C lvalue symbol}`` of a mode (what its kernels must write)."""
    if mode == "step":
        targets = {"theta_hat": "theta_hat", "rho_hat": "rho_hat", "K_hat": "K_hat", "u": "u",
                   "ed_last": "ed_last", "u_last": "u_last"}
        stores = {o: targets[t] for o, t in law.step.items()}
    else:
        stores = {o: o for o in law.rhs}
    stores.update({name: name for name, _ in law.intermediate})
    return stores


def _kept(kernel, stores) -> list:
    """The kernel's outputs that are stored, accumulated or feed one that is, in order."""
    keep, used = [], set()
    for name, expr, over in reversed(kernel.outputs):
        if name in stores or name in kernel.accumulate or name in used:
            keep.append((name, expr, over))
            used |= {x.name for x in expr.free_symbols}
    return keep[::-1]


def _indexed(access: dict, letter: str, n: int) -> dict:
    """``access`` with the index ``letter`` fixed to ``n`` (one term of an unrolled sum)."""
    return {k: re.sub(rf"\b{letter}\b", str(n), v) for k, v in access.items()}


def _c_kernel(kernel, stores, bound: str, indent: str, counts: dict) -> list:
    """C lines of one kernel: the loop-invariant factors (:func:`_hoisted`), loops over its
    letters not in ``bound``, the array elements the formulas read, its kept outputs as
    locals ``<name>_`` (sums over ``over`` unrolled, ``counts`` gives their lengths), then
    their stores and accumulations (in a block's loop into the partial sums
    :data:`_PARTIAL`)."""
    access = dict(_C_ACCESS)
    lines, pad = [], indent
    loops = [x for x in kernel.domain if x not in bound]
    kept, hoisted = _hoisted(kernel, _kept(kernel, stores), loops)
    for name, expr in hoisted:
        lines.append(f"{pad}const double {name} = {_one_line(_CPrinter(access).doprint(expr))};")
        access[name] = name
    for x in loops:
        lines.append(f"{pad}for ({x} = 0; {x} < {_BOUND[x]}; ++{x}) {{")
        pad += "    "
    stored = []
    # array elements read outside the sums are loaded first, unconditionally: the formulas
    # then read locals (a clip's bound is no conditional load, the loop can be vectorised)
    produced = {name for name, _, _ in kept}
    reads = [x.name for _, expr, over in kept if not over
             for x in sorted(expr.free_symbols, key=lambda x: x.name)]
    for name in dict.fromkeys(reads):
        if name not in produced and "[" in access[name]:
            lines.append(f"{pad}const double {name}_r = {access[name]};")
            access[name] = f"{name}_r"
    for name, expr, over in kept:
        if over:
            if len(over) != 1:
                raise ValueError(f"kernel {kernel.domain}: sum over {over!r}, one letter "
                                 f"expected")
            code = " + ".join(_one_line(_CPrinter(_indexed(access, over, n)).doprint(expr))
                              for n in range(counts[over]))
        else:
            code = _one_line(_CPrinter(access).doprint(expr))
        lines.append(f"{pad}const double {name}_ = {code};")
        access[name] = f"{name}_"
        if name in stores:
            stored.append(f"{pad}{_C_ACCESS[stores[name]]} = {name}_;")
        if name in kernel.accumulate:
            target = kernel.accumulate[name]
            if len(loops) == 1 and target in _PARTIAL:
                x = loops[0]
                stored.append(f"{pad}{target}_{x}[{_PARTIAL[target]} * {_BOUND[x]} + {x}] "
                              f"+= {name}_;")
            else:
                stored.append(f"{pad}{_C_ACCESS[target]} += {name}_;")
    lines += stored
    for _ in loops:
        pad = pad[:-4]
        lines.append(f"{pad}}}")
    return lines


def _hoisted(kernel, kept: list, loops: list):
    """``(kept, hoisted)``: the product of the factors of a formula that do not depend on the
    loop letters is computed once before the loop, as ``<output>_k`` (``hoisted``:
    ``[(name, expr)]``), and the formula reads it (``-Γ w sa PY`` becomes ``dtheta_k Γ PY``
    with ``dtheta_k = -w sa``)."""
    from derive.system.law import LETTERS

    letters = dict(LETTERS)
    for name, _, _ in kernel.outputs:
        letters[name] = kernel.domain

    def fixed(f):
        return not any(x in letters.get(y.name, kernel.domain)
                       for y in f.free_symbols for x in loops)

    out, hoisted = [], []
    for name, expr, over in kept:
        if loops and not over and isinstance(expr, sp.Mul):
            inv = [f for f in expr.args if fixed(f)]
            if len(inv) >= 2:
                h = f"{name}_k"
                hoisted.append((h, sp.Mul(*inv)))
                expr = sp.Symbol(h, real=True) * sp.Mul(*[f for f in expr.args
                                                         if not fixed(f)])
        out.append((name, expr, over))
    return out, hoisted


def _vanish(kernel, zero: dict):
    """The kernel with the symbols of ``zero`` set to 0: outputs that vanish are replaced by
    0 in the later formulas and no longer accumulated. Exact for finite values: ``0 * x``
    adds nothing and ``±0 + y = y``."""
    zero = dict(zero)
    outputs, accumulate = [], dict(kernel.accumulate)
    for name, expr, over in kernel.outputs:
        expr = expr.xreplace(zero)
        if expr == 0:
            zero[sp.Symbol(name, real=True)] = sp.Integer(0)
            accumulate.pop(name, None)
        outputs.append((name, expr, over))
    return type(kernel)(kernel.domain, tuple(outputs), accumulate)


def _zero_row(kernel):
    """The kernel of the block of a failed actuator (its row of ``P_k`` is zero)."""
    return _vanish(kernel, {sp.Symbol("P", real=True): sp.Integer(0)})


def _options(law, kernel) -> list:
    """``[(C condition when on, parameters)]`` of the options a kernel reads: a switch of the
    gains struct, or a scalar with an ``off`` value and no switch (``g->sigma != 0.0``)."""
    used = {x.name for _, e, _ in kernel.outputs for x in e.free_symbols}
    out = []
    for prm in law.parameters:
        if prm.name not in used or prm.off is None or prm.name == "K_max":
            continue
        if prm.switch:
            cond = f"g_{prm.switch}"
            if cond not in [c for c, _ in out]:
                out.append((cond, [q for q in law.parameters if q.switch == prm.switch]))
        elif prm.size == "scalar":
            out.append((f"g_{prm.name} != {_c_number(prm.off)}", [prm]))
    return out


def _c_variants(law, kernel, stores, bound: str, indent: str, counts: dict) -> list:
    """C lines of a kernel specialised per on/off combination of its options: with an option
    off its parameters take their ``off`` values and sympy drops what they no longer do (a
    bound at infinity its comparison, a zero leakage its term); all options on comes first,
    all off last (the ``else``)."""
    options = _options(law, kernel)
    if not options:
        return _c_kernel(kernel, stores, bound, indent, counts)
    lines = []
    combos = list(itertools.product((True, False), repeat=len(options)))
    for n, states in enumerate(combos):
        off = {}
        for (_, prms), on in zip(options, states):
            if not on:
                off.update({sp.Symbol(q.name, real=True): _sympy_number(q.off) for q in prms})
        k = _vanish(type(kernel)(kernel.domain, tuple((nm_, e.subs(off) if off else e, o)
                                                      for nm_, e, o in kernel.outputs),
                                 kernel.accumulate), {})
        cond = " && ".join(c if on else f"!({c})" for (c, _), on in zip(options, states))
        head = ("if (" + cond + ") {" if n == 0 else
                "} else {" if n == len(combos) - 1 else "} else if (" + cond + ") {")
        lines.append(indent + head)
        lines += _c_kernel(k, stores, bound, indent + "    ", counts)
    lines.append(indent + "}")
    return lines


def _numpy_kernel(kernel) -> list:
    """``[(name, numpy expression, sum axes)]``: each output over the axes
    ``domain + over`` (summed over the trailing ``over`` axes), and the accumulations as
    ``(target, expression, axes)`` summing the output over the letters the target lacks."""
    from derive.system.law import LETTERS

    letters = dict(LETTERS)
    out = []
    for name, expr, over in kernel.outputs:
        axes = kernel.domain + over
        access = {}
        for x in expr.free_symbols:
            have = letters.get(x.name, kernel.domain)
            access[x.name] = x.name if have in ("", axes) else \
                f"_al({x.name}, {have!r}, {axes!r})"
        code = _one_line(_NumpyPrinter(access).doprint(expr))
        sum_axes = tuple(range(len(kernel.domain), len(axes)))
        out.append((name, code, sum_axes))
        letters[name] = kernel.domain
    for name, target in kernel.accumulate.items():
        have = LETTERS[target]
        axes = tuple(n for n, x in enumerate(kernel.domain) if x not in have)
        out.append((target, f"{target} + numpy.sum({name}, axis={axes})", ()))
    return out


def _off(law, name: str) -> float:
    """The ``off`` value of the law parameter ``name``."""
    return next(p_.off for p_ in law.parameters if p_.name == name)


def cooperative_context(law, robot: str) -> dict:
    """Template context from the cooperative :class:`derive.contract.ControllerLaw`.

    Returns
    -------
    dict
        Sizes (``nm``, ``n_c``, ``p`` the estimated -- base -- parameters, ``p_std`` the
        standard ones), the parameter rows ``params`` (C declaration, length, validation), the
        printed C kernels per mode (``modes[mode][stage]``, stages ``task``, ``actuator``,
        ``block``, ``block_zero`` (a failed actuator's block) and ``command``), the partial-sum
        arrays ``partial``, the C condition ``no_leakage`` (every option of
        :data:`derive.system.law.LEAKAGES` off: a failed actuator's block does not move
        once boxed), the model function names and ``py_config``.
    """
    sz = law.sizes
    R = robot.upper()
    params, switches = [], []
    for prm in law.parameters:
        if prm.switch and prm.switch not in [s_["name"] for s_ in switches]:
            switches.append({"name": prm.switch, "params": [q.name for q in law.parameters
                                                            if q.switch == prm.switch]})
        n, _ = _SIZES[prm.size]
        count = {"": 1, "NC": sz["n_c"], "NA": sz["nm"], "NP": sz["p"],
                 "NA * NP": sz["nm"] * sz["p"], "NA * NA": sz["nm"] ** 2,
                 "NA * NC": sz["nm"] * sz["n_c"]}[n]
        params.append({
            "name": prm.name, "doc": prm.doc, "units": prm.units, "check": prm.check,
            "header_decl": f"double {prm.name}" + (
                "[" + " * ".join(f"{R}_CO_{t}" for t in n.split(" * ")) + "]" if n else ""),
            "ref": f"g->{prm.name}" if n else f"&g->{prm.name}", "count": count,
            "switch": prm.switch,
            "off": None if prm.off is None else _c_number(prm.off)})
    by_name = {k_.name: k_ for k_ in law.kernels}
    task, actuator, theta, rho, gain, command = (by_name[n] for n in _KERNELS)
    counts = {"c": sz["n_c"], "i": sz["nm"], "j": sz["nm"]}
    modes = {}
    for mode in ("step", "rhs"):
        st = _stores(law, mode)
        modes[mode] = {
            "task": _c_variants(law, task, st, "", "    ", counts),
            "actuator": _c_variants(law, actuator, st, "", "    ", counts),
            "block": sum((_c_variants(law, k_, st, "jk", "            ", counts)
                          for k_ in (theta, rho, gain)), []),
            "block_zero": sum((_c_variants(law, _zero_row(k_), st, "jk", "                ",
                                           counts) for k_ in (theta, rho, gain)), []),
            "command": _c_variants(law, command, st, "", "    ", counts)}
    partial = {}    # {target: its partial sums in the block kernels (domains jk + a letter)}
    for k_ in (theta, rho, gain):
        x = k_.domain.replace("j", "").replace("k", "")
        for t in dict.fromkeys(k_.accumulate.values()):
            if t in _PARTIAL:
                partial.setdefault(t, []).append({
                    "name": f"{t}_{x}", "letter": x, "size": f"NA * {_BOUND[x]}",
                    "bound": _BOUND[x], "index": f"{_PARTIAL[t]} * {_BOUND[x]} + {x}"})
    partial = [{"target": t, "sums": v} for t, v in partial.items()]
    for m in modes.values():   # the scalar gains and switches the mode's lines read
        text = "\n".join(line for lines in m.values() for line in lines)
        used = [f"g_{n} = g->{n}" for n in [p_.name for p_ in law.parameters
                                             if p_.size == "scalar"]
                if re.search(rf"\bg_{n}\b", text)]
        flags = [f"g_{n} = g->{n}" for n in [s_["name"] for s_ in switches]
                 if re.search(rf"\bg_{n}\b", text)]
        m["locals"] = ([f"    const double {', '.join(used)};"] if used else []) + \
            ([f"    const int {', '.join(flags)};"] if flags else [])
    py_params = [{"name": p_.name, "size": p_.size, "letters": _SIZES[p_.size][1],
                  "switch": p_.switch,
                  "default": repr(float(p_.default)), "check": p_.check,
                  "off": None if p_.off is None else repr(float(p_.off))}
                 for p_ in law.parameters]
    (efn, _), (yfn, _) = law.regressors
    return {
        "robot": robot, "nm": sz["nm"], "n_c": sz["n_c"], "p": sz["p"],
        "p_std": sz["p_std"],
        "guard": f"{R}_COOPERATIVE_H", "params": params, "switches": switches,
        "modes": modes, "partial": partial,
        "no_leakage": " && ".join(f"g->{n} == {_c_number(_off(law, n))}" for n in LEAKAGES),
        "E": f"{robot}_{efn}", "regressor": f"{robot}_{yfn}",
        "py_config": {
            "nm": sz["nm"], "n_c": sz["n_c"], "p": sz["p"], "p_std": sz["p_std"],
            "base_columns": list(sz["base_columns"]), "regressor": yfn,
            "parameters": py_params,
            "switches": [s_["name"] for s_ in switches],
            "step": dict(law.step), "rhs": list(law.rhs),
            "kernels": [{"name": k_.name, "domain": k_.domain, "outputs": _numpy_kernel(k_)}
                        for k_ in law.kernels]},
    }

