"""From measured samples to regressor inputs: zero-phase filtering, differentiation,
decimation.

When the file lacks velocities or accelerations they are computed from the positions:
a zero-phase low-pass (4th-order Butterworth, forward and backward, ``scipy.signal.
sosfiltfilt``) on the positions, then central differences (``numpy.gradient``, second order
at the ends). The torques (and any given velocities) go through the same filter, so that the
regressor and the torques are distorted alike (parallel filtering). The cut-off is
``CUTOFF_SHARE`` of the Nyquist frequency, ``rate / 20`` (50 Hz at 1 kHz), unless given; the
filtered signals are then decimated by ``floor(rate / (2 fc))`` (10 at the default cut-off:
the new Nyquist frequency is the cut-off, so that the filtered noise stays nearly white
between the samples kept and the least-squares standard deviations hold) and ``EDGE`` filter time constants
(``EDGE rate / fc`` samples) are dropped at each end, where the forward-backward filter's
start-up transients sit. With velocities and accelerations in the file nothing is filtered
unless asked for.

Parallel filtering is exact when the regressor is filtered rather than evaluated at the
filtered signals: the fit evaluates the regressor at every sample of the file (from the
filtered positions and their derivatives, :attr:`Prepared.full`) and passes its columns
through the same filter and decimation as the torques (:meth:`Prepared.reduce`), so that
``filter(τ) = filter(Y) θ`` holds for every term, Coulomb friction's ``sign(q̇)`` included.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .data import Measurements
from .errors import IdentifyError

__all__ = ["Prepared", "prepare", "default_cutoff", "CUTOFF_SHARE", "ORDER", "EDGE"]

#: Default cut-off as a share of the Nyquist frequency.
CUTOFF_SHARE = 0.1
#: Butterworth order (of each pass; forward and backward double it).
ORDER = 4
#: Samples dropped at each end, in units of ``rate / fc``.
EDGE = 2


@dataclass
class Prepared:
    """Regressor inputs at the (decimated) samples.

    Attributes
    ----------
    t : (N,) ndarray
        s.
    q, qd, qdd, tau : (N, n) ndarray
    rate : float
        Sample rate of the file (Hz), from the median time step.
    cutoff : float or None
        Cut-off (Hz) of the filter, ``None`` when nothing was filtered.
    decimation : int
        Kept every ``decimation``-th filtered sample.
    derived : list of str
        What was computed rather than read (``"qd"``, ``"qdd"``).
    full : tuple of (M, n) ndarray or None
        ``(q, qd, qdd)`` filtered at every sample of the file (``None`` when nothing was
        filtered).
    keep : (N,) ndarray of int or None
        The samples of the file kept.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    rate: float
    cutoff: object
    decimation: int
    derived: list
    full: object = None
    keep: object = None

    def reduce(self, x) -> np.ndarray:
        """``x`` (M, ...) at every sample of the file through the torques' filter, at the
        kept samples (N, ...); ``x`` itself when nothing was filtered."""
        x = np.asarray(x, dtype=float)
        return x if self.cutoff is None else _lowpass(x, self.rate, self.cutoff)[self.keep]


def default_cutoff(rate: float) -> float:
    """The default cut-off (Hz) at a sample rate (Hz): ``CUTOFF_SHARE * rate / 2``."""
    return CUTOFF_SHARE * 0.5 * float(rate)


def _rate(meas: Measurements) -> float:
    dt = np.diff(meas.t)
    h = float(np.median(dt))
    if np.max(np.abs(dt - h)) > 0.01 * h:
        k = int(np.argmax(np.abs(dt - h))) + 1
        raise IdentifyError(meas.source, "t", f"the sampling is not uniform (step "
                            f"{dt[k - 1]:g} s at row {k + 1} against the median {h:g} s); "
                            "filtering and differentiation need a constant rate")
    return 1.0 / h


def _lowpass(x, rate, fc):
    from scipy.signal import butter, sosfiltfilt
    sos = butter(ORDER, fc, btype="low", fs=rate, output="sos")
    return sosfiltfilt(sos, x, axis=0)


def prepare(meas: Measurements, cutoff=None, decimation=None, filtering="auto") -> Prepared:
    """Velocities, accelerations and filtered torques for the regressor (module docstring).

    Parameters
    ----------
    meas : Measurements
    cutoff : float, optional
        Cut-off frequency (Hz); default :func:`default_cutoff`.
    decimation : int, optional
        Keep every k-th filtered sample; default ``floor(rate / (2 cutoff))``.
    filtering : {"auto", "on", "off"}
        ``auto``: filter when velocities or accelerations must be computed.

    Returns
    -------
    Prepared
    """
    rate = _rate(meas)
    derived = [k for k, v in (("qd", meas.qd), ("qdd", meas.qdd)) if v is None]
    on = filtering == "on" or (filtering == "auto" and derived)
    if not on:
        if derived:
            raise IdentifyError(meas.source, derived[0], "missing, and filtering is off")
        return Prepared(meas.t, meas.q, meas.qd, meas.qdd, meas.tau, rate, None, 1, [])
    fc = default_cutoff(rate) if cutoff is None else float(cutoff)
    if not 0 < fc < rate / 2:
        raise IdentifyError(meas.source, "t", f"cut-off {fc:g} Hz is not between 0 and the "
                                              f"Nyquist frequency {rate / 2:g} Hz")
    k = max(1, int(rate / (2 * fc) + 1e-9)) if decimation is None else int(decimation)
    edge = int(np.ceil(EDGE * rate / fc))
    if meas.t.size <= 2 * edge + 3 * k * 10:
        raise IdentifyError(meas.source, "", f"has {meas.t.size} samples, too few to filter "
                            f"at {fc:g} Hz ({edge} are dropped at each end)")
    q = _lowpass(meas.q, rate, fc)
    qd = _lowpass(meas.qd, rate, fc) if meas.qd is not None else np.gradient(q, meas.t, axis=0,
                                                                               edge_order=2)
    qdd = _lowpass(meas.qdd, rate, fc) if meas.qdd is not None else \
        np.gradient(qd, meas.t, axis=0, edge_order=2)
    tau = _lowpass(meas.tau, rate, fc)
    keep = np.arange(edge, meas.t.size - edge, k)
    return Prepared(meas.t[keep], q[keep], qd[keep], qdd[keep], tau[keep], rate, fc, k,
                    derived, (q, qd, qdd), keep)
