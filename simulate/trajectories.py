"""Reference joint trajectories with analytic first and second derivatives.

Two kinds, both callables ``traj(t) -> (q_ref, qd_ref, qdd_ref)`` with ``(n,)`` arrays:

- :class:`SumOfSines`: per joint ``q_ref,i(t) = c_i + sum_k a_ik sin(2 pi f_ik t + phi_ik)``.
  Several incommensurate frequencies per joint make the reference persistently exciting for
  the regressor, which helps the estimates settle (tracking convergence does not need it).
- :class:`SplineTrajectory`: samples from a CSV file (columns ``t, q1..qn`` and optionally
  ``qd1..qdn, qdd1..qddn``). Without derivative columns a natural cubic spline through the
  samples gives ``q_ref`` (C2), ``qd_ref`` and ``qdd_ref`` (continuous, piecewise linear).
  Outside the sampled range the end values are held with zero velocity and acceleration.

:func:`make_trajectory` builds either from a scenario's ``trajectory`` mapping.
"""

from __future__ import annotations

import os
from typing import Optional

import numpy as np

from .errors import ScenarioError

__all__ = ["SumOfSines", "SplineTrajectory", "natural_cubic_spline", "make_trajectory"]


class SumOfSines:
    """Sum of sines per joint.

    Parameters
    ----------
    offsets : (n,) array_like
        Constant part ``c_i`` (rad or m).
    amplitudes : (n, K) array_like
        ``a_ik`` (rad or m).
    frequencies : (n, K) array_like
        ``f_ik`` (Hz).
    phases : (n, K) array_like, optional
        ``phi_ik`` (rad), default zero.
    """

    def __init__(self, offsets, amplitudes, frequencies, phases=None):
        self.offsets = np.asarray(offsets, dtype=float).reshape(-1)
        n = self.offsets.size
        self.amplitudes = np.asarray(amplitudes, dtype=float).reshape(n, -1)
        self.omega = 2 * np.pi * np.asarray(frequencies, dtype=float).reshape(n, -1)
        ph = np.zeros_like(self.amplitudes) if phases is None else phases
        self.phases = np.asarray(ph, dtype=float).reshape(n, -1)
        if not (self.amplitudes.shape == self.omega.shape == self.phases.shape):
            raise ValueError("amplitudes, frequencies and phases must have the same shape")
        self.n = n

    def __call__(self, t: float):
        """``(q_ref, qd_ref, qdd_ref)`` at time ``t`` (s), each ``(n,)``."""
        arg = self.omega * t + self.phases
        s, c = np.sin(arg), np.cos(arg)
        a, w = self.amplitudes, self.omega
        return (self.offsets + (a * s).sum(axis=1), (a * w * c).sum(axis=1),
                -(a * w * w * s).sum(axis=1))

    def sample(self, times):
        """``(q_ref, qd_ref, qdd_ref)`` at every time of ``times`` (N,), each ``(N, n)``: the
        values of :meth:`__call__`, evaluated for all times at once."""
        t = np.asarray(times, dtype=float).reshape(-1, 1, 1)
        arg = self.omega * t + self.phases
        s, c = np.sin(arg), np.cos(arg)
        a, w = self.amplitudes, self.omega
        return (self.offsets + (a * s).sum(axis=2), (a * w * c).sum(axis=2),
                -(a * w * w * s).sum(axis=2))


