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
"""

from __future__ import annotations

import json
import os

import numpy as np

__all__ = ["read_identified", "identified_start", "union_box", "SIGMAS"]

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
