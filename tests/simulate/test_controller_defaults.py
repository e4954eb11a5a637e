"""Default gains, step-ratio limit, anti-windup, measurement noise (docs/controller_defaults.md)."""

import numpy as np
import pytest

import generated.planar3 as robot
from simulate.controllers import NumpyConcurrentController
from runtime.concurrent_gains import default_bounds, default_gains
from simulate.noise import MeasurementNoise


def _gains(dt=1e-3):
    return default_gains(robot.inertia, robot.regressor, robot.THETA, robot.ACTUATORS, dt,
                         [-np.pi] * 3, [np.pi] * 3, [40.0, 20.0, None])


def test_default_gains_follow_the_rule():
    g = _gains()
    m = np.repeat(robot.ACTUATORS, robot.ACTUATORS)
    d_eff = np.repeat(g["D_eff"], robot.ACTUATORS)
    kappa = g["kappa"]
    assert kappa == pytest.approx(min(0.45e3, 0.9e3 / g["mu"]))
    assert np.allclose(np.array(g["K"]) * m / d_eff, kappa)
    assert g["lam"] == pytest.approx(kappa / 4)
    # step ratio at the reference motion is s_nom, split half and half
    y2 = np.repeat(g["Y2"], robot.ACTUATORS)
    s = 1e-3 * (np.array(g["Gamma"]) * y2 + np.array(g["gamma"])) * m / (kappa * d_eff)
    assert np.allclose(s, 0.3)
    # the joint's effort limit split over its two actuators, else the protective 5 x P_i
    assert g["u_max"] == [20.0, 20.0, 10.0, 10.0] + [5 * g["torque_scale"][2]] * 2
    # per-actuator limits replace the split
    given = default_gains(robot.inertia, robot.regressor, robot.THETA, robot.ACTUATORS, 1e-3,
                          None, None, [40.0, 20.0, None], [[30.0, 10.0], None, None])
    assert given["u_max"][:4] == [30.0, 10.0, 10.0, 10.0]
    assert np.all(np.asarray(g["torque_scale"]) > 0)
    # D_eff is the smallest 1 / (D^-1)_ii met: never above the value at any configuration
    for q in np.random.default_rng(3).uniform(-np.pi, np.pi, (20, 3)):
        assert np.all(np.array(g["D_eff"]) <= 1 / np.diag(np.linalg.inv(robot.inertia(q)))
                      * (1 + 0.05))
    # the leak: time constant leak_time = 1000 s (docs/controller_defaults.md), 0 turns it off
    assert g["leak"] == pytest.approx(1.0 / 1000.0)
    assert default_gains(robot.inertia, robot.regressor, robot.THETA, robot.ACTUATORS, 1e-3,
                         leak_time=0.0)["leak"] == 0.0
    # halving dt doubles the feedback bandwidth (both bounds scale with 1 / dt)
    assert _gains(2e-3)["kappa"] == pytest.approx(kappa / 2)


def test_default_bounds_contain_every_ideal_share():
    g = _gains()
    b = default_bounds(robot.THETA, robot.PARAM_NAMES, robot.ACTUATORS, g["torque_scale"])
    lo, hi = map(np.asarray, b["theta_bounds"])
    for share in (robot.THETA / 2, robot.THETA):
        assert np.all(lo <= share) and np.all(share <= hi)
    assert np.all(lo[[0, 10, 20]] == 0)  # masses stay non-negative


def _controllers(**opts):
    g = _gains()
    kw = dict(lam=g["lam"], K=g["K"], Gamma=g["Gamma"], gamma=g["gamma"], sigma=1e-3)
    lo, hi = default_bounds(robot.THETA, robot.PARAM_NAMES, robot.ACTUATORS,
                            g["torque_scale"])["theta_bounds"]
    pb = (-np.full(6, 30.0), np.full(6, 30.0))
    ref = NumpyConcurrentController(robot.regressor, robot.ACTUATORS, 0.7 * robot.THETA, 1e-3,
                                    theta_bounds=(lo, hi), p_bounds=pb, **kw, **opts)
    kw["Gamma"] = np.asarray(kw["Gamma"])[:, None]
    gen = robot.ConcurrentController(theta0=0.7 * robot.THETA, dt=1e-3, theta_bounds=(lo, hi),
                                     p_bounds=pb, defaults="law", **kw, **opts)
    return ref, gen


@pytest.mark.parametrize("opts", [dict(step_limit=0.1), dict(step_limit=0.1, u_max=15.0),
                                  dict(u_max=5.0)])
