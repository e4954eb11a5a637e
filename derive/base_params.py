"""Base (minimal identifiable) parameters by QR of a regressor stacked over random states.

The classical procedure (Gautier 1990): evaluate ``W = [Y(s_1); ...; Y(s_K)]`` at random
states, normalise its columns, and walk the columns in model order keeping a column when its
distance to the span of the kept ones (``|R_kk|`` of a QR factorisation) is above a tolerance.
Kept columns give the base parameters; every dropped column is a fixed linear combination of
kept ones, ``W_2 = W_1 beta``, so ``theta_b = theta_1 + beta theta_2`` and ``Y_b = Y[:, kept]``
satisfy ``Y_b theta_b = Y theta`` for every state.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .program import Program

__all__ = ["BaseParameters", "find_base_parameters", "base_parameters_from_samples"]

#: Relative tolerance on |R_kk| for unit-norm columns: numerical dependence sits near 1e-14,
#: while small but real offsets (millimetres) leave genuine columns well above 1e-10.
RANK_TOL = 1e-10
#: Below this ratio of extreme singular values of the kept columns, a warning is issued.
COND_WARN = 1e-6
#: Coefficients are rounded to this many significant digits (deterministic output; 14 keeps
#: Y_b theta_b = Y theta to ~1e-12 even with regrouping coefficients in the thousands).
SIG_DIGITS = 14


@dataclass(frozen=True)
class BaseParameters:
    """Result of :func:`find_base_parameters`.

    Attributes
    ----------
    independent : tuple of int
        Indices (model order) of the standard parameters kept as base-parameter leaders.
    names : tuple of str
        Base-parameter names: the leader's name, suffixed ``R`` when others are regrouped in.
    K : ndarray (pb, p)
        ``theta_b = K theta``.
    """

    independent: tuple
    names: tuple
    K: np.ndarray
    param_names: tuple

    @property
    def count(self) -> int:
        """Number of base parameters."""
        return len(self.independent)

    def expressions(self, theta_symbols) -> list:
        """``theta_b`` as sympy expressions of the standard parameter symbols."""
        out = []
        for row in self.K:
            terms = []
            for c, s in zip(row, theta_symbols):
                if c == 0:
                    continue
                terms.append(s if c == 1 else sp.Float(float(c), 12) * s)
            out.append(sp.Add(*terms))
        return out

    def expression_strings(self) -> list:
        """``["Izz_1 + 0.185 m_2 + ...", ...]`` for docs and ``params.json``."""
        out = []
        for row in self.K:
            parts = []
            for c, nm in zip(row, self.param_names):
                if c == 0:
                    continue
                if c == 1:
                    parts.append(f"+ {nm}")
                elif c == -1:
                    parts.append(f"- {nm}")
                else:
                    parts.append(f"{'-' if c < 0 else '+'} {abs(c):.12g}*{nm}")
            s = " ".join(parts)
            out.append(s[2:] if s.startswith("+ ") else "-" + s[2:])
        return out


def _random_states(desc, K: int, rng):
    n = desc.n
    q = np.empty((n, K))
    for i, j in enumerate(desc.joints):
        if j.is_revolute:
            q[i] = rng.uniform(-np.pi, np.pi, K)
        else:
            q[i] = rng.uniform(-1.0, 1.0, K)
    qd, v, vd = (rng.uniform(-2, 2, (n, K)) for _ in range(3))
    return q, qd, v, vd


def _round_sig(x: np.ndarray, digits: int) -> np.ndarray:
    out = np.zeros_like(x)
    nz = x != 0
    mag = np.floor(np.log10(np.abs(x[nz])))
    out[nz] = np.round(x[nz] / 10.0 ** mag, digits - 1) * 10.0 ** mag
    return out


#: Within a link block, the order in which columns are offered as leaders (indices into
#: ``[m, mx, my, mz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]``). Mass, ``mz`` and ``Iyy`` come last so
#: that they are the ones regrouped into others, as in the usual hand-derived sets
#: (``Izz_1R``, ``Ixx_2R`` = ``Ixx_2 - Iyy_2`` ...).
LEADER_PRIORITY = (4, 5, 7, 8, 9, 1, 2, 6, 3, 0)


def _priority_order(p: int, n: int) -> list:
    order = [10 * i + k for i in range(n) for k in LEADER_PRIORITY]
    return order + list(range(10 * n, p))


def find_base_parameters(regressor: Program, desc, param_names, samples: int | None = None,
                         seed: int = 0) -> BaseParameters:
    """Base parameters of the regressor program ``Y(q, qd, v, vd)``.

    Parameters
    ----------
    regressor : Program
        Inputs ``q, qd, v, vd`` (each n), output ``Y`` (n, p).
    desc : RobotDescription
        Used for joint types (sampling ranges).
    param_names : list of str
        Names of the p standard parameters.
    samples : int, optional
        Number of random states (default ``max(40, 2 p / n)``).
    seed : int
        Seed of the state sampler (fixed: deterministic output).
    """
    f = regressor.lambdify()
    p = len(param_names)
    n = desc.n
    K = samples or max(40, int(np.ceil(4 * p / n)))
    rng = np.random.default_rng(seed)
    (Y,) = f(*_random_states(desc, K, rng))  # (n, p, K)
    W = np.transpose(Y, (2, 0, 1)).reshape(K * n, p)
    return base_parameters_from_samples(W, param_names, _priority_order(p, n), desc.name)


def base_parameters_from_samples(W: np.ndarray, param_names, order, label: str
                                 ) -> BaseParameters:
    """Base parameters of a regressor stacked over sampled states (see the module docstring).

    Parameters
    ----------
    W : (rows, p) ndarray
        Regressor rows of many states.
    param_names : list of str
        Names of the p standard parameters.
    order : list of int
        Order in which columns are offered as leaders.
    label : str
        Model name for the conditioning warning.
    """
    p = len(param_names)
    norms = np.linalg.norm(W, axis=0)
    scale_ref = max(norms.max(), 1e-300)
    zero_cols = norms <= 1e-12 * scale_ref
    Ws = W / np.where(zero_cols, 1.0, norms)
    Ws[:, zero_cols] = 0.0
    kept: list = []
    basis = np.zeros((Ws.shape[0], 0))
    for c in order:
        if zero_cols[c]:
            continue
        # distance of the unit column to the span of the kept ones (|R_kk| of a QR), by
        # Gram-Schmidt with one re-orthogonalisation
        w = Ws[:, c].copy()
        for _ in range(2):
            w -= basis @ (basis.T @ w)
        dist = np.linalg.norm(w)
        if dist > RANK_TOL:
            kept.append(c)
            basis = np.column_stack([basis, w / dist])
    kept.sort()
    if kept:
        sv = np.linalg.svd(Ws[:, kept], compute_uv=False)
        if sv[-1] < COND_WARN * sv[0]:
            warnings.warn(f"{label}: the base parameters are ill-conditioned (smallest "
                          f"singular value {sv[-1] / sv[0]:.1e} of the largest): some "
                          f"parameters are barely identifiable, so the regrouping "
                          f"coefficients are large and inaccurate", RuntimeWarning,
                          stacklevel=2)
    dep = [c for c in range(p) if c not in kept and not zero_cols[c]]
    Kmat = np.zeros((len(kept), p))
    Kmat[np.arange(len(kept)), kept] = 1.0
    if dep:
        beta, *_ = np.linalg.lstsq(W[:, kept], W[:, dep], rcond=None)
        beta[np.abs(beta) < 1e-10 * max(1.0, np.abs(beta).max())] = 0.0
        beta = _round_sig(beta, SIG_DIGITS)
        Kmat[:, dep] = beta
    names = []
    for r, c in enumerate(kept):
        regrouped = np.count_nonzero(Kmat[r]) > 1
        names.append(param_names[c] + ("R" if regrouped else ""))
    return BaseParameters(tuple(kept), tuple(names), Kmat, tuple(param_names))
