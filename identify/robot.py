"""The generated package of a robot, and the joint limits identification works within.

A robot is named as the simulation names it (``planar3``: the package ``generated/<name>``,
generated there with ``python -m codegen gen <name>`` when missing, as ``make sim`` does) or
given as the directory of a generated package. Only the package's functions are used at run
time (``base_regressor``, ``regressor``, ``BASE_MAP``, ``THETA``, the limits); the symbolic
model is built only to generate a missing package.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import IdentifyError

__all__ = ["load_package", "Limits", "joint_limits", "DEFAULT_POSITION", "DEFAULT_VELOCITY"]

#: Position range (rad | m) of a joint whose description states none: ``±DEFAULT_POSITION``.
DEFAULT_POSITION = np.pi
#: Velocity limit (rad/s | m/s) of a joint whose description states none.
DEFAULT_VELOCITY = 2.0


def load_package(robot):
    """The generated package of ``robot`` (a name, or a package directory).

    Parameters
    ----------
    robot : str or path-like
        A robot name of ``robots/`` (its package ``generated/<name>``, generated when absent)
        or the directory of a generated package.

    Returns
    -------
    module
        The package (:func:`codegen.load`).

    Raises
    ------
    IdentifyError
        Neither a package nor a robot description of that name.
    """
    import codegen
    from simulate.robots import GENERATED_DIR, load_generated

    path = Path(robot)
    if (path / "__init__.py").is_file():
        return codegen.load(path)
    name = str(robot)
    pkg = load_generated(name)
    if pkg is not None:
        return pkg
    try:
        import derive
        from codegen.pipeline import generate
        generate(derive.load(name), GENERATED_DIR / name)
    except Exception as exc:  # noqa: BLE001 - reported as one paragraph
        raise IdentifyError(name, "", f"no generated package {GENERATED_DIR / name} and none "
                                      f"could be generated ({exc})") from exc
    return load_generated(name)


@dataclass(frozen=True)
class Limits:
    """Joint limits used by excitation design and data checks.

    Attributes
    ----------
    lower, upper : (n,) ndarray
        Position limits (rad | m).
    velocity : (n,) ndarray
        Velocity limits (rad/s | m/s).
    acceleration : (n,) ndarray
        Acceleration limits (rad/s^2 | m/s^2), ``inf`` where none.
    defaulted : list of str
        What came from the default rule rather than the description, e.g. ``"q1 position"``.
    """

    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    defaulted: list

    def as_dict(self) -> dict:
        """JSON-ready record (lists; ``null`` for an infinite acceleration limit)."""
        acc = [None if not np.isfinite(a) else float(a) for a in self.acceleration]
        return {"lower": self.lower.tolist(), "upper": self.upper.tolist(),
                "velocity": self.velocity.tolist(), "acceleration": acc,
                "defaulted": list(self.defaulted)}


def _position_limits(pkg) -> np.ndarray:
    """(n, 2) position limits of the package, ``±inf`` where none: ``POSITION_LIMITS``, else
    the package's ``params.json`` (packages generated before it had the constant)."""
    if hasattr(pkg, "POSITION_LIMITS"):
        return np.asarray(pkg.POSITION_LIMITS, dtype=float).reshape(-1, 2)
    meta = json.loads((Path(pkg.__file__).parent / "params.json").read_text(encoding="utf-8"))
    lims = meta.get("limits") or [{}] * pkg.N_JOINTS
    return np.array([[lim.get("lower", -np.inf), lim.get("upper", np.inf)] for lim in lims],
                    dtype=float)


def joint_limits(pkg, acceleration=None) -> Limits:
    """The package's joint limits, with the default rule where the description has none.

    A joint without position limits gets ``±DEFAULT_POSITION`` (π rad, or m for a prismatic
    joint), one without a velocity limit ``DEFAULT_VELOCITY`` (2 rad/s).

    Parameters
    ----------
    pkg : module
        A generated package.
    acceleration : float or (n,) array_like, optional
        Acceleration limits (rad/s^2); default none.

    Returns
    -------
    Limits
    """
    n = int(pkg.N_JOINTS)
    pos = _position_limits(pkg)
    vel = np.asarray(pkg.VELOCITY_LIMITS, dtype=float).copy()
    names, defaulted = list(pkg.JOINT_NAMES), []
    lower, upper = pos[:, 0].copy(), pos[:, 1].copy()
    for i in range(n):
        if not (np.isfinite(lower[i]) and np.isfinite(upper[i])):
            lower[i] = lower[i] if np.isfinite(lower[i]) else -DEFAULT_POSITION
            upper[i] = upper[i] if np.isfinite(upper[i]) else DEFAULT_POSITION
            defaulted.append(f"{names[i]} position")
        if not (np.isfinite(vel[i]) and vel[i] > 0):
            vel[i] = DEFAULT_VELOCITY
            defaulted.append(f"{names[i]} velocity")
    acc = np.full(n, np.inf) if acceleration is None else \
        np.broadcast_to(np.asarray(acceleration, dtype=float), (n,)).copy()
    return Limits(lower, upper, vel, acc, defaulted)
