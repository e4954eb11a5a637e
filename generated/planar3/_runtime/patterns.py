# generated from runtime/patterns.py, do not edit
"""Failure patterns of a cooperating system: enumeration, rank test, projections, conditioning.

An actuator failure pattern is a tuple of failed actuator indices, 0-based and arm-major (arm 1's
joints first), sorted increasingly; ``()`` is the no-failure pattern. With ``h_k`` the healthy
mask of pattern ``k`` (1 for a working actuator, 0 for a failed one), ``E`` the ``(nm, n_c)``
joint-rate map of the closure (``q̇ = E ẋ_c``) and ``Ē_k = diag(h_k) E``:

- the pattern is *admissible* when ``Ē_kᵀ = Eᵀ (I - σ_k)`` keeps full row rank ``n_c`` (the healthy
  actuators can still produce any object wrench);
- its projection is ``P_k = Ē_k (Ē_kᵀ Ē_k)⁻¹``, ``(nm, n_c)``, so that ``Ē_kᵀ P_k = I``;
- its conditioning is ``cond(Ē_kᵀ Ē_k)``, which the controller needs bounded: ``‖P_k‖`` grows like
  ``1 / σ_min(Ē_k)`` and the update laws of the controller (see docs/cooperative.md) are driven
  through ``P_k``, so one badly conditioned pattern makes the whole adaptation stiff.

**Online guard.** :func:`projections` with ``cond_max`` replaces ``(Ē_kᵀ Ē_k)⁻¹`` by
``(Ē_kᵀ Ē_k + μ_k I)⁻¹`` with the smallest ``μ_k ≥ 0`` that brings the condition number of the
damped Gram matrix down to ``cond_max``; ``μ_k = 0`` (exact projection) while the pattern is within
the bound. The damped ``P_k`` is continuous in the state (no switching), bounded, and used alike in
the command and the update laws, so for every pattern that is *not* the active one the Lyapunov
argument is untouched. If the active pattern is the guarded one, ``Ē_kᵀ P_k = I - μ_k (Ē_kᵀĒ_k +
μ_k I)⁻¹`` is no longer the identity: the matching condition holds only up to that residual,
which acts as a bounded disturbance, and ``V̇ ≤ 0`` is lost for as long as the guard acts (tracking
then degrades gracefully instead of the estimates diverging).

Everything here is plain numpy, batched over patterns: ``masks`` is ``(N, nm)``. Part of
``runtime/`` (every generated system package carries it in its ``_runtime``), used alike by the
generated ``CooperativeController`` and the numpy oracle of ``reference/``.
"""

from __future__ import annotations

from itertools import combinations
from typing import Callable, Optional, Sequence

import numpy as np

__all__ = ["PatternError", "enumerate_patterns", "pattern_masks", "count_patterns",
           "rank_ok", "check_pattern", "gram", "gram_condition", "projections",
           "conditioning_along", "select_patterns", "sample_E", "RANK_TOL"]

#: Relative singular-value threshold of the rank test (``σ_min(Ē_k) / σ_max(E)``).
RANK_TOL = 1e-9


class PatternError(ValueError):
    """A failure pattern that is malformed or leaves the object without full actuation."""


def count_patterns(n_act: int, max_failures: int) -> int:
    """``sum_{k=0}^{max_failures} C(n_act, k)``: the number of patterns before any rank test."""
    from math import comb
    return sum(comb(n_act, k) for k in range(int(max_failures) + 1))


def enumerate_patterns(n_act: int, max_failures: int) -> list:
    """Every pattern with at most ``max_failures`` failed actuators.

    Parameters
    ----------
    n_act : int
        Number of actuators ``nm`` (one per joint, arm-major).
    max_failures : int
        ``0 <= max_failures <= n_act``.

    Returns
    -------
    list of tuple of int
        The empty pattern first, then by number of failures, each size in lexicographic order.
    """
    n_act, max_failures = int(n_act), int(max_failures)
    if not 0 <= max_failures <= n_act:
        raise PatternError(f"max_failures = {max_failures} must lie in 0..{n_act}")
    return [c for k in range(max_failures + 1) for c in combinations(range(n_act), k)]


