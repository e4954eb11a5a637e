# generated from runtime/concurrent_gains.py, do not edit
"""Default gains of the concurrent controller from a robot's nominal model and control period.

Numpy only, no project imports: every generated package carries this module in its
``_runtime`` (behind ``ConcurrentController.default_gains(dt)``) and the simulator
uses it through :func:`simulate.gains.robot_defaults`, so the rule is the same in simulation
and on the robot. The rule and its reasoning are in
docs/controller_defaults.md; in short, per joint ``i`` with ``m_i`` actuators:

- ``D_eff,i = min_q 1 / (D(q)^-1)_ii`` over configurations drawn in the joint ranges (the
  inertia the joint's loop sees when the other joints are free to move);
- the feedback bandwidth ``kappa = min(c_K / dt, c_loop / (dt mu))`` (1/s), with ``mu`` the
  largest eigenvalue of ``D^-1 diag(D_eff)`` met (coupling: ``mu >= 1``), so that
  ``dt * eig(D^-1 sum_j K_ij) <= c_loop``;
- ``K_ij = kappa D_eff,i / m_i`` and ``lambda = kappa / c_lam``;
- the adaptation loops take the step ratio ``s = dt (Y_i Gamma Y_i^T + gamma) / K`` of the
  sampled loop (stable while ``s < 1``, see the docs) to ``s_nom`` at the reference motion:
  ``gamma_ij = f_p s_nom kappa D_eff,i / (m_i dt)`` and
  ``Gamma_ij = (1 - f_p) s_nom kappa D_eff,i / (m_i dt |Y_i|^2_ref)`` with ``|Y_i|^2_ref``
  the largest squared row norm of ``Y(q, w, w, a)`` over the samples at the reference motion
  (``w``, ``a`` of ``motion`` rad/s and rad/s^2 per joint, random signs);
- the step-ratio limit ``step_limit`` caps ``s`` in transients (docs/controller_defaults.md);
- sigma-modification ``sigma = lambda e_sigma / P`` with ``P`` the largest joint torque of the
  samples at the reference motion (N m): the leakage alone moves the steady filtered error by
  at most ``sigma |p_hat|`` and the position error by ``e_sigma`` for ``|p_hat| <= P``;
- ``leak = 1 / leak_time``: ``theta_hat_ij`` leaks towards its initial share and ``p_hat_ij``
  towards zero with the time constant ``leak_time`` (s), so that estimates driven by
  measurement noise nobody declared settle instead of drifting (docs/controller_defaults.md);
- ``u_max``: each actuator saturates at its joint's ``effort`` limit where one is given;
- ``vd_delay``: the regressor's ``vd`` takes the last step's velocity error, whose noise is
  independent of the current ``r`` (no noise bias in ``Y^T r``, docs/controller_defaults.md);
- :func:`default_bounds`: projection boxes of the estimates from the nominal parameters;
- ``velocity_noise``: the standard deviation of the measured joint rates (rad/s or m/s) the
  caller states (0: not stated); at ``noisy_above`` or more the constants of
  :data:`RULE_NOISY` replace those of :data:`RULE` (a slower loop and a tighter step-ratio
  limit, docs/controller_defaults.md), except those the caller gives.
"""

from __future__ import annotations

import numpy as np

__all__ = ["default_gains", "default_bounds", "RULE", "RULE_NOISY"]

#: Constants of the rule (dimensionless unless stated), see docs/controller_defaults.md.
RULE = dict(c_K=0.45, c_loop=0.9, c_lam=4.0, s_nom=0.3, f_p=0.5, step_limit=0.4,
            motion=1.0, e_sigma=3e-5, leak_time=1000.0, u_scale=5.0, vd_delay=1.0, samples=64,
            seed=0,
            velocity_noise=0.0, noisy_above=3e-3)

#: The constants that replace :data:`RULE`'s when the stated ``velocity_noise`` is at least
#: ``noisy_above`` (rad/s): a slower loop and the step-ratio limit at the nominal ratio, less
#: accurate without noise, without the noise-driven error bursts of the faster constants at
#: 1e-2 rad/s (docs/controller_defaults.md).
RULE_NOISY = dict(c_K=0.3, c_loop=0.7, c_lam=5.0, s_nom=0.2, step_limit=0.2)


