"""Cooperative controller on dual_planar3: Lyapunov identity, patterns, scenario errors, and the
closed-loop convergence with three failures on the closed-chain plant."""

from dataclasses import replace

import numpy as np
import pytest

from derive.system import load_system
from reference import cooperative as coop
from reference.cooperative_controller import NumpyCooperativeController, ReferenceSystemModel
from simulate.cli import main
from simulate.system.scenario import coop_scenario_from_dict, load_coop_scenario
from simulate.system.loop import simulate_coop
from simulate.system.metrics import coop_metrics
from simulate.system.scenario import default_coop_scenario_path
from simulate.system.setup import build_coop
from simulate.errors import ScenarioError


@pytest.fixture(scope="module")
def model():
    return ReferenceSystemModel(load_system("dual_planar3"))


def test_default_pattern_set_of_dual_planar3(model):
    ctrl = NumpyCooperativeController(model, dt=1e-3, lam=1, K=1, Gamma=1, Gamma_rho=1,
                                      gamma=1, xc0=model.system.object_pose)
    assert ctrl.N == 42 and ctrl.patterns[0] == () and ctrl.excluded_patterns == []
    assert ctrl.theta_hat.shape == (6, 42, 70)
    assert ctrl.rho_hat.shape == (6, 42, 6) and ctrl.K_hat.shape == (6, 42, 3)
    # a strict bound excludes the worst patterns and reports their worst condition number
    strict = NumpyCooperativeController(model, dt=1e-3, lam=1, K=1, Gamma=1, Gamma_rho=1,
                                        gamma=1, xc0=model.system.object_pose, cond_max=30.0)
    assert strict.excluded_patterns and strict.patterns[0] == ()
    assert len(strict.patterns) + len(strict.excluded_patterns) == 42
    assert all(c > 30.0 for _, c in strict.excluded_patterns)


@pytest.mark.parametrize("failed", [(), (1,), (0, 4), (1, 3, 5)])
def test_lyapunov_derivative_on_the_system(model, failed):
    """Continuous time, true task-space dynamics: V̇ = -rᵀ K_D r (Ḋ by central differences)."""
    s = model.system
    rng = np.random.default_rng(len(failed))
    # the continuous-time law: without the delayed velocity error (a one-step delay, which
    # tends to it as dt -> 0) and without leakage
    ctrl = NumpyCooperativeController(model, dt=1e-3, lam=3.0, K=[40.0, 50.0, 30.0], sigma=0.0,
                                      theta_leak=0.0, K_leak=0.0, Gamma=rng.uniform(0.5, 2, 70) * 1e-3,
                                      Gamma_rho=0.5, gamma=0.2, xc0=s.object_pose, cond_max=1e6,
                                      vd_delay=0.0)
    ctrl.set_state(ctrl.theta_hat + rng.normal(size=ctrl.theta_hat.shape) * 0.1,
                   rng.normal(size=ctrl.rho_hat.shape), ctrl.K_hat + rng.normal(
                       size=ctrl.K_hat.shape))
    theta = s.theta
    stuck = rng.normal(size=6) * 2
    xc = s.object_pose + np.array([0.03, -0.02, 0.05])
    q = coop.ik(s, xc)
    xcd = np.array([0.1, -0.2, 0.3])
    refs = (s.object_pose, np.array([0.05, 0.1, -0.1]), np.array([0.3, -0.2, 0.5]))
    u = ctrl.command(xc, xcd, q, *refs)
    tau = u.copy()
    tau[list(failed)] = stuck[list(failed)]
    xcdd = coop.task_forward_dynamics(s, xc, xcd, q, tau, theta)
    e, ed = xc - refs[0], xcd - refs[1]
    r, rd = ed + 3.0 * e, (xcdd - refs[2]) + 3.0 * ed
    D = coop.task_inertia(s, xc, q, theta)
    h = 1e-5
    qd = coop.E(s, xc, q) @ xcd
    Dp = coop.task_inertia(s, xc + h * xcd, coop.ik(s, xc + h * xcd, q + h * qd), theta)
    Dm = coop.task_inertia(s, xc - h * xcd, coop.ik(s, xc - h * xcd, q - h * qd), theta)
    Ddot = (Dp - Dm) / (2 * h)
    th_s, rh_s, K_s = ctrl.ideal_estimates(theta, failed, stuck)
    dth, drh, dK = ctrl.rhs(xc, xcd, q, *refs)
    hm = np.ones(6, bool)
    hm[list(failed)] = False
    Vdot = (r @ D @ rd + 0.5 * r @ Ddot @ r
            + np.sum((ctrl.theta_hat - th_s)[hm] * dth[hm] / ctrl.Gamma[hm])
            + np.sum((ctrl.rho_hat - rh_s)[hm] * drh[hm] / ctrl.Gamma_rho[hm])
            + np.sum((ctrl.K_hat - K_s)[hm] * dK[hm] / ctrl.gamma[hm]))
    expect = -r @ np.diag([40.0, 50.0, 30.0]) @ r
    assert expect < 0
    assert Vdot == pytest.approx(expect, rel=1e-6)


