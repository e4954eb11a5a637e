"""Controller gains: the robot's defaults, and suggestions along a given reference.

:func:`robot_defaults` applies the default rule of :mod:`runtime.concurrent_gains`
(docs/controller_defaults.md) to a simulated robot; the shipped scenarios use it.
:func:`suggest_gains` is the older trajectory-based suggestion, kept for studies:

Gain suggestions that scale with each joint's effective inertia and regressor size.

At a control period ``dt`` the sampled loop stays well damped while
``dt * eig(D^-1 sum_j K_ij)`` is a fraction of one, and the adaptation loops of joint ``i``
oscillate at about ``sqrt(m_i Gamma_i ||Y_i||^2 / D_eff,i)`` and ``sqrt(m_i gamma_i / D_eff,i)``
with ``D_eff,i = 1 / (D^-1)_ii``. Setting, per actuator of joint ``i``,

    K_ij     = kappa  * D_eff,i / m_i
    Gamma_ij = beta   * D_eff,i / (m_i ||Y_i||^2_max)
    gamma_ij = beta_p * D_eff,i / m_i

with the smallest ``D_eff,i`` and the largest ``||Y_i||^2`` met along the reference makes every
joint equally fast (``kappa`` in 1/s, ``beta`` and ``beta_p`` in 1/s^2), from a 3-link arm to a
PUMA wrist whose link inertias are five orders of magnitude smaller than the shoulder's.
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from runtime.concurrent_gains import actuator_limits, default_bounds, default_gains

from .arm.plant import joint_of_actuator

__all__ = ["suggest_gains", "loop_speed", "robot_defaults", "controller_options", "robot_limits",
           "robot_velocity_limits",
           "robot_actuator_limits", "robot_bound_inputs", "scenario_options"]


def _samples(trajectory: Callable, duration: float, samples: int):
    return [trajectory(t) for t in np.linspace(0.0, duration, samples)]


def suggest_gains(mass_matrix: Callable, regressor: Callable, trajectory: Callable,
                  actuators: Sequence[int], duration: float, kappa: float = 300.0,
                  beta: float = 1e5, beta_p: float = 1e4, samples: int = 300) -> dict:
    """Per-actuator ``K``, ``Gamma``, ``gamma`` lists (joint-major) from the rule above.

    Parameters
    ----------
    mass_matrix : callable
        ``D(q) -> (n, n)`` (true or nominal parameters).
    regressor : callable
        ``Y(q, qd, v, vd) -> (n, p)``.
    trajectory : callable
        ``traj(t) -> (q_ref, qd_ref, qdd_ref)``.
    actuators : sequence of int
        ``(m_1, ..., m_n)``.
    duration : float
        Reference length sampled (s).
    kappa, beta, beta_p : float
        Loop speeds, see the module docstring.
    samples : int
        Number of reference samples.

    Returns
    -------
    dict
        ``{"K": [...], "Gamma": [...], "gamma": [...], "D_eff": [...], "Y2": [...]}``.
    """
    dinv, y2 = [], []
    for q, qd, qdd in _samples(trajectory, duration, samples):
        dinv.append(np.diag(np.linalg.inv(mass_matrix(q))))
        y2.append(np.sum(np.asarray(regressor(q, qd, qd, qdd)) ** 2, axis=1))
    d_eff = 1.0 / np.max(dinv, axis=0)
    y2max = np.max(y2, axis=0)
    m = np.asarray(actuators, dtype=float)
    per = np.repeat
    return {"K": per(kappa * d_eff / m, actuators).tolist(),
            "Gamma": per(beta * d_eff / (m * y2max), actuators).tolist(),
            "gamma": per(beta_p * d_eff / m, actuators).tolist(),
            "D_eff": d_eff.tolist(), "Y2": y2max.tolist()}


def loop_speed(mass_matrix: Callable, trajectory: Callable, actuators: Sequence[int], K,
               duration: float, samples: int = 300) -> float:
    """``max_t max |eig(D(q_ref)^-1 diag(sum_j K_ij))|`` (1/s); times ``dt`` it should stay
    below about 0.5."""
    K = np.asarray(K, dtype=float)
    joint_of = joint_of_actuator(actuators)
    ksum = np.bincount(joint_of, weights=K, minlength=len(actuators))
    worst = 0.0
    for q, _, _ in _samples(trajectory, duration, samples):
        ev = np.linalg.eigvals(np.linalg.solve(mass_matrix(q), np.diag(ksum)))
        worst = max(worst, float(np.max(np.abs(ev))))
    return worst


def robot_limits(name: str, n: int):
    """``(lower, upper, effort)`` per joint from the robot's description (``nan``: none)."""
    lower, upper, effort = np.full(n, -np.inf), np.full(n, np.inf), np.full(n, np.nan)
    try:
        from derive.arm import load_description
        desc = load_description(name)
    except Exception:  # noqa: BLE001 - no description: no limits
        return lower, upper, effort
    for i, j in enumerate(desc.joints[:n]):
        lower[i] = j.limits.get("lower", -np.inf)
        upper[i] = j.limits.get("upper", np.inf)
        effort[i] = j.limits.get("effort", np.nan)
    return lower, upper, effort


def robot_velocity_limits(name: str, n: int) -> np.ndarray:
    """``(n,)`` joint velocity limits of the robot's description (rad/s or m/s; ``nan``:
    none, or no description)."""
    try:
        from derive.arm import load_description
        desc = load_description(name)
    except Exception:  # noqa: BLE001 - no description: no limits
        return np.full(n, np.nan)
    return np.array([float(j.limits.get("velocity", np.nan)) for j in desc.joints[:n]])


