"""Robot descriptions: the data contract between the loaders and the derivation.

A :class:`RobotDescription` is what every loader (DH YAML, URDF) produces and what every
consumer (the symbolic derivation, the numeric test reference, code generation) reads. It is
plain data: numbers, small sympy matrices for the constant joint transforms, and names.

Kinematic chain
---------------
Joint ``i`` (0-based here, 1-based in names and in the docs) connects the frame of link ``i-1``
(link ``-1`` is the base frame ``0`` of the DH table, i.e. ``base`` applied to the world) to the
frame of link ``i`` by::

    T_{i-1,i}(q_i) = pre_i @ M(axis_i, q_i) @ post_i

where ``M`` is a rotation by ``q_i`` about ``axis_i`` (revolute) or a translation by ``q_i`` along
``axis_i`` (prismatic), ``axis_i`` a unit vector expressed in the frame reached after ``pre_i``.

- standard DH:  ``pre = 1``, ``axis = z``, ``post = Rz(theta) Tz(d) Tx(a) Rx(alpha)``
- modified DH:  ``pre = Rx(alpha) Tx(a) Rz(theta) Tz(d)``, ``axis = z``, ``post = 1``
- URDF:         ``pre = joint origin (with merged fixed joints before it)``, ``axis = <axis>``,
  ``post = 1``

Entries of ``pre``/``post`` may contain the kinematic symbols listed in
``RobotDescription.kinematic_symbols`` (for display); :meth:`RobotDescription.numeric` substitutes
their values.

Inertial parameters
-------------------
Per link the 10 standard parameters, in the order of docs/conventions.md::

    [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]

with ``c`` the centre of mass in the link frame (m) and ``I`` the inertia about the link-frame
origin, expressed in the link frame (kg m^2).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Optional, Sequence

import numpy as np
import sympy as sp

__all__ = [
    "InputError",
    "DescriptionError",
    "Joint",
    "RobotDescription",
    "INERTIAL_PARAM_NAMES",
    "EXTRA_PARAM_KINDS",
    "standard_params_from_com",
    "com_from_standard_params",
    "rot_x",
    "rot_z",
    "trans",
    "rotation_about_axis",
    "rpy_matrix",
]

#: Names of the 10 standard inertial parameters of one link, in parameter-vector order.
INERTIAL_PARAM_NAMES = ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")

#: Optional per-joint parameters, in the order their columns follow a joint's link blocks:
#: rotor inertia (column ``vd_i``), viscous friction (``v_i``), Coulomb friction
#: (``sign(qd_i)``), constant torque offset (``1``).
EXTRA_PARAM_KINDS = ("Ia", "fv", "fc", "off")


class InputError(ValueError):
    """Bad user input located in a file: the base of the project's input errors.

    Parameters
    ----------
    source : str
        File the input came from (or ``"<memory>"``).
    field : str
        Dotted path of the offending field, e.g. ``"joints[2].inertial.mass"``.
    message : str
        What is wrong, in one sentence, with the offending value.
    """

    def __init__(self, source: str, field: str, message: str):
        self.source = str(source)
        self.field = str(field)
        self.message = str(message)
        where = f"{self.source}" + (f", field '{self.field}'" if self.field else "")
        super().__init__(f"{where}: {self.message}")


class DescriptionError(InputError):
    """A robot description is malformed (see :class:`InputError` for the fields)."""


# ---------------------------------------------------------------------------------------------
# Homogeneous transforms (sympy, exact where the input is exact)
# ---------------------------------------------------------------------------------------------

def rot_x(angle) -> sp.Matrix:
    """Homogeneous rotation about x by ``angle`` (rad), 4x4 sympy matrix."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_z(angle) -> sp.Matrix:
    """Homogeneous rotation about z by ``angle`` (rad), 4x4 sympy matrix."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans(x=0, y=0, z=0) -> sp.Matrix:
    """Homogeneous translation by ``(x, y, z)`` (m), 4x4 sympy matrix."""
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


def rotation_about_axis(axis: Sequence, angle) -> sp.Matrix:
    """3x3 rotation by ``angle`` about the unit vector ``axis`` (Rodrigues)."""
    k = sp.Matrix(list(axis))
    K = sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.eye(3) + s * K + (1 - c) * (K * K)


def rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    """URDF roll-pitch-yaw to a 3x3 rotation, ``Rz(yaw) Ry(pitch) Rx(roll)`` (numpy)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, spi, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array([
        [cy * cp, cy * spi * sr - sy * cr, cy * spi * cr + sy * sr],
        [sy * cp, sy * spi * sr + cy * cr, sy * spi * cr - cy * sr],
        [-spi, cp * sr, cp * cr],
    ])


