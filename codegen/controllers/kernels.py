"""Print a controller law's kernels (derive/arm/law.py) as C loop bodies and numpy code.

Index conventions of the kernels: joint ``i``, actuator ``a`` (with ``i = joint_of[a]``),
estimate entry ``k``, basis function ``b``, frequency ``j``. A symbol's size says how it is
indexed (``joint`` by ``i``, ``actuator`` by ``a``, ``estimate`` by ``(a, k)``, ``param`` by
``k``, ``row`` -- a row of the regressor -- by ``(i, k)``, ``coef`` by ``(a, b)``, ``basis``
by ``b``, ``frequency`` by ``j``, ``scalar`` not at all).

C: every quantity is an array (or a struct field) named by the caller's ``base`` mapping,
indexed ``[i]``, ``[a]``, ``[a * NP + k]``, ``[k]``, ``[a * NB + b]``, ``[b]``, ``[j]``; the
``row`` quantity is the copied row ``y[k]``.

numpy: joint quantities are ``(n,)`` arrays, actuator ones ``(n_act,)``, estimates
``(n_act, np)``, parameter-indexed ones ``(np,)``, the regressor row ``Y[J]`` ``(n_act, np)``,
basis coefficients ``(n_act, nb)``, the basis ``(nb,)`` and frequencies ``(n_freq,)``, with
``J`` the actuator table; in a wider domain a narrower quantity is indexed (``r[J]``) or
broadcast (``[:, None]``).
"""

from __future__ import annotations

from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter

__all__ = ["c_kernel", "numpy_kernel", "kept", "symbols_used"]

_C_INDEX = {"joint": "[i]", "actuator": "[a]", "estimate": "[a * NP + k]", "param": "[k]",
            "row": "[k]", "scalar": "", "coef": "[a * NB + b]", "basis": "[b]",
            "frequency": "[j]"}
_RANK = {"joint": 0, "actuator": 1, "actuator_sum": 2, "estimate": 2, "basis_sum": 2,
         "basis": 2, "clock": 0, "frequency": 0}


class _CPrinter(C99CodePrinter):
    def __init__(self, access):
        super().__init__({"math_macros": {}})
        self._access = access

    def _print_Symbol(self, expr):
        return self._access[expr.name]


class _NumpyPrinter(NumPyPrinter):
    def __init__(self, access):
        super().__init__({"fully_qualified_modules": True})
        self._access = access

    def _print_Symbol(self, expr):
        return self._access[expr.name]


def _one_line(text: str) -> str:
    return " ".join(text.split()).replace("( ", "(").replace(" )", ")")


def kept(kernel, stores) -> list:
    """The kernel's ``(name, expr)`` that are stored or feed a stored one, in order."""
    keep, used = [], set()
    for name, expr in reversed(kernel.outputs):
        if name in stores or name in used:
            keep.append((name, expr))
            used |= {x.name for x in expr.free_symbols}
    return keep[::-1]


def symbols_used(kernels, stores) -> set:
    """Names of the symbols the kept formulas of ``kernels`` read."""
    return {x.name for k in kernels for _, e in kept(k, stores) for x in e.free_symbols}


def c_kernel(kernel, sizes: dict, base: dict, stores: dict) -> list:
    """``[(local name, C lvalue, C expression)]`` of one kernel.

    Each output is computed into a local ``const double <name>_`` first (later formulas of
    the same kernel read the local), then stored to its lvalue (``None`` for temporaries of
    the kernel): no re-reads through pointers the compiler must assume aliased.

    Parameters
    ----------
    kernel : derive.arm.law.Kernel
    sizes : dict
        ``{symbol name: size kind}`` of every symbol.
    base : dict
        ``{symbol name: C array or field expression}`` (``"g->lam"``, ``"s->theta_hat"``,
        ``"u"``, ...); scalars map to a value expression (``"g->sigma"``).
    stores : dict
        ``{output name: C array it is stored to}``; outputs not listed stay local.
    """
    keep = kept(kernel, stores)
    access = {name: base.get(name, name) + _C_INDEX[kind] for name, kind in sizes.items()}
    out = []
    for name, expr in keep:
        code = _one_line(_CPrinter(access).doprint(expr))
        lvalue = stores[name] + _C_INDEX[sizes[name]] if name in stores else None
        out.append((f"{name}_", lvalue, code))
        access[name] = f"{name}_"
    return out


def _numpy_access(name: str, kind: str, domain: str) -> str:
    rank = _RANK[domain]
    if kind == "joint":
        return name if rank == 0 else f"{name}[J]" if rank == 1 else f"{name}[J][:, None]"
    if kind == "actuator":
        return name if rank == 1 else f"{name}[:, None]"
    if kind == "row":
        return "Y[J]"
    return name  # estimate (n_act, np), param (np,), scalar


def numpy_kernel(kernel, sizes: dict) -> list:
    """``[(name, numpy expression)]`` of one kernel, vectorised over its domain.

    ``actuator_sum`` and ``basis_sum`` outputs are summed over the estimate entries or the
    basis functions (the last axis).
    """
    access = {name: _numpy_access(name, kind, kernel.domain) for name, kind in sizes.items()}
    out = []
    for name, expr in kernel.outputs:
        code = _one_line(_NumpyPrinter(access).doprint(expr))
        access.setdefault(name, name)
        if kernel.domain in ("actuator_sum", "basis_sum"):
            code = f"numpy.sum({code}, axis=1)"
        out.append((name, code))
    return out
