"""Ordered symbol lists for one robot: joints, velocities, reference signals and parameters.

Every list is explicit and ordered; nothing here depends on set or dict iteration order of
sympy objects, so derivations are identical under any ``PYTHONHASHSEED``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .description import EXTRA_PARAM_KINDS, INERTIAL_PARAM_NAMES, RobotDescription

__all__ = ["RobotSymbols", "make_symbols", "param_latex"]

_LATEX_INERTIAL = {
    "m": "m_{{{i}}}",
    "mx": "mc_{{x,{i}}}",
    "my": "mc_{{y,{i}}}",
    "mz": "mc_{{z,{i}}}",
    "Ixx": "I_{{xx,{i}}}",
    "Ixy": "I_{{xy,{i}}}",
    "Iyy": "I_{{yy,{i}}}",
    "Ixz": "I_{{xz,{i}}}",
    "Iyz": "I_{{yz,{i}}}",
    "Izz": "I_{{zz,{i}}}",
    "Ia": "I_{{a,{i}}}",
    "fv": "f_{{v,{i}}}",
    "fc": "f_{{c,{i}}}",
    "off": "\\tau_{{0,{i}}}",
}


def param_latex(name: str) -> str:
    """LaTeX for a parameter name such as ``"Ixx_2"`` -> ``I_{xx,2}``."""
    kind, _, idx = name.rpartition("_")
    tmpl = _LATEX_INERTIAL.get(kind)
    if tmpl is None:
        return sp.latex(sp.Symbol(name))
    return tmpl.format(i=idx)


@dataclass(frozen=True)
class RobotSymbols:
    """The symbols of one robot's model.

    Attributes
    ----------
    q, qd, qdd : list of sympy.Symbol, length n
        Joint positions (rad | m), velocities, accelerations.
    v, vd : list of sympy.Symbol, length n
        Reference velocity and its derivative of the Slotine-Li regressor.
    tau : list of sympy.Symbol, length n
        Joint torques (N m | N), input of forward dynamics.
    theta : list of sympy.Symbol, length p
        Standard parameters in model order (link blocks, then joint extras).
    theta_blocks : list of list of sympy.Symbol
        ``theta`` split per link: ten symbols each.
    extras : list of dict
        Per joint ``{kind: symbol}`` for the extras present.
    latex_names : dict
        ``{symbol: latex}`` for readable printing.
    """

    q: list
    qd: list
    qdd: list
    v: list
    vd: list
    tau: list
    theta: list
    theta_blocks: list
    extras: list
    latex_names: dict


def make_symbols(desc: RobotDescription) -> RobotSymbols:
    """Create the ordered symbols of ``desc``'s model."""
    n = desc.n
    R = dict(real=True)
    q = [sp.Symbol(f"q{i + 1}", **R) for i in range(n)]
    qd = [sp.Symbol(f"qd{i + 1}", **R) for i in range(n)]
    qdd = [sp.Symbol(f"qdd{i + 1}", **R) for i in range(n)]
    v = [sp.Symbol(f"v{i + 1}", **R) for i in range(n)]
    vd = [sp.Symbol(f"vd{i + 1}", **R) for i in range(n)]
    tau = [sp.Symbol(f"tau{i + 1}", **R) for i in range(n)]
    names = desc.param_names()
    theta = [sp.Symbol(nm, **R) for nm in names]
    blocks = [theta[10 * i:10 * i + 10] for i in range(n)]
    extras, k = [], 10 * n
    for j in desc.joints:
        d = {}
        for kind in EXTRA_PARAM_KINDS:
            if kind in j.extras:
                d[kind] = theta[k]
                k += 1
        extras.append(d)
    latex = {}
    for i in range(n):
        latex[q[i]] = f"q_{{{i + 1}}}"
        latex[qd[i]] = f"\\dot{{q}}_{{{i + 1}}}"
        latex[qdd[i]] = f"\\ddot{{q}}_{{{i + 1}}}"
        latex[v[i]] = f"v_{{{i + 1}}}"
        latex[vd[i]] = f"\\dot{{v}}_{{{i + 1}}}"
        latex[tau[i]] = f"\\tau_{{{i + 1}}}"
    for s in theta:
        latex[s] = param_latex(s.name)
    for s, _ in desc.kinematic_symbols:
        latex[s] = sp.latex(s)
    assert len(INERTIAL_PARAM_NAMES) == 10
    return RobotSymbols(q, qd, qdd, v, vd, tau, theta, blocks, extras, latex)