def robot_bound_inputs(name: str, actuators) -> dict:
    """What the description adds to the limits for the rule: the per-actuator limits (when
    ``actuators`` are the description's counts), ``payload``, ``uncertainty`` and ``|g|``.

    Returns
    -------
    dict
        ``actuator_effort`` (per joint ``None`` or ``m_i`` floats, or ``None``), ``payload``
        (dict), ``uncertainty`` (float or ``None``), ``gravity`` (m/s^2).
    """
    out = {"actuator_effort": None, "payload": None, "uncertainty": None, "gravity": 9.81}
    try:
        from derive.arm import load_description
        desc = load_description(name)
    except Exception:  # noqa: BLE001 - no description: the rule's defaults
        return out
    if tuple(actuators) == tuple(desc.actuators):
        out["actuator_effort"] = [list(j.actuator_effort) or None for j in desc.joints]
    out.update(payload=dict(desc.payload) or None, uncertainty=desc.uncertainty,
               gravity=float(np.linalg.norm(np.asarray(desc.gravity, dtype=float))))
    return out


def robot_actuator_limits(name: str, n: int, actuators) -> np.ndarray:
    """``(M,)`` effort limit of every actuator (N m or N, ``inf``: none): the description's
    ``actuator_effort``, else the joint's effort split equally over ``actuators``."""
    _, _, effort = robot_limits(name, n)
    return actuator_limits(actuators, effort,
                           robot_bound_inputs(name, actuators)["actuator_effort"])


def robot_defaults(robot, dt: float, actuators=None, **rule) -> dict:
    """Default controller options of a :class:`~simulate.robots.RobotModel` at period ``dt``.

    The rule of :mod:`runtime.concurrent_gains` (docs/controller_defaults.md) on
    the nominal model: gains, sigma-modification, the leak, the step-ratio limit, the delayed
    velocity error in ``vd``, the velocity-limited error (from the description's velocity
    limits), the adaptation limit, saturation (at each actuator's effort limit: the description's
    ``actuator_effort``, else the joint's effort split equally; else the protective limit)
    and the projection boxes (from the payload and uncertainty, stated or derived). ``actuators``
    overrides the description's counts; ``rule`` overrides constants of
    :data:`runtime.concurrent_gains.RULE` (``velocity_noise=...`` states the rate
    noise, which selects the constants for noisy rates).

    Returns
    -------
    dict
        Keyword arguments of :class:`~simulate.controllers.NumpyConcurrentController` and of
        the generated ``ConcurrentController`` (``lam``, ``K``, ``Gamma``, ``gamma``,
        ``sigma``, ``leak``, ``step_limit``, ``vd_delay``, ``e_limit``, ``adapt_limit``,
        ``u_max``, ``theta_bounds``,
        ``p_bounds``), plus
        ``"rule"``: the model figures used.
    """
    acts = tuple(robot.actuators if actuators is None else actuators)
    lower, upper, effort = robot_limits(robot.name, robot.n)
    nominal = robot.make_dynamics(robot.theta_nominal)
    extra = robot_bound_inputs(robot.name, acts)
    g = default_gains(nominal.mass_matrix, robot.regressor, robot.theta_nominal, acts, dt,
                      lower, upper, effort, extra["actuator_effort"],
                      robot_velocity_limits(robot.name, robot.n), **rule)
    b = default_bounds(robot.theta_nominal, robot.param_names, acts, g["torque_scale"], effort,
                       extra["actuator_effort"], g["gravity_scale"], g["tip_lever"],
                       extra["gravity"], extra["payload"], extra["uncertainty"])
    out = {k: g[k] for k in ("lam", "K", "Gamma", "gamma", "sigma", "leak", "step_limit",
                             "vd_delay", "e_limit", "adapt_limit")}
    out.update(u_max=g["u_max"], theta_bounds=b["theta_bounds"], p_bounds=b["p_bounds"])
    out["rule"] = {k: g[k] for k in ("D_eff", "Y2", "torque_scale", "gravity_scale", "tip_lever",
                                     "v_max", "mu", "kappa", "noisy")}
    out["rule"]["payload"] = b["payload"]
    return out


def controller_options(robot, dt: float, actuators=None, rule=None, over=None) -> dict:
    """The controller keywords of :func:`robot_defaults` (without its ``"rule"`` figures),
    ``rule`` overriding constants of the gain rule and ``over`` replacing options
    (``None`` turns an option off)."""
    opts = robot_defaults(robot, dt, actuators, **(rule or {}))
    opts.pop("rule")
    opts.update(over or {})
    return opts


def scenario_options(sc, robot) -> dict:
    """The controller options of a single-arm scenario's runs: the one place that decides them.

    :func:`controller_options` at the scenario's rate, the rule told the rate noise of its
    ``noise:`` section, the scenario's ``controller:`` keys replacing entries. ``simulate run``,
    the campaign (either implementation) and :func:`simulate.arm.run.build` take them from here.

    Parameters
    ----------
    sc : Scenario
    robot : RobotModel

    Returns
    -------
    dict
        Keywords of :func:`simulate.controllers.concurrent_controller`'s ``options``.
    """
    noise = sc.noise.qd if sc.noise is not None else 0.0
    return controller_options(robot, sc.dt, rule={"velocity_noise": noise}, over=sc.controller)