def test_generated_controller_matches_the_oracle_with_the_new_options(opts):
    ref, gen = _controllers(**dict(opts))
    rng = np.random.default_rng(0)
    limited = wound = False
    for k in range(200):
        q, qd = rng.uniform(-1, 1, 3), rng.uniform(-3, 3, 3)
        sig = (rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3), rng.uniform(-30, 30, 3))
        th0 = ref.theta_hat
        Y, r = ref._evaluate(q, qd, *sig)
        sc = ref.step_lengths(Y, r) / ref.dt
        u_ref = ref.step(q, qd, *sig)
        u_gen = gen.step(q, qd, *sig)
        assert np.allclose(u_gen, u_ref, rtol=1e-9, atol=1e-9)
        assert np.allclose(gen.theta_hat, ref.theta_hat, rtol=1e-9, atol=1e-12)
        assert np.allclose(gen.p_hat, ref.p_hat, rtol=1e-9, atol=1e-12)
        limited |= bool(np.any((sc > 0) & (sc < 1)))
        wound |= bool(np.any(np.all(ref.theta_hat == th0, axis=1)))
    if "step_limit" in opts:
        assert limited
    if "u_max" in opts:
        assert wound


def test_step_limit_caps_the_step_ratio_and_vanishes_as_dt_goes_to_zero():
    g = _gains()
    kw = dict(lam=g["lam"], K=g["K"], Gamma=g["Gamma"], gamma=g["gamma"])
    q, qd = np.array([0.1, 0.2, 0.3]), np.array([5.0, -4.0, 3.0])
    sig = (np.zeros(3), np.zeros(3), np.zeros(3))
    for dt, capped in ((1e-3, True), (1e-7, False)):
        c = NumpyConcurrentController(robot.regressor, robot.ACTUATORS, robot.THETA, dt,
                                      step_limit=0.1, **kw)
        Y, r = c._evaluate(q, qd, *sig)
        scale = c.step_lengths(Y, r) / dt
        Yj = Y[c.joint_of]
        s = dt * (np.sum(c.Gamma * Yj * Yj, axis=1) + c.gamma) / c.K
        eff = s * scale
        assert np.all(eff <= 0.1 + 1e-12)
        assert np.any(scale < 1) == capped


def test_anti_windup_stops_integration_only_outward():
    c = NumpyConcurrentController(robot.regressor, robot.ACTUATORS, robot.THETA, 1e-3,
                                  lam=10.0, K=100.0, Gamma=1.0, gamma=10.0, u_max=1.0)
    z = np.zeros(3)
    # q above the reference: r > 0, u = Y theta - K r very negative, saturated at -1;
    # adaptation would push it further down (p_hat decreasing): frozen
    c.step(np.full(3, 0.5), z, z, z, z)
    assert np.all(c.p_hat == 0)
    # same state, but now the command is saturated high while r < 0 pushes it higher: frozen
    c2 = NumpyConcurrentController(robot.regressor, robot.ACTUATORS, robot.THETA, 1e-3,
                                   lam=10.0, K=100.0, Gamma=1.0, gamma=10.0, u_max=1.0)
    c2.step(np.full(3, -0.5), z, z, z, z)
    assert np.all(c2.p_hat == 0)
    # unsaturated: integrates
    c3 = NumpyConcurrentController(robot.regressor, robot.ACTUATORS, robot.THETA, 1e-3,
                                   lam=10.0, K=100.0, Gamma=1.0, gamma=10.0, u_max=1e9)
    c3.step(np.full(3, 0.5), z, z, z, z)
    assert np.all(c3.p_hat < 0)


def test_measurement_noise_statistics_and_quantisation():
    nz = MeasurementNoise(q=1e-3, qd=1e-2, seed=4)
    draws = np.array([np.concatenate(nz.measure(np.zeros(3), np.ones(3)))
                      for _ in range(4000)])
    assert np.std(draws[:, :3]) == pytest.approx(1e-3, rel=0.05)
    assert np.mean(draws[:, 3:]) == pytest.approx(1.0, abs=1e-3)
    assert np.std(draws[:, 3:]) == pytest.approx(1e-2, rel=0.05)
    nz.reset()
    assert np.array_equal(nz.measure(np.zeros(3), np.ones(3))[0], draws[0, :3])
    enc = MeasurementNoise(quantum=1e-3)
    q, _ = enc.measure(np.array([0.00149, -0.0021, 0.5]), np.zeros(3))
    assert np.allclose(q, [0.001, -0.002, 0.5])
    with pytest.raises(ValueError):
        MeasurementNoise(q=-1.0)


