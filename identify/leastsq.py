"""Ordinary and weighted least squares on the base parameters, with standard deviations.

``W θ_b = τ`` with ``W`` the stacked base regressor (rows sample-major). OLS:
``θ̂ = argmin ‖W θ − τ‖²``, ``σ² = ‖ρ‖² / (N n − r)``, covariance ``σ² (WᵀW)⁻¹``. WLS (Gautier
and Poignet): each joint's rows divided by ``σ_i``, that joint's OLS residual standard
deviation ``σ_i² = ‖ρ_i‖² / (N − r)``, then OLS again; its covariance is
``s² (W_wᵀ W_w)⁻¹`` with ``s²`` the weighted residual variance (near 1). The relative standard
deviation of an estimate is ``100 σ_k / |θ_k|`` (%).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import IdentifyError

__all__ = ["LeastSquares", "ols", "wls"]


@dataclass
class LeastSquares:
    """One least-squares estimate.

    Attributes
    ----------
    theta : (r,) ndarray
        Estimates.
    std : (r,) ndarray
        Their standard deviations.
    rel_std : (r,) ndarray
        ``100 std / |theta|`` (%; ``inf`` for a zero estimate).
    cov : (r, r) ndarray
    residual_rms : (n,) ndarray
        Per joint RMS of ``τ − W θ`` (N m | N).
    sigma_joint : (n,) ndarray
        Per joint residual standard deviation ``σ_i`` (the WLS weights are ``1 / σ_i``).
    information : (r, r) ndarray
        ``cov⁻¹``.
    joint_weights : (n,) ndarray
        The row weight of each joint's rows (ones for OLS, ``1 / σ_i`` for WLS).
    """

    theta: np.ndarray
    std: np.ndarray
    rel_std: np.ndarray
    cov: np.ndarray
    residual_rms: np.ndarray
    sigma_joint: np.ndarray
    information: np.ndarray
    joint_weights: np.ndarray


def _solve(W, y, source):
    theta, _, rank, _ = np.linalg.lstsq(W, y, rcond=None)
    if rank < W.shape[1]:
        raise IdentifyError(source, "", f"the data do not excite every base parameter "
                            f"(regressor rank {rank} of {W.shape[1]}); record a richer "
                            "trajectory, e.g. from `python -m identify design`")
    return theta


def _result(W, tau, theta, scale, n):
    """:class:`LeastSquares` of ``theta`` with ``W`` and ``tau`` already divided by the row
    weights ``scale`` (N n,)."""
    rows, r = W.shape
    res = tau - W @ theta
    s2 = float(res @ res) / max(rows - r, 1)
    info = (W.T @ W) / max(s2, np.finfo(float).tiny)
    cov = np.linalg.inv(W.T @ W) * s2
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    with np.errstate(divide="ignore"):
        rel = np.where(theta != 0, 100.0 * std / np.abs(theta), np.inf)
    raw = (res * scale).reshape(-1, n)
    N = raw.shape[0]
    rms = np.sqrt(np.mean(raw ** 2, axis=0))
    sigma = np.sqrt(np.sum(raw ** 2, axis=0) / max(N - r, 1))
    return LeastSquares(theta, std, rel, cov, rms, sigma, info, 1.0 / scale[:n])


def ols(W, tau, n: int, source: str = "<data>") -> LeastSquares:
    """Ordinary least squares.

    Parameters
    ----------
    W : (N n, r) ndarray
        Stacked regressor, rows sample-major.
    tau : (N n,) ndarray
        Stacked torques (N m | N).
    n : int
        Joints.
    source : str
        The data file, for errors.
    """
    theta = _solve(W, tau, source)
    return _result(W, tau, theta, np.ones(tau.size), n)


def wls(W, tau, n: int, source: str = "<data>", first: LeastSquares = None) -> LeastSquares:
    """Weighted least squares, each joint's rows weighted by ``1 / σ_i`` from the OLS
    residuals (``first``, computed when not given). A joint whose residual vanishes (noise-
    free data) gets the floor ``1e-9`` times its torque RMS, so weights stay finite."""
    first = ols(W, tau, n, source) if first is None else first
    t_rms = np.sqrt(np.mean(tau.reshape(-1, n) ** 2, axis=0))
    sigma = np.maximum(first.sigma_joint, 1e-9 * np.maximum(t_rms, 1e-300))
    scale = np.tile(sigma, tau.size // n)
    Ww, tw = W / scale[:, None], tau / scale
    theta = _solve(Ww, tw, source)
    return _result(Ww, tw, theta, scale, n)