def _leak(leak_time) -> float:
    """The leak rate (1/s) of a time constant (s); 0 (off) for 0, infinite or ``None``."""
    t = float("inf") if leak_time is None else float(leak_time)
    return 1.0 / t if 0.0 < t < float("inf") else 0.0


def _configurations(lower, upper, samples, rng):
    lo = np.where(np.isfinite(lower), lower, -np.pi)
    hi = np.where(np.isfinite(upper), upper, np.pi)
    mid = 0.5 * (lo + hi)
    draws = rng.uniform(lo, hi, (samples - 1, lo.size))
    return np.vstack([mid[None, :], draws])


def default_gains(mass_matrix, regressor, theta, actuators, dt, lower=None, upper=None,
                  effort=None, **rule) -> dict:
    """Gains of the concurrent controller for one robot and control period.

    Parameters
    ----------
    mass_matrix : callable
        ``D(q) -> (n, n)`` with the nominal parameters (kg m^2, kg).
    regressor : callable
        ``Y(q, qd, v, vd) -> (n, p)``.
    theta : (p,) array_like
        Nominal parameters.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    dt : float
        Control period (s).
    lower, upper : (n,) array_like, optional
        Joint ranges (rad or m); missing or infinite ends default to ``-pi``, ``pi``.
    effort : (n,) array_like, optional
        Joint effort limits (N m or N); ``nan``, ``inf`` or ``None`` entries mean none.
    **rule
        Overrides of :data:`RULE`.

    Returns
    -------
    dict
        ``lam`` (float, 1/s), ``K``, ``Gamma``, ``gamma`` (lists of ``M = sum m_i``,
        joint-major), ``sigma`` (float), ``leak`` (float, 1/s: ``1 / leak_time``, 0 for a
        ``leak_time`` of 0 or infinity), ``step_limit`` (float), ``u_max`` (list of ``M`` or
        ``None``), ``vd_delay`` (float), and the model figures the rule used: ``D_eff``, ``Y2``, ``torque_scale``
        (per joint), ``mu``, ``kappa``, and ``noisy`` (whether :data:`RULE_NOISY` applied).
    """
    c = dict(RULE)
    unknown = set(rule) - set(c)
    if unknown:
        raise ValueError(f"unknown rule constant(s) {sorted(unknown)}")
    c.update(rule)
    noisy = bool(c["velocity_noise"] >= c["noisy_above"] > 0)
    if noisy:  # the constants for noisy rate measurements, save those given
        c.update({k: v for k, v in RULE_NOISY.items() if k not in rule})
    if not dt > 0:
        raise ValueError(f"dt must be positive, got {dt}")
    m = np.asarray(actuators, dtype=int)
    n = m.size
    theta = np.asarray(theta, dtype=float).reshape(-1)
    lower = np.full(n, -np.inf) if lower is None else np.asarray(lower, dtype=float)
    upper = np.full(n, np.inf) if upper is None else np.asarray(upper, dtype=float)
    rng = np.random.default_rng(c["seed"])
    Q = _configurations(lower, upper, int(c["samples"]), rng)
    dinv = np.empty((len(Q), n))
    for k, q in enumerate(Q):
        dinv[k] = np.diag(np.linalg.inv(np.asarray(mass_matrix(q), dtype=float)))
    d_eff = 1.0 / dinv.max(axis=0)
    mu, y2, tau = 1.0, np.zeros(n), np.zeros(n)
    for q in Q:
        D = np.asarray(mass_matrix(q), dtype=float)
        mu = max(mu, float(np.max(np.abs(np.linalg.eigvals(np.linalg.solve(D, np.diag(d_eff)))))))
        w = c["motion"] * rng.choice([-1.0, 1.0], n)
        a = c["motion"] * rng.choice([-1.0, 1.0], n)
        Y = np.asarray(regressor(q, w, w, a), dtype=float).reshape(n, -1)
        y2 = np.maximum(y2, np.sum(Y * Y, axis=1))
        tau = np.maximum(tau, np.abs(Y @ theta))
    kappa = min(c["c_K"] / dt, c["c_loop"] / (dt * mu))
    lam = kappa / c["c_lam"]
    per = d_eff / m
    K = kappa * per
    gamma = c["f_p"] * c["s_nom"] * kappa * per / dt
    Gamma = (1.0 - c["f_p"]) * c["s_nom"] * kappa * per / (dt * np.maximum(y2, 1e-300))
    sigma = lam * c["e_sigma"] / max(float(tau.max()), 1e-300)
    eff = np.full(n, np.nan) if effort is None else np.array(
        [np.nan if x is None else float(x) for x in effort])
    if c["u_scale"] > 0:  # a protective limit where the description gives none
        eff = np.where(np.isfinite(eff), eff, c["u_scale"] * tau)
    u_max = None
    if np.any(np.isfinite(eff)):
        u_max = np.repeat(np.where(np.isfinite(eff), eff, np.inf), m).tolist()
    rep = lambda x: np.repeat(x, m).tolist()  # noqa: E731 - per joint to per actuator
    return {"lam": float(lam), "K": rep(K), "Gamma": rep(Gamma), "gamma": rep(gamma),
            "sigma": float(sigma), "leak": _leak(c["leak_time"]),
            "step_limit": float(c["step_limit"]), "u_max": u_max,
            "vd_delay": float(c["vd_delay"]),
            "D_eff": d_eff.tolist(), "Y2": y2.tolist(), "torque_scale": tau.tolist(),
            "mu": float(mu), "kappa": float(kappa), "noisy": noisy}


