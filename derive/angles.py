"""Angles close to a multiple of pi/2 taken as exact (docs/urdf.md, "Angles").

Published URDFs write right angles with a handful of digits (``rpy="0 1.57079632679 0"``);
``cos(1.57079632679) = 4.9e-12`` would then survive as a constant in every generated function
and cost operations. A numeric angle within :data:`SNAP_TOL` of ``k pi/2`` is replaced by the
exact multiple, so its sine and cosine are exact 0 and +-1. :class:`AngleSnapper` applies the
rule, can be told to keep every angle literal, and records what it changed for the one-line
report of the loaders.
"""

from __future__ import annotations

import math

import sympy as sp

__all__ = ["SNAP_TOL", "AngleSnapper", "snap_angle"]

#: An angle this close (rad) to a multiple of pi/2 is replaced by the exact multiple.
SNAP_TOL = 1e-9


def _nearest(angle: sp.Expr):
    """``(k, |angle - k pi/2|)`` for a numeric angle, or ``None`` for a symbolic one."""
    if angle.free_symbols:
        return None
    v = float(angle)
    k = round(v / (math.pi / 2))
    return k, abs(v - k * math.pi / 2)


def snap_angle(angle: sp.Expr) -> sp.Expr:
    """``angle`` (rad), replaced by ``k pi / 2`` when numeric and within :data:`SNAP_TOL`."""
    hit = _nearest(angle)
    if hit is not None and hit[1] <= SNAP_TOL:
        return sp.Rational(hit[0], 2) * sp.pi
    return angle


class AngleSnapper:
    """:func:`snap_angle` with a switch and a record of the angles it changed.

    Parameters
    ----------
    keep : bool
        Keep every angle as written (no snapping).

    Attributes
    ----------
    changed : list of (float, sympy.Expr)
        Each angle that was replaced and differed from ``k pi/2`` in double precision:
        ``(value, k pi/2)``.
    kept : list of float
        With ``keep``, the angles that would have been replaced.
    """

    def __init__(self, keep: bool = False):
        self.keep = bool(keep)
        self.changed: list = []
        self.kept: list = []

    def __call__(self, angle: sp.Expr) -> sp.Expr:
        hit = _nearest(angle)
        if hit is None or hit[1] > SNAP_TOL:
            return angle
        exact = sp.Rational(hit[0], 2) * sp.pi
        if hit[1] == 0.0 and not angle.atoms(sp.Float):  # already exact: 0, pi/2, -pi, ...
            return exact
        if self.keep:
            self.kept.append(float(angle))
            return angle
        if hit[1] > 0.0:  # the double nearest k pi/2 itself is not worth a report
            self.changed.append((float(angle), exact))
        return exact

    def report(self) -> str | None:
        """One line about the angles changed (or kept), ``None`` when there were none."""
        if self.changed:
            worst = max(abs(v - float(e)) for v, e in self.changed)
            return (f"{len(self.changed)} angle(s) within {SNAP_TOL:g} rad of a multiple of "
                    f"pi/2 taken as exact (largest difference {worst:.2g} rad); --keep-angles "
                    "keeps them as written")
        if self.kept:
            return (f"{len(self.kept)} angle(s) within {SNAP_TOL:g} rad of a multiple of pi/2 "
                    "kept as written (--keep-angles)")
        return None