def _scenario(**over):
    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3"))
    return replace(sc, **over)


def test_scenario_errors_name_file_and_field(tmp_path):
    with pytest.raises(ScenarioError, match="plant"):
        coop_scenario_from_dict({"robot": "dual_planar3", "plant": "rigid"}, "x.yaml")
    with pytest.raises(ScenarioError, match=r"failures\[0\].arm"):
        _scenario(failures_spec=[{"arm": 3, "joint": 1, "time": 1, "value": 1}]).failures((3, 3))
    with pytest.raises(ScenarioError, match="Gamma_rho"):
        coop_scenario_from_dict({"robot": "dual_planar3", "controller": {"Gamma_rho": -1}})
    # four failures leave fewer than n_c = 3 working actuators
    sc = _scenario(failures_spec=[{"arm": 1, "joint": j, "time": 1.0, "value": 0.0}
                                  for j in (1, 2, 3)] + [{"arm": 2, "joint": 1, "time": 2.0,
                                                          "value": 0.0}])
    with pytest.raises(ScenarioError, match="failures"):
        build_coop(sc)
    far = _scenario(trajectory={"type": "sines", "offsets": [5.0, 1.1, 0.0],
                                "amplitudes": [[0.0], [0.0], [0.0]],
                                "frequencies": [[1.0], [1.0], [1.0]]})
    with pytest.raises(ScenarioError, match="trajectory"):
        build_coop(far)
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: dual_planar3\ncontroller: {lam: -1}\n")
    assert main(["run", "dual_planar3", "--scenario", str(bad), "--no-progress"]) == 2


def test_converges_with_three_failures_on_the_closed_chain():
    """Shortened default: off the reference at start, estimates 30 % off, three stuck
    actuators on both arms; the last second is within 1e-3 (m, rad) and the fixed controller
    is not."""
    sc = _scenario(duration=4.0, substeps=1, failures_spec=[
        {"arm": 1, "joint": 2, "time": 0.8, "mode": "stuck", "value": 4.0},
        {"arm": 2, "joint": 1, "time": 1.4, "mode": "stuck", "value": -6.0},
        {"arm": 2, "joint": 3, "time": 2.0, "mode": "stuck", "value": 1.5}])
    setup = build_coop(sc)
    ctrl = setup.adaptive()
    res = simulate_coop(setup, ctrl, "adaptive")
    m = coop_metrics(res, 1e-3, 1.0, 1e-3)
    assert m["finite"] and m["final_window_ok"], m["final_window"]
    assert np.abs(res.e[0]).max() == pytest.approx(0.03)       # started off the reference
    fixed = simulate_coop(setup, setup.fixed(ctrl), "fixed", lyapunov=False)
    mf = coop_metrics(fixed, 1e-3, 1.0, 1e-3)
    assert mf["final_window"]["max_all"] > 10 * m["final_window"]["max_all"]
    assert np.all(np.isfinite(ctrl.theta_hat)) and np.abs(ctrl.theta_hat).max() < 1e3


