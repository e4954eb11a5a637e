"""MJCF (MuJoCo) files to :class:`~derive.description.RobotDescription` (docs/mjcf.md).

MuJoCo compiles the file (:mod:`derive.arm.mjcf_model`); this module reads the compiled arrays
and converts one chain of hinge and slide joints, with the rules of the URDF reader
(:mod:`derive.arm.urdf`) wherever MJCF says the same thing:

- joint ``i``'s link frame sits at the joint's anchor (``jnt_pos``) with its body's
  orientation; ``pre_i`` is the transform from the previous link frame (or the base) to it,
  times a rotation (hinge) or translation (slide) of ``-ref`` along the axis, so that the
  generated ``q`` is MuJoCo's ``qpos`` (``ref``/``qpos0`` the configuration the bodies are
  written in); ``axis_i`` is ``jnt_axis``; ``post_i = 1``;
- a body with several chain joints gets one link per joint, its mass on the last one;
  jointless bodies on the chain, and bodies off the chain (their joints locked at ``qpos0``),
  are merged into the link they hang from, like URDF fixed links; bodies before the first
  joint belong to the fixed base;
- ``base`` is the world -> base-body transform (the base body must not move); ``tool`` the
  last link frame -> the tip body or site;
- ``armature`` is the rotor inertia ``Ia``, ``damping`` the viscous ``fv``, ``frictionloss``
  the Coulomb ``fc`` (each when nonzero; ``urdf_friction=False`` leaves out the last two);
- ``range`` of a limited joint is its ``lower``/``upper``; ``actuatorfrcrange`` its
  ``effort``; the actuators on a joint (``gear`` times ``forcerange``, or for a motor times
  its gain and ``ctrlrange``) its ``actuator_effort`` and, unless given, its actuator count;
- rotations within :data:`~derive.angles.SNAP_TOL` of a right-angle rotation are made exact
  (unless ``keep_angles``), as URDF angles are.

What does not fit the model is refused (:mod:`derive.arm.mjcf_checks`).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Optional

import numpy as np
import sympy as sp

from derive.angles import SNAP_TOL, AngleSnapper
from derive.arm.mjcf_checks import (check_chain_joint, check_couplings, check_gravcomp,
                                    check_options)
from derive.arm.mjcf_model import HINGE, JOINT_TYPES, SLIDE, MjcfTree, compile_mjcf
from derive.arm.urdf import per_joint, robot_name
from derive.checks import check_inertial, exact_number
from derive.description import (EXTRA_PARAM_KINDS, DescriptionError, Joint, RobotDescription,
                                rotation_about_axis, trans, with_actuator_effort)

__all__ = ["description_from_mjcf"]

_TRN_JOINT, _TRN_JOINT_IN_PARENT = 0, 1
_GAIN_FIXED, _BIAS_NONE = 0, 0


class _Exact:
    """Numeric 4x4 transforms to sympy, right-angle rotations made exact (recorded)."""

    def __init__(self, keep: bool):
        self.keep, self.changed, self.kept = keep, [], 0

    def clean(self, T: np.ndarray) -> np.ndarray:
        """``T`` (4x4) with its rotation replaced by the signed permutation within
        :data:`SNAP_TOL` of it, if there is one (and not ``keep``)."""
        T = np.array(T, dtype=float)
        near = np.round(T[:3, :3])
        diff = float(np.max(np.abs(T[:3, :3] - near)))
        if not (diff <= SNAP_TOL and np.all(np.abs(near).sum(axis=0) == 1)
                and np.all(np.abs(near).sum(axis=1) == 1)) or diff == 0.0:
            return T
        if self.keep:
            self.kept += 1
            return T
        self.changed.append(diff)
        T[:3, :3] = near + 0.0  # no -0.0
        return T

    def __call__(self, T: np.ndarray) -> sp.Matrix:
        """The sympy 4x4 of ``T`` after :meth:`clean` (integral entries exact)."""
        T = self.clean(T)
        return sp.Matrix(4, 4, lambda r, c: exact_number(T[r, c]))

    def report(self) -> Optional[str]:
        if self.changed:
            return (f"{len(self.changed)} rotation(s) within {SNAP_TOL:g} of a right-angle "
                    f"rotation taken as exact (largest entry difference "
                    f"{max(self.changed):.2g}); --keep-angles keeps them as written")
        if self.kept:
            return (f"{self.kept} rotation(s) within {SNAP_TOL:g} of a right-angle rotation "
                    "kept as written (--keep-angles)")
        return None


def _ref_motion(m, j: int, ref: float, snap: AngleSnapper) -> sp.Matrix:
    """4x4 motion of joint ``j`` by ``-ref`` about/along its axis (so that ``q = qpos``);
    a hinge's ``ref`` near a multiple of pi/2 goes through ``snap``."""
    if ref == 0.0:
        return sp.eye(4)
    axis = _axis(m.jnt_axis[j])
    if int(m.jnt_type[j]) == SLIDE:
        return trans(*(exact_number(-ref * float(a)) for a in axis))
    T = sp.eye(4)
    T[:3, :3] = rotation_about_axis(axis, -snap(exact_number(ref)))
    return T


