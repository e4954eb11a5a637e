# generated from runtime/identified.py, do not edit
"""An identification result (``identified.json`` of ``python -m identify fit``) as a
controller's start: initial estimate and projection box. numpy and the standard library only.

The box of each estimate holds both the identified value and its per-actuator share, widened
by ``k`` standard deviations: ``[min(θ, 0) − k σ, max(θ, 0) + k σ]``, the shape of the
model rule's boxes (runtime/concurrent_gains.py, ``default_bounds``) with the identified
uncertainty in place of the physical margin. For base parameters ``θ = BASE_MAP θ_std`` (the
physically consistent fit) and ``σ`` the WLS standard deviations; for standard parameters
``σ`` is mapped back through the pseudo-inverse of ``BASE_MAP`` (correlations ignored), which
says nothing about the directions the data cannot see: those keep the caller's (the model
rule's) box, and the result is the union of both boxes.

A cooperating system's parameter vector holds its arms' parameters (``arm1_m_1``, ...) and the
object's (``obj_m``, ...): :func:`system_start` fills each arm's from its own identification by
name (``arm<k>_`` + the identified robot's ``param_names``) and keeps the description's values
elsewhere (the object, and arms given no identification).
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping

import numpy as np

__all__ = ["read_identified", "identified_start", "union_box", "is_per_arm", "system_start",
           "SIGMAS"]

#: Standard deviations each box extends beyond the identified values.
SIGMAS = 4.0


def read_identified(path) -> dict:
    """The record of an ``identified.json`` (``theta``, ``theta_base``, ``theta_base_std``)."""
    with open(os.fspath(path), encoding="utf-8") as fh:
        rec = json.load(fh)
    for key in ("theta", "theta_base", "theta_base_std"):
        if key not in rec:
            raise ValueError(f"{path}: no {key!r} (not an identified.json of "
                             "`python -m identify fit`?)")
    return rec


def identified_start(rec: dict, base_map, use_base: bool, k: float = SIGMAS):
    """``(theta0, (lo, hi))`` from an identification record (module docstring).

    Parameters
    ----------
    rec : dict
        :func:`read_identified`'s record.
    base_map : (r, p) array_like
        The package's ``BASE_MAP``.
    use_base : bool
        Base parameters (``(r,)``) instead of standard ones (``(p,)``).
    k : float
        Standard deviations of margin.
    """
    K = np.asarray(base_map, dtype=float)
    r, p = K.shape
    theta = np.asarray(rec["theta"], dtype=float)
    if theta.shape != (p,):
        raise ValueError(f"identified theta has {theta.size} entries, the package {p}")
    std_b = np.asarray(rec["theta_base_std"], dtype=float)[:r]   # friction columns dropped
    if use_base:
        th, std = K @ theta, std_b
    else:
        Kp = np.linalg.pinv(K)
        th, std = theta, np.sqrt((Kp ** 2) @ std_b ** 2)
    lo = np.minimum(th, 0.0) - k * std
    hi = np.maximum(th, 0.0) + k * std
    return th, (lo, hi)


def union_box(a, b):
    """The smallest box holding boxes ``a`` and ``b`` (``(lo, hi)`` pairs; ``None`` is
    ignored)."""
    if a is None or b is None:
        return b if a is None else a
    return (np.minimum(np.asarray(a[0], dtype=float), np.asarray(b[0], dtype=float)),
            np.maximum(np.asarray(a[1], dtype=float), np.asarray(b[1], dtype=float)))


def is_per_arm(theta0) -> bool:
    """Whether a cooperating system's ``theta0`` is given per arm (a mapping, or a list of
    ``identified.json`` paths, records or ``None``) rather than as one parameter vector."""
    if isinstance(theta0, Mapping):
        return True
    return isinstance(theta0, (list, tuple)) and any(
        x is None or isinstance(x, (str, os.PathLike, Mapping)) for x in theta0)


def _arm_prefixes(param_names) -> list:
    """``["arm1_", "arm2_", ...]``: the arm prefixes of a system's parameter names."""
    heads = dict.fromkeys(s.split("_", 1)[0] for s in param_names)
    return [f"{h}_" for h in heads if h.startswith("arm") and h[3:].isdigit()]


def _per_arm(theta0, prefixes) -> dict:
    """``{prefix: path, record or None}`` from a mapping (keys ``"arm1"`` or 1-based ints) or
    a list (one entry per arm)."""
    if not isinstance(theta0, Mapping):
        if len(theta0) != len(prefixes):
            raise ValueError(f"theta0: {len(theta0)} identifications for {len(prefixes)} "
                             "arms (one per arm, None to keep an arm's description)")
        return dict(zip(prefixes, theta0))
    out = dict.fromkeys(prefixes)
    for key, val in theta0.items():
        pre = f"arm{key}_" if isinstance(key, int) else f"{key}_"
        if pre not in out:
            raise ValueError(f"theta0: no arm {key!r} in the system (its arms: "
                             f"{', '.join(p[:-1] for p in prefixes)})")
        out[pre] = val
    return out


def system_start(theta0, param_names, theta_nominal) -> np.ndarray:
    """A cooperating system's standard parameters from per-arm identifications.

    Parameters
    ----------
    theta0 : mapping or sequence
        Per arm an ``identified.json`` path, its record (:func:`read_identified`) or ``None``
        (the description's values): a mapping with keys ``"arm1"``, ``"arm2"``, ... (or 1, 2,
        ...) or a list with one entry per arm.
    param_names : sequence of str
        The system package's ``PARAM_NAMES`` (``arm<k>_<name>``, ``obj_<name>``).
    theta_nominal : (p_std,) array_like
        The system package's ``THETA`` (kept for the object and arms without one).

    Returns
    -------
    (p_std,) ndarray

    Raises
    ------
    ValueError
        An arm the system does not have, a count other than the arms', or an identification
        whose parameter names are not those of the arm's (named, with the file).
    """
    names = list(param_names)
    index = {s: k for k, s in enumerate(names)}
    theta = np.array(theta_nominal, dtype=float)
    for pre, ident in _per_arm(theta0, _arm_prefixes(names)).items():
        if ident is None:
            continue
        rec = ident if isinstance(ident, Mapping) else read_identified(ident)
        where = rec.get("_source", ident if not isinstance(ident, Mapping) else "<record>")
        got = [pre + s for s in rec.get("param_names", [])]
        want = [s for s in names if s.startswith(pre)]
        if sorted(got) != sorted(want):
            extra = sorted(set(got) - set(want))
            missing = sorted(set(want) - set(got))
            raise ValueError(f"{where}: the identified parameters do not match arm "
                             f"{pre[:-1]}'s (identified for {rec.get('robot', '?')!r}); "
                             f"not in the system: {extra[:5] or 'none'}, not identified: "
                             f"{missing[:5] or 'none'}")
        values = np.asarray(rec["theta"], dtype=float)
        if values.size != len(got):
            raise ValueError(f"{where}: {values.size} values of theta for {len(got)} names")
        theta[[index[s] for s in got]] = values
    return theta