def test_pattern_events_map_indices_to_arms_and_joints():
    from simulate.campaign.cooperative import pattern_events
    evs = pattern_events((0, 3, 5), (2.0, 1.0, 3.0), (1.0, -2.0, 0.5), (3, 3))
    assert [(e.arm, e.joint, e.index, e.time, e.value) for e in evs] == [
        (2, 1, 3, 1.0, -2.0), (1, 1, 0, 2.0, 1.0), (2, 3, 5, 3.0, 0.5)]


def test_oracle_on_the_generated_model_functions(generated_package, model):
    """The controller evaluated with the generated package's E and Y_x (compiled C) steps as
    with the numeric reference."""
    import codegen
    gen = codegen.load(generated_package("dual_planar3"))
    s = model.system
    kw = dict(dt=1e-3, lam=20.0, K=[100.0, 100.0, 50.0], Gamma=1e-3, Gamma_rho=10.0,
              gamma=10.0, xc0=s.object_pose)
    a, b = NumpyCooperativeController(model, **kw), NumpyCooperativeController(gen, **kw)
    assert a.patterns == b.patterns
    rng = np.random.default_rng(3)
    q = model.ik(s.object_pose)
    refs = (s.object_pose, np.zeros(3), np.zeros(3))
    for _ in range(20):
        xc = s.object_pose + rng.normal(size=3) * 0.01
        q = model.ik(xc, q)
        xcd = rng.normal(size=3) * 0.1
        ua, ub = a.step(xc, xcd, q, *refs), b.step(xc, xcd, q, *refs)
        np.testing.assert_allclose(ub, ua, rtol=1e-11, atol=1e-11 * np.abs(ua).max())
    np.testing.assert_allclose(b.theta_hat, a.theta_hat, atol=1e-12)
    np.testing.assert_allclose(b.rho_hat, a.rho_hat, atol=1e-10)


def test_measurement_noise_reaches_the_controller():
    from simulate.system.loop import coop_measurement
    from simulate.noise import MeasurementNoise
    meas = coop_measurement(MeasurementNoise(1e-4, 1e-2, 1e-2, 4))
    xc, xcd, q = np.zeros(3), np.ones(3), np.full(6, 0.123)
    draws = [meas(xc, xcd, q) for _ in range(4000)]
    x = np.array([d[0] for d in draws])
    xd = np.array([d[1] for d in draws]) - 1.0
    qq = np.array([d[2] for d in draws])
    assert np.std(x) == pytest.approx(1e-4, rel=0.05) and np.std(xd) == pytest.approx(1e-2,
                                                                                        rel=0.05)
    np.testing.assert_allclose(qq / 1e-2, np.round(qq / 1e-2), atol=1e-9)   # encoder steps
    assert set(np.round(qq.ravel(), 6)) == {0.12}
    assert coop_measurement(None)(xc, xcd, q)[0] is xc
    with pytest.raises(ScenarioError, match="noise.sigma"):
        coop_scenario_from_dict({"robot": "dual_planar3", "noise": {"sigma": 1}}, "n.yaml")
    with pytest.raises(ScenarioError, match="noise"):
        coop_scenario_from_dict({"robot": "dual_planar3", "noise": {"q": -1}}, "n.yaml")