# ---------------------------------------------------------------------------------------------
# Inertial parameter conversions (numpy)
# ---------------------------------------------------------------------------------------------

def standard_params_from_com(mass: float, com: Sequence[float], inertia_com) -> np.ndarray:
    """The 10 standard parameters from mass, COM and inertia about the COM.

    Parameters
    ----------
    mass : float
        Link mass (kg).
    com : (3,) array_like
        Centre of mass in the link frame (m).
    inertia_com : (3, 3) array_like
        Inertia about the COM, expressed in the link frame (kg m^2).

    Returns
    -------
    (10,) ndarray
        ``[m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`` with ``I`` about the
        link-frame origin: ``I_o = I_c + m (c^T c 1 - c c^T)``.
    """
    c = np.asarray(com, dtype=float).reshape(3)
    Ic = np.asarray(inertia_com, dtype=float).reshape(3, 3)
    Io = Ic + mass * (c @ c * np.eye(3) - np.outer(c, c))
    return np.array([mass, *(mass * c), Io[0, 0], Io[0, 1], Io[1, 1], Io[0, 2], Io[1, 2],
                     Io[2, 2]])


def com_from_standard_params(theta: Sequence[float]):
    """Inverse of :func:`standard_params_from_com`: ``(mass, com (3,), inertia_com (3, 3))``."""
    t = np.asarray(theta, dtype=float).reshape(10)
    m = t[0]
    c = t[1:4] / m if m != 0 else np.zeros(3)
    Io = np.array([[t[4], t[5], t[7]], [t[5], t[6], t[8]], [t[7], t[8], t[9]]])
    Ic = Io - m * (c @ c * np.eye(3) - np.outer(c, c))
    return m, c, Ic


# ---------------------------------------------------------------------------------------------
# The description
# ---------------------------------------------------------------------------------------------

def actuator_table(actuators: Sequence[int]) -> tuple:
    """The one actuator table: ``(joint_of, m_of)``, one entry per actuator.

    Actuators are numbered joint-major (all actuators of joint 1, then joint 2, ...);
    ``joint_of[a]`` is the joint (0-based) actuator ``a`` drives and ``m_of[a]`` the number of
    actuators of that joint.

    Raises
    ------
    ValueError
        Unless every count is an integer >= 1.
    """
    acts = tuple(actuators)
    if not acts or any(int(m) != m or m < 1 for m in acts):
        raise ValueError(f"actuators must be one integer count >= 1 per joint, got {acts}")
    joint_of = tuple(i for i, m in enumerate(acts) for _ in range(int(m)))
    return joint_of, tuple(int(acts[i]) for i in joint_of)


