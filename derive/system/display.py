"""Sympy matrices of a planar cooperating system's terms, for display (docs/cooperative.md).

Built from the arms' display derivations (kinematic symbols kept) with every arm's joint and
parameter symbols renamed to the system's (``q1 ... q_nm``, ``arm<i>_<name>``), the joint rates
replaced by ``E_i xcd``, and ``E_i = J_i^-1 A_i`` as an explicit 3x3 solve. Nothing is
simplified; the code-generation path is :mod:`derive.system.programs`, not these matrices.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["ArmDisplay", "arm_display"]


class ArmDisplay:
    """Display terms of arm ``i`` (0-based) of a planar system.

    Attributes
    ----------
    h, pi : sympy.Matrix (4, 4)
        World tool pose from the joints, and the pose the grasp demands at ``x_c``.
    J, A, E, Jdot, Adot, Edot : sympy.Matrix (3, 3)
    Dbar : sympy.Matrix (3, 3)
        ``E^T D_i E``.
    gbar : sympy.Matrix (3, 1)
        ``E^T g_i``.

    Notes
    -----
    ``C_bar_i = E^T C_i E + E^T D_i Edot`` is not built here: written out with ``E`` as an
    explicit solve it has about 10^7 operations for a planar3 pair. It exists in program form
    (:mod:`derive.system.programs`).
    """

    def __init__(self, model, i: int):
        s = model.desc
        am = model.arm_models[i]
        sym = am.symbols
        k0 = sum(s.arm_joints[:i])
        c0 = sum(s.arm_param_sizes[:i])
        subs = dict(zip(sym.q, model.q[k0:k0 + am.n]))
        subs.update(zip(sym.theta, model.theta[c0:c0 + len(sym.theta)]))
        subs.update(_kinematic_values(model, i))
        closure = model.closure_program.expand()
        rows = model.rows
        self.h = am.tool_pose.xreplace(subs)
        self.pi = closure[f"T{i + 1}"]
        self.J = am.jacobian[rows, :].xreplace(subs)
        self.A = closure[f"A{i + 1}"]
        self.E = self.J.LUsolve(self.A)
        qd = self.E * sp.Matrix(model.xcd)
        rates = dict(subs)
        rates.update(zip(sym.qd, qd))
        self.Jdot = am.jacobian_dot[rows, :].xreplace(rates)
        self.Adot = closure[f"Adot{i + 1}"]
        self.Edot = self.J.LUsolve(self.Adot - self.Jdot * self.E)
        self.Dbar = self.E.T * am.D.xreplace(subs) * self.E
        self.gbar = self.E.T * am.g.xreplace(subs)


def _kinematic_values(model, i: int) -> dict:
    """Values for arm ``i``'s kinematic symbols that another arm uses with another value."""
    mine = dict(model.arm_models[i].desc.kinematic_symbols)
    clash = {}
    for j, other in enumerate(model.arm_models):
        if j == i:
            continue
        for sym_, val in other.desc.kinematic_symbols:
            if sym_ in mine and mine[sym_] != val:
                clash[sym_] = sp.Float(mine[sym_])
    return clash


def arm_display(model, i: int) -> ArmDisplay:
    """Cached :class:`ArmDisplay` of arm ``i`` (1-based) of a planar ``model``."""
    if model.desc.task != "planar":
        raise ValueError("the task-space terms are shown symbolically for planar systems only; "
                         "spatial ones keep the solves numeric (SystemModel.evaluate)")
    cache = model.__dict__.setdefault("_arm_display", {})
    if i not in cache:
        cache[i] = ArmDisplay(model, i - 1)
    return cache[i]
