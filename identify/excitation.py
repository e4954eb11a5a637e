"""Excitation design: a Fourier trajectory that makes the base regressor well conditioned.

Decision variables are the coefficients of :mod:`identify.fourier` (``n (2L + 1)`` numbers).
The objective is ``−log det C`` with ``C = S⁻¹ (WᵀW) S⁻¹`` the information matrix of the stacked
base regressor ``W`` (``W`` rows ``Y_b(q_k, q̇_k, q̇_k, q̈_k)`` over ``samples`` evenly spaced
times of one period) with its columns scaled to unit norm (``S = diag(‖w_j‖)``): ``C`` has a
unit diagonal, ``det C ≤ 1`` with equality for orthogonal columns, and its condition number
is the square of that of the scaled ``W``. Constraints, all linear in the coefficients: rest
at ``t = 0`` (hence at every whole period), position, velocity and (optionally) acceleration
limits at every output sample of one period. Solved by IPOPT through CasADi on the package's
own CasADi ``base_regressor``, from a random trajectory within the limits (the one the result
is compared with).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .errors import IdentifyError
from .fourier import FourierTrajectory, basis, random_trajectory, rest_matrix
from .nlp import casadi_function, solve
from .robot import Limits, joint_limits, load_package
from .stack import condition_number, stacked_base_regressor

__all__ = ["design", "Excitation", "DEFAULTS", "OBJECTIVE"]

#: Defaults of :func:`design` and ``python -m identify design``.
DEFAULTS = {"harmonics": 5, "base_frequency": 0.1, "rate": 100.0, "seed": 0,
            "samples": 120, "max_iter": 100}
#: Limit constraints at ``GRID * L`` evenly spaced times of a period (at most one per output
#: sample), on ``MARGIN`` of each limit; the result is then scaled into the limits at every
#: output sample where the grid missed a peak.
GRID, MARGIN = 20, 0.98
#: What the NLP minimises, for the record.
OBJECTIVE = "-log det of the information matrix of the base regressor, columns scaled to unit norm"


@dataclass
class Excitation:
    """A designed excitation trajectory, sampled.

    Attributes
    ----------
    robot : str
    trajectory : FourierTrajectory
    t : (N,) ndarray
        Sample times (s), ``0`` to ``duration`` inclusive.
    q, qd, qdd : (N, n) ndarray
        rad, rad/s, rad/s^2 (m, m/s, m/s^2 for prismatic joints).
    condition_number, random_condition_number : float
        Of the stacked base regressor over the samples, columns scaled to unit norm: the
        designed trajectory and the random start of the NLP.
    limits : Limits
    random : FourierTrajectory
    nlp : dict
        ``iterations``, ``status``, ``seconds``, ``objective`` and its start value.
    options : dict
        ``duration``, ``harmonics``, ``base_frequency``, ``rate``, ``seed``, ``samples``.
    """

    robot: str
    trajectory: FourierTrajectory
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    condition_number: float
    random_condition_number: float
    limits: Limits
    random: FourierTrajectory
    nlp: dict = field(default_factory=dict)
    options: dict = field(default_factory=dict)


def _check_options(duration, harmonics, base_frequency, rate, samples):
    period = 1.0 / base_frequency if base_frequency > 0 else np.inf
    if not (np.isfinite(period) and harmonics >= 1 and rate > 0 and samples >= 2):
        raise IdentifyError("<options>", "", "need base frequency > 0, harmonics >= 1, rate > 0 "
                                             "and samples >= 2")
    periods = duration / period
    if duration <= 0 or abs(periods - round(periods)) > 1e-9 * max(1.0, periods):
        raise IdentifyError("<options>", "duration", f"{duration} s is not a whole number of "
                            f"periods of {period:g} s (1 / base frequency): the trajectory "
                            "starts and ends at rest only there")
    if abs(duration * rate - round(duration * rate)) > 1e-6:
        raise IdentifyError("<options>", "rate", f"{rate} Hz does not divide {duration} s into "
                                                 "whole samples")
    if harmonics * base_frequency >= rate / 2:
        raise IdentifyError("<options>", "harmonics", f"the highest harmonic "
                            f"{harmonics * base_frequency:g} Hz is not below the Nyquist "
                            f"frequency {rate / 2:g} Hz of the sample rate")


def _limit_rows(n, L, t, omega, limits, margin=1.0):
    """Linear constraints ``lo <= G x <= hi`` of the limits at times ``t``, velocity and
    acceleration limits times ``margin``, the position range shrunk to ``margin`` of its
    width about its middle."""
    P, V, A = basis(t, omega, L)
    blocks, lo, hi = [], [], []
    nx = n * (2 * L + 1)
    for i in range(n):
        cols = np.r_[n + i * L:n + (i + 1) * L, n + n * L + i * L:n + n * L + (i + 1) * L]
        mid, half = 0.5 * (limits.upper[i] + limits.lower[i]), \
            0.5 * margin * (limits.upper[i] - limits.lower[i])
        vel, acc = margin * limits.velocity[i], margin * limits.acceleration[i]
        for M, lim_lo, lim_hi, q0 in ((P, mid - half, mid + half, True),
                                      (V, -vel, vel, False), (A, -acc, acc, False)):
            if not np.isfinite(lim_hi):
                continue
            G = np.zeros((M.shape[0], nx))
            G[:, cols] = M
            if q0:
                G[:, i] = 1.0
            blocks.append(G)
            lo.append(np.full(M.shape[0], lim_lo))
            hi.append(np.full(M.shape[0], lim_hi))
    return np.vstack(blocks), np.concatenate(lo), np.concatenate(hi)


def _objective(pkg, n, L, omega, samples, period):
    """``(x, f)``: the coefficients and ``−log det C`` over ``samples`` times (CasADi MX)."""
    F = casadi_function(pkg, "base_regressor")
    r = F.size_out(0)[1]
    t = np.linspace(0.0, period, samples, endpoint=False)
    P, V, A = basis(t, omega, L)
    x = ca.MX.sym("x", n * (2 * L + 1))
    q0 = x[:n]
    ab = ca.horzcat(ca.reshape(x[n:n + n * L], L, n).T,
                    ca.reshape(x[n + n * L:], L, n).T).T      # (2L, n)
    q = (ca.repmat(q0.T, samples, 1) + ca.DM(P) @ ab).T       # (n, samples)
    qd, qdd = (ca.DM(V) @ ab).T, (ca.DM(A) @ ab).T
    Ymap = F.map(samples)(q, qd, qd, qdd)                     # (n, r samples)
    Z = ca.reshape(Ymap.T, r, samples * n)
    info = Z @ Z.T
    f = -ca.log(ca.det(info)) + ca.sum1(ca.log(ca.diag(info)))
    return x, f


def _at_rest(x, n, L, frequency) -> FourierTrajectory:
    """The trajectory of coefficients ``x`` projected onto the rest conditions exactly (IPOPT
    meets them to its tolerance)."""
    traj = FourierTrajectory.from_vector(x, n, L, frequency)
    traj.a -= traj.a.mean(axis=1, keepdims=True)
    ll = np.arange(1, L + 1)
    traj.b -= np.outer(traj.b @ ll / (ll @ ll), ll)
    return traj


def _fit_into_limits(traj: FourierTrajectory, t, limits) -> FourierTrajectory:
    """Scale the series about ``q0`` where it exceeds a limit at a sample by rounding."""
    q, qd, qdd = traj.evaluate(t)
    ratio = np.ones(traj.q0.size)
    for i in range(traj.q0.size):
        up = (q[:, i].max() - traj.q0[i]) / max(limits.upper[i] - traj.q0[i], 1e-300)
        down = (traj.q0[i] - q[:, i].min()) / max(traj.q0[i] - limits.lower[i], 1e-300)
        ratio[i] = max(1.0, up, down, np.abs(qd[:, i]).max() / limits.velocity[i],
                       np.abs(qdd[:, i]).max() / limits.acceleration[i])
    traj.a /= ratio[:, None]
    traj.b /= ratio[:, None]
    return traj


def design(robot, duration=None, harmonics=DEFAULTS["harmonics"],
           base_frequency=DEFAULTS["base_frequency"], rate=DEFAULTS["rate"],
           seed=DEFAULTS["seed"], acceleration=None, samples=DEFAULTS["samples"],
           max_iter=DEFAULTS["max_iter"], progress=True) -> Excitation:
    """Design an excitation trajectory (module docstring).

    Parameters
    ----------
    robot : str, path-like or module
        A robot name, a generated package directory, or the package itself.
    duration : float, optional
        Length of the sampled trajectory (s), a whole number of periods; default one period.
    harmonics : int
        ``L``, harmonics per joint.
    base_frequency : float
        ``f`` (Hz); the period is ``1 / f``.
    rate : float
        Sample rate of the output (Hz); the limits hold at these samples.
    seed : int
        Seed of the random start (and comparison) trajectory.
    acceleration : float or (n,) array_like, optional
        Acceleration limits (rad/s^2); default none.
    samples : int
        Times per period in the NLP's information matrix.
    max_iter : int
        IPOPT iterations at most.
    progress : bool
        Show a progress bar of the IPOPT iterations.

    Returns
    -------
    Excitation
    """
    pkg = robot if hasattr(robot, "base_regressor") else load_package(robot)
    period = 1.0 / base_frequency if base_frequency > 0 else 0.0
    duration = period if duration is None else float(duration)
    _check_options(duration, harmonics, base_frequency, rate, samples)
    n, L = int(pkg.N_JOINTS), int(harmonics)
    limits = joint_limits(pkg, acceleration)
    rng = np.random.default_rng(seed)
    start = random_trajectory(n, L, base_frequency, limits, rng)
    x, f = _objective(pkg, n, L, start.omega, samples, period)
    t_grid = np.linspace(0.0, period, min(int(round(period * rate)), GRID * L),
                         endpoint=False)
    G, lo, hi = _limit_rows(n, L, t_grid, start.omega, limits, MARGIN)
    R = rest_matrix(n, L)
    g = ca.DM(np.vstack([R, G])) @ x
    lbg, ubg = np.r_[np.zeros(R.shape[0]), lo], np.r_[np.zeros(R.shape[0]), hi]
    f0 = float(ca.Function("f", [x], [f])(start.vector()))
    res = solve(x, f, g, start.vector(), lbg, ubg, max_iter=max_iter,
                desc=f"excitation {pkg.ROBOT}", progress=progress)
    t = np.arange(int(round(duration * rate)) + 1) / rate
    traj = _fit_into_limits(_at_rest(res["x"], n, L, base_frequency), t, limits)
    q, qd, qdd = traj.evaluate(t)
    cond = condition_number(stacked_base_regressor(pkg, q, qd, qdd))
    cond_random = condition_number(stacked_base_regressor(pkg, *start.evaluate(t)))
    nlp = {"iterations": res["iterations"], "status": res["status"],
           "seconds": res["seconds"], "objective": res["f"], "objective_start": f0,
           "objective_kind": OBJECTIVE}
    options = {"duration": duration, "harmonics": L, "base_frequency": float(base_frequency),
               "rate": float(rate), "seed": int(seed), "samples": int(samples)}
    return Excitation(pkg.ROBOT, traj, t, q, qd, qdd, cond, cond_random, limits, start, nlp,
                      options)
