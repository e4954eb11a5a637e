"""Physically consistent standard parameters closest to a least-squares fit.

A link's ten standard parameters ``[m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]``
(``h = m c``, ``Ī`` about the link origin) are those of a rigid body iff its pseudo-inertia
``J = [[½ tr(Ī) 1 − Ī, h], [hᵀ, m]]`` is positive semidefinite (Wensing, Kim and Slotine).
Each link is parameterised by a lower-triangular ``L`` with ``J = L Lᵀ`` and
``L_jj = exp(d_j)`` (log-Cholesky, Rucker and Wensing): 10 unconstrained numbers per link,
every value a realisable body. The joint extras (rotor inertia, friction, offsets) and any
friction columns of the fit are free.

The NLP (IPOPT through CasADi, exact Hessian) minimises the data misfit in base-parameter
space, ``(θ_b(θ) − θ̂_b)ᵀ G (θ_b(θ) − θ̂_b)`` with ``θ_b = BASE_MAP θ`` and ``G = W_wᵀW_w / s²``
the inverse covariance of the WLS estimate (``W_w`` the weighted regressor, ``s²`` its
residual variance, at least ``1e-12`` of the mean squared weighted torque so that noise-free
data keep a finite scale): the misfit is the rise of the weighted residual sum of squares
over the least-squares one in units of the residual variance (a χ², 1 for a shift of one
standard deviation along one estimate), plus ``PULL`` times the mean squared relative
distance of ``θ`` to the description's, which settles the directions the data cannot see.
When the least-squares fit is itself realisable the misfit can vanish and the result equals
it in base space up to the pull.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from .nlp import solve

__all__ = ["ConsistentFit", "consistent_fit", "pseudo_inertia", "from_pseudo_inertia", "PULL"]

#: Lower bound of the log-Cholesky diagonal: the optimum often lies on the boundary of the PSD
#: cone (a rank-deficient pseudo-inertia), which the unbounded variables approach only as a
#: logarithm goes to minus infinity; ``exp(2 LOG_FLOOR)`` (1e-16) is zero for any link.
LOG_FLOOR = np.log(1e-8)
#: Weight of the pull towards the description's parameters (relative to the data misfit).
PULL = 1e-8


def pseudo_inertia(p):
    """(4, 4) pseudo-inertia of one link's ten standard parameters (numpy or CasADi)."""
    m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz = (p[k] for k in range(10))
    tr = 0.5 * (ixx + iyy + izz)
    rows = [[tr - ixx, -ixy, -ixz, hx], [-ixy, tr - iyy, -iyz, hy],
            [-ixz, -iyz, tr - izz, hz], [hx, hy, hz, m]]
    if isinstance(m, (ca.SX, ca.MX)):
        return ca.vertcat(*[ca.horzcat(*r) for r in rows])
    return np.array(rows, dtype=float)


def from_pseudo_inertia(J):
    """The ten standard parameters of a pseudo-inertia (numpy or CasADi): ``m = J_33``,
    ``h = J_{0:3,3}``, ``Ī = tr(Σ) 1 − Σ`` with ``Σ = J_{0:3,0:3}``."""
    tr = J[0, 0] + J[1, 1] + J[2, 2]
    vals = [J[3, 3], J[0, 3], J[1, 3], J[2, 3], tr - J[0, 0], -J[0, 1], tr - J[1, 1],
            -J[0, 2], -J[1, 2], tr - J[2, 2]]
    return ca.vertcat(*vals) if isinstance(J, (ca.SX, ca.MX)) else np.array(vals, dtype=float)


def _log_cholesky(p):
    """10 log-Cholesky numbers of one link, from its parameters (its pseudo-inertia's
    eigenvalues raised to at least a small floor, so that a singular or unrealisable
    description still gives a start)."""
    J = pseudo_inertia(p)
    w, V = np.linalg.eigh(J)
    floor = 1e-6 * max(np.abs(w).max(), 1e-6)
    L = np.linalg.cholesky((V * np.maximum(w, floor)) @ V.T)
    return np.concatenate([np.log(np.diag(L)), L[np.tril_indices(4, -1)]])


