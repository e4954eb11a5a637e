"""NumpyConcurrentController and FixedController: update laws, options, convergence."""

import numpy as np
import pytest

from simulate.controllers import FixedController, NumpyConcurrentController, gain_matrix
from simulate.failures import FailureEvent
from simulate.arm.loop import simulate

from . import standin
from .conftest import GAINS2, final_max

ACT = standin.ACTUATORS
RNG = np.random.default_rng(7)
STATE = [RNG.normal(size=2) for _ in range(5)]  # q, qd, q_ref, qd_ref, qdd_ref


def make(**kw):
    args = dict(GAINS2, **kw)
    return NumpyConcurrentController(standin.regressor, ACT, 0.7 * standin.THETA, 1e-3, **args)


def test_initial_estimates_are_shares_and_layout_is_joint_major():
    c = NumpyConcurrentController(standin.regressor, (2, 3), standin.THETA, 1e-3)
    assert c.theta_hat.shape == (5, 5) and c.p_hat.shape == (5,)
    assert np.allclose(c.theta_hat[:2], standin.THETA / 2)
    assert np.allclose(c.theta_hat[2:], standin.THETA / 3)
    assert np.all(c.p_hat == 0)


def test_command_then_euler_update_match_the_formulas():
    q, qd, q_ref, qd_ref, qdd_ref = STATE
    K = np.array([10.0, 20.0, 30.0, 40.0])
    gamma = np.array([1.0, 2.0, 3.0, 4.0])
    c = make(K=K, gamma=gamma, Gamma=[0.5, 1.0, 1.5, 2.0], lam=[3.0, 4.0])
    lam = np.array([3.0, 4.0])
    e, ed = q - q_ref, qd - qd_ref
    r, v, vd = ed + lam * e, qd_ref - lam * e, qdd_ref - lam * ed
    Y = standin.regressor(q, qd, v, vd)
    th0, p0 = c.theta_hat, c.p_hat
    c._p = np.array([0.1, -0.2, 0.3, -0.4])
    u = c.step(q, qd, q_ref, qd_ref, qdd_ref)
    joint = [0, 0, 1, 1]
    for k, i in enumerate(joint):
        assert u[k] == pytest.approx(Y[i] @ th0[k] + [0.1, -0.2, 0.3, -0.4][k] - K[k] * r[i])
        G = [0.5, 1.0, 1.5, 2.0][k]
        assert np.allclose(c.theta_hat[k], th0[k] - 1e-3 * G * Y[i] * r[i])
        assert c.p_hat[k] == pytest.approx([0.1, -0.2, 0.3, -0.4][k] - 1e-3 * gamma[k] * r[i])
    assert np.all(p0 == 0)


def test_gamma_forms_agree():
    M, p = 4, 5
    d = np.linspace(1, 2, p)
    assert np.allclose(gain_matrix(2.0, M, p), 2.0)
    assert np.allclose(gain_matrix(d, M, p), np.tile(d, (M, 1)))
    full = gain_matrix(np.diag(d), M, p)
    assert full.shape == (M, p, p)
    q, qd, q_ref, qd_ref, qdd_ref = STATE
    a, b = make(Gamma=d), make(Gamma=np.diag(d))
    for c in (a, b):
        c.step(q, qd, q_ref, qd_ref, qdd_ref)
    assert np.allclose(a.theta_hat, b.theta_hat)
    with pytest.raises(ValueError):
        gain_matrix(np.ones((3, 3)), M, p)
    with pytest.raises(ValueError):
        gain_matrix(-1.0, M, p)


def test_continuous_rhs_is_the_update_laws():
    q, qd, q_ref, qd_ref, qdd_ref = STATE
    c = make()
    _, th_dot, p_dot = c.rhs(q, qd, q_ref, qd_ref, qdd_ref)
    before = c.theta_hat
    c.step(q, qd, q_ref, qd_ref, qdd_ref)
    assert np.allclose(c.theta_hat, before + 1e-3 * th_dot)
    assert np.allclose(c.p_hat, 1e-3 * p_dot)


