"""The failure basis of the concurrent controller: its keyword and its boxes.

A failed actuator of the general failure model (docs/algorithms.md 4.7 of failsafe-dyn)
applies ``tau_ij(t) = sum_k taubar_ijk f_k(t)`` with known signals ``f(t)``. The controller's
``failure_basis`` keyword says which: the constant ``1`` (the paper's stuck-at-a-constant
model, the default) and/or ``sin(omega t), cos(omega t)`` pairs at given frequencies
(rad/s), in the order ``1, sin w_1 t, cos w_1 t, sin w_2 t, ...``.

Part of ``runtime/`` (copied into every generated package); the independent oracle
(``reference/concurrent.py``) takes its keyword handling from here, never its arithmetic.
Numpy and the standard library only.
"""

from __future__ import annotations

import math
from typing import NamedTuple, Optional

import numpy as np

__all__ = ["FailureBasis", "parse_failure_basis", "coefficient_box"]


class FailureBasis(NamedTuple):
    """A resolved failure basis.

    Attributes
    ----------
    constant : bool
        Whether ``f_1 = 1`` is in the basis.
    frequencies : tuple of float
        ``omega_j > 0`` (rad/s) of the ``sin, cos`` pairs.
    """

    constant: bool
    frequencies: tuple

    @property
    def size(self) -> int:
        """``nb``, the number of basis functions (one estimate each per actuator)."""
        return int(self.constant) + 2 * len(self.frequencies)

    @property
    def is_constant(self) -> bool:
        """The constant alone: the model (3.5), estimates of shape ``(M,)`` as without a basis."""
        return self.constant and not self.frequencies

    def as_dict(self) -> dict:
        """Plain data, the keyword's spelling."""
        return {"constant": self.constant, "frequencies": list(self.frequencies)}


def parse_failure_basis(spec, max_frequencies: Optional[int] = None) -> FailureBasis:
    """Validate a ``failure_basis`` keyword.

    Parameters
    ----------
    spec : None, "constant", FailureBasis or dict
        ``None`` or ``"constant"``: the constant alone. A dict ``{"constant": bool (default
        True), "frequencies": [omega_1, ...] (rad/s, default none)}``.
    max_frequencies : int, optional
        Most frequencies allowed (the generated C holds a fixed number).

    Returns
    -------
    FailureBasis

    Raises
    ------
    ValueError, TypeError
        With what is wrong: an unknown key, a non-boolean ``constant``, a frequency that is
        not a finite positive number or appears twice, too many frequencies, an empty basis.
    """
    if spec is None or (isinstance(spec, str) and spec == "constant"):
        return FailureBasis(True, ())
    if isinstance(spec, FailureBasis):
        spec = spec.as_dict()
    if not isinstance(spec, dict):
        raise TypeError(f"failure_basis must be None, 'constant' or a dict "
                        f"{{'constant': bool, 'frequencies': [rad/s, ...]}}, got {spec!r}")
    unknown = sorted(set(spec) - {"constant", "frequencies"})
    if unknown:
        raise ValueError(f"failure_basis: unknown key(s) {unknown}; known: 'constant', "
                         f"'frequencies'")
    constant = spec.get("constant", True)
    if not isinstance(constant, (bool, np.bool_)):
        raise TypeError(f"failure_basis['constant'] must be True or False, got {constant!r}")
    freqs = _frequencies(spec.get("frequencies", ()))
    if max_frequencies is not None and len(freqs) > max_frequencies:
        raise ValueError(f"failure_basis: {len(freqs)} frequencies, at most {max_frequencies} "
                         f"in the generated controller")
    basis = FailureBasis(bool(constant), tuple(freqs))
    if basis.size == 0:
        raise ValueError("failure_basis is empty: give 'constant': True or a frequency")
    return basis


def _frequencies(raw) -> list:
    """The checked ``frequencies`` of a ``failure_basis`` (rad/s)."""
    if raw is None:
        raw = ()
    if isinstance(raw, (str, bytes)) or not hasattr(raw, "__iter__"):
        raise TypeError(f"failure_basis['frequencies'] must be a list of frequencies (rad/s), "
                        f"got {raw!r}")
    freqs = []
    for w in raw:
        try:
            w = float(w)
        except (TypeError, ValueError):
            raise TypeError(f"failure_basis: frequency {w!r} is not a number (rad/s)") from None
        if not (math.isfinite(w) and w > 0):
            raise ValueError(f"failure_basis: frequency {w!r} must be finite and > 0 (rad/s); "
                             f"the constant is given by 'constant'")
        if w in freqs:
            raise ValueError(f"failure_basis: frequency {w!r} appears twice")
        freqs.append(w)
    return freqs


def coefficient_box(lo, hi, n_act: int, basis: FailureBasis):
    """The box of every ``p_hat_ijk`` from a per-actuator (or per-coefficient) box.

    Parameters
    ----------
    lo, hi : float, (n_act,) or (n_act, nb) array_like
        Bounds (N m | N). Per actuator (or scalars): the bounds of the constant coefficient;
        each ``sin``/``cos`` coefficient gets ``[-(hi - lo) / 2, (hi - lo) / 2]``, the largest
        amplitude of an oscillation inside ``[lo, hi]``. ``(n_act, nb)``: used as given.

    Returns
    -------
    (lo, hi) : two (n_act, nb) ndarrays
    """
    nb = basis.size
    out = []
    lo_a, hi_a = (np.asarray(x, dtype=float) for x in (lo, hi))
    if lo_a.shape == (n_act, nb) and hi_a.shape == (n_act, nb):
        return lo_a.copy(), hi_a.copy()
    try:
        lo_a, hi_a = (np.broadcast_to(x, (n_act,)).copy() for x in (lo_a, hi_a))
    except ValueError:
        raise ValueError(f"p_bounds: each bound must be a scalar, ({n_act},) or "
                         f"({n_act}, {nb}), got {lo_a.shape} and {hi_a.shape}") from None
    with np.errstate(invalid="ignore"):
        half = np.where(hi_a > lo_a, 0.5 * (hi_a - lo_a), 0.0)
    for sign, bound in ((-1.0, lo_a), (1.0, hi_a)):
        cols = [bound] if basis.constant else []
        for _ in basis.frequencies:
            cols += [sign * half, sign * half]
        out.append(np.stack(cols, axis=1))
    return out[0], out[1]