#: Parameter kinds whose every actuator share is non-negative (masses, diagonal inertias,
#: rotor inertia, friction coefficients); the others get a symmetric margin.
_NONNEGATIVE = ("m", "Ixx", "Iyy", "Izz", "Ia", "fv", "fc")
_GROUPS = (("m",), ("mx", "my", "mz"), ("Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"))


def default_bounds(theta, names, actuators, torque_scale, effort=None, model_error=0.5,
                   margin=0.2):
    """Projection boxes ``theta_bounds`` ``(lo, hi)`` of ``(p,)`` and ``p_bounds`` of ``(M,)``.

    Each healthy actuator's ideal share of ``theta`` lies between ``theta / m_i`` and
    ``theta`` (docs/controller_defaults.md); the box allows a true parameter up to
    ``1 + model_error`` times its nominal value, plus a margin of ``margin`` times the largest
    nominal entry of the same kind in the same link (so nominal zeros can move), and keeps the
    shares of masses, diagonal inertias and friction non-negative. ``p_hat_ij`` of joint ``i``
    is held within ``max(m_i - 1, 1)`` times the joint's effort limit, or twice its torque
    scale where there is none.

    Parameters
    ----------
    theta : (p,) array_like
        Nominal parameters.
    names : sequence of str
        Parameter names (``m_1``, ``mx_1``, ... ``Izz_n``, extras), docs/conventions.md.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    torque_scale : (n,) array_like
        Per-joint torque scale (N m or N), e.g. ``default_gains(...)["torque_scale"]``.
    effort : (n,) array_like, optional
        Joint effort limits (``nan``/``None``: none).
    """
    theta = np.asarray(theta, dtype=float).reshape(-1)
    kind = [str(s).rsplit("_", 1)[0] for s in names]
    link = [str(s).rsplit("_", 1)[-1] for s in names]
    scale = np.abs(theta).copy()
    for k, (kd, lk) in enumerate(zip(kind, link)):
        group = next((g for g in _GROUPS if kd in g), (kd,))
        scale[k] = max(abs(theta[j]) for j in range(theta.size)
                       if kind[j] in group and link[j] == lk)
    grow = 1.0 + model_error
    lo = grow * np.minimum(theta, 0.0) - margin * scale
    hi = grow * np.maximum(theta, 0.0) + margin * scale
    lo = np.where(np.isin(kind, _NONNEGATIVE), 0.0, lo)
    m = np.asarray(actuators, dtype=int)
    tau = 2.0 * np.asarray(torque_scale, dtype=float)
    if effort is not None:
        eff = np.array([np.nan if x is None else float(x) for x in effort])
        tau = np.where(np.isfinite(eff), eff, tau)
    pmax = np.repeat(np.maximum(m - 1, 1) * tau, m)
    return {"theta_bounds": (lo.tolist(), hi.tolist()),
            "p_bounds": ((-pmax).tolist(), pmax.tolist())}
