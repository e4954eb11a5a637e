"""Structural model error: plants that differ from their description, not only in scale.

A scenario's ``true_parameters`` may, beyond ``scale`` or ``values``, change the plant in ways a
scaled description cannot (the controller starts from the description, ``initial_estimate``):

``payload`` (single arms)
    a rigid body fixed to a link (default the last), ``{mass: KG, com: [x, y, z], inertia:
    I, link: i}``: ``com`` (m) in that link's frame, ``inertia`` (kg m^2, optional, default a
    point mass) about the payload's own COM, axes of the link frame, as a 3x3 matrix or its
    diagonal ``[Ixx, Iyy, Izz]``. Its 10 standard parameters (:func:`payload_params`) are added
    to the link's.
``links`` (single arms)
    per-link factors, ``{2: {mass: 1.12}}``: link 2's mass scaled by 1.12 with its COM and
    its inertia about the COM kept, so its whole block of 10 standard parameters (``m``,
    ``m c`` and ``I`` about the link origin) scales by the factor.
``object`` (cooperating systems)
    ``{mass_factor: F, com_offset: [dx, dy, dz]}``: the held object's mass scaled by ``F``, its
    COM moved by ``com_offset`` (m, object frame) and its inertia about the COM scaled by
    ``F``; the system's ``obj_*`` parameters are recomputed from them (THETA order).

Parameters are named as :meth:`derive.description.RobotDescription.param_names` (``m_3``,
``mx_3``, ...) and :attr:`derive.system.SystemDescription.param_names` (``obj_m``, ...): the
block of a link or the object is the 10 names from its mass on, in the order of
:func:`derive.description.standard_params_from_com`.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from derive.description import com_from_standard_params, standard_params_from_com

from .errors import ScenarioError

__all__ = ["payload_params", "scale_link", "add_payload", "shift_object", "apply_model_error",
           "ARM_KEYS", "SYSTEM_KEYS"]

#: ``true_parameters`` keys of structural error, per model kind.
ARM_KEYS = ("payload", "links")
SYSTEM_KEYS = ("object",)


def payload_params(mass: float, com, inertia=None) -> np.ndarray:
    """The 10 standard parameters a rigid payload adds to the link it is fixed to.

    Parameters
    ----------
    mass : float
        kg.
    com : (3,) array_like
        Its centre of mass in the link frame (m).
    inertia : (3, 3) or (3,) array_like, optional
        Inertia about its COM, link-frame axes (kg m^2), or the diagonal; default zero (a
        point mass).

    Returns
    -------
    (10,) ndarray
        ``[m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]``, ``I`` about the link
        origin (parallel-axis theorem).
    """
    if inertia is None:
        Ic = np.zeros((3, 3))
    else:
        Ic = np.asarray(inertia, dtype=float)
        Ic = np.diag(Ic) if Ic.shape == (3,) else Ic.reshape(3, 3)
    return standard_params_from_com(float(mass), com, Ic)


def _block(names: Sequence[str], first: str, source: str, field: str) -> slice:
    """The 10 entries of a link or object whose mass is named ``first``."""
    try:
        k = list(names).index(first)
    except ValueError:
        raise ScenarioError(source, field, f"the model has no parameter {first!r}")
    return slice(k, k + 10)


def _number(val, source, field, positive=True) -> float:
    try:
        out = float(val)
    except (TypeError, ValueError):
        raise ScenarioError(source, field, f"{val!r} is not a number")
    if not np.isfinite(out) or (positive and out <= 0):
        raise ScenarioError(source, field, f"{val!r} must be a finite positive number")
    return out


def _vector(val, source, field, sizes=(3,)) -> np.ndarray:
    try:
        arr = np.asarray(val, dtype=float)
    except (TypeError, ValueError):
        raise ScenarioError(source, field, f"{val!r} is not numeric")
    if arr.size not in sizes or not np.all(np.isfinite(arr)):
        raise ScenarioError(source, field, f"{val!r}: expected {' or '.join(map(str, sizes))} "
                                           "finite numbers")
    return arr


def scale_link(theta, names, link: int, factor: float, source="<memory>",
               field="true_parameters.links") -> np.ndarray:
    """``theta`` with link ``link``'s (1-based) 10 standard parameters times ``factor``."""
    out = np.array(theta, dtype=float)
    out[_block(names, f"m_{link}", source, f"{field}.{link}")] *= factor
    return out