def _translation(p) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = np.asarray(p, dtype=float)
    return T


class _Chain:
    """The links of the chain ``base -> tip``: poses, merged bodies, groups of bodies."""

    def __init__(self, tree: MjcfTree, base: int, path: list, physical: bool, exact: _Exact):
        self.tree, self.physical, self.exact = tree, physical, exact
        self.links = []          # per link: {"joint": id, "pre": 4x4, "params": (10,)}
        self.groups = {b: -1 for b in tree.subtree(base)}  # body -> link it is merged into
        self.locked = []         # joint names locked at qpos0
        self.on_path = set(path)
        X = np.eye(4)            # current link frame (or base) -> current body frame
        for b in path:
            X = self._body(b, X @ exact.clean(tree.body_transform(b)))
        self.tool_X = X

    def _body(self, b: int, X: np.ndarray) -> np.ndarray:
        """Add body ``b`` (``X``: link frame -> parent-placed body frame) and its joints."""
        m = self.tree.m
        for j in self.tree.joints_of(b):
            name = self.tree.joint_names[j]
            if int(m.jnt_type[j]) not in (HINGE, SLIDE):
                raise self.tree.error("joint", name, f"joint {name!r} of type "
                                      f"{JOINT_TYPES[int(m.jnt_type[j])]!r} is on the chain; "
                                      "only hinge and slide joints can be (choose --base "
                                      "below it, or split a ball joint into three hinges)")
            check_chain_joint(self.tree, j)
            anchor = _translation(m.jnt_pos[j])
            ref = float(m.qpos0[int(m.jnt_qposadr[j])])
            self.links.append({"joint": j, "pre": X @ anchor, "ref": ref,
                               "params": np.zeros(10)})
            X = _translation(-np.asarray(m.jnt_pos[j], dtype=float))
        if self.links:
            self._merge(b, X)
        return X

    def _merge(self, b: int, X: np.ndarray) -> None:
        """Add body ``b`` and its off-chain subtree to the last link (``X``: link -> body)."""
        stack = [(b, X)]
        while stack:
            body, T = stack.pop()
            self.groups[body] = len(self.links) - 1
            self.links[-1]["params"] += self._params(body, T)
            for c in self.tree.children[body]:
                if c in self.on_path:
                    continue
                self.locked.extend(self.tree.joint_names[j] for j in self.tree.joints_of(c))
                stack.append((c, T @ self.exact.clean(self.tree.body_transform(c))))

    def _params(self, b: int, X: np.ndarray) -> np.ndarray:
        """Standard parameters of body ``b`` in the link frame (``X``: link -> body)."""
        mass, com, Ic = self.tree.body_params(b)
        field = f"body[{self.tree.body_names[b]}]"
        if mass == 0.0:
            com = np.zeros(3)
        check_inertial(mass, com, Ic, self.tree.source, field, self.physical,
                       parts=("mass", "ipos", "inertia"))
        R = X[:3, :3]
        c = R @ com + X[:3, 3] if mass != 0.0 else np.zeros(3)
        return check_inertial(mass, c, R @ Ic @ R.T, self.tree.source, field, physical=False)


def _automatic_tip(tree: MjcfTree, base: int) -> int:
    """Tip body of the single chain of joints below ``base`` (the URDF reader's rule)."""
    b = base
    while True:
        branches = [c for c in tree.children[b] if tree.joints_of(c) or tree.has_joints(c)]
        if len(branches) > 1:
            raise tree.error("body", tree.body_names[b], f"the tree branches at body "
                             f"{tree.body_names[b]!r} into "
                             f"{', '.join(repr(tree.body_names[c]) for c in branches)}; choose "
                             "the tip body or site with --tip BODY|SITE (or tip_link in a YAML "
                             "wrapper)")
        if not branches:
            break
        b = branches[0]
    leaves = [c for c in tree.subtree(b)[1:] if not tree.children[c]]
    return leaves[0] if len(leaves) == 1 else b


