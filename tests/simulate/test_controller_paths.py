"""Every path that closes a loop builds the same controller for the same scenario.

``simulate run``, the campaign (generated C and the numpy oracle, as its workers build it), the
sweep, the C loop and the noise benchmarks all take their controller options from
``simulate.gains`` and build through ``simulate.controllers.concurrent_controller``; a campaign
that ran the law's neutral gains instead (lam = 5, K = 10, no robustness option) re-converged 0
of 26 planar3 patterns while ``simulate run`` met its target. The cooperative kind: ``simulate
run`` and the campaign worker build the same controller. And a few single-arm campaign patterns
on the generated controller re-converge.
"""

from dataclasses import replace

import numpy as np
import pytest

from simulate import fastloop
from simulate.campaign.concurrent import (concurrent_campaign, draw_failures,
                                          infeasible_joints, run_pattern, run_setup)
from simulate.controllers import NumpyConcurrentController, controller_settings
from simulate.arm.run import build
from simulate.arm.scenario import default_scenario_path, load_scenario
from simulate.sweep import default_controller

pytestmark = pytest.mark.skipif(not fastloop.c_available(), reason="no C compiler")


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(default_scenario_path("planar3"))


@pytest.fixture(scope="module")
def noisy():
    return load_scenario(default_scenario_path("planar3").replace("_default", "_noisy"))


def _same(a: dict, b: dict, what: str):
    assert set(a) == set(b), what
    for k in a:
        np.testing.assert_array_equal(np.asarray(a[k]), np.asarray(b[k]), err_msg=f"{what}: {k}")


def _campaign_controller(sc, impl):
    camp = concurrent_campaign(sc, max_patterns=1, impl=impl)
    spec = camp.specs[0]
    failures = draw_failures(camp.context, spec)
    packages = {p.name: str(p.unpack()) for p in camp.packages}
    return camp, run_setup(camp.context, failures, packages)[1]


@pytest.mark.parametrize("which", ["default", "noisy"])
def test_run_campaign_sweep_and_c_loop_build_one_controller(scenario, noisy, which):
    sc = scenario if which == "default" else noisy
    setup = build(sc)
    run_gen = setup.adaptive("generated")
    run_np = setup.adaptive("oracle")
    assert isinstance(run_np, NumpyConcurrentController)
    assert not isinstance(run_gen, NumpyConcurrentController)
    want = controller_settings(run_gen)
    # the rule, not the law's neutral values
    assert np.all(want["lam"] != 5.0) and np.all(np.isfinite(want["u_max"]))
    assert want["step_limit"] < np.inf and want["sigma"] > 0 and want["vd_delay"] > 0
    _same(want, controller_settings(run_np), "simulate run: generated vs oracle")
    for impl in ("generated", "oracle"):
        camp, ctrl = _campaign_controller(sc, impl)
        assert camp.definition["controller_impl"] == impl
        _same(want, controller_settings(ctrl), f"campaign ({impl})")
    noise = {"velocity_noise": sc.noise.qd if sc.noise is not None else 0.0}
    robot = setup.robot
    c_loop = fastloop.make_controller(fastloop.package_for(robot.name, robot.actuators), robot,
                                      robot.actuators, setup.theta0, sc.dt, rule=noise,
                                      **sc.controller)
    _same(want, controller_settings(c_loop), "C loop / sweep / noise benchmark (C)")
    swept = default_controller(robot, robot.actuators, setup.theta0, sc.dt, rule=noise,
                               **sc.controller)
    _same(want, controller_settings(swept), "sweep (python)")


def test_scenario_keys_override_the_rule_on_every_path(scenario):
    sc = replace(scenario, controller={"sigma": 0.0, "u_max": None})
    run = controller_settings(build(sc).adaptive("generated"))
    assert run["sigma"] == 0.0 and np.all(run["u_max"] == np.inf)
    _same(run, controller_settings(_campaign_controller(sc, "generated")[1]), "campaign")


