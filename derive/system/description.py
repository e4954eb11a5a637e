"""Cooperating systems: several arms rigidly holding one object (descriptions and their reader).

A system file (format in robots/README.md, schema :data:`derive.schema.SYSTEM_SCHEMA`) is a YAML
document with an ``arms`` list; :func:`derive.sources.is_system_file` tells it apart from a robot
description. Each arm's own file is read by :func:`derive.arm.description.load_description`.
:func:`load_system` reads it into a :class:`SystemDescription`: plain numpy data plus each arm's
own :class:`~derive.description.RobotDescription`. The task coordinates ``x_c`` are the pose of the
object frame (docs/cooperative.md):

- ``planar``: ``(x, y, phi)``, the object frame ``Trans(x, y, 0) Rz(phi)`` moving in the world
  x-y plane; every arm has 3 joints and must move in that plane;
- ``spatial``: ``(x, y, z, roll, pitch, yaw)``, ``Trans(x, y, z) Rz(yaw) Ry(pitch) Rx(roll)``;
  every arm has 6 joints; the coordinates are singular at ``pitch = +-pi/2``.

Loading checks, beyond what the robot loaders check for each arm: joint counts, planarity,
that every grasp is reachable at the nominal object pose (a numeric inverse kinematics solve,
Levenberg-Marquardt on the tool pose, :mod:`derive.system.ik`), duplicate arm placements, the
failure bound, and that the arm models have no friction or offset columns (the task-space model
has none).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Optional, Union

import numpy as np

from derive.checks import check_identifier, check_inertial, parse_expression, show
from derive.description import (INERTIAL_PARAM_NAMES, DescriptionError, RobotDescription,
                                com_from_standard_params, rpy_matrix)
from derive.schema import SYSTEM_SCHEMA, validate
from derive.sources import (ROBOTS_DIR, LoadOptions, display_path, is_system_file, line_of,
                            read_yaml, resolve_path)
from derive.arm.description import load_description
from derive.system.ik import REACH_TOL, ArmKinematics, axis_angle, ik_seeds, object_frame, solve_ik

__all__ = ["ArmMount", "SystemDescription", "SystemDescriptionError", "load_system",
           "system_from_dict", "TASK_DIMENSION", "PITCH_SINGULAR_TOL", "DUPLICATE_TOL"]

_log = logging.getLogger("derive.system")
#: Notices already logged in this process (each is logged once; all stay in ``notices``).
_WARNED: set = set()

#: Task-space dimension ``n_c`` (and the joint count of every arm) per task kind.
TASK_DIMENSION = {"planar": 3, "spatial": 6}
#: ``|cos(pitch)|`` below this is treated as the singularity of the spatial coordinates.
PITCH_SINGULAR_TOL = 1e-6
#: Minimum distance (m, or rad of rotation) between two arm bases, or two grasps.
DUPLICATE_TOL = 1e-9


class SystemDescriptionError(DescriptionError):
    """A cooperating-system file is malformed (fields as in :class:`InputError`).

    Named so as not to shadow the builtin ``SystemError``.
    """


@dataclass(frozen=True, eq=False)
class ArmMount:
    """One arm of a cooperating system.

    Attributes
    ----------
    description : RobotDescription
        The arm's own description with its gravity replaced by the system's, expressed in the
        frame the description is written in (``base[:3, :3].T @ gravity``).
    base : (4, 4) ndarray
        World <- the frame the arm's description is written in (m).
    grasp : (4, 4) ndarray
        Object frame <- the arm's tool frame (rigid grasp, m).
    q0 : (n,) ndarray or None
        Inverse kinematics seed at the nominal object pose (rad | m).
    """

    description: RobotDescription
    base: np.ndarray
    grasp: np.ndarray
    q0: Optional[np.ndarray] = None

    @property
    def n(self) -> int:
        """Number of joints of the arm."""
        return self.description.n


@dataclass(frozen=True, eq=False)
class SystemDescription:
    """Arms rigidly holding one object, as read from a system file.

    Attributes
    ----------
    name, notes, source : str
        C identifier, provenance text, file shown in errors.
    task : {"planar", "spatial"}
    n_c : int
        Task-space dimension (3 or 6); every arm has ``n_c`` joints.
    gravity : (3,) ndarray
        World frame, m/s^2.
    object_params : (10,) ndarray
        The object's standard parameters about the object frame origin (docs/conventions.md).
    object_pose : (n_c,) ndarray
        Nominal ``x_c`` (m, rad).
    arms : tuple of ArmMount
    max_failures : int
        Largest number of failed actuators in an admissible pattern (default ``n m - n_c``).
    notices : tuple of str
        One-line remarks made while loading (e.g. ignored actuator counts).
    """

    name: str
    notes: str
    source: str
    task: str
    n_c: int
    gravity: np.ndarray
    object_params: np.ndarray
    object_pose: np.ndarray
    arms: tuple
    max_failures: int
    notices: tuple = ()

    @property
    def n_arms(self) -> int:
        """Number of arms ``m``."""
        return len(self.arms)

    @property
    def n_joints(self) -> int:
        """All joints ``n m`` (= actuators, one per joint), arm-major."""
        return sum(a.n for a in self.arms)

    @property
    def arm_joints(self) -> tuple:
        """Joint count of each arm."""
        return tuple(a.n for a in self.arms)

    @property
    def arm_param_sizes(self) -> tuple:
        """Length of each arm's standard parameter vector."""
        return tuple(len(a.description.param_names()) for a in self.arms)

    @property
    def n_params(self) -> int:
        """Length of ``theta``: the arms' vectors, then the object's 10."""
        return sum(self.arm_param_sizes) + 10

    @property
    def theta(self) -> np.ndarray:
        """True parameter vector ``(p,)``: arm 1's standard vector, arm 2's, ..., the object's."""
        return np.concatenate([a.description.standard_params() for a in self.arms]
                              + [self.object_params])

    @property
    def param_names(self) -> list:
        """Names matching :attr:`theta`: ``arm1_m_1``, ..., ``obj_Izz``."""
        names = [f"arm{i + 1}_{nm}" for i, a in enumerate(self.arms)
                 for nm in a.description.param_names()]
        return names + [f"obj_{nm}" for nm in INERTIAL_PARAM_NAMES]

    def split_theta(self, theta=None) -> list:
        """``theta`` cut into the arms' vectors and the object's 10 (``m + 1`` arrays)."""
        t = self.theta if theta is None else np.asarray(theta, dtype=float).reshape(-1)
        if t.shape[0] != self.n_params:
            raise ValueError(f"theta has length {t.shape[0]}, the system needs {self.n_params}")
        cuts = np.cumsum((0,) + self.arm_param_sizes)
        return [t[cuts[i]:cuts[i + 1]] for i in range(self.n_arms)] + [t[cuts[-1]:]]


