"""Template context of the concurrent-actuation controller (docs/algorithms.md §4-6).

The law is defined once, in :mod:`derive.arm.law`, as kernels (scalar formulas per joint,
per actuator, per estimate entry). Here they are printed twice by
:mod:`codegen.controllers.kernels`: as the loop bodies of the C controller
(``c/concurrent.c.j2``; the template holds the state struct, validation and the loops over the
index ranges, no formulas) and as numpy code for the package's fallback (the ``py_config``
rendered into ``__init__.py`` and run by ``runtime/concurrent.py``, which every package carries
in its ``_runtime``).
"""

from __future__ import annotations

import itertools
import math
import re

import sympy as sp

from runtime.concurrent_gains import RULE, RULE_NOISY

from .kernels import c_kernel, numpy_kernel, symbols_used

__all__ = ["concurrent_context"]

_C_SIZE = {"joint": "NJ", "actuator": "NA", "estimate": "NA * NP", "param": "NP",
           "scalar": "", "coef": "NA * NB", "basis": "NB", "frequency": "NF"}
# (count, stride, used) of the validation loop per size kind; "np" = parameters in use
_CHECK_LOOP = {"joint": ("NJ", "1", "1"), "actuator": ("NA", "1", "1"),
               "estimate": ("NA", "NP", "np"), "param": ("1", "NP", "np"),
               "scalar": ("1", "1", "1"), "coef": ("NA", "NB", "NB"),
               "frequency": ("1", "NF", "g->n_freq")}


def _c_number(x: float) -> str:
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    r = repr(float(x))
    return r if ("." in r or "e" in r) else r + ".0"


def _symbol_sizes(law) -> dict:
    sizes = {name: "joint" for name, _, _ in law.signals}
    sizes.update({name: size for name, size, _ in law.state})
    sizes.update({p.name: p.size for p in law.parameters})
    sizes.update({name: size for name, size, _ in law.outputs})
    sizes.update(dict(law.intermediate))
    return sizes


def _read_later(law) -> set:
    """Outputs of a kernel that a later kernel reads."""
    out, later = set(), set()
    for k in reversed(law.kernels):
        out |= {name for name, _ in k.outputs} & later
        later |= {x.name for _, e in k.outputs for x in e.free_symbols}
    return out


def _stores(law, mode: str) -> dict:
    """``{output: C array}`` a mode stores to: its results (into the state for a step) and,
    in local arrays, the intermediates and every output a later kernel reads."""
    state = {name for name, _, _ in law.state} | {"r"}
    if mode == "step":
        stores = {o: (f"s->{t}" if t in state else t) for o, t in law.step.items()}
    else:
        stores = {o: o for o in law.rhs}
    stores.update({name: name for name, _ in law.intermediate})
    for name in _read_later(law):
        stores.setdefault(name, name)
    return stores


def _c_base(law, stores: dict) -> dict:
    """C expression of every symbol's array (or scalar field) inside the law's body."""
    base = {name: name for name, _, _ in law.signals}
    base.update({name: f"s->{name}" for name, _, _ in law.state})
    base.update({p.name: f"g->{p.name}" for p in law.parameters})
    base.update(stores)
    return base


def _variants(law, kernel, sizes, base, stores) -> list:
    """The kernel printed once per on/off combination of the options it reads.

    An option is a C switch (its parameters are off while the ``int`` field is 0) or a scalar
    parameter with an ``off`` value and no switch (off while it equals that value, e.g.
    ``sigma == 0``). Returns ``[(C condition or "", rows)]``, the all-off variant last with
    condition "". With an option off its parameters take their ``off`` values and sympy
    simplifies them away (a bound at infinity drops its comparison, a zero gain its term), so
    the loop does only the work in use.
    """
    used = symbols_used([kernel], stores)
    options = []  # (C condition when on, parameters)
    for p in law.parameters:
        if p.name not in used or p.off is None:
            continue
        if p.switch:
            cond = f"g->{p.switch}"
            if cond not in [c for c, _ in options]:
                options.append((cond, [q for q in law.parameters if q.switch == p.switch]))
        elif p.size == "scalar":
            options.append((f"g->{p.name} != {_c_number(p.off)}", [p]))
    out = []
    for states in itertools.product((True, False), repeat=len(options)):
        off = {}
        for (_, prms), on in zip(options, states):
            if not on:
                off.update({sp.Symbol(q.name, real=True): _sympy_number(q.off) for q in prms})
        k = type(kernel)(kernel.domain, tuple((n, e.subs(off) if off else e)
                                              for n, e in kernel.outputs))
        cond = " && ".join(c if on else f"!({c})" for (c, _), on in zip(options, states))
        out.append((cond, c_kernel(k, sizes, base, stores)))
    out[-1] = ("", out[-1][1])
    return out


def _sympy_number(x: float):
    if math.isinf(x):
        return sp.oo if x > 0 else -sp.oo
    return sp.Integer(0) if x == 0 else sp.Float(x)