def test_short_noisy_run_keeps_estimates_in_the_default_boxes():
    """1.5 s with noise on x_c, its rate and q and one stuck actuator: the measured noise is
    seen (the run differs from the noiseless one), the oracle's estimates stay inside its
    default boxes, tracking stays within 1e-3 with either controller (the long version:
    benchmarks/coop_noise.py)."""
    from simulate.noise import MeasurementNoise
    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3", "campaign"))
    sc = replace(sc, duration=1.5, plant="closed_chain", failures_spec=[
        {"arm": 1, "joint": 2, "time": 0.3, "mode": "stuck", "value": 4.0}])
    noisy = replace(sc, noise=MeasurementNoise(1e-5, 1e-3, 0.0, 1))
    out = {}
    for key, s, impl in (("clean", sc, "oracle"), ("noisy", noisy, "oracle"),
                         ("generated", noisy, "generated")):
        setup = build_coop(s, impl=impl)
        ctrl = setup.adaptive()
        res = simulate_coop(setup, ctrl, key, lyapunov=False, window=0.5)
        out[key] = (ctrl, res)
    ctrl, res = out["noisy"]
    assert res.finite and len(res.windows["theta"]) == 3
    assert not np.allclose(res.u_cmd, out["clean"][1].u_cmd, rtol=0, atol=1e-9)
    lo, hi = ctrl.theta_bounds
    assert np.all(ctrl.theta_hat >= lo - 1e-12) and np.all(ctrl.theta_hat <= hi + 1e-12)
    assert np.all(np.abs(ctrl.rho_hat) <= ctrl.p_bounds[1] + 1e-12)
    assert np.all(np.abs(ctrl.K_hat) <= ctrl.K_max + 1e-9) and ctrl.sigma > 0
    assert max(res.windows["e"][1:]) < 1e-3
    assert res.windows["rho"][-1] < ctrl.p_bounds[1].max()
    gen = out["generated"][1]
    assert gen.finite and max(gen.windows["e"][1:]) < 1e-3
    assert max(gen.windows["rho"]) < ctrl.p_bounds[1].max()


def test_generated_and_oracle_controllers_run_alike():
    """The scenario's `implementation` picks the controller; the generated one (compiled C)
    and the numpy oracle close the same loop to the same errors on the task-space plant,
    whose generated model functions integrate as the numpy reference's do. The oracle is given
    the generated controller's base columns and map, the parameterisation the generated one
    runs on."""
    sc = _scenario(duration=0.5, substeps=1, plant="task_space", failures_spec=[
        {"arm": 1, "joint": 2, "time": 0.2, "mode": "stuck", "value": 4.0}])
    from reference.cooperative_controller import NumpyCooperativeController
    runs = {}
    for impl in ("generated", "oracle"):
        setup = build_coop(sc, impl=impl)
        assert setup.impl == impl
        ctrl = setup.adaptive()
        if impl == "oracle":  # on the generated controller's base parameters (data only)
            gen = runs["generated"][1]
            assert ctrl.base_columns is None  # the scenario's oracle: standard parameters
            ctrl = NumpyCooperativeController(setup.model, base_columns=gen.base_columns,
                                              base_map=gen.base_map, **setup._controller_kw())
        runs[impl] = (setup, ctrl, simulate_coop(setup, ctrl, impl))
    (gs, gc, g), (os_, oc, o) = runs["generated"], runs["oracle"]
    assert gs.package is not None and os_.package is None
    assert gc.patterns == oc.patterns
    assert g.V is None and o.V is not None          # V needs the oracle's ideal estimates
    np.testing.assert_allclose(g.e, o.e, rtol=0, atol=1e-9)
    np.testing.assert_allclose(g.u_cmd, o.u_cmd, rtol=1e-7, atol=1e-7)
    np.testing.assert_allclose(g.theta_norm[-1], o.theta_norm[-1], rtol=1e-8)
    assert g.failed[-1, 1] and np.all(g.u_act[-1, 1] == 4.0)


def test_task_space_plant_keeps_the_grasps_closed():
    """The task-space plant integrates q with q̇ = E ẋ_c and re-solves it from x_c every
    `reproject` ticks: between projections q stays on the closure (IK of x_c) to 1e-9 rad."""
    from simulate.system.plant import TaskSpacePlant
    from simulate.loop import rk4_step
    s = load_system("dual_planar3")
    model = ReferenceSystemModel(s)
    plant = TaskSpacePlant(s, s.theta, model, reproject=1000)
    y = plant.initial_state(s.object_pose, np.array([0.05, -0.04, 0.1]))
    tau = np.array([1.0, -2.0, 0.5, -1.0, 2.0, 0.3])
    for k in range(200):
        y = plant.project(rk4_step(lambda _t, z: plant.rhs(z, tau), 0.0, y, 1e-3))
    xc, xcd, q = plant.measure(y)
    np.testing.assert_allclose(q, model.ik(xc, q), atol=1e-9)
    np.testing.assert_allclose(model.E(xc, q) @ xcd, (plant.rhs(y, tau))[6:], atol=1e-12)
    assert not np.allclose(xc, s.object_pose, atol=1e-3)        # it did move