def _number(raw, source: str, field: str) -> float:
    v = float(parse_expression(raw, {}, source, field)) if isinstance(raw, str) else float(raw)
    if not math.isfinite(v):
        raise SystemDescriptionError(source, field, f"value must be finite, got {raw}")
    return v


def _pose(doc, source: str, field: str) -> np.ndarray:
    doc = doc or {}
    xyz = [_number(v, source, f"{field}.xyz[{k}]") for k, v in enumerate(doc.get("xyz", [0] * 3))]
    rpy = [_number(v, source, f"{field}.rpy[{k}]") for k, v in enumerate(doc.get("rpy", [0] * 3))]
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(rpy)
    T[:3, 3] = xyz
    return T


def _object_params(doc: dict, source: str) -> np.ndarray:
    has_com, has_params = "inertial" in doc, "params" in doc
    if has_com == has_params:
        raise SystemDescriptionError(
            source, "object", "give exactly one of 'inertial' (about the COM) or "
            "'params' (10 standard parameters about the object frame origin), got "
            + ("both" if has_com else "neither"))
    physical = doc.get("inertia_check", "physical") == "physical"
    if has_com:
        d = doc["inertial"]
        i = {k: d["inertia"].get(k, 0.0) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        Ic = np.array([[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]],
                       [i["ixz"], i["iyz"], i["izz"]]], dtype=float)
        theta = check_inertial(d["mass"], d["com"], Ic, source, "object.inertial", physical)
    else:
        theta = np.array(doc["params"], dtype=float)
        if not np.all(np.isfinite(theta)):
            raise SystemDescriptionError(
                source, "object.params",
                f"params must be finite, got {show(list(theta))}")
        if theta[0] <= 0:
            raise SystemDescriptionError(
                source, "object.params",
                f"the object mass must be > 0, got {theta[0]}")
        mass, com, Ic = com_from_standard_params(theta)
        check_inertial(mass, com, Ic, source, "object", physical, parts=("params",) * 3,
                       scale=theta[4] + theta[6] + theta[9])
    if theta[0] <= 0:
        raise SystemDescriptionError(
            source, "object.inertial.mass", f"the object mass must be > 0, "
            f"got {theta[0]}")
    return theta