def test_options_projection_deadzone_sigma_saturation():
    q, qd, q_ref, qd_ref, qdd_ref = STATE
    big = dict(Gamma=1e6, gamma=1e6)
    c = make(theta_bounds=(-1.0, 1.0), p_bounds=(-0.5, 0.5), **big)
    c.step(q, qd, q_ref, qd_ref, qdd_ref)
    assert np.all(np.abs(c.theta_hat) <= 1.0) and np.all(np.abs(c.p_hat) <= 0.5)
    dz = make(deadzone=1e9)
    before = dz.theta_hat
    dz.step(q, qd, q_ref, qd_ref, qdd_ref)
    assert np.array_equal(dz.theta_hat, before) and np.all(dz.p_hat == 0)
    # sigma-modification alone (no error): estimates leak towards zero
    s = make(sigma=2.0, Gamma=0.5)
    s.step(q_ref, qd_ref, q_ref, qd_ref, qdd_ref)
    assert np.allclose(s.theta_hat, 0.7 * standin.THETA / 2 * (1 - 1e-3 * 2.0 * 0.5))
    sat = make(u_max=0.25)
    assert np.all(np.abs(sat.step(q, qd, q_ref, qd_ref, qdd_ref)) <= 0.25)


def test_fixed_controller_shares_the_model_torque():
    q, qd, q_ref, qd_ref, qdd_ref = STATE
    f = FixedController(standin.regressor, ACT, standin.THETA, lam=5.0, K=3.0)
    e = q - q_ref
    r = qd - qd_ref + 5.0 * e
    tau = standin.regressor(q, qd, qd_ref - 5 * e, qdd_ref - 5 * (qd - qd_ref)) @ standin.THETA
    u = f.step(q, qd, q_ref, qd_ref, qdd_ref)
    assert np.allclose(u, np.repeat(tau / 2, 2) - 3.0 * np.repeat(r, 2))


def paper_failures():
    return [FailureEvent(1, 1, 2.0, "stuck", 15.0), FailureEvent(2, 2, 4.5, "stuck", -5.0)]


def test_adaptive_meets_the_target_and_fixed_does_not(plant2, traj2):
    """15 s at 1 kHz, estimates 30 % off, one stuck actuator on each joint."""
    res = simulate(plant2, make(), traj2, paper_failures(), 15.0, 1e-3, 4)
    fin = final_max(res)
    assert np.all(fin < 1e-3), fin
    assert np.all(np.isfinite(res.theta_hat_final))
    assert res.theta_norm.max() < 3 * np.linalg.norm(standin.THETA)
    fixed = FixedController(standin.regressor, ACT, 0.7 * standin.THETA, lam=GAINS2["lam"],
                            K=GAINS2["K"])
    resf = simulate(plant2, fixed, traj2, paper_failures(), 15.0, 1e-3, 4)
    assert np.all(final_max(resf) > 5 * fin) and final_max(resf).max() > 1e-3


@pytest.mark.parametrize("mode", ["lock", "float"])
def test_adaptive_compensates_lock_and_float(plant2, traj2, mode):
    ev = [FailureEvent(1, 2, 1.0, mode), FailureEvent(2, 1, 2.0, mode)]
    res = simulate(plant2, make(), traj2, ev, 8.0, 1e-3, 4)
    assert np.all(final_max(res) < 1e-3)


def test_on_the_generated_planar3():
    """The default planar3 scenario with the committed generated package."""
    from simulate.arm.run import build, run_once
    from simulate.arm.scenario import default_scenario_path, load_scenario

    sc = load_scenario(default_scenario_path("planar3"))
    setup = build(sc)
    assert setup.robot.plant_backend == "generated"
    res = run_once(setup, setup.adaptive(), lyapunov=False)
    assert np.all(final_max(res) < 1e-3)
    assert np.all(np.isfinite(res.theta_hat_final))


def test_generated_controller_matches_the_numpy_reference():
    """Same closed loop (planar3, two failures) with both implementations, 1 s at 1 kHz."""
    from dataclasses import replace

    from simulate.arm.run import build, run_once
    from simulate.arm.scenario import default_scenario_path, load_scenario

    sc = replace(load_scenario(default_scenario_path("planar3")), duration=1.0,
                 failures_spec=[{"joint": 1, "actuator": 1, "time": 0.3, "value": 20.0},
                                {"joint": 3, "actuator": 2, "time": 0.6, "mode": "lock"}])
    setup = build(sc)
    gen = setup.adaptive("generated")
    a = run_once(setup, setup.adaptive("oracle"))
    b = run_once(setup, gen)
    assert np.allclose(a.u_cmd, b.u_cmd, rtol=1e-9, atol=1e-8)
    assert np.allclose(a.theta_hat_final, b.theta_hat_final, rtol=1e-9, atol=1e-12)
    assert np.allclose(a.p_hat_final, b.p_hat_final, rtol=1e-9, atol=1e-10)
    assert np.allclose(a.V, b.V, rtol=1e-9)