def test_generated_campaign_patterns_reconverge(scenario):
    """Three planar3 patterns, two of them with three failed actuators, on the generated C
    controller as the campaign's workers run it (shortened to 8 s, failures by 3.6 s)."""
    sc = replace(scenario, duration=8.0)
    camp = concurrent_campaign(sc, impl="generated", t_range=(0.8, 3.6))
    want = {"J1A1", "J1A2+J2A1+J3A2", "J1A1+J2A2+J3A1"}
    specs = [s for s in camp.specs if s.label in want]
    assert len(specs) == 3
    packages = {p.name: str(p.unpack()) for p in camp.packages}
    for spec in specs:
        failures = draw_failures(camp.context, spec)
        row = run_pattern(camp.context, spec, failures, packages)
        assert row["feasible"], (spec.label, failures)
        assert row["reconverged"], (spec.label, row["final_window_max"], failures)
        assert row["final_window_max"] < 1e-3


def test_feasibility_rule():
    times = np.linspace(0.0, 1.0, 11)
    tau = np.tile([50.0, -20.0], (11, 1))
    acts, u_max = (2, 2), [40.0, 40.0, 40.0, 40.0]
    stuck = [{"joint": 1, "actuator": 1, "time": 0.5, "mode": "stuck", "value": -10.0}]
    # the other actuator of joint 1 must give 60 > 0.9 * 40 from t = 0.5 on
    assert infeasible_joints(stuck, times, tau, acts, u_max) == [1]
    helps = [{**stuck[0], "value": 20.0}]          # leaves 30 <= 36
    assert infeasible_joints(helps, times, tau, acts, u_max) == []
    floating = [{"joint": 2, "actuator": 2, "time": 0.2, "mode": "float", "value": None}]
    assert infeasible_joints(floating, times, tau, acts, u_max) == []   # 20 <= 36
    assert infeasible_joints(floating, times, tau, acts, [40, 40, 20, 20]) == [2]
    locked = [{"joint": 1, "actuator": 2, "time": 0.3, "mode": "lock", "value": None}]
    assert infeasible_joints(locked, times, tau, acts, u_max) == []    # 25 left, 36 there
    assert infeasible_joints(stuck, times, tau, acts, None) == []
    # a weak actuator keeps kappa * u_max: joint 1 needs 50 of 0.9 * (40 + 0.5 * 40) = 54
    weak = [{"joint": 1, "actuator": 1, "time": 0.5, "mode": "weak", "value": None,
             "factor": 0.5}]
    assert infeasible_joints(weak, times, tau, acts, u_max) == []
    assert infeasible_joints([{**weak[0], "factor": 0.3}], times, tau, acts, u_max) == [1]


def test_coop_run_and_campaign_build_one_controller():
    from simulate.system.scenario import load_coop_scenario
    from simulate.campaign.cooperative import prepared
    from simulate.system.scenario import default_coop_scenario_path
    from simulate.system.setup import build_coop, controller_summary

    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3", "campaign"))
    run = build_coop(replace(sc, failures_spec=[]), events=[]).adaptive()
    worker = prepared(sc)[1]
    assert controller_summary(run) == controller_summary(worker)
    for name in ("theta_hat", "rho_hat", "K_hat", "lam", "K"):
        np.testing.assert_array_equal(np.asarray(getattr(run, name)),
                                      np.asarray(getattr(worker, name)), err_msg=name)



def test_campaign_command_reconverges_on_planar3(tmp_path, capsys):
    """The README's ``make campaign ROBOT=planar3`` as the command line runs it, cut to two
    patterns of 6 s on one worker: exit status 0 and both runs re-converged."""
    from simulate.cli import main

    out = tmp_path / "camp"
    status = main(["campaign", "planar3", "--max-patterns", "2", "--duration", "6",
                   "--workers", "1", "--no-progress", "--out", str(out)])
    text = capsys.readouterr().out
    assert status == 0, text
    assert "planar3: 2/2 feasible runs re-converged (100.0 %)" in text
    assert "controller generated" in (out / "report.md").read_text()