def _ends(tree: MjcfTree, base_name, tip_name, options_source: str) -> tuple:
    """``(base body, tip body, tip site or None)`` from the names given."""
    base = 0 if base_name is None else tree.body_id(base_name)
    if base is None:
        raise DescriptionError(options_source, "base_link", f"base body {base_name!r} not "
                               f"found; bodies: {', '.join(tree.body_names)}")
    for b in tree.path(0, base) or []:
        if tree.joints_of(b):
            raise DescriptionError(options_source, "base_link", f"base body {base_name!r} is "
                                   f"moved by joint {tree.joint_names[tree.joints_of(b)[0]]!r};"
                                   " the base must be fixed to the world")
    site = None
    if tip_name is None:
        tip = _automatic_tip(tree, base)
    elif tree.body_id(tip_name) is not None:
        tip = tree.body_id(tip_name)
    elif tip_name in tree.site_names:
        site = tree.site_names.index(tip_name)
        tip = int(tree.m.site_bodyid[site])
    else:
        raise DescriptionError(options_source, "tip_link", f"tip {tip_name!r} is neither a body "
                               f"nor a site; bodies: {', '.join(tree.body_names)}")
    return base, tip, site


def _effort(tree: MjcfTree, j: int) -> dict:
    """``{"lower", "upper", "effort"}`` of joint ``j`` from ``range`` and
    ``actuatorfrcrange`` (the smaller magnitude of an asymmetric range)."""
    m, out = tree.m, {}
    if bool(m.jnt_limited[j]):
        out.update(lower=float(m.jnt_range[j][0]), upper=float(m.jnt_range[j][1]))
    if bool(m.jnt_actfrclimited[j]):
        effort = _bound(*(float(v) for v in m.jnt_actfrcrange[j]))
        if effort is not None:
            out["effort"] = effort
    return out


def _bound(lo: float, hi: float):
    """The magnitude a range ``[lo, hi]`` allows both ways, ``None`` unless ``lo < 0 < hi``."""
    return min(-lo, hi) if min(-lo, hi) > 0 else None


def _actuator_force_bound(m, a: int):
    """Bound on actuator ``a``'s force (before its gear): ``forcerange`` where limited, and
    for a motor (fixed gain, no bias) ``|gain| * ctrlrange`` where that is limited; the
    tighter of the two, ``None`` without either."""
    bounds = []
    if bool(m.actuator_forcelimited[a]):
        bounds.append(_bound(*(float(v) for v in m.actuator_forcerange[a])))
    if bool(m.actuator_ctrllimited[a]) and int(m.actuator_gaintype[a]) == _GAIN_FIXED \
            and int(m.actuator_biastype[a]) == _BIAS_NONE:
        ctrl = _bound(*(float(v) for v in m.actuator_ctrlrange[a]))
        bounds.append(abs(float(m.actuator_gainprm[a][0])) * ctrl if ctrl else None)
    bounds = [b for b in bounds if b is not None]
    return min(bounds) if bounds else None


def _actuator_limits(tree: MjcfTree, j: int) -> list:
    """Per MJCF actuator on joint ``j``: its joint-side limit ``|gear|`` times its force bound
    (:func:`_actuator_force_bound`; N m or N), ``None`` where it has none."""
    m, out = tree.m, []
    for a in range(m.nu):
        if int(m.actuator_trntype[a]) in (_TRN_JOINT, _TRN_JOINT_IN_PARENT) \
                and int(m.actuator_trnid[a][0]) == j:
            bound = _actuator_force_bound(m, a)
            out.append(abs(float(m.actuator_gear[a][0])) * bound if bound else None)
    return out


def _extras(tree: MjcfTree, j: int, friction: bool) -> dict:
    """``{"Ia", "fv", "fc"}`` of joint ``j`` where nonzero (``fv``, ``fc`` only if
    ``friction``)."""
    m = tree.m
    dof, flags = int(m.jnt_dofadr[j]), int(m.opt.disableflags)
    values = {"Ia": float(m.dof_armature[dof])}
    if friction:
        if not flags & _disable_bit("mjDSBL_DAMPER"):
            values["fv"] = float(m.dof_damping[dof])
        if not flags & (_disable_bit("mjDSBL_FRICTIONLOSS") | _disable_bit("mjDSBL_CONSTRAINT")):
            values["fc"] = float(m.dof_frictionloss[dof])
    return {k: v for k, v in values.items() if v != 0.0}


def _disable_bit(name: str) -> int:
    from derive.arm.mjcf_model import import_mujoco

    return int(getattr(import_mujoco().mjtDisableBit, name, 0))