@dataclass(frozen=True)
class Joint:
    """One moving joint and the link it drives.

    Attributes
    ----------
    name : str
        Joint name (``"q1"``-style default for DH tables).
    type : {"revolute", "prismatic"}
    pre, post : sympy.Matrix (4, 4)
        Constant transforms around the joint motion, see the module docstring.
    axis : tuple of 3 float
        Unit joint axis, in the frame reached after ``pre``.
    inertial : tuple of 10 float
        Standard parameters of the driven link (see module docstring).
    extras : dict
        Optional per-joint parameters present in the model, keys a subset of
        :data:`EXTRA_PARAM_KINDS` in that order, values their nominal numbers.
    actuators : int
        Number of concurrent actuators driving the joint (``m_i >= 1``).
    limits : dict
        Optional ``lower``, ``upper`` (rad or m), ``velocity`` (rad/s or m/s), ``effort``
        (N m or N): the joint's, whatever drives it.
    actuator_effort : tuple of float
        Per-actuator effort limits (N m or N), ``actuators`` entries, or ``()`` when the
        description gives none (the joint's ``effort`` is then split equally,
        :meth:`actuator_limits`).
    """

    name: str
    type: str
    pre: sp.Matrix
    axis: tuple
    post: sp.Matrix
    inertial: tuple
    extras: dict = field(default_factory=dict)
    actuators: int = 1
    limits: dict = field(default_factory=dict)
    actuator_effort: tuple = ()

    def actuator_limits(self) -> Optional[tuple]:
        """Effort limit of each of the joint's ``m_i`` actuators (N m or N), or ``None``.

        The description's ``actuator_effort`` where given, else the joint's ``effort`` split
        equally (``effort / m_i`` each: the joint's limit is the joint's, however many
        actuators share it), else ``None`` (no limit stated).
        """
        if self.actuator_effort:
            return tuple(float(v) for v in self.actuator_effort)
        if "effort" in self.limits:
            return (float(self.limits["effort"]) / self.actuators,) * self.actuators
        return None

    @property
    def is_revolute(self) -> bool:
        """Whether the joint turns (else it slides)."""
        return self.type == "revolute"


def with_actuator_effort(joint: Joint, values, source: str, field_name: str) -> Joint:
    """``joint`` with its per-actuator effort limits ``values`` checked and set.

    Parameters
    ----------
    joint : Joint
    values : sequence of float or None
        ``m_i`` positive finite limits (N m or N); ``None`` leaves the joint as it is.
    source, field_name : str
        File and dotted field named by the error.

    Returns
    -------
    Joint
        With ``actuator_effort`` set; where the joint states no ``effort``, its ``effort``
        becomes the sum of its actuators' limits.

    Raises
    ------
    DescriptionError
        When the count is not ``m_i``, an entry is not a positive finite number, or the sum
        exceeds the joint's own ``effort`` (the actuators cannot together exceed what the
        joint carries).
    """
    if values is None:
        return joint
    vals = list(values) if isinstance(values, (list, tuple)) else [values]
    if len(vals) != joint.actuators:
        raise DescriptionError(source, field_name, f"joint {joint.name!r} has "
                               f"{joint.actuators} actuator(s), so actuator_effort needs "
                               f"{joint.actuators} value(s) (N m or N), got {len(vals)}: {vals}")
    bad = [v for v in vals if isinstance(v, bool) or not isinstance(v, (int, float))
           or not np.isfinite(v) or v <= 0]
    if bad:
        raise DescriptionError(source, field_name, f"actuator_effort of joint {joint.name!r} "
                               f"must be positive finite numbers (N m or N), got {vals}")
    total, effort = float(sum(vals)), joint.limits.get("effort")
    if effort is not None and total > float(effort) * (1 + 1e-12):
        raise DescriptionError(source, field_name, f"the actuators of joint {joint.name!r} "
                               f"sum to {total:g}, above the joint's effort limit {effort:g}; "
                               "lower actuator_effort or raise the joint's effort")
    limits = dict(joint.limits) if effort is not None else {**joint.limits, "effort": total}
    return replace(joint, actuator_effort=tuple(float(v) for v in vals), limits=limits)