def _link_params(z):
    """CasADi: ten standard parameters from ten log-Cholesky numbers."""
    L = ca.SX.zeros(4, 4)
    for j in range(4):
        L[j, j] = ca.exp(z[j])
    for k, (i, j) in enumerate(zip(*np.tril_indices(4, -1))):
        L[int(i), int(j)] = z[4 + k]
    return from_pseudo_inertia(L @ L.T)


@dataclass
class ConsistentFit:
    """Result of :func:`consistent_fit`.

    Attributes
    ----------
    theta : (p,) ndarray
        Standard parameters, every link's pseudo-inertia PSD.
    theta_base : (r,) ndarray
        ``BASE_MAP @ theta`` (followed by the fit's friction columns, if any).
    misfit : float
        The data term at the solution (χ²; 0 when the LS fit is realisable).
    min_eigenvalues : (n,) ndarray
        Smallest eigenvalue of each link's pseudo-inertia (kg m^2).
    nlp : dict
        ``iterations``, ``status``, ``seconds``.
    """

    theta: np.ndarray
    theta_base: np.ndarray
    misfit: float
    min_eigenvalues: np.ndarray
    nlp: dict


def min_eigenvalues(theta, n: int) -> np.ndarray:
    """(n,) smallest eigenvalue of each link's pseudo-inertia."""
    links = np.asarray(theta, dtype=float)[:10 * n].reshape(n, 10)
    return np.array([np.linalg.eigvalsh(pseudo_inertia(p))[0] for p in links])


def consistent_fit(pkg, theta_ls, G, n_friction: int = 0, progress: bool = True,
                   max_iter: int = 500) -> ConsistentFit:
    """Physically consistent standard parameters nearest the fit (module docstring).

    Parameters
    ----------
    pkg : module
        The generated package (``BASE_MAP``, ``THETA``, ``N_JOINTS``).
    theta_ls : (r + n_friction,) array_like
        Least-squares base parameters (then the fit's friction coefficients).
    G : (r + n_friction, r + n_friction) array_like
        The metric of the misfit (module docstring).
    n_friction : int
        Friction columns appended to the package's base regressor.
    progress : bool
    max_iter : int

    Returns
    -------
    ConsistentFit
    """
    K = np.asarray(pkg.BASE_MAP, dtype=float)
    theta_d = np.asarray(pkg.THETA, dtype=float)
    n, p = int(pkg.N_JOINTS), theta_d.size
    n_extra = p - 10 * n
    z = ca.SX.sym("z", 10 * n + n_extra + n_friction)
    theta = ca.vertcat(*[_link_params(z[10 * i:10 * i + 10]) for i in range(n)],
                       z[10 * n:10 * n + n_extra])
    full = ca.vertcat(ca.DM(K) @ theta, z[10 * n + n_extra:])
    d = full - ca.DM(np.asarray(theta_ls, dtype=float))
    scale = np.maximum(np.abs(theta_d), 1e-3 * max(np.abs(theta_d).max(), 1e-12))
    pull = ca.sumsqr((theta - theta_d) / scale) / p
    misfit = ca.bilin(ca.DM(np.asarray(G, dtype=float)), d, d)
    f = misfit + PULL * pull
    z0 = np.concatenate([*(_log_cholesky(theta_d[10 * i:10 * i + 10]) for i in range(n)),
                         theta_d[10 * n:], np.asarray(theta_ls, dtype=float)[K.shape[0]:]])
    lbx = np.full(z0.size, -np.inf)
    for i in range(n):
        lbx[10 * i:10 * i + 4] = LOG_FLOOR
    z0[:10 * n] = np.where(lbx[:10 * n] > z0[:10 * n], LOG_FLOOR + 1.0, z0[:10 * n])
    res = solve(z, f, None, z0, [], [], max_iter=max_iter, desc=f"consistent {pkg.ROBOT}",
                progress=progress, tol=1e-10, exact_hessian=True, lbx=lbx)
    evaluate = ca.Function("theta", [z], [theta, full, misfit])
    th, fb, mf = (np.asarray(v, dtype=float).reshape(-1) for v in evaluate(res["x"]))
    return ConsistentFit(th, fb, float(mf[0]), min_eigenvalues(th, n),
                         {k: res[k] for k in ("iterations", "status", "seconds")})
