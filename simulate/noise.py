"""Measurement noise: what the controller reads instead of the true joint state.

The plant is integrated with its true state; at every control tick the controller receives

    q_meas  = Q(q + n_q),      qd_meas = qd + n_qd,

with ``n_q ~ N(0, q_std^2)`` and ``n_qd ~ N(0, qd_std^2)`` independent per joint and per tick
(rad, rad/s; m, m/s for prismatic joints), and ``Q`` the rounding of an incremental encoder of
resolution ``quantum`` (rad or m; 0 disables it). The draws come from one seeded generator, so
a run is reproducible. Scenario key ``noise: {q, qd, quantum, seed}``, see
docs/controller_defaults.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["MeasurementNoise"]


@dataclass
class MeasurementNoise:
    """Gaussian position and velocity noise with optional encoder quantisation.

    Attributes
    ----------
    q, qd : float
        Standard deviations (rad, rad/s), ``>= 0``.
    quantum : float
        Encoder resolution (rad), ``>= 0``; 0: no quantisation.
    seed : int
        Seed of the generator.
    """

    q: float = 0.0
    qd: float = 0.0
    quantum: float = 0.0
    seed: int = 0

    def __post_init__(self):
        for name in ("q", "qd", "quantum"):
            val = float(getattr(self, name))
            if not np.isfinite(val) or val < 0:
                raise ValueError(f"noise {name} must be finite and >= 0, got {val!r}")
            setattr(self, name, val)
        self.reset()

    def reset(self) -> None:
        """Restart the random sequence from ``seed``."""
        self._rng = np.random.default_rng(int(self.seed))

    @property
    def active(self) -> bool:
        """Whether the measurement differs from the true state at all."""
        return self.q > 0 or self.qd > 0 or self.quantum > 0

    def measure(self, q, qd):
        """``(q_meas, qd_meas)``, each ``(n,)``, from the true ``q``, ``qd``."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        if self.q > 0:
            q = q + self.q * self._rng.standard_normal(q.shape)
        if self.qd > 0:
            qd = qd + self.qd * self._rng.standard_normal(qd.shape)
        if self.quantum > 0:
            q = np.round(q / self.quantum) * self.quantum
        return q, qd

    def draws(self, count: int, n: int):
        """The additive parts of the next ``count`` calls of :meth:`measure` for ``n`` joints.

        Continues the same random sequence: ``measure(q, qd)`` at call ``k`` reads
        ``(Q(q + dq[k]), qd + dqd[k])``. Used by :mod:`simulate.fastloop`, which adds and
        quantises them in C.

        Returns
        -------
        dq, dqd : (count, n) ndarray or None
            ``None`` where that standard deviation is 0 (nothing is drawn for it).
        """
        both = self.q > 0 and self.qd > 0
        if both:
            z = self._rng.standard_normal((count, 2 * n))
            return self.q * z[:, :n], self.qd * z[:, n:]
        if self.q > 0:
            return self.q * self._rng.standard_normal((count, n)), None
        if self.qd > 0:
            return None, self.qd * self._rng.standard_normal((count, n))
        return None, None
