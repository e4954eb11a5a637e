"""Pieces shared by the description loaders: exact numbers, safe expressions, physical checks.

Every ``check_*`` function raises :class:`~derive.description.DescriptionError` naming the source
file, the dotted field path and the offending value; nothing else escapes for bad input.

Exactness rules (docs/conventions.md relies on structural zeros staying zero):

- integers, and floats with an integral value, become exact ``sympy.Integer``;
- other floats become ``sympy.Float``;
- an angle within :data:`ANGLE_SNAP_TOL` of a multiple of pi/2 becomes that exact multiple, so
  ``cos(pi/2)`` is exactly 0 in every transform built from it.
"""

from __future__ import annotations

import ast
import math
from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from derive.description import (DescriptionError, rot_x, rot_z, standard_params_from_com,
                                trans)
from derive.angles import SNAP_TOL, snap_angle
from derive.names import IDENTIFIER, identifier_problem, sanitize

__all__ = [
    "ANGLE_SNAP_TOL",
    "INERTIA_REL_TOL",
    "C_IDENTIFIER",
    "exact_number",
    "snap_angle",
    "parse_expression",
    "rot_y",
    "rotation_from_rpy",
    "transform_from_xyz_rpy",
    "check_identifier",
    "check_inertial",
    "show",
]

#: An angle this close (rad) to a multiple of pi/2 is replaced by the exact multiple.
ANGLE_SNAP_TOL = SNAP_TOL
#: Relative tolerance of the positive-semidefinite and triangle-inequality checks.
INERTIA_REL_TOL = 1e-12
#: Regular expression of a usable name (the rule of :mod:`derive.names`).
C_IDENTIFIER = IDENTIFIER


def show(value) -> str:
    """Short printable form of an offending value for error messages."""
    text = repr(value) if isinstance(value, str) else str(value)
    return text if len(text) <= 60 else text[:57] + "..."


# ---------------------------------------------------------------------------------------------
# Exact numbers
# ---------------------------------------------------------------------------------------------

def exact_number(value) -> sp.Expr:
    """A sympy number for a finite int/float: integral values exact, others ``sympy.Float``."""
    if isinstance(value, sp.Basic):
        return value
    if isinstance(value, (int, np.integer)):
        return sp.Integer(int(value))
    v = float(value)
    if v.is_integer():
        return sp.Integer(int(v))
    return sp.Float(v)


_BINARY = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
           ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b,
           ast.Pow: lambda a, b: a ** b}
_FUNCTIONS = {"sqrt": sp.sqrt}


def _build(node, symbols: Mapping[str, sp.Symbol], fail) -> sp.Expr:
    """The sympy value of an :mod:`ast` node of :func:`parse_expression`; ``fail(why)`` raises."""
    if isinstance(node, ast.Expression):
        return _build(node.body, symbols, fail)
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        if isinstance(node.value, float) and not math.isfinite(node.value):
            fail(f"non-finite number {node.value}")
        return exact_number(node.value)
    if isinstance(node, ast.Name):
        if node.id == "pi":
            return sp.pi
        if node.id in symbols:
            return symbols[node.id]
        declared = ", ".join(symbols) or "none"
        fail(f"name {node.id!r} is not declared in 'symbols' (declared: {declared})")
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        left, right = _build(node.left, symbols, fail), _build(node.right, symbols, fail)
        if isinstance(node.op, ast.Pow) and not (right.is_number and abs(right) <= 64):
            fail(f"exponent {right} is not a number of magnitude <= 64")
        return _BINARY[type(node.op)](left, right)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        operand = _build(node.operand, symbols, fail)
        return -operand if isinstance(node.op, ast.USub) else operand
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
            and node.func.id in _FUNCTIONS and len(node.args) == 1 and not node.keywords):
        return _FUNCTIONS[node.func.id](_build(node.args[0], symbols, fail))
    fail(f"unsupported construct {ast.unparse(node)!r}")


def parse_expression(text: str, symbols: Mapping[str, sp.Symbol], source: str,
                     field: str) -> sp.Expr:
    """Parse an arithmetic expression over ``pi``, ``sqrt`` and the declared ``symbols``.

    The string is parsed with :mod:`ast` (never evaluated): only numbers, ``+ - * / **``,
    parentheses, ``pi``, ``sqrt(...)`` and names from ``symbols`` are accepted.

    Parameters
    ----------
    text : str
        The expression, e.g. ``"-pi/2"`` or ``"l1/2"``.
    symbols : mapping of str to sympy.Symbol
        Declared kinematic symbols.
    source, field : str
        Where the expression came from, for error messages.

    Returns
    -------
    sympy.Expr
        Exact where the text is exact (``"1/2"`` gives ``Rational(1, 2)``).
    """
    def fail(why: str):
        raise DescriptionError(source, field, f"{why} in expression {show(text)}")

    if len(text) > 1000:
        fail("more than 1000 characters")
    try:
        expr = _build(ast.parse(text.strip(), mode="eval"), symbols, fail)
    except DescriptionError:
        raise
    except (SyntaxError, ValueError, OverflowError):  # ValueError: too long integer literals
        fail("syntax error")
    except ZeroDivisionError:
        fail("division by zero")
    except RecursionError:
        fail("nesting too deep")
    if expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        fail("value is not a finite real number")
    if not expr.free_symbols:
        try:
            finite = bool(expr.is_real) and math.isfinite(float(expr))
        except (OverflowError, TypeError):
            finite = False
        if not finite:
            fail("value is not a finite real number")
    return expr


