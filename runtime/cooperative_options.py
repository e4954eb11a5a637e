"""The keywords of the cooperative controller, resolved once for the generated class and the oracle.

:func:`resolve_options` turns the constructor keywords of the generated
``CooperativeController`` (:mod:`.cooperative`) and of the numpy oracle
(``reference.cooperative_controller.NumpyCooperativeController``) into the values both run
with: the reference samples, the pattern selection (:mod:`.patterns`), the default gains and
pattern weights of the rule (:mod:`.cooperative_gains`) for what is left out, the robustness
options (``"auto"`` sizes, ``None``/0 off) and the validation of every value. Neither the
arithmetic of the law nor the state is here: each controller keeps its own (docs/cooperative.md
of failsafe-dyn). Numpy and the standard library only.
"""

from __future__ import annotations

import numpy as np

from . import cooperative_gains as rule
from . import patterns as pat

__all__ = ["GAINS", "positive_gain", "resolve_options"]

#: The gains a caller may leave out (the rule's :func:`~.cooperative_gains.default_gains`).
GAINS = ("lam", "K", "Gamma", "Gamma_rho", "gamma")


def positive_gain(value, shape, name: str) -> np.ndarray:
    """A finite positive gain: scalar, per actuator ``(nm,)``, per component, or full.

    Parameters
    ----------
    value : float or array_like
    shape : (int, int)
        ``(rows, columns)`` of the result; a ``(rows,)`` value is taken per row.
    name : str
        For the error message.

    Returns
    -------
    ndarray of ``shape``

    Raises
    ------
    ValueError
        A shape that does not broadcast, or an entry that is not finite and positive.
    """
    a = np.asarray(value, dtype=float)
    nm, last = shape
    if a.ndim == 1 and a.shape[0] == nm and nm != last:
        a = a[:, None]
    try:
        out = np.broadcast_to(a, shape).copy()
    except ValueError:
        raise ValueError(f"{name} of shape {a.shape} fits neither a scalar, ({nm},) per "
                         f"actuator, ({last},) per component nor ({nm}, {last})") from None
    if not np.all(np.isfinite(out)) or np.any(out <= 0):
        raise ValueError(f"{name} must be finite and positive")
    return out


def _patterns(model, out: dict, nm: int, n_c: int, kw: dict) -> None:
    """Reference samples and the pattern selection along them, into ``out``."""
    out["max_failures"] = nm - n_c if kw["max_failures"] is None else int(kw["max_failures"])
    xs, qs = rule.reference_samples(model, kw["reference"], kw["reference_duration"],
                                    kw["xc0"], kw["q0"])
    E_s = [np.asarray(model.E(x, q), dtype=float) for x, q in zip(xs[:, :, 0], qs)]
    out["patterns"], out["excluded_patterns"] = pat.select_patterns(
        E_s, out["max_failures"], out["cond_max"], kw["patterns"])
    out["masks"] = pat.pattern_masks(out["patterns"], nm)
    out["N"] = len(out["patterns"])
    out["xs"], out["qs"] = xs, qs


def _gains(model, out: dict, theta_std, base_columns, sizes, kw: dict) -> None:
    """The gains and pattern weights (the rule's where left out), checked, into ``out``."""
    nm, n_c, p = sizes
    given = {k: kw[k] for k in GAINS}
    weights = kw["pattern_weights"]
    out["default_gains"] = None
    if any(v is None for v in given.values()):
        d = out["default_gains"] = rule.default_gains(
            model, theta_std, out["xs"], out["qs"], out["masks"], out["dt"], out["cond_max"],
            columns=base_columns)
        given = {k: d[k] if v is None else v for k, v in given.items()}
        if weights is None:
            weights = d["pattern_weights"]
    if weights is None:
        weights = np.ones(out["N"])
    out["pattern_weights"] = positive_gain(weights, (1, out["N"]), "pattern_weights")[0]
    for name, shape in (("lam", (1, n_c)), ("K", (1, n_c)), ("Gamma", (nm, p)),
                        ("Gamma_rho", (nm, nm)), ("gamma", (nm, n_c))):
        g = positive_gain(given[name], shape, name)
        out[name] = g[0] if shape[0] == 1 else g


def _box(bounds, n: int):
    """``None`` or ``(lo (n,), hi (n,))`` of a box given as scalars or arrays."""
    if bounds is None:
        return None
    lo, hi = bounds
    return tuple(np.broadcast_to(np.asarray(b, dtype=float), (n,)).copy() for b in (lo, hi))


def _e_limit(model, out: dict, value):
    """``None`` or the velocity-limited error ``(n_c,)``: ``"auto"`` the rule's
    (:func:`~.cooperative_gains.default_e_limit`), a value checked positive."""
    if isinstance(value, str):
        if value != "auto":
            raise ValueError(f"e_limit takes values, None or 'auto', not {value!r}")
        return rule.default_e_limit(model, out["xs"], out["qs"], out["lam"])
    if value is None:
        return None
    a = np.broadcast_to(np.asarray(value, dtype=float), out["lam"].shape).copy()
    if np.any(np.isnan(a)) or np.any(a <= 0):
        raise ValueError("e_limit must be positive")
    return a