def test_implementation_field_is_checked(tmp_path):
    with pytest.raises(ScenarioError, match="implementation"):
        coop_scenario_from_dict({"robot": "dual_planar3", "implementation": "fortran"},
                                "i.yaml")
    assert coop_scenario_from_dict({"robot": "dual_planar3"}).implementation == "generated"


@pytest.mark.parametrize("system,purpose", [("dual_planar3", "default"),
                                            ("dual_puma560", "default"),
                                            ("dual_planar3", "campaign")])
def test_each_cooperative_scenario_has_a_noisy_variant(system, purpose):
    """``<system>_noisy.yaml`` is the default scenario plus measurement noise, and
    ``<system>_campaign_noisy.yaml`` the campaign scenario."""
    import os
    base = load_coop_scenario(default_coop_scenario_path(system, purpose))
    stem = f"{system}_noisy" if purpose == "default" else f"{system}_{purpose}_noisy"
    path = os.path.join(os.path.dirname(default_coop_scenario_path(system)), f"{stem}.yaml")
    noisy = load_coop_scenario(path)
    assert base.noise is None or not base.noise.active
    assert noisy.noise.active and noisy.noise.q == 1e-5 and noisy.noise.qd == 1e-3
    assert noisy.noise.quantum == 6e-6
    for f in ("robot", "duration", "dt", "plant", "controller", "trajectory", "initial_error",
              "failures_spec", "initial_estimate", "true_parameters"):
        assert getattr(noisy, f) == getattr(base, f), f


def _leak_run(theta_leak, duration=40.0, window=10.0):
    """dual_planar3 on the task-space plant, started on the reference, noise 1e-4 / 1e-2, one
    stuck actuator; the largest |θ̂ − θ̂(0)| per window."""
    from simulate.campaign.cooperative import coop_peak_torque
    from simulate.campaign.cooperative import pattern_events
    from simulate.noise import MeasurementNoise
    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3", "campaign"))
    sc = replace(sc, duration=duration, controller={**sc.controller, "theta_leak": theta_leak},
                 noise=MeasurementNoise(1e-4, 1e-2, 0.0, 1))
    setup = build_coop(sc, events=[], impl="generated", progress=False)
    peak = coop_peak_torque(setup)
    setup.events = pattern_events((1,), [0.5], [0.3 * float(peak[1])], setup.system.arm_joints)
    ctrl = setup.adaptive()
    assert ctrl.theta_leak == theta_leak
    res = simulate_coop(setup, ctrl, "leak", lyapunov=False, window=window, estimate_every=10)
    assert res.finite and max(res.windows["e"][1:]) < 1e-3
    return np.asarray(res.windows["theta_drift"])


def test_theta_leak_makes_the_noise_driven_drift_settle():
    """The short version of ``make noise-coop``: under noise 1e-4 / 1e-2 the θ̂ drift grows
    linearly without the leak and settles with it. The test shortens the leak's time constant
    to 10 s (the default is 100 s, benchmarks/coop_noise.py runs it for an hour) so that four
    10 s windows show the difference."""
    off = _leak_run(0.0)
    on = _leak_run(0.1)
    grow_off, grow_on = np.diff(off), np.diff(on)
    assert np.all(grow_off > 0.5 * grow_off[0])          # steady growth without the leak
    assert grow_on[-1] < 0.3 * grow_on[0] + 1e-12         # levelling off with it
    assert on[-1] < 0.6 * off[-1]