def test_package_exposes_the_same_defaults_as_the_simulator():
    """``ConcurrentController.default_gains(dt)`` (the package's copy of the rule, limits from
    its params.json) gives the simulator's defaults, and the constructor takes them."""
    from simulate.gains import robot_defaults
    from simulate.robots import load_robot

    pkg = robot.ConcurrentController.default_gains(2e-3)
    sim = robot_defaults(load_robot("planar3"), 2e-3)
    for key in ("lam", "K", "gamma", "sigma", "leak", "step_limit", "vd_delay"):
        assert np.allclose(pkg[key], sim[key]), key
    assert np.allclose(pkg["Gamma"], np.asarray(sim["Gamma"])[:, None])
    assert np.allclose(pkg["theta_bounds"], sim["theta_bounds"])
    # planar3 gives no effort limits: the protective limit of 5 torque scales
    assert np.allclose(pkg["u_max"], sim["u_max"])
    assert np.allclose(sim["u_max"], np.repeat(5 * np.asarray(sim["rule"]["torque_scale"]), 2))
    c = robot.ConcurrentController(theta0=0.7 * robot.THETA, **pkg)
    assert c.dt == 2e-3 and c.step_limit == pkg["step_limit"]
    assert pkg["vd_delay"] == 1.0 and c.vd_delay == 1.0


def test_constructor_takes_what_is_left_out_from_the_model():
    """``ConcurrentController(dt=...)`` runs the robot's defaults, not fixed numbers."""
    d = robot.ConcurrentController.default_gains(2e-3)
    c = robot.ConcurrentController(theta0=0.7 * robot.THETA, dt=2e-3)
    for key in ("lam", "K", "gamma", "sigma", "leak", "step_limit", "vd_delay", "u_max",
                "adapt_limit"):
        assert np.allclose(getattr(c, key), d[key]), key
    assert c.leak == pytest.approx(1.0 / 1000.0)
    # the estimates learn from r up to lam * 1 mrad; the velocity-limited error asks for at
    # most v_share of a joint's stated velocity limit, off by default (v_share = 0); planar3
    # states none, so even on it is off unless limit_unstated gives those joints the rule's
    # 2 rad/s (docs/controller_defaults.md)
    assert c._on["limit_adaptation"] and not c._on["limit_error"]
    assert np.allclose(c.adapt_limit, c.lam * 1e-3)
    assert d["e_limit"] is None
    d3 = robot.ConcurrentController.default_gains(2e-3, v_share=0.3, limit_unstated=True)
    assert np.allclose(np.asarray(d3["e_limit"]) * d3["lam"], 0.3 * 2.0)
    c3 = robot.ConcurrentController(dt=2e-3, e_limit=d3["e_limit"])
    assert c3._on["limit_error"] and np.allclose(c3.e_limit, d3["e_limit"])
    off = robot.ConcurrentController(dt=2e-3, e_limit=None, adapt_limit=None)
    assert not off._on["limit_error"] and not off._on["limit_adaptation"]
    assert np.allclose(c.Gamma, d["Gamma"])
    assert np.allclose(c.theta_min, d["theta_bounds"][0])
    assert np.allclose(c.p_max, d["p_bounds"][1])
    # what is given wins, None turns an option off, and "law" gives the plain law
    c2 = robot.ConcurrentController(dt=2e-3, lam=7.0, u_max=None, theta_bounds=None)
    assert np.allclose(c2.lam, 7.0) and np.allclose(c2.K, d["K"])
    assert np.all(np.isinf(c2.u_max)) and np.all(np.isinf(c2.theta_max))
    plain = robot.ConcurrentController(dt=2e-3, defaults="law")
    assert plain.sigma == 0.0 and plain.leak == 0.0 and np.all(np.isinf(plain.u_max))
    with pytest.raises(ValueError, match="defaults"):
        robot.ConcurrentController(defaults="tuned")


def test_velocity_limited_error_follows_the_stated_limits():
    """With ``v_share > 0`` (off by default), ``e_limit = v_share v_max / lam`` on the joints
    whose description states a velocity limit, ``inf`` (the law as written) on the others;
    ``limit_unstated`` gives those the rule's ``v_default`` (docs/controller_defaults.md)."""
    args = (robot.inertia, robot.regressor, robot.THETA, robot.ACTUATORS, 1e-3)
    assert default_gains(*args, velocity=[1.5, None, 3.0])["e_limit"] is None  # v_share = 0
    d = default_gains(*args, velocity=[1.5, None, 3.0], v_share=0.3)
    lam = d["lam"]
    np.testing.assert_allclose(np.asarray(d["e_limit"]) * lam, [0.3 * 1.5, np.inf, 0.9])
    d = default_gains(*args, velocity=[1.5, None, 3.0], v_share=0.3, limit_unstated=True)
    np.testing.assert_allclose(np.asarray(d["e_limit"]) * lam, [0.45, 0.6, 0.9])
    assert default_gains(*args, velocity=[1.5, None, 3.0], v_share=0.0)["e_limit"] is None
    assert default_gains(*args)["e_limit"] is None
