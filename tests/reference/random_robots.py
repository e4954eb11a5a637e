"""Random serial manipulators for property tests (hypothesis strategies) and random states.

:func:`robots` builds :class:`~derive.description.RobotDescription` objects directly from DH
rows (standard or modified), mixing revolute and prismatic joints, with physically consistent
random inertias, random gravity, and sometimes random base/tool transforms, joint extras
(``Ia, fv, fc, off``), several actuators per joint and symbolic kinematic lengths. Sizes stay
moderate (lengths within 1 m, masses 0.1-5 kg, gravity within 15 m/s^2) so that the numbers
remain well conditioned.
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import strategies as st

from derive.description import (EXTRA_PARAM_KINDS, Joint, RobotDescription, rot_x, rot_z,
                                standard_params_from_com, trans)

__all__ = [
    "robots",
    "inertial_params",
    "random_state",
    "random_theta",
    "random_inertial",
    "rotation_from_euler",
]

#: Exact special DH angles drawn alongside random floats.
SPECIAL_ANGLES = (sp.Integer(0), sp.pi / 2, -sp.pi / 2, sp.pi)


def _uniform(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False, allow_subnormal=False)


def rotation_from_euler(a: float, b: float, c: float) -> np.ndarray:
    """(3, 3) rotation ``Rz(a) Ry(b) Rx(c)`` (angles in rad)."""
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    Rz = np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    Ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    Rx = np.array([[1, 0, 0], [0, cc, -sc], [0, sc, cc]])
    return Rz @ Ry @ Rx


def _inertial_from(mass, com, second_moments, euler) -> np.ndarray:
    """10 standard parameters from mass (kg), COM (m), principal second moments per unit mass
    ``s`` (m^2, giving principal inertias ``m (s_j + s_k)``, which satisfy the triangle
    inequalities) and the Euler angles (rad) of the principal axes."""
    s = np.asarray(second_moments, dtype=float)
    principal = mass * (s.sum() - s)
    R = rotation_from_euler(*euler)
    return standard_params_from_com(mass, com, R @ np.diag(principal) @ R.T)


@st.composite
def inertial_params(draw) -> np.ndarray:
    """Strategy: the 10 standard parameters of a physically consistent random link."""
    mass = draw(_uniform(0.1, 5.0))
    com = [draw(_uniform(-0.5, 0.5)) for _ in range(3)]
    s = [draw(_uniform(1e-3, 0.2)) for _ in range(3)]
    euler = [draw(_uniform(-np.pi, np.pi)) for _ in range(3)]
    return _inertial_from(mass, com, s, euler)


#: Geometry is either exact or clearly generic: a random length or gravity component within
#: this of zero, or a random angle within it of a multiple of pi/2, is snapped to the exact
#: value. (A robot 1e-10 rad away from a special angle has parameters whose influence is 1e-10
#: of the others: numerically neither identifiable nor dependent, which no real design has.)
SANE_MARGIN = 1e-3


def _snap_length(x: float) -> float:
    return 0.0 if abs(x) < SANE_MARGIN else x


def _snap_angle(x: float):
    k = round(x / (np.pi / 2))
    return SPECIAL_ANGLES_BY_QUARTER.get(k, sp.Integer(k) * sp.pi / 2) \
        if abs(x - k * np.pi / 2) < SANE_MARGIN else x


SPECIAL_ANGLES_BY_QUARTER = {0: sp.Integer(0), 1: sp.pi / 2, -1: -sp.pi / 2, 2: sp.pi,
                             -2: -sp.pi}


def _angle():
    return st.one_of(st.sampled_from(SPECIAL_ANGLES), _uniform(-np.pi, np.pi).map(_snap_angle))


def _length():
    return st.one_of(st.just(0.0), _uniform(-1.0, 1.0).map(_snap_length))


@st.composite
def _rigid_transform(draw) -> sp.Matrix:
    R = rotation_from_euler(*(float(draw(_uniform(-np.pi, np.pi).map(_snap_angle)))
                              for _ in range(3)))
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = [draw(_uniform(-1.0, 1.0).map(_snap_length)) for _ in range(3)]
    return sp.Matrix(T)


_EXTRA_RANGES = {"Ia": (0.0, 1.0), "fv": (0.0, 2.0), "fc": (0.0, 2.0), "off": (-1.0, 1.0)}


@st.composite
def _extras(draw) -> dict:
    kinds = [k for k in EXTRA_PARAM_KINDS if draw(st.booleans())]
    return {k: draw(_uniform(*_EXTRA_RANGES[k])) for k in kinds}


@st.composite
def robots(draw, min_joints: int = 1, max_joints: int = 7,
           conventions=("standard", "modified"), extras: bool = True,
           prismatic: bool = True, symbols: bool = True) -> RobotDescription:
    """Strategy: a random serial manipulator description.

    Parameters
    ----------
    min_joints, max_joints : int
        Range of the number of moving joints.
    conventions : sequence of {"standard", "modified"}
        DH conventions to draw from. Standard: ``pre = 1``,
        ``post = Rz(theta) Tz(d) Tx(a) Rx(alpha)``; modified: ``pre = Rx(alpha) Tx(a) Rz(theta)
        Tz(d)``, ``post = 1``; axis ``z`` in both.
    extras : bool
        Allow joint extras (``Ia, fv, fc, off``) on some joints.
    prismatic : bool
        Allow prismatic joints (otherwise all revolute).
    symbols : bool
        Sometimes replace the nonzero ``a`` and ``d`` by kinematic symbols (``a_i``, ``d_i``)
        with their values in ``kinematic_symbols``.

    Returns
    -------
    RobotDescription
        ``a, d`` in [-1, 1] m; ``alpha, theta`` exact in {0, +-pi/2, pi} or random floats
        (rad); masses 0.1-5 kg; gravity components in [-8.6, 8.6] m/s^2; 1-3 actuators per
        joint.
    """
    n = draw(st.integers(min_joints, max_joints))
    convention = draw(st.sampled_from(tuple(conventions)))
    use_symbols = symbols and draw(st.booleans())
    kin_syms = []
    joints = []
    for i in range(n):
        jtype = draw(st.sampled_from(("revolute", "prismatic"))) if prismatic else "revolute"
        a, d = draw(_length()), draw(_length())
        alpha, theta = draw(_angle()), draw(_angle())
        if use_symbols:
            if a != 0.0:
                s = sp.Symbol(f"a_{i + 1}", real=True)
                kin_syms.append((s, a))
                a = s
            if d != 0.0:
                s = sp.Symbol(f"d_{i + 1}", real=True)
                kin_syms.append((s, d))
                d = s
        if convention == "standard":
            pre, post = sp.eye(4), rot_z(theta) * trans(z=d) * trans(x=a) * rot_x(alpha)
        else:
            pre, post = rot_x(alpha) * trans(x=a) * rot_z(theta) * trans(z=d), sp.eye(4)
        joints.append(Joint(
            name=f"q{i + 1}", type=jtype, pre=pre, axis=(0.0, 0.0, 1.0), post=post,
            inertial=tuple(float(x) for x in draw(inertial_params())),
            extras=draw(_extras()) if extras and draw(st.booleans()) else {},
            actuators=draw(st.integers(1, 3))))
    gravity = tuple(draw(_uniform(-15.0, 15.0).map(_snap_length)) / np.sqrt(3.0)
                    for _ in range(3))
    base = draw(_rigid_transform()) if draw(st.booleans()) else sp.eye(4)
    tool = draw(_rigid_transform()) if draw(st.booleans()) else sp.eye(4)
    return RobotDescription(name=f"random{n}", joints=tuple(joints), gravity=gravity,
                            base=base, tool=tool, kinematic_symbols=tuple(kin_syms),
                            convention=convention)


def random_state(rng: np.random.Generator, n: int, scale: float = 1.0):
    """A random joint state.

    Parameters
    ----------
    rng : numpy.random.Generator
    n : int
        Number of joints.
    scale : float
        Multiplies the ranges of ``qd`` and ``qdd``.

    Returns
    -------
    q : (n,) ndarray
        Uniform in [-pi, pi] (rad, or m for prismatic joints).
    qd : (n,) ndarray
        Uniform in [-2, 2] * scale.
    qdd : (n,) ndarray
        Uniform in [-3, 3] * scale.
    """
    q = rng.uniform(-np.pi, np.pi, n)
    qd = rng.uniform(-2.0, 2.0, n) * scale
    qdd = rng.uniform(-3.0, 3.0, n) * scale
    return q, qd, qdd


def random_inertial(rng: np.random.Generator) -> np.ndarray:
    """10 standard parameters of a physically consistent random link (same ranges as
    :func:`inertial_params`)."""
    return _inertial_from(rng.uniform(0.1, 5.0), rng.uniform(-0.5, 0.5, 3),
                          rng.uniform(1e-3, 0.2, 3), rng.uniform(-np.pi, np.pi, 3))


def random_theta(rng: np.random.Generator, desc, physical: bool = True) -> np.ndarray:
    """A random parameter vector of the model's length (model order).

    Parameters
    ----------
    rng : numpy.random.Generator
    desc : RobotDescription
    physical : bool
        ``True``: consistent link inertias and nonnegative ``Ia, fv, fc`` (any sign for
        ``off``). ``False``: every entry standard normal (not a physical body in general).

    Returns
    -------
    (p,) ndarray
        ``p = len(desc.standard_params())``.
    """
    p = len(desc.standard_params())
    if not physical:
        return rng.standard_normal(p)
    vals = [x for _ in desc.joints for x in random_inertial(rng)]
    for j in desc.joints:
        vals.extend(rng.uniform(*_EXTRA_RANGES[k]) for k in EXTRA_PARAM_KINDS if k in j.extras)
    return np.array(vals, dtype=float)