def _resolve_robot(text: str, base_dir: Path, source: str, field: str):
    """The file of an arm's ``robot`` entry: a bare name in ``robots/`` or a relative path."""
    path = Path(text)
    bare = path.suffix == "" and "/" not in text and "\\" not in text
    if bare:
        candidates = [ROBOTS_DIR / f"{text}{s}" for s in (".yaml", ".yml", ".urdf")]
        found = next((c for c in candidates if c.is_file()), None)
        if found is None:
            raise SystemDescriptionError(
                source, field, f"unknown robot {text!r} (no robots/{text}.yaml, "
                ".yml or .urdf)")
        path = found
    else:
        path = path if path.is_absolute() else base_dir / path
        if not path.is_file():
            raise SystemDescriptionError(
                source, field, f"robot file {text!r} not found (relative to "
                f"{base_dir})")
    if is_system_file(path):
        raise SystemDescriptionError(
            source, field, f"{text!r} is a cooperating system, not a robot")
    return path


def _check_planar(kin: ArmKinematics, desc: RobotDescription, source: str, field: str):
    """Every revolute axis along world z and every prismatic axis in the world x-y plane."""
    _, _, z = kin.pose_jacobian(np.zeros(desc.n))
    for k, (axis, rev) in enumerate(zip(z, kin.revolute)):
        off = math.hypot(axis[0], axis[1]) if rev else abs(axis[2])
        if off > 1e-9:
            what = "turns about" if rev else "slides along"
            raise SystemDescriptionError(
                source, field, f"the task is planar (world x-y plane) but joint "
                f"{k + 1} of {desc.name} {what} {np.round(axis, 6).tolist()} in "
                "the world, so the arm leaves the plane")


def _distinct(T, earlier: list, i: int, source: str, what: str):
    """``T`` (the ``what`` pose of arm ``i``) differs from every pose in ``earlier``."""
    for j, Tj in enumerate(earlier):
        d = np.linalg.norm(T[:3, 3] - Tj[:3, 3]) \
            + np.linalg.norm(axis_angle(T[:3, :3] @ Tj[:3, :3].T))
        if d < DUPLICATE_TOL:
            raise SystemDescriptionError(
                source, f"arms[{i}].{what}", f"arms[{i}] has the same {what} "
                f"pose as arms[{j}]: {show(np.round(T[:3, 3], 9).tolist())}")


def _object_pose(obj: dict, task: str, n_c: int, source: str) -> np.ndarray:
    """The nominal object pose ``x_c``: ``n_c`` finite values away from the pitch singularity."""
    pose = np.array(obj.get("pose", [0.0] * n_c), dtype=float)
    if pose.shape != (n_c,):
        raise SystemDescriptionError(
            source, "object.pose", f"a {task} task has {n_c} coordinates "
            f"{'(x, y, phi)' if task == 'planar' else '(x, y, z, roll, pitch, yaw)'}"
            f", got {len(pose)}: {show(pose.tolist())}")
    if not np.all(np.isfinite(pose)):
        raise SystemDescriptionError(
            source, "object.pose", f"values must be finite, got {pose.tolist()}")
    if task == "spatial" and abs(math.cos(pose[4])) < PITCH_SINGULAR_TOL:
        raise SystemDescriptionError(
            source, "object.pose[4]", f"pitch {pose[4]} is at the singularity "
            "(+-pi/2) of the roll-pitch-yaw task coordinates")
    return pose


def _arm_description(a: dict, f: str, task: str, n_c: int, base_dir: Path, source: str,
                     notices: list) -> RobotDescription:
    """Arm entry ``f``'s own description, checked for the task; notices appended to ``notices``."""
    path = _resolve_robot(a["robot"], base_dir, source, f"{f}.robot")
    # a URDF's <dynamics> damping/friction would add columns the task-space model lacks
    desc = load_description(path, LoadOptions(urdf_friction=False))
    if desc.n != n_c:
        raise SystemDescriptionError(
            source, f"{f}.robot", f"a {task} task needs arms with {n_c} "
            f"joints, {desc.name} ({a['robot']}) has {desc.n}")
    kinds = sorted({k for j in desc.joints for k in j.extras if k != "Ia"})
    if kinds:
        raise SystemDescriptionError(
            source, f"{f}.robot", f"{desc.name} has joint friction/offset "
            f"parameters ({', '.join(kinds)}), which the task-space model of a "
            "cooperating system does not include; use a description without them")
    if any(m != 1 for m in desc.actuators):
        notice = (f"{source}: {f}: the actuator counts {list(desc.actuators)} of {desc.name} "
                  "are not used; in a cooperating system each joint has one actuator")
        notices.append(notice)
        if notice not in _WARNED:     # once per process: a run loads its system often
            _WARNED.add(notice)
            _log.warning(notice)
    return desc


