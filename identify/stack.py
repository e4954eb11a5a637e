"""The stacked base regressor and its condition number, shared by design and fit."""

from __future__ import annotations

import numpy as np

__all__ = ["stacked_base_regressor", "condition_number", "friction_columns",
           "friction_names"]


def stacked_base_regressor(pkg, q, qd, qdd) -> np.ndarray:
    """``W`` (N n, r): the package's base regressor ``Y_b(q, q̇, q̇, q̈)`` stacked over N
    samples, rows sample-major (sample k's n joints, then sample k + 1's).

    Parameters
    ----------
    pkg : module
        A generated package.
    q, qd, qdd : (N, n) array_like
        rad, rad/s, rad/s^2 (m, m/s, m/s^2 for prismatic joints).
    """
    Y = np.asarray(pkg.base_regressor(q, qd, qd, qdd), dtype=float)
    return Y.reshape(-1, Y.shape[-1])


def friction_names(pkg) -> list:
    """Names ``fv_i``, ``fc_i`` of the viscous and Coulomb friction columns ``--friction``
    adds: each joint's, except those its description already has (``PARAM_NAMES``)."""
    have = set(pkg.PARAM_NAMES)
    return [f"{k}_{i + 1}" for i in range(int(pkg.N_JOINTS)) for k in ("fv", "fc")
            if f"{k}_{i + 1}" not in have]


def friction_columns(qd, names) -> np.ndarray:
    """(N n, len(names)) friction columns, ``q̇_i`` for ``fv_i`` and ``sign(q̇_i)`` for
    ``fc_i``, in the row order of :func:`stacked_base_regressor`."""
    qd = np.asarray(qd, dtype=float)
    N, n = qd.shape
    C = np.zeros((N, n, len(names)))
    for k, name in enumerate(names):
        kind, joint = name.rsplit("_", 1)
        i = int(joint) - 1
        C[:, i, k] = qd[:, i] if kind == "fv" else np.sign(qd[:, i])
    return C.reshape(N * n, len(names))


def condition_number(W) -> float:
    """Condition number of ``W`` with its columns scaled to unit norm (``inf`` if a column is
    zero or the scaled matrix is rank deficient)."""
    W = np.asarray(W, dtype=float)
    norms = np.linalg.norm(W, axis=0)
    if np.any(norms == 0):
        return float("inf")
    s = np.linalg.svd(W / norms, compute_uv=False)
    return float(s[0] / s[-1]) if s[-1] > 0 else float("inf")
