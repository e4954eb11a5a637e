"""LaTeX pieces shared by the renderings of both model kinds (:mod:`derive.arm.latex`,
:mod:`derive.system.latex`): tidy printing, trigonometric reduction, element names, escaping.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["tidy", "to_latex", "reduce_trig", "sym_latex", "tex_escape"]


def tidy(expr):
    """Print integral floats as integers (``1.0*m`` -> ``m``)."""
    reps = {f: sp.Integer(int(f)) for f in expr.atoms(sp.Float) if float(f).is_integer()}
    return expr.xreplace(reps) if reps else expr


def to_latex(expr, names) -> str:
    """LaTeX of ``expr`` with the symbol names ``names`` and a centred dot for products."""
    return sp.latex(tidy(expr), symbol_names=names, mul_symbol="dot")


def reduce_trig(e, qs):
    """Remainder of ``e`` modulo ``sin^2 q_i + cos^2 q_i - 1``: Pythagorean pairs cancel.

    ``e`` is treated as a polynomial in ``sin q_i, cos q_i``; the generators form a Groebner
    basis already (coprime leading terms), so the remainder is canonical, free of ``sin^2``.
    """
    e = sp.expand(e)
    sc = [(sp.sin(q), sp.cos(q)) for q in qs]
    present = [(s, c) for s, c in sc if e.has(s)]
    if not present:
        return e
    S = [sp.Dummy(f"s{k}") for k in range(len(present))]
    Cs = [sp.Dummy(f"c{k}") for k in range(len(present))]
    sub = {}
    for (s, c), s2, c2 in zip(present, S, Cs):
        sub[s], sub[c] = s2, c2
    ep = e.xreplace(sub)
    G = [s2 ** 2 + c2 ** 2 - 1 for s2, c2 in zip(S, Cs)]
    _, r = sp.reduced(ep, G, *S, *Cs)
    back = {v: k for k, v in sub.items()}
    return sp.expand(r.xreplace(back))


def sym_latex(name: str, i: int, j: int | None) -> str:
    """The element ``(i, j)`` (0-based; ``j`` None for a vector) of ``name``: ``D_{1,2}``."""
    return f"{name}_{{{i + 1}{',' + str(j + 1) if j is not None else ''}}}"


def tex_escape(s: str) -> str:
    """Text for LaTeX: underscores escaped."""
    return s.replace("_", r"\_")