def _joints(tree: MjcfTree, chain: _Chain, exact: _Exact, snap: AngleSnapper, actuators,
            friction, urdf_friction, options_source: str) -> tuple:
    """The :class:`Joint` records of the chain's links."""
    names = [tree.joint_names[link["joint"]] for link in chain.links]
    mj_limits = [_actuator_limits(tree, link["joint"]) for link in chain.links]
    counts = per_joint(actuators, names, "actuators", options_source, None)
    extras = per_joint(friction or None, names, "friction", options_source, {})
    out = []
    for link, count, extra, lims in zip(chain.links, counts, extras, mj_limits):
        j = link["joint"]
        limits = _effort(tree, j)
        count = int(count) if count is not None else max(1, len(lims))
        known = bool(lims) and all(v is not None for v in lims)
        if known and "effort" not in limits and count != len(lims):
            limits["effort"] = float(sum(lims))
        ex = {**_extras(tree, j, urdf_friction), **extra}
        joint = Joint(name=tree.joint_names[j],
                      type="revolute" if int(tree.m.jnt_type[j]) == HINGE else "prismatic",
                      pre=exact(link["pre"]) * _ref_motion(tree.m, j, link["ref"], snap),
                      axis=_axis(tree.m.jnt_axis[j]), post=sp.eye(4),
                      inertial=tuple(float(v) for v in link["params"]),
                      extras={k: ex[k] for k in EXTRA_PARAM_KINDS if k in ex},
                      actuators=count, limits=limits)
        if known and count == len(lims):
            joint = with_actuator_effort(joint, lims, tree.source,
                                         f"actuator[{joint.name}].forcerange")
        out.append(joint)
    return tuple(out)


def _axis(axis) -> tuple:
    unit = np.asarray(axis, dtype=float)
    return tuple(int(v) if float(v).is_integer() else float(v) for v in unit)


def _gravity(tree: MjcfTree, gravity) -> tuple:
    if gravity is not None:
        return tuple(float(v) for v in gravity)
    if int(tree.m.opt.disableflags) & _disable_bit("mjDSBL_GRAVITY"):
        return (0.0, 0.0, 0.0)
    return tuple(float(v) + 0.0 for v in tree.m.opt.gravity)


def _world_to(tree: MjcfTree, body: int, exact: _Exact) -> np.ndarray:
    """4x4 world -> ``body`` (a body no joint moves)."""
    T = np.eye(4)
    for b in tree.path(0, body) or []:
        T = T @ exact.clean(tree.body_transform(b))
    return T


def description_from_mjcf(path, *, source: Optional[str] = None, name: Optional[str] = None,
                          notes: str = "", base_link: Optional[str] = None,
                          tip_link: Optional[str] = None, gravity=None, actuators=None,
                          friction: Optional[dict] = None, inertia_check: str = "physical",
                          options_source: Optional[str] = None, urdf_friction: bool = True,
                          keep_angles: bool = False, package_paths=()) -> RobotDescription:
    """Build a description from an MJCF file, compiled by MuJoCo.

    Parameters are those of :func:`derive.arm.urdf.description_from_urdf` (``base_link`` a
    body, ``tip_link`` a body or a site; ``gravity`` defaults to ``<option gravity>``;
    ``actuators`` to the number of MJCF actuators on each joint, at least 1;
    ``urdf_friction=False`` leaves ``damping`` and ``frictionloss`` out;
    ``package_paths`` is unused).

    Raises
    ------
    DescriptionError
        For files MuJoCo rejects, and for anything the derived model cannot represent
        (docs/mjcf.md), naming the file and the element.
    """
    source = source or str(path)
    options_source = options_source or source
    tree = MjcfTree(compile_mjcf(Path(path), source), source, path)
    check_options(tree)
    base, tip, site = _ends(tree, base_link, tip_link, options_source)
    path_ = tree.path(base, tip)
    if path_ is None:
        raise DescriptionError(options_source, "tip_link", f"tip {tree.body_names[tip]!r} is "
                               f"not below base body {tree.body_names[base]!r}")
    exact, snap = _Exact(keep_angles), AngleSnapper(keep=keep_angles)
    chain = _Chain(tree, base, path_, inertia_check == "physical", exact)
    if not chain.links:
        raise DescriptionError(options_source, "tip_link" if tip_link else "", "no joints "
                               f"between base body {tree.body_names[base]!r} and tip "
                               f"{tip_link or tree.body_names[tip]!r}")
    check_gravcomp(tree, chain.groups)
    check_couplings(tree, {link["joint"] for link in chain.links}, chain.groups)
    joints = _joints(tree, chain, exact, snap, actuators, friction, urdf_friction,
                     options_source)
    tool = chain.tool_X if site is None else chain.tool_X @ exact.clean(tree.site_transform(site))
    notices = []
    written = tree.model_name or Path(path).stem
    robot = robot_name(written, name, options_source, notices)
    if chain.locked:
        notices.append(f"joints off the chain {tree.body_names[base]} -> "
                       f"{tip_link or tree.body_names[tip]} locked at their reference "
                       f"positions (qpos0) and merged into their bodies: "
                       f"{', '.join(chain.locked)}")
    desc = RobotDescription(name=robot, joints=joints, gravity=_gravity(tree, gravity),
                            base=exact(_world_to(tree, base, exact)), tool=exact(tool),
                            convention="urdf", source=source, notes=notes)
    notices.extend(r for r in (exact.report(), snap.report()) if r)
    return replace(desc, notices=tuple(notices))