def natural_cubic_spline(t, y):
    """Second derivatives at the knots of the natural cubic spline through ``(t, y)``.

    Parameters
    ----------
    t : (N,) array_like
        Strictly increasing knots (s), ``N >= 2``.
    y : (N, n) array_like
        Values at the knots.

    Returns
    -------
    (N, n) ndarray
        ``y''`` at the knots (zero at both ends).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float).reshape(t.size, -1)
    N = t.size
    M = np.zeros_like(y)
    if N < 3:
        return M
    h = np.diff(t)
    rhs = 6 * (np.diff(y[1:], axis=0) / h[1:, None] - np.diff(y[:-1], axis=0) / h[:-1, None])
    diag = 2 * (h[:-1] + h[1:])
    off = h[1:-1]
    # Thomas algorithm on the symmetric tridiagonal system for the interior knots.
    c = np.zeros(N - 2)
    d = np.zeros_like(rhs)
    c_prev, d_prev = 0.0, np.zeros(y.shape[1])
    for k in range(N - 2):
        lower = off[k - 1] if k > 0 else 0.0
        denom = diag[k] - lower * c_prev
        c[k] = off[k] / denom if k < N - 3 else 0.0
        d[k] = (rhs[k] - lower * d_prev) / denom
        c_prev, d_prev = c[k], d[k]
    for k in range(N - 3, -1, -1):
        M[k + 1] = d[k] - (c[k] * M[k + 2] if k < N - 3 else 0.0)
    return M


class SplineTrajectory:
    """Trajectory from samples: cubic spline, or linear interpolation of given derivatives.

    Parameters
    ----------
    t : (N,) array_like
        Strictly increasing sample times (s).
    q : (N, n) array_like
        Joint positions.
    qd, qdd : (N, n) array_like, optional
        Given velocities and accelerations; when both are present they are interpolated
        linearly instead of differentiating a spline of ``q``.
    """

    def __init__(self, t, q, qd=None, qdd=None):
        self.t = np.asarray(t, dtype=float)
        if self.t.ndim != 1 or self.t.size < 2 or np.any(np.diff(self.t) <= 0):
            raise ValueError("sample times must be strictly increasing, at least two")
        self.q = np.asarray(q, dtype=float).reshape(self.t.size, -1)
        self.n = self.q.shape[1]
        self.given = qd is not None and qdd is not None
        if self.given:
            self.qd = np.asarray(qd, dtype=float).reshape(self.q.shape)
            self.qdd = np.asarray(qdd, dtype=float).reshape(self.q.shape)
        else:
            self.M = natural_cubic_spline(self.t, self.q)

    def __call__(self, t: float):
        """``(q_ref, qd_ref, qdd_ref)`` at time ``t`` (s)."""
        if t < self.t[0] or t > self.t[-1]:  # outside the samples: hold the end, at rest
            end = 0 if t < self.t[0] else -1
            z = np.zeros(self.n)
            return self.q[end].copy(), z, z.copy()
        # the sample times themselves (first and last included) lie on the curve
        k = min(int(np.searchsorted(self.t, t, side="right")) - 1, self.t.size - 2)
        t0, t1 = self.t[k], self.t[k + 1]
        h = t1 - t0
        a, b = (t1 - t) / h, (t - t0) / h
        if self.given:
            return (a * self.q[k] + b * self.q[k + 1], a * self.qd[k] + b * self.qd[k + 1],
                    a * self.qdd[k] + b * self.qdd[k + 1])
        y0, y1, M0, M1 = self.q[k], self.q[k + 1], self.M[k], self.M[k + 1]
        q = a * y0 + b * y1 + ((a ** 3 - a) * M0 + (b ** 3 - b) * M1) * h * h / 6
        qd = (y1 - y0) / h + ((1 - 3 * a * a) * M0 + (3 * b * b - 1) * M1) * h / 6
        qdd = a * M0 + b * M1
        return q, qd, qdd

    @classmethod
    def from_csv(cls, path: str, n: int, source: str = "<memory>",
                 field: str = "trajectory.file") -> "SplineTrajectory":
        """Read ``t, q1..qn[, qd1..qdn, qdd1..qddn]`` (header line optional, comma separated)."""
        try:
            with open(path) as fh:
                first = fh.readline()
            skip = 1 if any(ch.isalpha() for ch in first) else 0
            data = np.loadtxt(path, delimiter=",", skiprows=skip, ndmin=2)
        except (OSError, ValueError) as exc:
            raise ScenarioError(source, field, f"cannot read {path!r}: {exc}")
        if data.shape[1] not in (1 + n, 1 + 3 * n):
            raise ScenarioError(source, field,
                                f"{path!r} has {data.shape[1]} columns; expected {1 + n} "
                                f"(t, q) or {1 + 3 * n} (t, q, qd, qdd) for {n} joints")
        try:
            if data.shape[1] == 1 + n:
                return cls(data[:, 0], data[:, 1:])
            return cls(data[:, 0], data[:, 1:1 + n], data[:, 1 + n:1 + 2 * n],
                       data[:, 1 + 2 * n:])
        except ValueError as exc:
            raise ScenarioError(source, field, f"{path!r}: {exc}")


def _per_joint(value, n: int, name: str, source: str, field: str, width: Optional[int] = None):
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full((n,) if width is None else (n, width), float(arr))
    elif width is not None and arr.ndim == 1:
        arr = np.tile(arr, (n, 1))
    shape_ok = arr.shape[0] == n and (arr.ndim == 1 if width is None else arr.ndim == 2)
    if not shape_ok:
        raise ScenarioError(source, f"{field}.{name}",
                            f"shape {arr.shape} does not fit {n} joints")
    return arr


def make_trajectory(spec: dict, n: int, source: str = "<memory>", field: str = "trajectory",
                    base_dir: Optional[str] = None):
    """Build a trajectory from a scenario mapping.

    Parameters
    ----------
    spec : dict
        ``{"type": "sines", "offsets": ..., "amplitudes": ..., "frequencies": ...,
        "phases": ...}``: scalars apply to every joint, a flat list to every joint (one entry per
        sine), a list of lists gives one row per joint. Or ``{"type": "csv", "file": path}``
        (relative paths are taken from ``base_dir``).
    n : int
        Number of joints.
    source, field : str
        For error messages.
    base_dir : str, optional
        Directory of the scenario file.
    """
    kind = spec.get("type", "sines")
    if kind == "csv":
        path = spec.get("file")
        if not path:
            raise ScenarioError(source, f"{field}.file", "a csv trajectory needs a file")
        if base_dir and not os.path.isabs(path):
            path = os.path.join(base_dir, path)
        return SplineTrajectory.from_csv(path, n, source, f"{field}.file")
    if kind != "sines":
        raise ScenarioError(source, f"{field}.type", f"{kind!r} is not 'sines' or 'csv'")
    amps = np.asarray(spec.get("amplitudes", 0.3), dtype=float)
    width = 1 if amps.ndim == 0 else amps.shape[-1]
    a = _per_joint(amps, n, "amplitudes", source, field, width)
    f = _per_joint(spec.get("frequencies", 0.2), n, "frequencies", source, field, width)
    ph = _per_joint(spec.get("phases", 0.0), n, "phases", source, field, width)
    c = _per_joint(spec.get("offsets", 0.0), n, "offsets", source, field)
    if not (a.shape == f.shape == ph.shape):
        raise ScenarioError(source, field, "amplitudes, frequencies and phases differ in shape")
    return SumOfSines(c, a, f, ph)
