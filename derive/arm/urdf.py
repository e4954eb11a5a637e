"""URDF files to :class:`~derive.description.RobotDescription`.

Parsing is done by ``urdf_parser_py`` (its warnings are captured, not printed); this module
chooses the serial chain and converts it:

- link ``i`` frame is the child-link frame of moving joint ``i``; ``pre_i`` is the product of
  the fixed-joint origins since the previous moving link frame and joint ``i``'s own origin,
  ``axis_i`` its normalised ``<axis>`` (default ``(1, 0, 0)``), ``post_i = 1``;
- links hanging off moving link ``i`` by fixed joints are merged into body ``i``: each inertia
  about the COM is rotated into the body frame (``R I_c R^T``, with the ``<inertial><origin
  rpy>`` rotation) and shifted to the body origin, and the 10-vectors are added; a link of
  zero mass adds no first moment, whatever COM it states (zero-mass frames such as ``tool0``);
- ``base`` is the identity (fixed transforms from the base link to joint 1 are folded into
  ``pre_1``); ``tool`` is the fixed transform from the last moving link to the tip link;
- ``<dynamics damping friction>`` become the extras ``fv`` and ``fc`` (unless turned off);
- angles go through :class:`derive.angles.AngleSnapper` (near-right angles made exact).

Without a tip link the moving joints must form a single chain from the base; the tip is the
single fixed leaf after the last moving joint if there is exactly one, else the last moving
link. With a tip link (``--tip`` or a YAML wrapper's ``tip_link``), moving joints off the
chain are locked at zero and merged like fixed ones. What was changed or chosen for the user
(sanitised robot name, locked joints, snapped angles) is listed in
``RobotDescription.notices``. Rules in docs/urdf.md and robots/README.md.
"""

from __future__ import annotations

import logging
import math
import re
from pathlib import Path
from typing import Optional

import numpy as np
import sympy as sp
from lxml import etree
from urdf_parser_py import urdf as _urdf
from urdf_parser_py import xml_reflection as _xml_pkg
from urdf_parser_py.xml_reflection import core as _xml

from derive.angles import AngleSnapper
from derive.checks import (check_identifier, check_inertial, rotation_from_rpy,
                           transform_from_xyz_rpy)
from derive.description import DescriptionError, EXTRA_PARAM_KINDS, Joint, RobotDescription
from derive.names import sanitize

__all__ = ["parse_urdf", "description_from_urdf", "per_joint", "robot_name"]

log = logging.getLogger(__name__)

_MOVING = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}


def _element_field(element) -> str:
    """Dotted field of an lxml element: ``link[l1].inertial.mass``."""
    parts = []
    while element is not None and element.getparent() is not None:
        name = element.get("name")
        parts.append(f"{element.tag}[{name}]" if name is not None else str(element.tag))
        element = element.getparent()
    return ".".join(reversed(parts))


def _locate(root, message: str):
    """Best guess of the element a location-less parser message is about: (field, line)."""
    duplicate = re.search(r"defined multiple times: (\w+)", message)
    quoted = re.findall(r"'([^']*)'", message)
    for element in root.iter(tag=etree.Element):
        twins = element.findall(duplicate.group(1)) if duplicate else []
        if len(twins) > 1:
            return _element_field(twins[1]), twins[1].sourceline
        for attr, value in element.attrib.items():
            if quoted and quoted[-1] in (value.strip(), *value.split()):
                return f"{_element_field(element)}.{attr}", element.sourceline
    return "", None


def _parse_error(root, source: str, exc) -> DescriptionError:
    """DescriptionError for an urdf_parser_py failure, located where possible."""
    inner = " ".join(str(getattr(exc, "e", exc)).split())
    if not isinstance(exc, _xml.ParseError):
        inner = f"invalid URDF: {inner}"
        field, line = _locate(root, inner)
    else:
        where, field, line = str(exc.path), "", None
        try:
            hits = root.getroottree().xpath(where)
        except etree.Error:
            hits = []
        if hits:
            attr = re.search(r"\[@(\w+)\]$", where)
            field = _element_field(hits[0]) + (f".{attr.group(1)}" if attr else "")
            line = hits[0].sourceline
            value = hits[0].get(attr.group(1)) if attr else None
            if value is not None and repr(value) not in inner:
                inner += f", got {value!r}"
        if inner.startswith("Invalid joint type"):
            field += ".type"
            inner = (f"unsupported joint type {inner.split(':', 1)[1].strip()!r}; expected "
                     "revolute, continuous, prismatic or fixed")
    return DescriptionError(source, field, inner + (f" (line {line})" if line else ""))


