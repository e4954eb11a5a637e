"""The Lyapunov function (4.7) of the concurrent-actuation controller and its ideal estimates.

Between failure instants the failure pattern is fixed: on joint ``i`` the failed set ``F_i``
(actuators stuck at constants ``tau_bar_ik``) and the healthy set ``H_i`` (never empty). The
ideal estimates ``theta*_ij``, ``p*_ij`` of the healthy actuators must satisfy the matching
conditions (docs/algorithms.md §4.5)::

    sum_{j in H_i} theta*_ij = theta,        sum_{j in H_i} p*_ij + sum_{k in F_i} tau_bar_ik = 0

(``theta`` is the full true parameter vector: every row ``Y_i`` of the regressor multiplies the
same vector). Any constant choice satisfying them makes ``V_dot = -sum_i sum_{j in H_i}
K_ij r_i^2`` on the interval; the split is therefore a convention. **Choice made here:** share in
proportion to the adaptation gains,

    theta*_ij = Gamma_ij (sum_{k in H_i} Gamma_ik)^-1 theta,
    p*_ij     = -gamma_ij / (sum_{k in H_i} gamma_ik) * sum_{k in F_i} tau_bar_ik,

which is the equal split ``theta / |H_i|`` when the gains are equal (and the healthy estimates,
started equal and driven by the same signal, stay equal). Failed actuators do not enter ``V``;
their rows of the ideal estimates are NaN. ``V`` jumps at failure instants (the pattern and the
ideal values change) and decreases in between.

``V = 1/2 r^T D(q) r + 1/2 sum_i sum_{j in H_i} (theta~_ij^T Gamma_ij^-1 theta~_ij
+ p~_ij^2 / gamma_ij)`` with ``x~ = x_hat - x*``.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .arm.plant import joint_of_actuator

__all__ = ["ideal_estimates", "lyapunov"]


def _gain_inv_quadratic(G: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Row-wise ``x_k^T G_k^-1 x_k`` for diagonal ``(M, p)`` or full ``(M, p, p)`` gains."""
    if G.ndim == 2:
        return np.sum(x * x / G, axis=1)
    return np.einsum("mp,mp->m", x, np.linalg.solve(G, x[..., None])[..., 0])


def ideal_estimates(theta_true, actuators: Sequence[int], failed, stuck, Gamma, gamma):
    """Ideal estimates ``(theta_star (M, p), p_star (M,))`` for one failure pattern.

    Parameters
    ----------
    theta_true : (p,) array_like
        True parameters.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    failed : (M,) array_like of bool
        Failed actuators (joint-major).
    stuck : (M,) array_like
        Stuck torques (read where ``failed``).
    Gamma : (M, p) or (M, p, p) ndarray
        Adaptation gains as returned by :func:`simulate.controllers.gain_matrix`.
    gamma : (M,) array_like
        ``gamma_ij``.

    Returns
    -------
    theta_star : (M, p) ndarray
        NaN rows for failed actuators.
    p_star : (M,) ndarray
        NaN for failed actuators.
    """
    theta = np.asarray(theta_true, dtype=float).reshape(-1)
    failed = np.asarray(failed, dtype=bool)
    stuck = np.asarray(stuck, dtype=float)
    gamma = np.asarray(gamma, dtype=float)
    joint_of = joint_of_actuator(actuators)
    M, p = joint_of.size, theta.size
    th_star = np.full((M, p), np.nan)
    p_star = np.full(M, np.nan)
    for i in range(len(actuators)):
        H = np.flatnonzero((joint_of == i) & ~failed)
        F = np.flatnonzero((joint_of == i) & failed)
        if H.size == 0:
            raise ValueError(f"joint {i + 1} has no healthy actuator left")
        if Gamma.ndim == 2:
            th_star[H] = Gamma[H] / Gamma[H].sum(axis=0) * theta
        else:
            w = np.linalg.solve(Gamma[H].sum(axis=0), theta)
            th_star[H] = Gamma[H] @ w
        p_star[H] = -gamma[H] / gamma[H].sum() * stuck[F].sum()
    return th_star, p_star


def lyapunov(r, D, theta_hat, p_hat, theta_star, p_star, Gamma, gamma) -> float:
    """Value of (4.7) for the healthy actuators (those with finite ideal estimates).

    Parameters
    ----------
    r : (n,) array_like
        Filtered error.
    D : (n, n) array_like
        Inertia matrix at the current ``q``.
    theta_hat : (M, p) array_like
    p_hat : (M,) array_like
    theta_star, p_star : ndarray
        From :func:`ideal_estimates` (NaN marks failed actuators, which are left out).
    Gamma : (M, p) or (M, p, p) ndarray
    gamma : (M,) array_like

    Returns
    -------
    float
    """
    r = np.asarray(r, dtype=float)
    healthy = np.isfinite(np.asarray(p_star, dtype=float))
    th_t = (np.asarray(theta_hat, dtype=float) - np.nan_to_num(theta_star))[healthy]
    p_t = (np.asarray(p_hat, dtype=float) - np.nan_to_num(p_star))[healthy]
    G = np.asarray(Gamma)[healthy]
    g = np.asarray(gamma, dtype=float)[healthy]
    kinetic = 0.5 * r @ np.asarray(D, dtype=float) @ r
    return float(kinetic + 0.5 * _gain_inv_quadratic(G, th_t).sum() + 0.5 * np.sum(p_t ** 2 / g))
