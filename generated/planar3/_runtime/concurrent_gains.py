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
- ``e_limit = v_share v_max / lambda`` per joint: the velocity-limited error, so that the loop
  asks for an error rate of at most ``v_share`` times the joint's velocity limit ``v_max``
  (the description's limit bounds what a start-up, a push or a failure asks for); joints whose
  description states no velocity limit are not limited (``e_limit = inf`` there, the law as
  written) unless ``limit_unstated`` is true, then ``v_default`` stands in for the limit (the
  cooperative rule's default, runtime/cooperative_gains.py); ``None`` where no joint is
  limited or ``v_share = 0``, the default: on, it keeps panda's start-ups within its limits
  but loses payloads the defaults hold (docs/controller_defaults.md, "Start-up transients");
- ``adapt_limit = lambda e_adapt``: ``theta_hat`` learns from ``r`` saturated there (``p_hat``
  at ``lambda e_limit``, the law's), so that a
  transient's large ``r`` (an offset, a push, a failure) drives the parameter estimates no
  faster than an error of ``e_adapt`` would (docs/controller_defaults.md);
- ``u_max``: each actuator saturates at its own effort limit: the description's per-actuator
  ``actuator_effort`` where given, else its joint's ``effort`` split equally (``effort / m_i``:
  the joint's limit is the joint's total, as a simulator reading the same file caps it);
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

__all__ = ["default_gains", "default_bounds", "actuator_limits", "protected_limits",
           "limits_from_metadata", "RULE", "RULE_NOISY", "BOUNDS"]

#: Constants of the rule (dimensionless unless stated), see docs/controller_defaults.md.
RULE = dict(c_K=0.45, c_loop=0.9, c_lam=4.0, s_nom=0.3, f_p=0.5, step_limit=0.4,
            motion=1.0, e_sigma=3e-5, leak_time=1000.0, u_scale=5.0, vd_delay=1.0, samples=64,
            seed=0, v_share=0.0, v_default=2.0, limit_unstated=False, e_adapt=1e-3,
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


def actuator_limits(actuators, effort=None, actuator_effort=None) -> np.ndarray:
    """Effort limit of every actuator, joint-major (N m or N; ``inf``: none stated).

    Parameters
    ----------
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    effort : (n,) array_like, optional
        Joint effort limits (``nan``, ``inf`` or ``None``: none). Split equally over the
        joint's actuators, ``effort_i / m_i`` each.
    actuator_effort : sequence, optional
        Per joint ``None`` or a list of its ``m_i`` per-actuator limits, which replace the
        split (the description's ``actuator_effort``).

    Returns
    -------
    (M,) ndarray
        ``M = sum m_i``.
    """
    m = np.asarray(actuators, dtype=int)
    eff = np.full(m.size, np.nan) if effort is None else np.array(
        [np.nan if x is None else float(x) for x in effort])
    out = np.repeat(np.where(np.isfinite(eff), eff / m, np.inf), m)
    if actuator_effort is not None:
        start = np.concatenate([[0], np.cumsum(m)])
        for i, vals in enumerate(actuator_effort):
            if vals is None or len(vals) == 0:
                continue
            if len(vals) != m[i]:
                raise ValueError(f"joint {i + 1} has {m[i]} actuators but {len(vals)} "
                                 f"per-actuator effort limits {list(vals)}")
            out[start[i]:start[i + 1]] = np.asarray(vals, dtype=float)
    return out


def limits_from_metadata(meta: dict, n: int) -> dict:
    """Per-joint ``lower``, ``upper``, ``effort`` and ``actuator_effort`` from a package's
    ``params.json`` (``limits``: one dict per joint, or a dict by joint name)."""
    limits = meta.get("limits") or [{}] * n
    if isinstance(limits, dict):
        limits = [limits.get(name, {}) for name in meta["joint_names"]]
    return {"lower": [float(lim.get("lower", -np.inf)) for lim in limits],
            "upper": [float(lim.get("upper", np.inf)) for lim in limits],
            "effort": [lim.get("effort") for lim in limits],
            "actuator_effort": [lim.get("actuator_effort") for lim in limits],
            "velocity": [float(lim.get("velocity", np.nan)) for lim in limits]}


def _velocity_limits(velocity, n: int, v_default: float) -> np.ndarray:
    """``(n,)`` velocity limits with ``v_default`` where none is stated (rad/s or m/s)."""
    v = np.full(n, np.nan) if velocity is None else np.array(
        [np.nan if x is None else float(x) for x in velocity])
    return np.where(np.isfinite(v) & (v > 0), v, float(v_default))


def protected_limits(limits, m, tau, u_scale):
    """Per-actuator limits with the protective ``u_scale P_i`` where none is stated.

    Parameters
    ----------
    limits : (M,) ndarray
        Stated limits (:func:`actuator_limits`; ``inf``: none), N m or N.
    m : (n,) array_like of int
        Actuators per joint (``M = sum m``).
    tau : (n,) ndarray
        Torque scale ``P_i`` of each joint (N m or N).
    u_scale : float
        Factor of the protective limit (0: none where nothing is stated).

    Returns
    -------
    list of float or None
        ``M`` limits, or ``None`` when no actuator is limited.
    """
    if u_scale > 0:  # a protective limit where the description gives none
        limits = np.where(np.isfinite(limits), limits, np.repeat(u_scale * tau, m))
    return limits.tolist() if np.any(np.isfinite(limits)) else None


def default_gains(mass_matrix, regressor, theta, actuators, dt, lower=None, upper=None,
                  effort=None, actuator_effort=None, velocity=None, **rule) -> dict:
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
        Joint effort limits (N m or N); ``nan``, ``inf`` or ``None`` entries mean none. Split
        equally over the joint's actuators (:func:`actuator_limits`).
    actuator_effort : sequence, optional
        Per joint ``None`` or its ``m_i`` per-actuator limits (N m or N), replacing the split.
    velocity : (n,) array_like, optional
        Joint velocity limits (rad/s or m/s); ``nan``, ``inf`` or ``None`` entries mean none
        (``v_default`` of the rule then sizes ``e_limit``).
    **rule
        Overrides of :data:`RULE`.

    Returns
    -------
    dict
        ``lam`` (float, 1/s), ``K``, ``Gamma``, ``gamma`` (lists of ``M = sum m_i``,
        joint-major), ``sigma`` (float), ``leak`` (float, 1/s: ``1 / leak_time``, 0 for a
        ``leak_time`` of 0 or infinity), ``step_limit`` (float), ``u_max`` (list of ``M`` or
        ``None``), ``vd_delay`` (float), ``e_limit`` (list of ``n``, rad or m, or ``None``: off),
        ``adapt_limit`` (list of ``n``, rad/s or m/s), and the model figures the rule used: ``D_eff``, ``Y2``,
        ``torque_scale``, ``gravity_scale`` (largest ``|g_i(q)|``, N m or N) and ``tip_lever``
        (largest gravity torque of 1 kg at the last link's origin, N m/kg or N/kg), per joint,
        ``v_max`` (the velocity limits used), ``mu``, ``kappa``, and ``noisy`` (whether
        :data:`RULE_NOISY` applied).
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
    mu, y2, tau, grav, lever = 1.0, np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    z, tip = np.zeros(n), 10 * (n - 1)  # the mass column of the last link
    for q in Q:
        Y0 = np.asarray(regressor(q, z, z, z), dtype=float).reshape(n, -1)
        grav = np.maximum(grav, np.abs(Y0 @ theta))
        lever = np.maximum(lever, np.abs(Y0[:, tip]))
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
    u_max = protected_limits(actuator_limits(m, effort, actuator_effort), m, tau, c["u_scale"])
    v_max = _velocity_limits(velocity, n, c["v_default"])
    v_cap = v_max if c["limit_unstated"] else _velocity_limits(velocity, n, np.inf)
    rep = lambda x: np.repeat(x, m).tolist()  # noqa: E731 - per joint to per actuator
    return {"lam": float(lam), "K": rep(K), "Gamma": rep(Gamma), "gamma": rep(gamma),
            "sigma": float(sigma), "leak": _leak(c["leak_time"]),
            "step_limit": float(c["step_limit"]), "u_max": u_max,
            "vd_delay": float(c["vd_delay"]),
            "e_limit": ((c["v_share"] * v_cap / lam).tolist()
                        if c["v_share"] > 0 and np.isfinite(v_cap).any() else None),
            "adapt_limit": [float(lam * c["e_adapt"])] * n, "v_max": v_max.tolist(),
            "D_eff": d_eff.tolist(), "Y2": y2.tolist(), "torque_scale": tau.tolist(),
            "gravity_scale": grav.tolist(), "tip_lever": lever.tolist(),
            "mu": float(mu), "kappa": float(kappa), "noisy": noisy}


#: Constants of the projection boxes (docs/controller_defaults.md): ``uncertainty`` of the
#: nominal link masses (relative), ``com`` (the centre of mass uncertain within this fraction
#: of the link's radius of gyration), ``friction`` (friction torque or offset within this fraction
#: of the joint's effort), ``motion`` (rad/s or m/s at which viscous friction is sized),
#: ``tool`` (the payload's default reach beyond the last link, as a fraction of the arm's
#: reach), ``margin`` (the former margin, where no size can be derived).
BOUNDS = dict(uncertainty=0.3, com=0.1, friction=0.1, motion=1.0, tool=0.1, margin=0.2)

#: Parameter kinds whose every actuator share is non-negative (masses, diagonal inertias,
#: rotor inertia, friction coefficients); the others get a symmetric margin.
_NONNEGATIVE = ("m", "Ixx", "Iyy", "Izz", "Ia", "fv", "fc")
_GROUPS = (("m",), ("mx", "my", "mz"), ("Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"))
#: Per link kind: the power of the length and the factor of a mass ``m`` within a distance
#: ``r`` of the link frame (``|m c| <= m r``, ``I_xx <= m r^2``, ``|I_xy| <= m r^2 / 2``).
_MASS_TERM = {"m": (0, 1.0), "mx": (1, 1.0), "my": (1, 1.0), "mz": (1, 1.0),
              "Ixx": (2, 1.0), "Iyy": (2, 1.0), "Izz": (2, 1.0),
              "Ixy": (2, 0.5), "Ixz": (2, 0.5), "Iyz": (2, 0.5)}


def payload_bound(capacity, gravity_scale=None, tip_lever=None, gravity=9.81, payload=None):
    """The payload mass bound ``M`` (kg) and the arm's reach ``R`` (m), or ``None`` each.

    Without a stated ``mass_max``, ``M`` is the largest mass at the last link's origin that the
    weakest gravity-loaded joint can hold at its worst configuration with what its own weight
    leaves of its effort, ``min_i max(E_i - G_i, 0.1 E_i) / L_i``; ``R`` is the largest lever
    of that point about a joint axis, ``max_i L_i / |g|``.

    Parameters
    ----------
    capacity : (n,) array_like
        ``E_i``, the joint's stated effort (N m or N; ``nan``: none, the joint bounds no
        payload, and without any stated limit no payload is derived).
    gravity_scale, tip_lever : (n,) array_like, optional
        ``G_i`` (N m or N) and ``L_i`` (N m/kg or N/kg), :func:`default_gains` figures.
    gravity : float
        ``|g|`` (m/s^2).
    payload : dict, optional
        ``mass_max`` (kg), stated by the description.
    """
    mass, reach = (payload or {}).get("mass_max"), None
    if tip_lever is not None and gravity_scale is not None:
        lever = np.asarray(tip_lever, dtype=float)
        loaded = lever > 1e-9 * max(float(lever.max()), 1e-300)
        cap = np.asarray(capacity, dtype=float)
        holds = loaded & np.isfinite(cap)  # only joints with a stated limit bound a payload
        if mass is None and holds.any():
            spare = np.maximum(cap - np.asarray(gravity_scale, dtype=float), 0.1 * cap)
            mass = float(np.min(spare[holds] / lever[holds]))
        if loaded.any() and gravity > 0:
            reach = float(lever.max()) / gravity
    return mass, reach


def _link_sizes(theta, kind, link):
    """Per link ``(mass, radius)``: its nominal mass (kg) and radius of gyration about its
    frame origin, ``sqrt(max(Ixx, Iyy, Izz) / m)`` (m; 0 for a massless link)."""
    sizes = {}
    for lk in dict.fromkeys(link):
        at = {kd: k for k, (kd, l2) in enumerate(zip(kind, link)) if l2 == lk}
        if "m" not in at:
            continue
        m = max(theta[at["m"]], 0.0)
        diag = max((theta[at[kd]] for kd in ("Ixx", "Iyy", "Izz") if kd in at), default=0.0)
        sizes[lk] = (m, float(np.sqrt(max(diag, 0.0) / m)) if m > 0 else 0.0)
    return sizes


def _link_margin(theta, kind, link, c, payload, capacity):
    """Per parameter the margin beyond ``(1 + uncertainty)`` times its nominal value: the
    link's own mass within ``uncertainty`` times its radius, the payload ``(M, r)`` on the
    last link, friction from the joint's effort."""
    out = np.zeros(theta.size)
    sizes = _link_sizes(theta, kind, link)
    last = next((lk for lk in reversed(link) if lk in sizes), None)
    u = c["uncertainty"]
    for k, (kd, lk) in enumerate(zip(kind, link)):
        joint = int(lk) - 1 if lk.isdigit() else 0
        physical = True
        if kd in _MASS_TERM and lk in sizes:
            power, factor = _MASS_TERM[kd]
            m, radius = sizes[lk]
            out[k] = factor * (1 + u) * m * (c["com"] * radius) ** power if power else 0.0
            if lk == last and payload is not None:
                out[k] += factor * payload[0] * payload[1] ** power
            physical = m > 0 or (lk == last and payload is not None)
        elif kd in ("fc", "off"):
            out[k] = c["friction"] * capacity[joint]
        elif kd == "fv":
            out[k] = c["friction"] * capacity[joint] / c["motion"]
        else:
            physical = False
        if not physical:  # a massless link, a rotor inertia: the former margin
            group = next((g for g in _GROUPS if kd in g), (kd,))
            out[k] = c["margin"] * max(abs(theta[j]) for j in range(theta.size)
                                       if kind[j] in group and link[j] == lk)
    return out


def default_bounds(theta, names, actuators, torque_scale, effort=None, actuator_effort=None,
                   gravity_scale=None, tip_lever=None, gravity=9.81, payload=None,
                   uncertainty=None, **constants):
    """Projection boxes ``theta_bounds`` ``(lo, hi)`` of ``(p,)`` and ``p_bounds`` of ``(M,)``.

    Each healthy actuator's ideal share of ``theta`` lies between ``theta / m_i`` and
    ``theta`` (docs/controller_defaults.md), so each box is
    ``[(1+u) min(theta, 0) - d, (1+u) max(theta, 0) + d]`` with ``d`` from a physical set:
    the link's own mass ``(1+u) m_k`` with its centre of mass uncertain within ``com`` times
    its radius of gyration ``rho_k`` (``d`` = ``(1+u) m_k com rho_k`` for first moments,
    ``(1+u) m_k (com rho_k)^2`` for diagonal inertias, half that for products); on the
    last link also a payload of mass ``M`` within ``r`` of its frame (``M``, ``M r``,
    ``M r^2``, ``M r^2/2``; :func:`payload_bound`, ``r`` = ``rho_n + tool R`` unless stated);
    ``friction`` times the joint's effort for Coulomb friction and offsets (over ``motion``
    for viscous friction). Where none applies (a massless link), the former margin. Masses,
    diagonal inertias and friction stay non-negative. ``p_hat_ij`` is held within what the
    joint's other actuators can deliver at their limits (its own limit for a single
    actuator), or ``max(m_i - 1, 1)`` times twice the torque scale where no limit is stated.

    Parameters
    ----------
    theta : (p,) array_like
        Nominal parameters.
    names : sequence of str
        Parameter names (``m_1``, ``mx_1``, ... ``Izz_n``, extras), docs/conventions.md.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    torque_scale : (n,) array_like
        Per-joint torque scale ``P_i`` (N m or N), ``default_gains(...)["torque_scale"]``.
    effort, actuator_effort
        Joint and per-actuator effort limits, as :func:`actuator_limits` takes them.
    gravity_scale, tip_lever : (n,) array_like, optional
        :func:`default_gains` figures, for the payload bound; without them (and without a
        stated payload) the last link gets no payload share.
    gravity : float
        ``|g|`` (m/s^2).
    payload : dict, optional
        ``mass_max`` (kg) and ``reach`` (m: the payload's centre of mass from the last link's
        frame at most), stated by the description.
    uncertainty : float, optional
        Relative uncertainty of the nominal parameters (default ``BOUNDS["uncertainty"]``).
    **constants
        Overrides of :data:`BOUNDS`.

    Returns
    -------
    dict
        ``theta_bounds`` ``(lo, hi)`` lists of ``p``; ``p_bounds`` lists of ``M``; ``payload``
        ``{"mass_max", "reach", "arm_reach"}`` used (kg, m, m; ``None`` where not derived).
    """
    c = {**BOUNDS, **constants}
    if uncertainty is not None:
        c["uncertainty"] = float(uncertainty)
    theta = np.asarray(theta, dtype=float).reshape(-1)
    m = np.asarray(actuators, dtype=int)
    lim = actuator_limits(m, effort, actuator_effort)
    start = np.concatenate([[0], np.cumsum(m)])
    stated = np.array([np.all(np.isfinite(lim[start[i]:start[i + 1]])) for i in range(m.size)])
    tau2 = 2.0 * np.asarray(torque_scale, dtype=float)
    capacity = np.array([lim[start[i]:start[i + 1]].sum() if stated[i] else tau2[i]
                         for i in range(m.size)])
    mass, reach = payload_bound(np.where(stated, capacity, np.nan), gravity_scale, tip_lever,
                                gravity, payload)
    kind = [str(s).rsplit("_", 1)[0] for s in names]
    link = [str(s).rsplit("_", 1)[-1] for s in names]
    sizes = _link_sizes(theta, kind, link)
    last = sizes[max(sizes, key=lambda lk: link.index(lk))] if sizes else (0.0, 0.0)
    r_pay = (payload or {}).get("reach")
    if r_pay is None and reach is not None:
        r_pay = last[1] + c["tool"] * reach
    pay = (mass, r_pay) if mass is not None and r_pay is not None else None
    d = _link_margin(theta, kind, link, c, pay, capacity)
    grow = 1.0 + c["uncertainty"]
    lo = grow * np.minimum(theta, 0.0) - d
    hi = grow * np.maximum(theta, 0.0) + d
    lo = np.where(np.isin(kind, _NONNEGATIVE), 0.0, lo)
    pmax = np.empty(lim.size)
    for i in range(m.size):
        own = lim[start[i]:start[i + 1]]
        if not stated[i]:
            pmax[start[i]:start[i + 1]] = max(m[i] - 1, 1) * tau2[i]
        else:  # what the joint's other actuators deliver at their limits
            pmax[start[i]:start[i + 1]] = own.sum() - own if m[i] > 1 else own
    return {"theta_bounds": (lo.tolist(), hi.tolist()),
            "p_bounds": ((-pmax).tolist(), pmax.tolist()),
            "payload": {"mass_max": mass, "reach": r_pay, "arm_reach": reach}}