# ---------------------------------------------------------------------------------------------
# Rotations and transforms (sympy, exact where the angles snap)
# ---------------------------------------------------------------------------------------------

def rot_y(angle) -> sp.Matrix:
    """Homogeneous rotation about y by ``angle`` (rad), 4x4 sympy matrix."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


def rotation_from_rpy(rpy: Sequence, snap=snap_angle) -> sp.Matrix:
    """URDF roll-pitch-yaw ``Rz(yaw) Ry(pitch) Rx(roll)`` as a 4x4 sympy matrix.

    Same convention as :func:`derive.description.rpy_matrix`; each angle goes through ``snap``
    first (default :func:`derive.angles.snap_angle`, or an :class:`derive.angles.AngleSnapper`),
    so multiples of pi/2 give exact 0 and +-1 entries.
    """
    r, p, y = (snap(exact_number(a)) for a in rpy)
    return rot_z(y) * rot_y(p) * rot_x(r)


def transform_from_xyz_rpy(xyz: Sequence, rpy: Sequence, snap=snap_angle) -> sp.Matrix:
    """Homogeneous transform ``Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)`` (m, rad), 4x4 sympy."""
    x, y, z = (exact_number(v) for v in xyz)
    return trans(x, y, z) * rotation_from_rpy(rpy, snap)


# ---------------------------------------------------------------------------------------------
# Names
# ---------------------------------------------------------------------------------------------

def check_identifier(name, source: str, field: str) -> str:
    """``name`` if it obeys the identifier rule of :mod:`derive.names`, else DescriptionError."""
    problem = identifier_problem(name)
    if problem is not None:
        hint = (f"; {sanitize(name)!r} would do, or give --name NAME on the command line"
                if isinstance(name, str) else "")
        raise DescriptionError(source, field, f"{show(name)} is not usable as a name: "
                                              f"{problem}{hint}")
    return name


# ---------------------------------------------------------------------------------------------
# Inertial parameters
# ---------------------------------------------------------------------------------------------

def check_inertial(mass: float, com: Sequence[float], inertia_com, source: str, field: str,
                   physical: bool = True, scale: float = 0.0,
                   parts: Sequence[str] = ("mass", "com", "inertia")) -> np.ndarray:
    """Check that mass, COM and inertia about the COM describe a rigid body.

    Parameters
    ----------
    mass : float
        Link mass (kg), must be ``>= 0``.
    com : (3,) array_like
        Centre of mass (m); must be zero when ``mass == 0`` (no first moment).
    inertia_com : (3, 3) array_like
        Symmetric inertia about the COM (kg m^2); must be positive semidefinite.
    source, field : str
        Where the values came from.
    physical : bool
        Also require the principal moments to satisfy the triangle inequality
        ``I1 + I2 >= I3`` (every real body does; some published data sets do not).
    scale : float
        Magnitude the relative tolerance refers to (default: the trace of ``inertia_com``).
    parts : 3 str
        Field names of mass, COM and inertia below ``field``, used in the error's field path.

    Returns
    -------
    (10,) ndarray
        The standard parameters (:func:`derive.description.standard_params_from_com`).

    Raises
    ------
    DescriptionError
        Naming the first violated condition and the offending values.
    """
    f_mass, f_com, f_inertia = (f"{field}.{p}" if field else p for p in parts)
    c = np.asarray(com, dtype=float).reshape(3)
    Ic = np.asarray(inertia_com, dtype=float).reshape(3, 3)
    values = [float(mass), *c.tolist(), *Ic.ravel().tolist()]
    if not all(math.isfinite(v) for v in values):
        raise DescriptionError(source, field, f"inertial values must be finite, got {values}")
    if mass < 0:
        raise DescriptionError(source, f_mass, f"mass must be >= 0, got {mass}")
    if mass == 0 and np.any(c != 0):
        raise DescriptionError(source, f_com, "a massless link must have its COM at the "
                               f"origin, got {c.tolist()}")
    with np.errstate(over="ignore", invalid="ignore"):
        theta = standard_params_from_com(mass, c, Ic)
    if not np.all(np.isfinite(theta)):
        raise DescriptionError(source, field, f"inertial values overflow: mass {mass}, "
                                              f"COM {c.tolist()}")
    moments = np.linalg.eigvalsh(Ic)
    tol = INERTIA_REL_TOL * max(scale, float(np.trace(Ic)), 1e-300)
    shown = [float(f"{v:.6g}") for v in moments]
    if moments[0] < -tol:
        raise DescriptionError(source, f_inertia, "inertia about the COM must be positive "
                               f"semidefinite, got principal moments {shown}")
    if physical and moments[0] + moments[1] < moments[2] - tol:
        raise DescriptionError(source, f_inertia, f"principal moments {shown} violate the "
                               f"triangle inequality {shown[0]} + {shown[1]} >= {shown[2]}")
    return theta
