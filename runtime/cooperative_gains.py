"""Default gains of the cooperative controller, computed from the system and its patterns.

The rule (docs/cooperative.md, "Default gains"): with ``D`` the task-space inertia at the initial
estimate and ``dt`` the control period, along the reference samples and over the no-failure
configuration,

- feedback: ``κ = 0.3 / dt`` (1/s), ``λ = κ / 5``, ``K_D,l = κ D_eff,l`` with
  ``D_eff,l = 1 / max (D⁻¹)_ll`` (kg or kg m²), so ``dt · eig(D⁻¹ K_D) ≈ 0.3`` whatever the masses;
- adaptation: each update law closes a loop ``D r̈ ≈ -M r`` with ``M = Σ_j c_j E_(j)ᵀ E_(j)``,
  ``c_j = Γ Σ_k ‖P_k[j,:] Y_x‖²`` (``θ̂``), ``Γρ Σ_k ‖P_k[j,:] Eᵀ‖²`` (``ρ̂``); the scalar gains are
  chosen so that ``max eig(D⁻¹ M) = β``, ``β = 0.1 / dt²`` (1/s²), i.e. the adaptation loops are
  ``√0.1 ≈ 0.3`` rad per control period at their fastest;
- ``K̂`` laws: ``γ`` such that ``max eig(K_D⁻¹ M_K) = β_K`` with ``c_j = γ Σ_k ‖P_k[j,:]‖²``,
  ``β_K = 1`` (relative growth of the feedback gain per second at ``|r| = 1``).

The three gains are multiplied in the blocks of pattern ``k`` by ``w_k = max ‖P_1‖²_F /
max ‖P_k‖²_F`` (maxima along the reference), so that a pattern whose projection is large (poorly
conditioned, yet within ``cond_max``) does not set the pace for all the others. Every sum runs over
all ``N`` patterns, so the effective gains stay the same whether the
controller carries 4 patterns or 2510; the projections ``P_k`` (and so the geometry of the
grasps) enter through ``c_j``. ``Y_x`` is evaluated at the reference's rates and with a unit
acceleration probe, the larger of the two norms.

:func:`default_robustness` sizes the default projection boxes and σ-modification from the
nominal parameters and the reference (docs/cooperative.md, "Bounded estimates under noise").
Part of ``runtime/`` (numpy only; every generated system package carries it in its
``_runtime``), so the generated controller and the oracle of ``reference/`` use one rule.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from . import concurrent_gains as _cg
from . import patterns as _pat

__all__ = ["default_gains", "reference_samples", "loop_rates", "default_robustness",
           "peak_torques", "arm_limits", "default_u_max", "joint_velocity_limits",
           "default_e_limit", "base_box",
           "resolve_robustness", "ROBUST_RULE", "ROBUST_OPTIONS", "V_SCALE"]


def reference_samples(model, reference=None, duration: float = 10.0, xc0=None, q0=None,
                      samples: int = 101):
    """Poses along a reference and the joint positions there.

    Parameters
    ----------
    model : object
        Has ``ik(xc, q0)`` (and ``XC0`` when neither ``reference`` nor ``xc0`` is given).
    reference : (S, n_c) array_like or callable, optional
        Samples of ``x_c``, or ``ref(t)`` returning ``xc`` or ``(xc, xcd, xcdd)``.
    duration : float
        Time span sampled from a callable (s).
    xc0 : (n_c,) array_like, optional
        Single pose used when ``reference`` is None.
    q0 : (nm,) array_like, optional
        Start of the first inverse-kinematics solve.
    samples : int
        Samples of a callable reference.

    Returns
    -------
    xs : (S, n_c, 3) ndarray
        ``(xc, xcd, xcdd)`` per sample (rates zero for plain samples).
    qs : (S, nm) ndarray
    """
    n_c = int(model.N_TASK)
    if reference is None:
        pose = xc0 if xc0 is not None else getattr(model, "XC0", None)
        if pose is None:
            raise ValueError("the controller needs a reference (samples of x_c or a callable) "
                             "or the nominal pose xc0")
        reference = np.asarray(pose, dtype=float).reshape(1, n_c)
    rows = []
    if callable(reference):
        for t in np.linspace(0.0, float(duration), int(samples)):
            val = reference(t)
            if isinstance(val, tuple):
                rows.append(np.stack([np.asarray(v, dtype=float).reshape(n_c) for v in val[:3]],
                                     axis=1))
            else:
                rows.append(np.stack([np.asarray(val, dtype=float).reshape(n_c),
                                      np.zeros(n_c), np.zeros(n_c)], axis=1))
    else:
        arr = np.atleast_2d(np.asarray(reference, dtype=float))
        if arr.shape[1] != n_c:
            raise ValueError(f"reference samples have {arr.shape[1]} columns, the task has "
                             f"{n_c} coordinates")
        rows = [np.stack([x, np.zeros(n_c), np.zeros(n_c)], axis=1) for x in arr]
    xs = np.asarray(rows)
    qs, q = [], q0
    for x in xs[:, :, 0]:
        q = np.asarray(model.ik(x, q), dtype=float)
        qs.append(q)
    return xs, np.asarray(qs)


def loop_rates(E, P, D, Y, weights=None):
    """``max eig(D⁻¹ M)`` for unit gains: ``(theta, rho, K)`` loops at one state.

    Parameters
    ----------
    E : (nm, n_c) ndarray
    P : (N, nm, n_c) ndarray
    D : (n_c, n_c) ndarray
        Task inertia (or ``K_D`` for the ``K̂`` loop, the caller's choice).
    Y : (n_c, p) ndarray
    weights : (N,) ndarray, optional
        Pattern weights ``w_k`` (default ones).
    """
    if weights is not None:
        P = P * np.sqrt(weights)[:, None, None]
    PY = np.einsum("kjc,cp->kjp", P, Y)
    c_th = np.sum(PY ** 2, axis=(0, 2))
    c_rho = np.sum(np.einsum("kjc,ic->kji", P, E) ** 2, axis=(0, 2))
    c_K = np.sum(P ** 2, axis=(0, 2))
    out = []
    for c in (c_th, c_rho, c_K):
        M = np.einsum("j,jc,jd->cd", c, E, E)
        out.append(float(np.max(np.real(np.linalg.eigvals(np.linalg.solve(D, M))))))
    return out


def default_gains(model, theta0, xs, qs, masks, dt: float, cond_max: Optional[float] = None,
                  kappa_dt: float = 0.3, beta_dt2: float = 0.1, beta_rho_dt2: float = 0.3,
                  beta_K: float = 100.0, e0: float = 0.1, columns=None) -> dict:
    """Gains from the rule of the module docstring.

    Parameters
    ----------
    model : object
        ``E``, ``task_regressor``, ``task_inertia``.
    theta0 : (p,) ndarray
        Initial estimate of the standard parameters (the inertia used for the scaling).
    xs, qs : ndarray
        From :func:`reference_samples`.
    masks : (N, nm) ndarray
        Healthy masks of the controller's patterns.
    dt : float
        Control period (s).
    cond_max : float, optional
        Guard of the projections (as in the controller).
    kappa_dt, beta_dt2, beta_K : float
        ``κ dt``, ``β dt²`` and ``β_K``.
    columns : sequence of int, optional
        The columns of ``Y_x`` the controller's regressor keeps (the base regressor ``Y_b``
        of docs/cooperative.md, "Base parameters"); default all.

    Returns
    -------
    dict
        ``lam``, ``K`` (n_c,), ``Gamma``, ``Gamma_rho``, ``gamma`` (scalars), and the scalings
        found (``D_eff``, ``rates``).
    """
    kappa = kappa_dt / dt
    beta = beta_dt2 / dt ** 2
    n_c = int(model.N_TASK)
    Ds, dinv = [], []
    for x, q in zip(xs, qs):
        D = np.asarray(model.task_inertia(x[:, 0], q, theta0), dtype=float)
        Ds.append(D)
        dinv.append(np.diag(np.linalg.inv(D)))
    d_eff = 1.0 / np.max(dinv, axis=0)
    K = kappa * d_eff
    Ps = []
    for x, q in zip(xs, qs):
        P, _, _ = _pat.projections(np.asarray(model.E(x[:, 0], q), dtype=float), masks, cond_max)
        Ps.append(P)
    pmax = np.max([np.sum(P ** 2, axis=(1, 2)) for P in Ps], axis=0)     # (N,)
    weights = pmax[0] / pmax
    worst = np.zeros(3)
    lam = kappa / 5.0
    probe = np.full(n_c, lam * lam * e0)
    for (x, q), D in zip(zip(xs, qs), Ds):
        xc, xcd, xcdd = x[:, 0], x[:, 1], x[:, 2]
        E = np.asarray(model.E(xc, q), dtype=float)
        P, _, _ = _pat.projections(E, masks, cond_max)
        for vd in (xcdd, probe):
            Y = np.asarray(model.task_regressor(xc, xcd + lam * e0, q, xcd + lam * e0, vd),
                           dtype=float)
            if columns is not None:
                Y = Y[:, list(columns)]
            th, rh, _ = loop_rates(E, P, D, Y, weights)
            worst[0], worst[1] = max(worst[0], th), max(worst[1], rh)
        worst[2] = max(worst[2], loop_rates(E, P, np.diag(K), Y, weights)[2])
    return {"lam": lam, "K": K, "Gamma": beta / worst[0],
            "Gamma_rho": beta_rho_dt2 / dt ** 2 / worst[1], "gamma": beta_K / worst[2],
            "pattern_weights": weights,
            "D_eff": d_eff, "rates": worst}


#: Constants of :func:`default_robustness` (docs/cooperative.md, "Bounded estimates under noise").
ROBUST_RULE = {"theta_scale": 1.5, "theta_rel": 0.2, "theta_abs": 0.02, "p_scale": 2.0,
               "e_sigma": 3e-5, "leak_time": 100.0, "K_leak_time": 10.0}


def peak_torques(model, theta, xs, qs, masks=None, cond_max=None) -> np.ndarray:
    """``max |E (EᵀE)⁻¹ Y_x θ|`` per actuator along the samples (N m), ``(nm,)``.

    The failure-free minimum-norm joint torques at the reference's rates (gravity included).
    With ``masks`` (``(N, nm)`` healthy masks) the largest over those patterns of
    ``|P_k Y_x θ|`` (the projections of :func:`runtime.patterns.projections`, guarded at
    ``cond_max``): the torque each actuator is asked for when the others of a pattern have
    failed, stuck torques aside.
    """
    peak = np.zeros(int(model.N_JOINTS))
    for x, q in zip(xs, qs):
        xc, xcd, xcdd = x[:, 0], x[:, 1], x[:, 2]
        E = np.asarray(model.E(xc, q), dtype=float)
        Y = np.asarray(model.task_regressor(xc, xcd, q, xcd, xcdd), dtype=float)
        if masks is None:
            tau = np.abs(E @ np.linalg.solve(E.T @ E, Y @ theta))
        else:
            P = _pat.projections(E, masks, cond_max)[0]
            tau = np.max(np.abs(P @ (Y @ theta)), axis=0)
        peak = np.maximum(peak, tau)
    return peak


def arm_limits(model) -> np.ndarray:
    """The arms' effort limit of every actuator, arm-major (N m | N; ``inf``: none stated).

    One actuator per joint, so the concurrent rule's
    :func:`~.concurrent_gains.actuator_limits` with ``m_i = 1``: the description's
    per-actuator limit where given (``ACTUATOR_EFFORT``: per joint ``None`` or one value),
    else the joint's ``EFFORT_LIMITS``; a model without them states none.

    Parameters
    ----------
    model : object
        ``N_JOINTS``; optionally ``EFFORT_LIMITS`` ``(nm,)`` and ``ACTUATOR_EFFORT``.

    Returns
    -------
    (nm,) ndarray
    """
    nm = int(model.N_JOINTS)
    effort = getattr(model, "EFFORT_LIMITS", None)
    per = getattr(model, "ACTUATOR_EFFORT", None)
    return _cg.actuator_limits([1] * nm, None if effort is None else list(effort), per)


def default_u_max(model, xs, qs, masks=None, cond_max=None, u_scale=None):
    """The default saturation of the cooperative controller, ``(nm,)`` N m | N, or ``None``.

    The concurrent rule's (:func:`~.concurrent_gains.protected_limits`, docs/cooperative.md
    "Torque and speed limits"): each actuator at the arms' effort limit
    (:func:`arm_limits`); where the description states none, ``u_scale`` times its torque
    scale ``P_j``, ``u_scale`` the concurrent rule's (5). ``P_j`` is the largest torque
    actuator ``j`` is asked for along the reference (gravity included, stuck torques aside)
    with no failure or any single one (:func:`peak_torques` over those of ``masks``): the
    concurrent rule gives each of a joint's actuators five times the joint's torque scale,
    which is what it carries alone when its partner fails; here the partners are the other
    actuators holding the object.

    Parameters
    ----------
    model : object
        As :func:`peak_torques` and :func:`arm_limits`.
    xs, qs : ndarray
        From :func:`reference_samples`.
    masks : (N, nm) ndarray, optional
        Healthy masks of the controller's patterns (those with at most one failure are
        used); default the no-failure one only.
    cond_max : float, optional
        Guard of the projections (as in the controller).
    u_scale : float, optional
        Default ``concurrent_gains.RULE["u_scale"]``; 0: no protective limit.

    Returns
    -------
    (nm,) ndarray or None
        ``None`` when no actuator is limited.
    """
    c = float(_cg.RULE["u_scale"] if u_scale is None else u_scale)
    limits = arm_limits(model)
    single = None if masks is None else np.asarray(masks)[
        np.sum(1.0 - np.asarray(masks), axis=1) <= 1]
    tau = peak_torques(model, np.asarray(model.THETA, dtype=float), xs, qs, single, cond_max) \
        if c > 0 and not np.all(np.isfinite(limits)) else np.zeros(limits.size)
    out = _cg.protected_limits(limits, np.ones(limits.size, dtype=int), tau, c)
    return None if out is None else np.asarray(out, dtype=float)


#: Fraction of the velocity limits the loop may ask for (:func:`default_e_limit`).
V_SCALE = 0.5


def joint_velocity_limits(model, xs=None, qs=None, v_default=None) -> np.ndarray:
    """The joints' velocity limits ``(nm,)`` (rad/s | m/s), arm-major, with the default rule's.

    The arms' stated limits (``VELOCITY_LIMITS``, ``inf``: none) and, for every joint that
    states none, the concurrent rule's ``v_default`` (``concurrent_gains.RULE``, 2 rad/s),
    as the concurrent controller sizes its ``e_limit`` (docs/cooperative.md, "Torque and speed
    limits"). Given reference samples, a default limit is raised to twice the joint's peak
    speed along the reference, ``2 max |E_(j) ẋ_ref|``, where that is more: a default never
    refuses a reference (a stated limit does, :func:`default_e_limit`), and the reference
    leaves at least half of it to the transient.

    Parameters
    ----------
    model : object
        ``N_JOINTS``; optionally ``VELOCITY_LIMITS`` ``(nm,)``; ``E`` with samples.
    xs, qs : ndarray, optional
        From :func:`reference_samples`.
    v_default : float, optional
        Default ``concurrent_gains.RULE["v_default"]``; ``inf``: no default (joints without a
        stated limit stay unlimited).

    Returns
    -------
    (nm,) ndarray
        ``inf`` only where neither a limit is stated nor ``v_default`` is finite.
    """
    nm = int(model.N_JOINTS)
    v = np.full(nm, float(_cg.RULE["v_default"] if v_default is None else v_default))
    if xs is not None and np.all(np.isfinite(v)):
        for x, q in zip(xs, qs):
            E = np.asarray(model.E(x[:, 0], q), dtype=float)
            v = np.maximum(v, 2.0 * np.abs(E @ x[:, 1]))
    vmax = getattr(model, "VELOCITY_LIMITS", None)
    vmax = np.full(nm, np.inf) if vmax is None else np.asarray(vmax, dtype=float).reshape(nm)
    return np.where(np.isfinite(vmax) & (vmax > 0), vmax, v)


def default_e_limit(model, xs, qs, lam, v_scale: float = V_SCALE, v_default=None):
    """The default velocity-limited error ``(n_c,)`` (m | rad), or ``None``.

    With the joints' velocity limits ``v_max,j`` (:func:`joint_velocity_limits`: the arms'
    stated ones, the concurrent rule's ``v_default`` = 2 rad/s where none is stated, or twice
    the reference's peak joint speed where that is more): with
    ``r → 0`` the loop asks for ``|ė_c| ≤ λ_c e_limit,c = β``, so the joints move at most
    ``|E_(j) ẋ_ref| + β Σ_c |E_jc|``; ``β`` is the largest rate (m/s | rad/s, one for every
    coordinate) that keeps ``β Σ_c |E_jc|`` within ``v_scale`` of the speed the reference
    leaves, ``v_max,j − |E_(j) ẋ_ref|``, along the reference samples for every limited joint
    (half of it: the other half is the transient's overshoot). ``e_limit = β / λ``.

    Parameters
    ----------
    model : object
        ``E``, ``N_JOINTS``; optionally ``VELOCITY_LIMITS`` ``(nm,)``.
    xs, qs : ndarray
        From :func:`reference_samples`.
    lam : (n_c,) array_like
        ``λ`` of the controller (1/s).
    v_scale : float
        Fraction of the limits.
    v_default : float, optional
        Limit of the joints that state none (rad/s | m/s); default the concurrent rule's
        ``v_default``; ``inf``: those joints unlimited.

    Returns
    -------
    (n_c,) ndarray or None
        ``None`` when no joint is limited (``v_default = inf`` and no stated limit).

    Raises
    ------
    ValueError
        The reference alone asks a joint for its stated velocity limit or more.
    """
    vmax = joint_velocity_limits(model, xs, qs, v_default)
    lim = np.isfinite(vmax)
    if not np.any(lim):
        return None
    beta = np.inf
    for x, q in zip(xs, qs):
        E = np.asarray(model.E(x[:, 0], q), dtype=float)
        room = v_scale * (vmax[lim] - np.abs(E @ x[:, 1])[lim])
        if np.any(room <= 0):
            j = int(np.flatnonzero(lim)[np.argmin(room)])
            raise ValueError(f"the reference asks joint {j} for {abs(E[j] @ x[:, 1]):.3g}, at "
                             f"or beyond its velocity limit {vmax[j]:.3g}")
        beta = min(beta, float(np.min(room / np.sum(np.abs(E[lim]), axis=1))))
    return beta / np.asarray(lam, dtype=float)


def default_robustness(model, xs, qs, lam, u_max=None, **rule) -> dict:
    """Default projection boxes and leakages of the cooperative controller.

    From the nominal parameters ``θ`` (``model.THETA``) and the reference samples:

    - ``theta_bounds``: component ``k`` of every block ``θ̂_jk`` within
      ``[θs·min(θ_k, 0) − m_k, θs·max(θ_k, 0) + m_k]``, ``m_k = θr |θ_k| + θa ‖θ‖_∞``: the
      ideal values (``θ`` in the active block, 0 elsewhere) lie inside, true parameters up to
      ``θs`` times the nominal ones are reachable, nominal zeros can move;
    - ``p_bounds``: ``ρ̂`` entries of stuck actuator ``i`` within ``±u_max,i`` when a saturation
      is given (an actuator cannot be stuck beyond what it can produce), else
      ``±ps · max_i P_i`` with ``P_i`` the failure-free peak torque (:func:`peak_torques`);
    - ``sigma``: ``λ e_σ min_j ‖E_(j)‖ / max_i P_i``. At the leakage's equilibrium
      ``E P_k[j,:]ᵀ s_j = σ ρ̂_jk`` with ``s_j = E_(j) r`` and ``‖P_k Eᵀ‖ ≈ 1``, so
      ``|r| ≲ σ |ρ̂| / ‖E_(j)‖`` and the steady position error it causes stays near ``e_σ``
      (m, rad) for ``|ρ̂| ≤ max P`` (``ρ̂`` leaks at ``σ Γρ``);
    - ``theta_leak``: ``1 / T_θ`` (1/s), ``T_θ`` = ``leak_time``: every ``θ̂_jk`` relaxes towards
      its initial value (``θ̂(0)`` in the no-failure block, 0 elsewhere) with the time constant
      ``T_θ``, whatever ``Γ`` (whose entries, scaled to the regressor, are far too small for
      ``σ Γ`` to act within hours). ``T_θ`` is long against the adaptation (seconds along the
      reference) so the bias it adds stays small, and short against an operating shift so that
      an estimate pushed by noise settles within minutes instead of drifting;
    - ``K_leak``: ``1 / T_K`` (1/s), ``T_K`` = ``K_leak_time``: every ``K̂_jk`` relaxes towards
      ``K̂(0)`` (``K_D`` in the no-failure block, 0 elsewhere). The ``K̂`` laws are quadratic in
      ``r`` and integrate the noise variance; summed over the blocks, their drift raises the
      loop gain past the sampled-loop limit (dual_puma560 at 1e-4 / 1e-2 diverged after 58 s
      with the former ``σ γ``, a time constant of 1160 s there). Any ``K̂ > 0`` is an ideal
      value, so pulling the gains back costs only the extra feedback they would have added.

    Parameters
    ----------
    model : object
        ``E``, ``task_regressor``, ``THETA``, ``N_JOINTS``.
    xs, qs : ndarray
        From :func:`reference_samples`.
    lam : (n_c,) array_like
        ``λ`` of the controller (1/s); its smallest entry is used.
    u_max : float or (nm,) array_like, optional
    **rule
        Overrides of :data:`ROBUST_RULE`: ``theta_scale`` (θs), ``theta_rel`` (θr),
        ``theta_abs`` (θa), ``p_scale`` (ps), ``e_sigma`` (e_σ), ``leak_time`` (T_θ, s),
        ``K_leak_time`` (T_K, s).

    Returns
    -------
    dict
        ``theta_bounds`` ((p,), (p,)), ``p_bounds`` ((nm,), (nm,)), ``sigma`` (float),
        ``theta_leak``, ``K_leak`` (float, 1/s), ``peak`` ((nm,) N m).
    """
    bad = set(rule) - set(ROBUST_RULE)
    if bad:
        raise ValueError(f"unknown rule constant(s) {sorted(bad)}, expected {sorted(ROBUST_RULE)}")
    c = {**ROBUST_RULE, **rule}
    theta_scale, theta_rel, theta_abs = c["theta_scale"], c["theta_rel"], c["theta_abs"]
    p_scale, e_sigma = c["p_scale"], c["e_sigma"]
    theta = np.asarray(model.THETA, dtype=float).reshape(-1)
    margin = theta_rel * np.abs(theta) + theta_abs * np.max(np.abs(theta))
    lo = theta_scale * np.minimum(theta, 0.0) - margin
    hi = theta_scale * np.maximum(theta, 0.0) + margin
    peak = peak_torques(model, theta, xs, qs)
    nm = peak.size
    if u_max is not None:
        pb = np.broadcast_to(np.asarray(u_max, dtype=float), (nm,)).copy()
    else:
        pb = np.full(nm, p_scale * float(np.max(peak)))
    e_row = min(float(np.min(np.linalg.norm(np.asarray(model.E(x[:, 0], q), dtype=float),
                                            axis=1))) for x, q in zip(xs, qs))
    sigma = float(np.min(lam)) * e_sigma * e_row / float(np.max(peak))
    for key in ("leak_time", "K_leak_time"):
        if not c[key] > 0:
            raise ValueError(f"{key} = {c[key]!r} must be positive")
    return {"theta_bounds": (lo, hi), "p_bounds": (-pb, pb), "sigma": sigma,
            "theta_leak": 1.0 / float(c["leak_time"]),
            "K_leak": 1.0 / float(c["K_leak_time"]), "peak": peak}


#: The options :func:`default_robustness` sizes, as the controllers' keywords.
ROBUST_OPTIONS = ("theta_bounds", "p_bounds", "sigma", "theta_leak", "K_leak")


def resolve_robustness(model, xs, qs, lam, u_max, base_map, given: dict):
    """The values of the :data:`ROBUST_OPTIONS` a controller runs with.

    ``given`` maps each option to its keyword value: ``"auto"`` takes the size of
    :func:`default_robustness` (the ``θ̂`` box mapped by :func:`base_box` when ``base_map`` is
    given), any other value is kept as it is.

    Returns
    -------
    (dict, dict or None)
        The values by option, and the rule's :func:`default_robustness` (``None`` when no
        option is ``"auto"``).

    Raises
    ------
    ValueError
        A string other than ``"auto"``.
    """
    auto = [v for v in given.values() if isinstance(v, str)]
    if any(v != "auto" for v in auto):
        raise ValueError(f"{', '.join(ROBUST_OPTIONS[:-1])} and {ROBUST_OPTIONS[-1]} take "
                         f"values, None/0 or 'auto', not {auto}")
    if not auto:
        return dict(given), None
    d = default_robustness(model, xs, qs, lam, u_max)
    if base_map is not None:
        d["theta_bounds"] = base_box(base_map, *d["theta_bounds"])
    return {k: d[k] if isinstance(v, str) else v for k, v in given.items()}, d


def base_box(base_map, lo, hi):
    """The box of ``θ_b = K θ`` over the box ``lo <= θ <= hi`` (interval image, per row).

    ``K⁺ lo + K⁻ hi <= θ_b <= K⁺ hi + K⁻ lo`` with ``K⁺ = max(K, 0)``, ``K⁻ = min(K, 0)``:
    every standard vector of the box maps inside, so the ideal values of the box (``θ`` in the
    active block, 0 elsewhere) stay inside it in base coordinates (docs/cooperative.md,
    "Base parameters").

    Parameters
    ----------
    base_map : (p_b, p) array_like
        ``K``.
    lo, hi : (p,) array_like
        The box of the standard parameters.

    Returns
    -------
    (p_b,) ndarray, (p_b,) ndarray
    """
    K = np.asarray(base_map, dtype=float)
    lo, hi = (np.broadcast_to(np.asarray(b, dtype=float), (K.shape[1],)) for b in (lo, hi))
    kp, kn = np.maximum(K, 0.0), np.minimum(K, 0.0)
    return kp @ lo + kn @ hi, kp @ hi + kn @ lo
