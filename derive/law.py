"""Building blocks shared by the two controller laws (:mod:`derive.arm.law`, the concurrent
law of one arm, and :mod:`derive.system.law`, the cooperative law of a system).

Each law is a parameter table of :class:`LawParameter` and kernels of scalar formulas in the
symbols :func:`sym`; :func:`clip` writes a box bound as branch-free selections.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import sympy as sp

__all__ = ["LawParameter", "sym", "clip"]


@dataclass(frozen=True)
class LawParameter:
    """One gain or option of a law: a C struct field and a Python keyword.

    Attributes
    ----------
    name : str
        Symbol, C struct field and Python keyword name.
    size : str
        A named size of the law's quantities: for the concurrent law (:data:`derive.arm.law.SIZES`)
        ``"joint"``, ``"actuator"``, ``"estimate"``, ``"param"`` or ``"scalar"`` (``n``,
        ``n_act``, ``n_act * NP`` row-major, ``NP`` or 1 values); for the cooperative law the
        sizes listed above :data:`derive.system.law.PARAMETERS`.
    doc, units : str
        Meaning and units, for the C header and the docs.
    default : float
        Default of the Python class (the C caller sets every field it uses).
    check : {"positive", "nonnegative", ""}
        Validity condition of the values in use (checked by the C ``init`` and in Python).
    switch : str, optional
        Name of the C ``int`` field that turns the option on; while it is 0 the law uses
        ``off`` instead of the field.
    off : float, optional
        The value that makes the law behave as without the option (``inf`` for bounds, 0 for
        a leakage). The generated C specialises its loops on it: on the switch, or, for a
        scalar without switch, on the value being ``off``.
    """

    name: str
    size: str
    doc: str
    units: str
    default: float
    check: str = ""
    switch: Optional[str] = None
    off: Optional[float] = None


def sym(name: str) -> sp.Symbol:
    """The scalar symbol of a signal, state, parameter or kernel output."""
    return sp.Symbol(name, real=True)


def clip(name: str, x, lo, hi) -> tuple:
    """Kernel outputs for ``name = min(max(x, lo), hi)``, as two selections.

    ``name_raw = x``, ``name_lo = lo if name_raw < lo else name_raw``, ``name = hi if name_lo >
    hi else name_lo``: the temporaries ``_raw`` and ``_lo`` are local to the kernel. Written as
    comparisons, which compile to branch-free selections in the C loops (``fmin``/``fmax``
    are library calls), and built unevaluated (sympy would try to decide them).
    """
    raw, low = sym(f"{name}_raw"), sym(f"{name}_lo")
    return ((f"{name}_raw", x),
            (f"{name}_lo", sp.Piecewise((lo, sp.StrictLessThan(raw, lo, evaluate=False)),
                                        (raw, True), evaluate=False)),
            (name, sp.Piecewise((hi, sp.StrictGreaterThan(low, hi, evaluate=False)),
                                (low, True), evaluate=False)))