def _options(model, out: dict, base_map, sizes, kw: dict) -> None:
    """Robustness options (``"auto"`` resolved), the other options, checked, into ``out``."""
    nm, _, p = sizes
    u_max = kw["u_max"]
    if isinstance(u_max, str):
        if u_max != "auto":
            raise ValueError(f"u_max takes values, None or 'auto', not {u_max!r}")
        u_max = rule.default_u_max(model, out["xs"], out["qs"], out["masks"], out["cond_max"])
    if u_max is not None:
        u_max = np.broadcast_to(np.asarray(u_max, dtype=float), (nm,)).copy()
        if np.any(np.isnan(u_max)) or np.any(u_max <= 0):
            raise ValueError("u_max must be positive")
    out["u_max"] = u_max
    out["e_limit"] = _e_limit(model, out, kw["e_limit"])
    robust, out["default_robustness"] = rule.resolve_robustness(
        model, out["xs"], out["qs"], out["lam"], u_max, base_map,
        {k: kw[k] for k in rule.ROBUST_OPTIONS})
    out["theta_bounds"] = _box(robust["theta_bounds"], p)
    out["p_bounds"] = _box(robust["p_bounds"], nm)
    K_max = kw["K_max"]
    if K_max is not None and not float(K_max) >= 1.0:
        raise ValueError(f"K_max = {K_max!r} must be at least 1 (or None)")
    out["K_max"] = None if K_max is None else float(K_max)
    for name, x in (("sigma", robust["sigma"]), ("theta_leak", robust["theta_leak"]),
                    ("K_leak", robust["K_leak"]), ("deadzone", kw["deadzone"]),
                    ("vd_delay", kw["vd_delay"])):
        if not float(x) >= 0:
            raise ValueError(f"{name} = {x!r} must be non-negative")
        out[name] = float(x)


def resolve_options(model, theta_std, base_map=None, base_columns=None, p=None, **kw) -> dict:
    """The values a cooperative controller runs with, from its constructor keywords.

    Parameters
    ----------
    model : object
        ``E(xc, q)``, ``ik(xc, q0)``, ``task_inertia``, ``task_regressor``, ``N_TASK``,
        ``N_JOINTS`` (a generated system package or the reference's model).
    theta_std : (p_std,) array_like
        Standard parameters the default gains are computed at.
    base_map : (p, p_std) array_like, optional
        ``K`` of ``θ_b = K θ`` (the ``"auto"`` ``θ̂`` box is mapped by it).
    base_columns : sequence of int, optional
        Independent columns of ``Y_x`` (the default gains use them).
    p : int, optional
        Number of estimated parameters (default ``len(theta_std)``).
    **kw
        Every keyword of the controllers: ``dt``, ``cond_max``, ``max_failures``,
        ``patterns``, ``pattern_weights``, ``reference``, ``reference_duration``, ``xc0``,
        ``q0``, the :data:`GAINS`, the robustness options (``theta_bounds``, ``p_bounds``,
        ``sigma``, ``theta_leak``, ``K_leak``), ``K_max``, ``deadzone``, ``u_max``
        (``"auto"``: the arms' effort limits, :func:`~.cooperative_gains.default_u_max`),
        ``e_limit`` (``"auto"``: from the arms' velocity limits, 2 rad/s where none is
        stated, :func:`~.cooperative_gains.default_e_limit`) and ``vd_delay``; their meaning in the
        controllers' docstrings.

    Returns
    -------
    dict
        ``dt`` (s), ``cond_max``, ``max_failures``, ``xs`` ``(S, n_c, 3)`` and ``qs``
        ``(S, nm)`` (the reference samples), ``patterns``, ``excluded_patterns``, ``masks``
        ``(N, nm)``, ``N``, ``default_gains`` (``None`` when every gain is given),
        ``pattern_weights`` ``(N,)``, ``lam`` and ``K`` ``(n_c,)``, ``Gamma`` ``(nm, p)``,
        ``Gamma_rho`` ``(nm, nm)``, ``gamma`` ``(nm, n_c)`` (not yet times the weights),
        ``u_max`` (``None`` or ``(nm,)``), ``e_limit`` (``None`` or ``(n_c,)``),
        ``theta_bounds`` (``None`` or ``(lo, hi)`` of
        ``(p,)``), ``p_bounds`` (``None`` or of ``(nm,)``), ``default_robustness``, ``K_max``
        (``None`` or the factor on ``K``), ``sigma``, ``theta_leak``, ``K_leak``,
        ``deadzone``, ``vd_delay`` (floats).

    Raises
    ------
    ValueError
        A value out of its range or of the wrong shape.
    """
    nm, n_c = int(model.N_JOINTS), int(model.N_TASK)
    p = len(theta_std) if p is None else int(p)
    out = {"dt": float(kw["dt"]), "cond_max": float(kw["cond_max"])}
    if not out["cond_max"] > 1.0:
        raise ValueError(f"cond_max = {kw['cond_max']!r} must exceed 1")
    if not out["dt"] > 0:
        raise ValueError(f"dt = {kw['dt']!r} must be positive")
    _patterns(model, out, nm, n_c, kw)
    _gains(model, out, theta_std, base_columns, (nm, n_c, p), kw)
    _options(model, out, base_map, (nm, n_c, p), kw)
    return out