def _peaks_within_limits(sc, effort, velocity=None):
    """Run ``sc`` with the generated controller; its peak commands must stay within the
    controller's saturation and the stated ``effort`` limits, its joint speeds within
    ``velocity``; returns ``(controller, result, metrics)``."""
    setup = build_coop(sc, impl="generated", progress=False)
    ctrl = setup.adaptive()
    res = simulate_coop(setup, ctrl, "adaptive")
    m = coop_metrics(res, 1e-3, 0.5, 1e-3)
    peak = np.asarray(m["torque"]["max_abs_cmd"])
    assert np.all(peak <= np.asarray(ctrl.u_max) * (1 + 1e-12))
    stated = np.isfinite(effort)
    assert np.all(peak[stated] <= effort[stated] * (1 + 1e-12)), (peak, effort)
    if velocity is not None:
        speed = np.asarray(m["joint_speed"]["max_abs"])
        lim = np.isfinite(velocity)
        assert np.all(speed[lim] <= velocity[lim]), (speed, velocity)
    return ctrl, res, m


def test_start_off_the_reference_stays_within_the_torque_limits():
    """dual_planar3 states no effort limits: the protective default saturation (five
    single-failure torque scales, below 200 N m; before it the start peaked at 993 N m) holds
    the start 3 cm off the reference and a failure at 1 s, and the run re-converges."""
    sc = _scenario(duration=2.0, failures_spec=[
        {"arm": 1, "joint": 2, "time": 1.0, "mode": "stuck", "value": 4.0}])
    ctrl, res, m = _peaks_within_limits(sc, np.full(6, np.inf))
    assert np.all(np.asarray(ctrl.u_max) < 200.0)
    assert np.any(np.abs(res.u_cmd[:50]) >= np.asarray(ctrl.u_max) * (1 - 1e-12))  # saturated
    assert m["finite"] and m["final_window_ok"], m["final_window"]


def test_default_velocity_limit_holds_the_joint_speeds_without_stated_limits():
    """dual_planar3 states no velocity limits: the default rule (the concurrent rule's
    2 rad/s per joint) keeps every joint within 2 rad/s from a start at rest 0.1 m and rad off
    the reference (before it, with e_limit off, the same start reached 9.6 rad/s), and the
    error re-converges."""
    from runtime.concurrent_gains import RULE
    sc = _scenario(duration=1.5, failures_spec=[], initial_error=[0.1, -0.1, 0.1])
    setup = build_coop(sc, impl="generated", progress=False)
    setup = replace(setup, xcd0=np.zeros(3))
    ctrl = setup.adaptive()
    assert np.all(np.isfinite(ctrl.e_limit))
    res = simulate_coop(setup, ctrl, "adaptive", lyapunov=False)
    speed = np.nanmax(np.abs(res.qd), axis=0)
    assert res.finite and np.all(speed <= RULE["v_default"]), speed
    assert np.max(np.abs(res.e[-200:])) < 1e-4


def test_stated_effort_and_velocity_limits_hold_on_a_limited_system(tmp_path):
    """The same start on a system whose arms state effort limits (100 N m per actuator on
    joint 1, 60 N m on joint 2) and velocity limits (2 rad/s): the peak torques stay within
    them and, through the default velocity-limited error, the joint speeds within their
    limits, which the same run without it exceeds."""
    from tests.limited_system import EFFORT, PER_ACTUATOR, VELOCITY, limited_system
    path = limited_system(tmp_path / "robots")
    sc = _scenario(robot=str(path), duration=2.0, failures_spec=[
        {"arm": 1, "joint": 2, "time": 1.0, "mode": "stuck", "value": 4.0}])
    limit = np.array([per[0] if per else (np.inf if e is None else e)
                      for e, per in zip(EFFORT, PER_ACTUATOR)] * 2)
    speed = np.array([np.inf if v is None else v for v in VELOCITY] * 2)
    ctrl, res, m = _peaks_within_limits(sc, limit, speed)
    assert np.all(np.isfinite(ctrl.e_limit))
    assert m["finite"] and m["final_window_ok"], m["final_window"]
    free = replace(sc, controller={**sc.controller, "e_limit": None})
    setup = build_coop(free, impl="generated", progress=False)
    res = simulate_coop(setup, setup.adaptive(), "adaptive")
    assert np.nanmax(np.abs(res.qd) / speed) > 1.5
