"""Periodic finite Fourier series trajectories (Swevers et al.), per joint.

``q_i(t) = q_i0 + Σ_l (a_il / (ω l)) sin(ω l t) − (b_il / (ω l)) cos(ω l t)``, ``l = 1..L``,
``ω = 2π f`` the base frequency (rad/s). The coefficient vector of an ``n``-joint trajectory
is ``x = [q0 (n), a (n, L) row-major, b (n, L) row-major]``; ``q``, ``q̇`` and ``q̈`` are linear
in ``x``, so position, velocity and acceleration limits at given times are linear
constraints. The trajectory is at rest at ``t = 0`` (and so at every whole period) when
``Σ_l a_il = 0`` and ``Σ_l l b_il = 0``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["FourierTrajectory", "basis", "random_trajectory", "rest_matrix"]


def basis(t, omega: float, harmonics: int):
    """Sample matrices of the series at times ``t``.

    Parameters
    ----------
    t : (N,) array_like
        Times (s).
    omega : float
        Base angular frequency (rad/s).
    harmonics : int
        ``L``.

    Returns
    -------
    (P, V, A) : tuple of three (N, 2L) ndarray
        Position, velocity and acceleration of unit coefficients ``[a_1..a_L, b_1..b_L]`` of
        one joint: ``q = q0 + P [a; b]``, ``q̇ = V [a; b]``, ``q̈ = A [a; b]``.
    """
    t = np.asarray(t, dtype=float).reshape(-1, 1)
    wl = omega * np.arange(1, harmonics + 1)[None, :]
    s, c = np.sin(wl * t), np.cos(wl * t)
    P = np.hstack([s / wl, -c / wl])
    V = np.hstack([c, s])
    A = np.hstack([-s * wl, c * wl])
    return P, V, A


def rest_matrix(n: int, harmonics: int) -> np.ndarray:
    """(2n, n(2L+1)) matrix ``R`` with ``R x = 0`` iff every joint is at rest at ``t = 0``
    (``q̇ = q̈ = 0``)."""
    L = harmonics
    R = np.zeros((2 * n, n * (2 * L + 1)))
    for i in range(n):
        R[i, n + i * L:n + (i + 1) * L] = 1.0
        R[n + i, n + n * L + i * L:n + n * L + (i + 1) * L] = np.arange(1, L + 1)
    return R


@dataclass
class FourierTrajectory:
    """An ``n``-joint finite Fourier series.

    Attributes
    ----------
    q0 : (n,) ndarray
        Offsets (rad | m).
    a, b : (n, L) ndarray
        Sine and cosine coefficients of the velocity (rad/s | m/s).
    frequency : float
        Base frequency ``f`` (Hz); the period is ``1 / f``.
    """

    q0: np.ndarray
    a: np.ndarray
    b: np.ndarray
    frequency: float

    @property
    def omega(self) -> float:
        """Base angular frequency (rad/s)."""
        return 2.0 * np.pi * self.frequency

    @property
    def harmonics(self) -> int:
        return int(self.a.shape[1])

    def vector(self) -> np.ndarray:
        """The coefficient vector ``x`` (module docstring)."""
        return np.concatenate([self.q0, self.a.ravel(), self.b.ravel()])

    @classmethod
    def from_vector(cls, x, n: int, harmonics: int, frequency: float) -> "FourierTrajectory":
        x = np.asarray(x, dtype=float).reshape(-1)
        L = harmonics
        return cls(x[:n].copy(), x[n:n + n * L].reshape(n, L).copy(),
                   x[n + n * L:].reshape(n, L).copy(), float(frequency))

    def evaluate(self, t):
        """``(q, qd, qdd)`` at times ``t`` (s), each of shape (N, n)."""
        P, V, A = basis(t, self.omega, self.harmonics)
        ab = np.hstack([self.a, self.b]).T          # (2L, n)
        return self.q0[None, :] + P @ ab, V @ ab, A @ ab


def random_trajectory(n: int, harmonics: int, frequency: float, limits, rng,
                      share: float = 0.9) -> FourierTrajectory:
    """A random trajectory at rest at ``t = 0``, scaled into ``share`` of the limits.

    Coefficients are standard normal, projected onto the rest conditions; ``q0`` is the
    middle of each joint's range; the whole series is then scaled down until position,
    velocity and acceleration stay within ``share`` of their limits.

    Parameters
    ----------
    n, harmonics : int
    frequency : float
        Base frequency (Hz).
    limits : identify.robot.Limits
    rng : numpy.random.Generator
    share : float
        Fraction of each limit the trajectory may use.

    Returns
    -------
    FourierTrajectory
    """
    L = harmonics
    a, b = rng.standard_normal((n, L)), rng.standard_normal((n, L))
    a -= a.mean(axis=1, keepdims=True)
    ll = np.arange(1, L + 1)
    b -= np.outer(b @ ll / (ll @ ll), ll)
    traj = FourierTrajectory(0.5 * (limits.lower + limits.upper), a, b, frequency)
    t = np.linspace(0.0, 1.0 / frequency, 64 * L, endpoint=False)
    q, qd, qdd = traj.evaluate(t)
    half = 0.5 * (limits.upper - limits.lower)
    ratios = [np.abs(q - traj.q0).max(axis=0) / half, np.abs(qd).max(axis=0) / limits.velocity,
              np.abs(qdd).max(axis=0) / limits.acceleration]
    scale = share / np.max(ratios, axis=0)
    traj.a *= scale[:, None]
    traj.b *= scale[:, None]
    return traj
