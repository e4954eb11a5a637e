"""The one feasibility rule of failure draws: can the working actuators carry what is left?

A set of failures is **feasible** when, at every sample of the reference after each of its
failures, the actuators of each joint that are still working can carry what the failed ones
leave, within :data:`FEASIBLE_HEADROOM` of their limits: ``|tau_i(t) - d_i(t)| <= headroom *
sum_j u_max,ij`` over the working actuators, with ``tau_i`` the failure-free model torque
along the reference (:func:`model_torques`, true parameters) and ``d_i`` what the failed
actuators deliver (the stuck value; 0 when floating; for ``lock``, the healthy share
``tau_i(t_f) / m_i`` at the failure time, an estimate). A ``weak`` actuator keeps working at a
share ``kappa`` of its command: it is not counted as failed, and its capacity is ``kappa *
u_max,ij``. Without limits (``u_max`` ``None``) every draw is feasible. The rest of the limit
is headroom for the feedback.

Used by the failure campaigns (:mod:`simulate.campaign.concurrent`, which counts infeasible
runs apart), by :func:`simulate.sweep.sweep` (which counts infeasible draws apart) and by the
noise benchmark's choice of a stuck actuator (:func:`simulate.sweep.feasible_stuck`).
Depends on numpy only, so that every caller can import it without a cycle. See
docs/campaigns.md.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

__all__ = ["FEASIBLE_HEADROOM", "infeasible_joints", "model_torques"]

#: Share of the working actuators' limits that a feasible run's load may take (the rest is
#: headroom for the feedback), see the module docstring.
FEASIBLE_HEADROOM = 0.9


def model_torques(regressor: Callable, theta, trajectory: Callable, times) -> np.ndarray:
    """Failure-free model torques along a reference, ``(S, n)`` (N m or N).

    Parameters
    ----------
    regressor : callable
        ``Y(q, qd, qd_r, qdd_r) -> (n, p)``.
    theta : (p,) array_like
        Parameters (the true ones for the feasibility rule).
    trajectory : callable
        ``t -> (q, qd, qdd)`` of the reference, each ``(n,)``.
    times : (S,) array_like
        Sample times (s).

    Returns
    -------
    (S, n) ndarray
        ``tau(t) = Y(q_ref, qd_ref, qd_ref, qdd_ref) theta`` at ``times``.
    """
    theta = np.asarray(theta, dtype=float)
    rows = []
    for t in np.asarray(times, dtype=float):
        q, qd, qdd = trajectory(float(t))
        rows.append(regressor(q, qd, qd, qdd) @ theta)
    return np.asarray(rows, dtype=float)


def infeasible_joints(failures, times, tau, actuators, u_max,
                      headroom: float = FEASIBLE_HEADROOM) -> list:
    """Joints whose working actuators cannot carry the load the failures leave them.

    Parameters
    ----------
    failures : list of dict
        ``joint``, ``actuator`` (1-based), ``time`` (s), ``mode``, ``value`` (N m or N),
        ``factor`` of a weak actuator.
    times : (S,) array_like
        Reference sample times (s).
    tau : (S, n) array_like
        Failure-free model torques at ``times`` (N m or N), :func:`model_torques`.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    u_max : (M,) array_like or None
        Per-actuator limits (joint-major); ``None``: no limit, nothing infeasible.
    headroom : float
        Share of the working actuators' limits the load may take.

    Returns
    -------
    list of int
        1-based joints where the rule of the module docstring fails, ascending.
    """
    if u_max is None:
        return []
    times, tau = np.asarray(times, dtype=float), np.asarray(tau, dtype=float)
    u_max = np.asarray(u_max, dtype=float)
    first = np.concatenate([[0], np.cumsum(actuators)[:-1]]).astype(int)
    bad = []
    for joint in sorted({int(f["joint"]) for f in failures}):
        i, m = joint - 1, int(actuators[joint - 1])
        own = sorted((f for f in failures if int(f["joint"]) == joint), key=lambda f: f["time"])
        for k, t in enumerate(times):
            active = [f for f in own if f["time"] <= t]
            if not active:
                continue
            lost = [f for f in active if f["mode"] != "weak"]
            delivered = sum(_delivered(f, times, tau[:, i], m) for f in lost)
            share = {j: 1.0 for j in range(m)}
            for f in active:
                share[int(f["actuator"]) - 1] = float(f["factor"]) if f["mode"] == "weak" \
                    else 0.0
            cap = sum(share[j] * u_max[first[i] + j] for j in range(m))
            if abs(tau[k, i] - delivered) > headroom * cap:
                bad.append(joint)
                break
    return bad


def _delivered(failure, times, tau_i, m: int) -> float:
    """Torque a failed actuator delivers after its failure (rule of the module docstring)."""
    if failure["mode"] == "stuck":
        return float(failure["value"])
    if failure["mode"] == "lock":
        return float(np.interp(failure["time"], times, tau_i)) / m
    return 0.0