def add_payload(theta, names, spec: dict, n: int, source="<memory>",
                field="true_parameters.payload") -> np.ndarray:
    """``theta`` with a payload ``{mass, com, inertia, link}`` (module docstring) added."""
    if not isinstance(spec, dict):
        raise ScenarioError(source, field, f"expected a mapping, got {spec!r}")
    bad = set(spec) - {"mass", "com", "inertia", "link"}
    if bad:
        raise ScenarioError(source, f"{field}.{sorted(bad)[0]}",
                            "unknown payload key (expected mass, com, inertia, link)")
    for key in ("mass", "com"):
        if key not in spec:
            raise ScenarioError(source, f"{field}.{key}", "missing")
    link = spec.get("link", n)
    if not isinstance(link, int) or not 1 <= link <= n:
        raise ScenarioError(source, f"{field}.link", f"{link!r} is not a link 1..{n}")
    mass = _number(spec["mass"], source, f"{field}.mass")
    com = _vector(spec["com"], source, f"{field}.com")
    inertia = spec.get("inertia")
    if inertia is not None:
        inertia = _vector(inertia, source, f"{field}.inertia", (3, 9))
    out = np.array(theta, dtype=float)
    out[_block(names, f"m_{link}", source, field)] += payload_params(mass, com, inertia)
    return out


def shift_object(theta, names, spec: dict, source="<memory>",
                 field="true_parameters.object") -> np.ndarray:
    """``theta`` with the held object changed by ``{mass_factor, com_offset}``."""
    if not isinstance(spec, dict):
        raise ScenarioError(source, field, f"expected a mapping, got {spec!r}")
    bad = set(spec) - {"mass_factor", "com_offset"}
    if bad:
        raise ScenarioError(source, f"{field}.{sorted(bad)[0]}",
                            "unknown object key (expected mass_factor, com_offset)")
    factor = _number(spec.get("mass_factor", 1.0), source, f"{field}.mass_factor")
    offset = _vector(spec.get("com_offset", [0.0, 0.0, 0.0]), source, f"{field}.com_offset")
    out = np.array(theta, dtype=float)
    blk = _block(names, "obj_m", source, field)
    m, c, Ic = com_from_standard_params(out[blk])
    out[blk] = standard_params_from_com(factor * m, c + offset, factor * Ic)
    return out


def apply_model_error(theta, names, tp: dict, keys, n: int = 0,
                      source="<memory>") -> np.ndarray:
    """The plant's parameters: ``theta`` (``(p,)``, the scaled description) changed by the
    structural-error keys of ``true_parameters`` ``tp`` allowed for the kind (``keys``,
    :data:`ARM_KEYS` or :data:`SYSTEM_KEYS`); ``n`` joints of an arm."""
    for key in ("payload", "links", "object"):
        if key in tp and key not in keys:
            raise ScenarioError(source, f"true_parameters.{key}",
                                f"not available for this kind of model (use {list(keys)})")
    theta = np.array(theta, dtype=float)
    links = tp.get("links") or {}
    if not isinstance(links, dict):
        raise ScenarioError(source, "true_parameters.links", f"expected a mapping, got {links!r}")
    for link, spec in links.items():
        f = f"true_parameters.links.{link}"
        if not isinstance(link, int) or not 1 <= link <= n:
            raise ScenarioError(source, f, f"{link!r} is not a link 1..{n}")
        if not isinstance(spec, dict) or set(spec) != {"mass"}:
            raise ScenarioError(source, f, f"expected {{mass: FACTOR}}, got {spec!r}")
        theta = scale_link(theta, names, link, _number(spec["mass"], source, f + ".mass"),
                           source)
    if "payload" in tp:
        theta = add_payload(theta, names, tp["payload"], n, source)
    if "object" in tp:
        theta = shift_object(theta, names, tp["object"], source)
    return theta
