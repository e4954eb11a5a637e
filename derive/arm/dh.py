"""Denavit-Hartenberg description documents to :class:`~derive.description.RobotDescription`.

The document is the parsed YAML of ``robots/<name>.yaml`` (format in robots/README.md, schema in
:data:`derive.schema.DH_SCHEMA`). Per joint ``i`` the constant transforms are built exactly:

- standard DH (distal): ``pre = 1``, ``post = Rz(theta) Tz(d) Tx(a) Rx(alpha)``;
- modified DH (proximal, Craig): ``pre = Rx(alpha) Tx(a) Rz(theta) Tz(d)``, ``post = 1``;

with the joint motion about/along ``z`` in between. The joint variable adds to ``theta``
(revolute) or ``d`` (prismatic); both placements are exact because ``Rz(q)`` and ``Tz(q)``
commute with ``Rz(theta) Tz(d)``.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np
import sympy as sp

from derive.angles import AngleSnapper
from derive.checks import (check_identifier, check_inertial, exact_number, parse_expression,
                           show, transform_from_xyz_rpy)
from derive.description import (DescriptionError, EXTRA_PARAM_KINDS, Joint, RobotDescription,
                                com_from_standard_params, rot_x, rot_z, trans,
                                with_actuator_effort)
from derive.schema import DH_SCHEMA, validate

__all__ = ["description_from_dh", "EXTRA_FIELDS"]

#: YAML field of each optional per-joint parameter, in :data:`EXTRA_PARAM_KINDS` order.
EXTRA_FIELDS = dict(zip(("rotor_inertia", "viscous", "coulomb", "offset_torque"),
                        EXTRA_PARAM_KINDS))

_RESERVED = {"pi", "sqrt"}


def _finite(value, source: str, field: str) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise DescriptionError(source, field, f"{field.rsplit('.', 1)[-1]} must be finite, "
                                              f"got {value}")
    return v


class _Numbers:
    """Parses kinematic numbers and remembers which declared symbols were used."""

    def __init__(self, declared: Mapping, source: str, snap: AngleSnapper):
        self.source = source
        self.snap = snap
        self.values = {}
        self.symbols = {}
        for name, value in declared.items():
            if name in _RESERVED:
                raise DescriptionError(source, f"symbols.{name}",
                                       f"{name!r} is reserved and cannot be a symbol name")
            check_identifier(name, source, f"symbols.{name}")
            self.values[name] = _finite(value, source, f"symbols.{name}")
            self.symbols[name] = sp.Symbol(name, real=True)
        self.used = set()

    def expr(self, raw, field: str, angle: bool = False) -> sp.Expr:
        """Exact sympy value of a number or expression string (angles snapped to k pi/2)."""
        if isinstance(raw, str):
            value = parse_expression(raw, self.symbols, self.source, field)
            self.used |= value.free_symbols
        else:
            value = exact_number(_finite(raw, self.source, field))
        return self.snap(value) if angle else value

    def number(self, raw, field: str) -> float:
        """Float value of a number or expression string, symbols substituted (not recorded)."""
        if not isinstance(raw, str):
            return _finite(raw, self.source, field)
        subs = {self.symbols[k]: v for k, v in self.values.items()}
        return float(parse_expression(raw, self.symbols, self.source, field).xreplace(subs))

    def kinematic_symbols(self) -> tuple:
        """``(Symbol, value)`` pairs of the used symbols, in declaration order."""
        return tuple((s, self.values[k]) for k, s in self.symbols.items() if s in self.used)


def _pose(doc, field: str, nums: _Numbers) -> sp.Matrix:
    if doc is None:
        return sp.eye(4)
    xyz = [nums.expr(v, f"{field}.xyz[{k}]") for k, v in enumerate(doc.get("xyz", [0, 0, 0]))]
    rpy = [nums.expr(v, f"{field}.rpy[{k}]", angle=True)
           for k, v in enumerate(doc.get("rpy", [0, 0, 0]))]
    return transform_from_xyz_rpy(xyz, rpy, nums.snap)


def _inertial(doc: dict, source: str, field: str) -> tuple:
    """The 10 standard parameters of one link from either inertial form, checked."""
    has_com, has_params = "inertial" in doc, "params" in doc
    if has_com == has_params:
        raise DescriptionError(source, field, "give exactly one of 'inertial' (about the COM) "
                                              "or 'params' (10 standard parameters), got "
                                              + ("both" if has_com else "neither"))
    physical = doc.get("inertia_check", "physical") == "physical"
    if has_com:
        d = doc["inertial"]
        i = {k: d["inertia"].get(k, 0.0) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        Ic = np.array([[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]],
                       [i["ixz"], i["iyz"], i["izz"]]], dtype=float)
        theta = check_inertial(d["mass"], d["com"], Ic, source, f"{field}.inertial", physical)
    else:
        theta = np.array(doc["params"], dtype=float)
        if not np.all(np.isfinite(theta)):
            raise DescriptionError(source, f"{field}.params",
                                   f"params must be finite, got {theta.tolist()}")
        if theta[0] == 0 and np.any(theta[1:4] != 0):
            raise DescriptionError(source, f"{field}.params", "a massless link must have zero "
                                   f"first moments, got {theta[1:4].tolist()}")
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            mass, com, Ic = com_from_standard_params(theta)
        check_inertial(mass, com, Ic, source, field, physical, parts=("params",) * 3,
                       scale=theta[4] + theta[6] + theta[9])
    return tuple(float(v) for v in theta)


def _limits(doc, nums: _Numbers, field: str) -> dict:
    if not doc:
        return {}
    out = {k: nums.number(doc[k], f"{field}.{k}") for k in ("lower", "upper") if k in doc}
    out.update({k: _finite(doc[k], nums.source, f"{field}.{k}")
                for k in ("velocity", "effort") if k in doc})
    if "lower" in out and "upper" in out and not out["lower"] < out["upper"]:
        raise DescriptionError(nums.source, field, f"lower limit {out['lower']} must be below "
                                                   f"upper limit {out['upper']}")
    return {k: out[k] for k in ("lower", "upper", "velocity", "effort") if k in out}


def _joint(doc: dict, i: int, convention: str, nums: _Numbers) -> Joint:
    f, source = f"joints[{i}]", nums.source
    a, d = nums.expr(doc.get("a", 0), f"{f}.a"), nums.expr(doc.get("d", 0), f"{f}.d")
    alpha = nums.expr(doc.get("alpha", 0), f"{f}.alpha", angle=True)
    theta = nums.expr(doc.get("theta", 0), f"{f}.theta", angle=True)
    if convention == "standard":
        pre, post = sp.eye(4), rot_z(theta) * trans(z=d) * trans(x=a) * rot_x(alpha)
    else:
        pre, post = rot_x(alpha) * trans(x=a) * rot_z(theta) * trans(z=d), sp.eye(4)
    extras = {kind: _finite(doc[key], source, f"{f}.{key}")
              for key, kind in EXTRA_FIELDS.items() if key in doc}
    joint = Joint(name=doc.get("name", f"q{i + 1}"), type=doc["type"], pre=pre,
                  axis=(0, 0, 1), post=post, inertial=_inertial(doc, source, f), extras=extras,
                  actuators=int(doc.get("actuators", 1)),
                  limits=_limits(doc.get("limits"), nums, f"{f}.limits"))
    return with_actuator_effort(joint, doc.get("actuator_effort"), source,
                                f"{f}.actuator_effort")


def description_from_dh(doc, source: str = "<memory>",
                        keep_angles: bool = False) -> RobotDescription:
    """Build a description from a parsed DH document.

    Parameters
    ----------
    doc : dict
        The document (validated here against :data:`derive.schema.DH_SCHEMA`).
    source : str
        File it came from, recorded in the result and named by errors.
    keep_angles : bool
        Keep numeric angles near a multiple of pi/2 as written (:mod:`derive.angles`).

    Returns
    -------
    RobotDescription
        ``convention`` ``"standard"`` or ``"modified"``; ``kinematic_symbols`` the declared
        symbols that appear in some transform, in declaration order.

    Raises
    ------
    DescriptionError
        For any schema or semantic violation.
    """
    validate(doc, DH_SCHEMA, source)
    name = check_identifier(doc["name"], source, "name")
    snap = AngleSnapper(keep=keep_angles)
    nums = _Numbers(doc.get("symbols", {}), source, snap)
    joints = tuple(_joint(j, i, doc["convention"], nums) for i, j in enumerate(doc["joints"]))
    first = {}
    for i, j in enumerate(joints):
        if j.name in first:
            raise DescriptionError(source, f"joints[{i}].name", f"joint name {show(j.name)} is "
                                   f"already used by joints[{first[j.name]}]")
        first[j.name] = i
    gravity = tuple(_finite(g, source, f"gravity[{k}]")
                    for k, g in enumerate(doc.get("gravity", (0.0, 0.0, -9.81))))
    base = _pose(doc.get("base"), "base", nums)
    tool = _pose(doc.get("tool"), "tool", nums)
    return RobotDescription(name=name, joints=joints, gravity=gravity, base=base, tool=tool,
                            kinematic_symbols=nums.kinematic_symbols(),
                            convention=doc["convention"], source=source,
                            notes=doc["notes"].strip(),
                            notices=(snap.report(),) if snap.report() else (),
                            payload=dict(doc.get("payload", {})),
                            uncertainty=doc.get("uncertainty"))