def _locals(law, mode: str, stores: dict, count: dict) -> list:
    """``(name, length)`` of the local arrays a mode's body declares (what it stores to that
    is neither the state nor one of its C function's output arguments)."""
    sizes = _symbol_sizes(law)
    args = {"u"} if mode == "step" else set(law.rhs)
    return [(name, count[sizes[name]]) for name, target in stores.items()
            if target == name and name not in args]


def concurrent_context(law, robot: str) -> dict:
    """Template context from a :class:`derive.contract.ControllerLaw`.

    Returns
    -------
    dict
        Sizes (``n``, ``n_act``, ``p``, ``pb``, ``n_max``), ``actuators``, ``joint_of``,
        ``m_of``, ``guard``, the parameter rows ``params`` (C declaration, field expression,
        validation loop), the ``switches`` (C ``int`` fields), the printed ``kernels`` by
        domain, the regressor functions and ``py_config``, the plain data the Python class
        is built from (including the numpy kernels).
    """
    sz = law.sizes
    joint_of, m_of = law.joint_of, law.m_of
    count = {"joint": sz["n"], "actuator": sz["n_act"], "estimate": sz["n_act"] * sz["n_max"],
             "param": sz["n_max"], "scalar": 1, "coef": sz["n_act"] * sz["n_basis"],
             "basis": sz["n_basis"], "frequency": sz["n_freq"]}
    switches, params = [], []
    for prm in law.parameters:
        size = _C_SIZE[prm.size]
        params.append({
            "name": prm.name, "doc": prm.doc, "units": prm.units, "size": size,
            "header_decl": f"double {prm.name}" + (
                "[" + re.sub(r"\b(NJ|NA|NP|NB|NF)\b", rf"{robot.upper()}_CC_\1", size) + "]"
                if size else ""),
            "ref": f"g->{prm.name}" if size else f"&g->{prm.name}",
            "count": count[prm.size], "check": prm.check, "switch": prm.switch,
            "off": _c_number(prm.off) if prm.off is not None else None,
            "loop": _CHECK_LOOP[prm.size]})
        if prm.switch and prm.switch not in [s["name"] for s in switches]:
            switches.append({"name": prm.switch,
                             "params": [p.name for p in law.parameters
                                        if p.switch == prm.switch]})
    sizes = _symbol_sizes(law)
    count["row"] = sz["n_max"]
    modes = {}
    for mode in ("step", "rhs"):
        stores = _stores(law, mode)
        # actuator intermediates no kept formula of this mode reads (the step length in rhs)
        while True:
            used = symbols_used(law.kernels, stores)
            idle = [name for name, size in law.intermediate
                    if size == "actuator" and name in stores and name not in used]
            if not idle:
                break
            for name in idle:
                stores.pop(name)
        base = _c_base(law, stores)
        modes[mode] = {k.domain: _variants(law, k, sizes, base, stores) for k in law.kernels}
        modes[mode]["locals"] = _locals(law, mode, stores, count)
    (std, p), (basefn, pb) = law.regressors
    return {
        "robot": robot, **{k: int(v) for k, v in sz.items()},
        "actuators": list(law.actuators), "joint_of": list(joint_of), "m_of": list(m_of),
        "guard": f"{robot.upper()}_CONCURRENT_H",
        "params": params, "switches": switches, "modes": modes,
        "rule": _rule_text(),
        "regressor": f"{robot}_{std}", "base_regressor": f"{robot}_{basefn}",
        "py_config": _py_config(law, [s["name"] for s in switches], sizes),
    }


def _py_config(law, switches: list, sizes: dict) -> dict:
    """The plain data the package's Python class is built from (sizes, actuator table,
    parameter table, the kernels printed as numpy)."""
    sz = law.sizes
    params = [{"name": p.name, "size": p.size, "default": repr(float(p.default)),
               "check": p.check, "switch": p.switch,
               "off": None if p.off is None else repr(float(p.off))} for p in law.parameters]
    return {
        "n": int(sz["n"]), "n_act": int(sz["n_act"]), "p": int(sz["p"]),
        "pb": int(sz["pb"]), "n_max": int(sz["n_max"]), "n_basis": int(sz["n_basis"]),
        "n_freq": int(sz["n_freq"]), "actuators": list(law.actuators),
        "joint_of": list(law.joint_of), "m_of": list(law.m_of),
        "regressors": [name for name, _ in law.regressors], "switches": switches,
        "parameters": params,
        "kernels": [{"domain": k.domain, "outputs": numpy_kernel(k, sizes)}
                    for k in law.kernels]}


def _rule_text() -> str:
    """The default rule's constants as the package README states them (from the rule itself)."""
    def text(rule):
        return ", ".join(f"`{k} = {v:g}`" for k, v in rule.items())
    return (f"{text(RULE)}; from a stated `velocity_noise` of {RULE['noisy_above']:g} rad/s "
            f"on: {text(RULE_NOISY)}")