@dataclass(frozen=True)
class RobotDescription:
    """A serial manipulator: what the derivation needs and where it came from.

    Attributes
    ----------
    name : str
        Robot name, an identifier by the rule of :mod:`derive.names` (prefix of every generated
        symbol).
    joints : tuple of Joint
        Moving joints from base to tip.
    gravity : tuple of 3 float
        Gravitational acceleration in the world frame (m/s^2), e.g. ``(0, 0, -9.81)``.
    base : sympy.Matrix (4, 4)
        World to frame 0 (the frame before joint 1).
    tool : sympy.Matrix (4, 4)
        Last link frame to tool frame.
    kinematic_symbols : tuple of (sympy.Symbol, float)
        Symbols appearing in ``pre``/``post``/``base``/``tool``, with their values, in order.
    convention : {"standard", "modified", "urdf"}
    source : str
        File the description was loaded from.
    notes : str
        Provenance of the numbers (free text from the description).
    notices : tuple of str
        One line per thing the loader changed or chose for the user (a sanitised name, locked
        joints, angles taken as exact); shown by the command line (docs/urdf.md).
    payload : dict
        Optional ``mass_max`` (kg) and ``reach`` (m) of the payload the arm may carry, for
        the projection boxes of the concurrent controller (docs/controller_defaults.md);
        ``{}`` when the description states none (the rule then derives them).
    uncertainty : float or None
        Relative uncertainty of the nominal link parameters (default of the rule: 0.3).
    """

    name: str
    joints: tuple
    gravity: tuple = (0.0, 0.0, -9.81)
    base: sp.Matrix = field(default_factory=lambda: sp.eye(4))
    tool: sp.Matrix = field(default_factory=lambda: sp.eye(4))
    kinematic_symbols: tuple = ()
    convention: str = "standard"
    source: str = "<memory>"
    notes: str = ""
    notices: tuple = ()
    payload: dict = field(default_factory=dict)
    uncertainty: Optional[float] = None

    @property
    def n(self) -> int:
        """Number of moving joints."""
        return len(self.joints)

    @property
    def actuators(self) -> tuple:
        """Actuator count per joint ``(m_1, ..., m_n)``."""
        return tuple(j.actuators for j in self.joints)

    def numeric(self) -> "RobotDescription":
        """A copy with every kinematic symbol replaced by its value (no symbols left)."""
        if not self.kinematic_symbols:
            return self
        subs = {s: _as_number(v) for s, v in self.kinematic_symbols}
        joints = tuple(replace(j, pre=j.pre.xreplace(subs), post=j.post.xreplace(subs))
                       for j in self.joints)
        return replace(self, joints=joints, base=self.base.xreplace(subs),
                       tool=self.tool.xreplace(subs), kinematic_symbols=())

    def standard_params(self) -> np.ndarray:
        """Nominal parameter vector ``theta`` in model order: link blocks, then joint extras."""
        vals = [v for j in self.joints for v in j.inertial]
        for j in self.joints:
            vals.extend(j.extras[k] for k in EXTRA_PARAM_KINDS if k in j.extras)
        return np.array(vals, dtype=float)

    def param_names(self) -> list:
        """Names matching :meth:`standard_params`, e.g. ``"m_1"``, ``"Ixx_2"``, ``"fv_3"``."""
        names = [f"{p}_{i + 1}" for i in range(self.n) for p in INERTIAL_PARAM_NAMES]
        for i, j in enumerate(self.joints):
            names.extend(f"{k}_{i + 1}" for k in EXTRA_PARAM_KINDS if k in j.extras)
        return names

    def transforms_numeric(self) -> list:
        """Per joint ``(pre, axis, post)`` as numpy arrays (4x4, (3,), 4x4), symbols valued."""
        d = self.numeric()
        return [(np.array(j.pre, dtype=float), np.array(j.axis, dtype=float),
                 np.array(j.post, dtype=float)) for j in d.joints]


def _as_number(v):
    """A sympy number for ``v``: exact integers stay exact, floats become ``sympy.Float``."""
    if isinstance(v, sp.Basic):
        return v
    if float(v).is_integer():
        return sp.Integer(int(v))
    return sp.Float(v)