def _mount(a: dict, i: int, earlier: list, ctx: dict, notices: list) -> ArmMount:
    """Arm entry ``i`` mounted: placed, checked against the ``earlier`` arms, its grasp reached.

    ``ctx`` holds the system's ``task``, ``n_c``, ``gravity``, ``pose``, ``base_dir`` and
    ``source``.
    """
    f, source, task = f"arms[{i}]", ctx["source"], ctx["task"]
    desc = _arm_description(a, f, task, ctx["n_c"], ctx["base_dir"], source, notices)
    base = _pose(a.get("base"), source, f"{f}.base")
    grasp = _pose(a.get("grasp"), source, f"{f}.grasp")
    _distinct(base, [m.base for m in earlier], i, source, "base")
    _distinct(grasp, [m.grasp for m in earlier], i, source, "grasp")
    q0 = None
    if "q0" in a:
        q0 = np.array(a["q0"], dtype=float)
        if q0.shape != (desc.n,):
            raise SystemDescriptionError(
                source, f"{f}.q0", f"q0 needs {desc.n} entries, got "
                f"{len(q0)}: {show(q0.tolist())}")
    g_arm = tuple(float(x) for x in base[:3, :3].T @ ctx["gravity"])
    desc = replace(desc, gravity=g_arm)
    kin = ArmKinematics(base, desc)
    if task == "planar":
        _check_planar(kin, desc, source, f"{f}.robot")
    target = object_frame(task, ctx["pose"]) @ grasp
    rows = [0, 1, 5] if task == "planar" else list(range(6))
    _, residual = solve_ik(kin, target, rows, ik_seeds(desc.n, [] if q0 is None else [q0]))
    if residual > REACH_TOL:
        raise SystemDescriptionError(
            source, f"{f}.grasp", f"{desc.name} cannot reach its grasp at the "
            f"nominal object pose {ctx['pose'].tolist()} (tool pose "
            f"{np.round(target[:3, 3], 6).tolist()} in the world; closest "
            f"residual {residual:.3g} m/rad)")
    return ArmMount(description=desc, base=base, grasp=grasp, q0=q0)


def system_from_dict(doc, source: str = "<memory>",
                     base_dir: Union[str, Path, None] = None) -> SystemDescription:
    """Build a :class:`SystemDescription` from a parsed system document.

    Parameters
    ----------
    doc : dict
        Validated here against :data:`derive.schema.SYSTEM_SCHEMA`.
    source : str
        File name used in errors.
    base_dir : str or Path, optional
        Directory that relative ``robot`` paths are relative to (default: current directory).

    Raises
    ------
    InputError
        :class:`SystemDescriptionError` for the system's own fields; the robot loaders' errors
        (naming the arm's file) for a malformed arm description.
    """
    if not isinstance(doc, dict):
        raise SystemDescriptionError(source, "", f"the document must be a mapping, got {show(doc)}")
    validate(doc, SYSTEM_SCHEMA, source)
    name = check_identifier(doc["name"], source, "name")
    task = doc["task"]
    n_c = TASK_DIMENSION[task]
    gravity = np.array([_number(g, source, f"gravity[{k}]")
                        for k, g in enumerate(doc.get("gravity", (0.0, 0.0, -9.81)))])
    obj = doc["object"]
    theta_o = _object_params(obj, source)
    pose = _object_pose(obj, task, n_c, source)
    ctx = dict(task=task, n_c=n_c, gravity=gravity, pose=pose, base_dir=Path(base_dir or "."),
               source=source)
    arms, notices = [], []
    for i, a in enumerate(doc["arms"]):
        arms.append(_mount(a, i, arms, ctx, notices))
    nm = sum(a.n for a in arms)
    bound = nm - n_c
    max_failures = int(doc.get("max_failures", bound))
    if max_failures > bound:
        raise SystemDescriptionError(
            source, "max_failures", f"at least n_c = {n_c} actuators must "
            f"remain, so at most {bound} of the {nm} may fail, got {max_failures}")
    return SystemDescription(name=name, notes=doc["notes"].strip(), source=source, task=task,
                             n_c=n_c, gravity=gravity, object_params=theta_o, object_pose=pose,
                             arms=tuple(arms), max_failures=max_failures, notices=tuple(notices))


def load_system(name_or_path) -> SystemDescription:
    """Load a cooperating system by name (``robots/<name>.yaml``) or path.

    Raises
    ------
    InputError
        Naming the file, the field and, where known, the line.
    """
    path = resolve_path(name_or_path)
    source = display_path(path)
    doc, node = read_yaml(path, source)
    if not (isinstance(doc, dict) and "arms" in doc):
        raise SystemDescriptionError(
            source, "arms", "a cooperating system needs an 'arms' list; this file "
            "looks like a robot description")
    try:
        return system_from_dict(doc, source, path.parent)
    except DescriptionError as err:
        if err.source != source or not err.field or "(line " in err.message:
            raise
        raise type(err)(source, err.field,
                        f"{err.message} (line {line_of(node, err.field)})") from None