def _normalise(pattern, n_act: int) -> tuple:
    try:
        idx = tuple(sorted(int(i) for i in pattern))
    except (TypeError, ValueError):
        raise PatternError(f"failure pattern {pattern!r} is not a sequence of actuator indices")
    if len(set(idx)) != len(idx) or any(not 0 <= i < n_act for i in idx):
        raise PatternError(f"failure pattern {tuple(pattern)} must hold distinct actuator "
                           f"indices 0..{n_act - 1} (0-based, arm-major)")
    return idx


def pattern_masks(patterns: Sequence, n_act: int) -> np.ndarray:
    """Healthy masks ``(N, nm)``: 1.0 for a working actuator, 0.0 for a failed one."""
    h = np.ones((len(patterns), n_act))
    for k, pat in enumerate(patterns):
        h[k, list(_normalise(pat, n_act))] = 0.0
    return h


def gram(E: np.ndarray, masks: np.ndarray) -> np.ndarray:
    """``Ē_kᵀ Ē_k = Eᵀ diag(h_k) E`` for every pattern, ``(N, n_c, n_c)``."""
    E = np.asarray(E, dtype=float)
    return np.einsum("kj,jc,jd->kcd", masks, E, E)


def _eig(Gm: np.ndarray) -> np.ndarray:
    return np.linalg.eigvalsh(Gm)   # ascending, (N, n_c)


def gram_condition(E: np.ndarray, masks: np.ndarray) -> np.ndarray:
    """``cond(Ē_kᵀ Ē_k)`` per pattern, ``(N,)``; ``inf`` where the rank test fails."""
    lam = _eig(gram(E, masks))
    ok = rank_ok(E, masks)
    return np.where(ok, lam[:, -1] / np.where(ok, lam[:, 0], 1.0), np.inf)


def rank_ok(E: np.ndarray, masks: np.ndarray) -> np.ndarray:
    """Rank test of ``Eᵀ (I - σ_k)`` per pattern, ``(N,)`` bool.

    Full row rank ``n_c`` is decided on the singular values of ``Ē_k`` relative to ``σ_max(E)``
    (threshold :data:`RANK_TOL`).
    """
    E = np.asarray(E, dtype=float)
    smax = np.linalg.norm(E, 2)
    lam = _eig(gram(E, masks))
    return np.sqrt(np.maximum(lam[:, 0], 0.0)) > RANK_TOL * max(smax, 1e-300)


def check_pattern(E: np.ndarray, pattern, where: str = "failure pattern") -> tuple:
    """Normalised pattern, or :class:`PatternError` when it leaves the object under-actuated.

    Parameters
    ----------
    E : (nm, n_c) ndarray
        Joint-rate map at the pose of interest.
    pattern : sequence of int
        Failed actuators, 0-based arm-major.
    where : str
        Names the pattern in the message (e.g. a scenario file and field).
    """
    E = np.asarray(E, dtype=float)
    nm, n_c = E.shape
    pat = _normalise(pattern, nm)
    if nm - len(pat) < n_c:
        raise PatternError(f"{where} {pat} fails {len(pat)} of {nm} actuators; at least "
                           f"n_c = {n_c} must keep working")
    if not rank_ok(E, pattern_masks([pat], nm))[0]:
        raise PatternError(f"{where} {pat}: the remaining actuators cannot move the object in "
                           f"every direction (Eᵀ(I - σ) has rank < {n_c})")
    return pat