def parse_urdf(path: Path, source: str, package_paths=()):
    """Parse a URDF or xacro file: ``(urdf_parser_py Robot, lxml root element)``.

    Files ending in ``.xacro`` are expanded first (:mod:`derive.arm.xacro`, ``$(find pkg)``
    and ``package://`` resolved from ``package_paths``); line numbers then refer to the
    expanded document.

    Raises
    ------
    DescriptionError
        For unreadable files, XML syntax errors and anything urdf_parser_py rejects, with the
        line number where known.
    """
    if Path(path).suffix.lower() == ".xacro":
        from derive.arm.xacro import expand

        data = expand(Path(path), source, package_paths)
    else:
        try:
            data = Path(path).read_bytes()
        except OSError as exc:
            raise DescriptionError(source, "", f"cannot read the file: {exc}") from None
    parser = etree.XMLParser(resolve_entities=False, no_network=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        raise DescriptionError(source, "", f"invalid XML: {exc.msg} (line {exc.lineno})") \
            from None
    if root.tag != "robot":
        raise DescriptionError(source, "", f"the root element must be <robot>, got <{root.tag}> "
                                           f"(line {root.sourceline})")
    messages = []
    saved = _xml.on_error
    _xml.on_error = _xml_pkg.on_error = messages.append
    try:
        robot = _urdf.Robot.from_xml(root, _xml.Path("robot", tree=etree.ElementTree(root)))
    except Exception as exc:  # urdf_parser_py raises bare ValueError/AssertionError too
        raise _parse_error(root, source, exc) from None
    finally:
        _xml.on_error = _xml_pkg.on_error = saved
    for message in messages:
        if "defined multiple times" in message:
            raise _parse_error(root, source, ValueError(message))
        log.info("%s: %s", source, message)
    return robot, root


class _Tree:
    """Link/joint maps of a parsed URDF, with checks and line-numbered errors."""

    def __init__(self, robot, root, source: str):
        self.root_element, self.source = root, source
        self.links, self.joints, self.parent_of = {}, {}, {}
        for link in robot.links:
            if link.name in self.links:
                raise self.error("link", link.name, "", f"link name {link.name!r} is used twice")
            self.links[link.name] = link
        self.children = {name: [] for name in self.links}
        for j in robot.joints:
            if j.name in self.joints:
                raise self.error("joint", j.name, "", f"joint name {j.name!r} is used twice")
            self.joints[j.name] = j
            for end in ("parent", "child"):
                if getattr(j, end) not in self.links:
                    raise self.error("joint", j.name, f".{end}",
                                     f"{end} link {getattr(j, end)!r} is not defined")
            if j.child in self.parent_of:
                raise self.error("joint", j.name, ".child", f"link {j.child!r} already has "
                                 f"parent joint {self.parent_of[j.child].name!r}")
            self.parent_of[j.child] = j
            self.children[j.parent].append(j)
        roots = [n for n in self.links if n not in self.parent_of]
        if len(roots) != 1:
            raise DescriptionError(source, "", "the links must form one tree, got root links "
                                               f"{roots or 'none (a cycle)'}")
        self.root = roots[0]
        unreachable = set(self.links) - set(self.subtree(self.root))
        if unreachable:
            raise DescriptionError(source, "", "links not connected to the root (a cycle): "
                                               f"{', '.join(sorted(unreachable))}")
        self.has_moving = {}  # link -> whether its subtree has a moving joint
        for name in reversed(self.subtree(self.root)):
            self.has_moving[name] = any(j.type != "fixed" or self.has_moving[j.child]
                                        for j in self.children[name])

    def line(self, kind: str, name: str) -> str:
        hits = self.root_element.xpath(f"{kind}[@name=$n]", n=name)
        return f" (line {hits[0].sourceline})" if hits else ""

    def error(self, kind: str, name: str, suffix: str, message: str) -> DescriptionError:
        return DescriptionError(self.source, f"{kind}[{name}]{suffix}",
                                message + self.line(kind, name))

    def subtree(self, link: str) -> list:
        """Links of the subtree rooted at ``link``, depth first in document order."""
        out, stack = [], [link]
        while stack:
            name = stack.pop()
            out.append(name)
            stack.extend(j.child for j in reversed(self.children[name]))
        return out

    def automatic_tip(self, base: str) -> str:
        """Tip link of the single moving chain below ``base`` (see the module docstring)."""
        link = base
        while True:
            branches = [j for j in self.children[link]
                        if j.type != "fixed" or self.has_moving[j.child]]
            if len(branches) > 1:
                raise self.error("link", link, "", f"the tree branches at link {link!r} into "
                                 f"{', '.join(repr(j.name) for j in branches)}; choose the tip "
                                 "link with --tip LINK (or tip_link in a YAML wrapper)")
            if not branches:
                break
            link = branches[0].child
        leaves = [n for n in self.subtree(link)[1:] if not self.children[n]]
        return leaves[0] if len(leaves) == 1 else link

    def chain(self, base: str, tip: str, options_source: str) -> list:
        """Joints from ``base`` to ``tip``."""
        joints, link = [], tip
        while link != base:
            j = self.parent_of.get(link)
            if j is None:
                below = ", ".join(self.subtree(base)[1:]) or "none"
                raise DescriptionError(options_source, "tip_link", f"tip link {tip!r} is not "
                                       f"below base link {base!r} (links below it: {below})")
            joints.append(j)
            link = j.parent
        return joints[::-1]


def _origin(element, snap) -> sp.Matrix:
    """Exact-where-possible 4x4 transform of an ``<origin>`` (identity when absent)."""
    if element is None:
        return sp.eye(4)
    return transform_from_xyz_rpy(element.xyz or (0, 0, 0), element.rpy or (0, 0, 0), snap)


class _Converter:
    def __init__(self, tree: _Tree, on_path: set, physical: bool, snap: AngleSnapper):
        self.tree, self.on_path, self.physical, self.snap = tree, on_path, physical, snap
        self.locked: list = []  # moving joints off the chain, merged rigidly at q = 0

    def origin(self, element) -> sp.Matrix:
        return _origin(element, self.snap)

    def link_params(self, name: str, X: np.ndarray) -> np.ndarray:
        """Standard parameters of link ``name`` in the body frame, ``X`` body -> link."""
        inertial = self.tree.links[name].inertial
        field = f"link[{name}].inertial"
        if inertial.inertia is None:
            raise self.tree.error("link", name, ".inertial.inertia",
                                  f"link {name!r} has an <inertial> without <inertia>")
        origin = inertial.origin
        xyz = np.array(origin.xyz if origin and origin.xyz else (0, 0, 0), dtype=float)
        rpy = origin.rpy if origin and origin.rpy else (0, 0, 0)
        Ic = np.array(inertial.inertia.to_matrix(), dtype=float)
        try:
            mass = float(inertial.mass)
            if mass == 0.0:  # no first moment wherever its COM is said to be (docs/urdf.md)
                xyz = np.zeros(3)
            check_inertial(mass, xyz, Ic, self.tree.source, field, self.physical,
                           parts=("mass", "origin.xyz", "inertia"))
            R = X[:3, :3] @ np.array(rotation_from_rpy(rpy, self.snap)[:3, :3], dtype=float)
            com = X[:3, :3] @ xyz + X[:3, 3] if mass != 0.0 else np.zeros(3)
            return check_inertial(mass, com, R @ Ic @ R.T, self.tree.source, field,
                                  physical=False)
        except DescriptionError as err:
            raise DescriptionError(err.source, err.field, err.message
                                   + self.tree.line("link", name)) from None

    def merge(self, name: str, X: sp.Matrix, body: np.ndarray, driver=None) -> None:
        """Add link ``name`` and its off-chain subtree to ``body`` (``X``: body -> link)."""
        if self.tree.links[name].inertial is None and driver is not None:
            raise self.tree.error("link", name, ".inertial", f"link {name!r} moved by joint "
                                  f"{driver!r} has no <inertial>")
        stack = [(name, X)]
        while stack:
            link, T = stack.pop()
            if self.tree.links[link].inertial is not None:
                body += self.link_params(link, np.array(T, dtype=float))
            for j in self.tree.children[link]:
                if j.name in self.on_path:
                    continue
                if j.type not in ("fixed",) + tuple(_MOVING):
                    raise self.tree.error("joint", j.name, ".type", f"joint {j.name!r} of type "
                                          f"{j.type!r} cannot be merged into a rigid body")
                if j.type != "fixed":
                    log.info("%s: joint %r is off the chain, locked at 0", self.tree.source,
                             j.name)
                    self.locked.append(j.name)
                stack.append((j.child, T * self.origin(j.origin)))


def _axis(j, tree: _Tree) -> tuple:
    raw = [float(v) for v in (j.axis if j.axis is not None else (1, 0, 0))]
    norm = math.sqrt(sum(v * v for v in raw))
    if not all(math.isfinite(v) for v in raw) or norm < 1e-12:
        raise tree.error("joint", j.name, ".axis", f"axis must be a non-zero vector, got {raw}")
    unit = [v / norm for v in raw]
    return tuple(int(v) if v.is_integer() else v for v in unit)


def _limits(j, tree: _Tree) -> dict:
    lim, out = j.limit, {}
    if lim is None:
        return out
    lower, upper = float(lim.lower or 0.0), float(lim.upper or 0.0)
    if j.type != "continuous" and (lower, upper) != (0.0, 0.0):
        if not lower < upper:
            raise tree.error("joint", j.name, ".limit", f"lower limit {lower} must be below "
                                                        f"upper limit {upper}")
        out.update(lower=lower, upper=upper)
    for key in ("velocity", "effort"):
        value = getattr(lim, key)
        if value is not None and float(value) > 0:
            out[key] = float(value)
    return out


def _dynamics(j, tree: _Tree) -> dict:
    """``<dynamics damping friction>`` of a moving joint as extras ``{"fv", "fc"}`` (written
    attributes only, even when 0)."""
    dyn, out = j.dynamics, {}
    if dyn is None:
        return out
    for attr, key in (("damping", "fv"), ("friction", "fc")):
        value = getattr(dyn, attr)
        if value is None:
            continue
        value = float(value)
        if not (math.isfinite(value) and value >= 0):
            raise tree.error("joint", j.name, f".dynamics.{attr}", f"{attr} must be finite and "
                             f">= 0, got {value}")
        out[key] = value
    return out


def per_joint(option, names: list, key: str, source: str, default):
    """Expand an ``actuators``/``friction`` option to one value per moving joint."""
    if option is None:
        return [default] * len(names)
    if isinstance(option, (int, float)):
        return [option] * len(names)
    if isinstance(option, list):
        if len(option) != len(names):
            raise DescriptionError(source, key, f"{key} lists {len(option)} values for "
                                                f"{len(names)} moving joints ({', '.join(names)})")
        return option
    for joint in option:
        if joint not in names:
            raise DescriptionError(source, f"{key}.{joint}", f"unknown moving joint {joint!r} "
                                                             f"(moving joints: {', '.join(names)})")
    return [option.get(n, default) for n in names]


def _bodies(tree: _Tree, chain: list, convert: _Converter) -> tuple:
    """The moving joints of ``chain`` with their merged bodies: ``([(joint, params, pre)], X)``.

    ``pre`` is the transform from the previous body frame (or the base) to the joint; fixed
    links are merged into the body before them; ``X`` is the last body frame -> the tip.
    """
    bodies, X = [], sp.eye(4)  # X: current body frame (or base) -> current link frame
    for j in chain:
        T = X * convert.origin(j.origin)
        if j.type == "fixed":
            X = T
            if bodies:
                convert.merge(j.child, X, bodies[-1][1])
            continue
        if j.type not in _MOVING:
            raise tree.error("joint", j.name, ".type", f"joint {j.name!r} has type {j.type!r}; "
                             "only revolute, continuous, prismatic and fixed are supported")
        if j.mimic is not None:
            raise tree.error("joint", j.name, ".mimic", f"joint {j.name!r} mimics joint "
                             f"{j.mimic.joint!r}; mimic joints are not supported")
        bodies.append((j, np.zeros(10), T))
        X = sp.eye(4)
        convert.merge(j.child, X, bodies[-1][1], driver=j.name)
    return bodies, X


def _joints(tree: _Tree, bodies: list, actuators, friction, urdf_friction: bool,
            options_source: str) -> tuple:
    """The :class:`Joint` records of ``bodies`` with their actuator counts and extras."""
    names = [j.name for j, _, _ in bodies]
    counts = per_joint(actuators, names, "actuators", options_source, 1)
    extras = per_joint(friction or None, names, "friction", options_source, {})
    if urdf_friction:
        extras = [{**_dynamics(j, tree), **extra} for (j, _, _), extra in zip(bodies, extras)]
    return tuple(Joint(name=j.name, type=_MOVING[j.type], pre=pre, axis=_axis(j, tree),
                       post=sp.eye(4), inertial=tuple(float(v) for v in params),
                       extras={k: extra[k] for k in EXTRA_PARAM_KINDS if k in extra},
                       actuators=int(count), limits=_limits(j, tree))
                 for (j, params, pre), count, extra in zip(bodies, counts, extras))


def robot_name(written: str, name: Optional[str], options_source: str, notices: list) -> str:
    """The given ``name`` checked, or the name ``written`` in the file (URDF ``<robot
    name>``, MJCF ``<mujoco model>``) made an identifier, the change noted in ``notices``."""
    if name:
        return check_identifier(name, options_source, "name")
    sanitised = sanitize(written)
    if sanitised != written:
        notices.append(f"robot name {written!r} is not usable as an identifier; using "
                       f"{sanitised!r} (--name NAME chooses another)")
    return sanitised


def description_from_urdf(path, *, source: Optional[str] = None, name: Optional[str] = None,
                          notes: str = "", base_link: Optional[str] = None,
                          tip_link: Optional[str] = None, gravity=None, actuators=None,
                          friction: Optional[dict] = None, inertia_check: str = "physical",
                          options_source: Optional[str] = None, urdf_friction: bool = True,
                          keep_angles: bool = False, package_paths=()) -> RobotDescription:
    """Build a description from a URDF file.

    Parameters
    ----------
    path : str or Path
        The ``.urdf`` file.
    source : str, optional
        Name of the file in errors and in the result (default ``str(path)``).
    name : str, optional
        Robot name (default: the URDF robot name made a C identifier).
    notes : str
        Provenance notes.
    base_link, tip_link : str, optional
        Chain ends (default: the root link, and the automatic tip of the module docstring).
    gravity : (3,) sequence of float, optional
        World-frame gravity (m/s^2), default ``(0, 0, -9.81)``.
    actuators : int, list of int or dict of joint name to int, optional
        Actuators per moving joint (default 1 each).
    friction : dict of joint name to dict, optional
        Per joint ``{"Ia", "fv", "fc", "off"}`` subset: the ``Joint.extras``.
    inertia_check : {"physical", "psd"}
        ``"psd"`` skips the triangle inequality on the principal moments.
    options_source : str, optional
        File that gave the options (a YAML wrapper), blamed for errors in them.
    urdf_friction : bool
        Take ``<dynamics damping friction>`` as the viscous and Coulomb extras ``fv``, ``fc``
        (``friction`` entries override them key by key).
    keep_angles : bool
        Keep angles near a multiple of pi/2 as written (:mod:`derive.angles`).
    package_paths : sequence of path-like
        Directories holding ROS packages, for ``$(find pkg)`` and ``package://`` in xacro
        files (:mod:`derive.arm.xacro`).

    Raises
    ------
    DescriptionError
        For anything malformed or unsupported.
    """
    source = source or str(path)
    options_source = options_source or source
    tree = _Tree(*parse_urdf(Path(path), source, package_paths), source)
    base = base_link or tree.root
    for key, link in (("base_link", base), ("tip_link", tip_link)):
        if link is not None and link not in tree.links:
            raise DescriptionError(options_source, key, f"{key.replace('_', ' ')} {link!r} not "
                                   f"found; links: {', '.join(tree.subtree(tree.root))}")
    tip = tip_link or tree.automatic_tip(base)
    chain = tree.chain(base, tip, options_source)
    snap = AngleSnapper(keep=keep_angles)
    convert = _Converter(tree, {j.name for j in chain}, inertia_check == "physical", snap)
    bodies, X = _bodies(tree, chain, convert)
    if not bodies:
        raise DescriptionError(options_source, "tip_link" if tip_link else "", "no moving joints "
                               f"between base link {base!r} and tip link {tip!r}")
    joints = _joints(tree, bodies, actuators, friction, urdf_friction, options_source)
    g = tuple(float(v) for v in (gravity if gravity is not None else (0.0, 0.0, -9.81)))
    if not all(math.isfinite(v) for v in g):
        raise DescriptionError(options_source, "gravity", f"gravity must be finite, got {g}")
    notices = []
    robot = robot_name(tree.root_element.get("name", ""), name, options_source, notices)
    if convert.locked:
        notices.append(f"joints off the chain {base} -> {tip} locked at 0 and merged into "
                       f"their bodies: {', '.join(convert.locked)}")
    if snap.report():
        notices.append(snap.report())
    return RobotDescription(name=robot, joints=joints, gravity=g, base=sp.eye(4), tool=X,
                            convention="urdf", source=source, notes=notes,
                            notices=tuple(notices))