def projections(E: np.ndarray, masks: np.ndarray, cond_max: Optional[float] = None):
    """Projections ``P_k`` with the online guard, and the conditioning they were built from.

    Parameters
    ----------
    E : (nm, n_c) ndarray
    masks : (N, nm) ndarray
        Healthy masks.
    cond_max : float, optional
        Bound on ``cond(Ē_kᵀ Ē_k)``; beyond it the Gram matrix is damped (see the module
        docstring). ``None``: exact inverses (every pattern must then have full rank).

    Returns
    -------
    P : (N, nm, n_c) ndarray
    cond : (N,) ndarray
        Undamped ``cond(Ē_kᵀ Ē_k)`` (``inf`` when singular).
    guarded : (N,) ndarray of bool
        Patterns whose Gram matrix was damped.
    """
    E = np.asarray(E, dtype=float)
    Gm = gram(E, masks)
    lam = _eig(Gm)
    lo, hi = np.maximum(lam[:, 0], 0.0), lam[:, -1]
    with np.errstate(divide="ignore", invalid="ignore"):
        cond = np.where(lo > 0, hi / np.where(lo > 0, lo, 1.0), np.inf)
    n_c = E.shape[1]
    if cond_max is None:
        mu = np.zeros(len(masks))
    else:
        c = float(cond_max)
        mu = np.maximum(0.0, (hi - c * lo) / (c - 1.0))
    guarded = mu > 0
    A = Gm + mu[:, None, None] * np.eye(n_c)
    Ebar = masks[:, :, None] * E[None]
    # P_k = Ē_k A_k^-1  <=>  P_kᵀ = A_k^-1 Ē_kᵀ (A_k symmetric)
    P = np.swapaxes(np.linalg.solve(A, np.swapaxes(Ebar, 1, 2)), 1, 2)
    return P, cond, guarded


def conditioning_along(E_samples, masks: np.ndarray) -> np.ndarray:
    """Worst ``cond(Ē_kᵀ Ē_k)`` over samples of ``E``, ``(N,)``.

    Parameters
    ----------
    E_samples : iterable of (nm, n_c) ndarray
        ``E`` at poses along a reference.
    masks : (N, nm) ndarray
    """
    worst = np.zeros(len(masks))
    for E in E_samples:
        worst = np.maximum(worst, gram_condition(E, masks))
    return worst


def select_patterns(E_samples, max_failures: int, cond_max: float,
                    patterns: Optional[Sequence] = None):
    """Admissible, well-conditioned patterns along a reference.

    Parameters
    ----------
    E_samples : sequence of (nm, n_c) ndarray
        ``E`` along the reference (at least one sample).
    max_failures : int
        Bound on the number of failed actuators per pattern.
    cond_max : float
        Patterns whose worst ``cond(Ē_kᵀ Ē_k)`` exceeds it are excluded.
    patterns : sequence of tuple, optional
        Candidate patterns instead of every one up to ``max_failures``; each must pass the rank
        test at the first sample (:class:`PatternError` otherwise) and the empty pattern must be
        among them.

    Returns
    -------
    kept : list of tuple
        The empty pattern first.
    excluded : list of (tuple, float)
        Patterns left out and their worst condition number (``inf`` when they lose rank
        somewhere along the reference), in enumeration order.
    """
    E_samples = [np.asarray(E, dtype=float) for E in E_samples]
    if not E_samples:
        raise ValueError("select_patterns needs at least one sample of E")
    nm, n_c = E_samples[0].shape
    if patterns is None:
        cand = [p for p in enumerate_patterns(nm, min(int(max_failures), nm))
                if len(p) <= nm - n_c]
    else:
        cand = [check_pattern(E_samples[0], p, "given pattern") for p in patterns]
        if () not in cand:
            raise PatternError("the given patterns must include the no-failure pattern ()")
        cand.remove(())
        cand.insert(0, ())
    worst = conditioning_along(E_samples, pattern_masks(cand, nm))
    if not worst[0] <= cond_max:
        raise PatternError(f"even the no-failure pattern reaches cond(EᵀE) = {worst[0]:.3g} > "
                           f"cond_max = {cond_max:g} along the reference (a singular pose?)")
    kept = [p for p, c in zip(cand, worst) if c <= cond_max]
    excluded = [(p, float(c)) for p, c in zip(cand, worst) if not c <= cond_max]
    return kept, excluded


def sample_E(E_fn: Callable, ik: Callable, xc_samples, q0=None) -> list:
    """``E`` at each ``x_c`` sample, the joint positions from ``ik`` warm-started along the way.

    Parameters
    ----------
    E_fn : callable
        ``E(xc, q) -> (nm, n_c)``.
    ik : callable
        ``ik(xc, q0) -> (nm,)``.
    xc_samples : (S, n_c) array_like
    q0 : (nm,) array_like, optional
        Start of the first inverse-kinematics solve.
    """
    out, q = [], q0
    for xc in np.atleast_2d(np.asarray(xc_samples, dtype=float)):
        q = ik(xc, q)
        out.append(np.asarray(E_fn(xc, q), dtype=float))
    return out

