"""MuJoCo as the plant of a cooperating system (``plant: mujoco``,
simulate/system/mujoco_plant.py): its task-space dynamics agree with the generated model, the
heavier object is MuJoCo's free body, the welds hold the grasps to 1e-6 m, and the generated
cooperative controller closes the loop on it (a CI-sized run of dual_planar3)."""

from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("mujoco")

from derive.system import load_system  # noqa: E402
from simulate.errors import ScenarioError  # noqa: E402
from simulate.system.loop import simulate_coop  # noqa: E402
from simulate.system.metrics import coop_metrics  # noqa: E402
from simulate.system.mujoco_plant import MujocoSystemPlant, system_agreement  # noqa: E402
from simulate.system.package import system_package  # noqa: E402
from simulate.system.run import plant_check  # noqa: E402
from simulate.system.scenario import coop_scenario_from_dict, load_coop_scenario  # noqa: E402
from simulate.system.setup import build_coop  # noqa: E402

SCENARIO = "simulate/scenarios/dual_planar3_mujoco.yaml"


@pytest.fixture(scope="module")
def system():
    return load_system("dual_planar3")


@pytest.fixture(scope="module")
def package(system):
    return system_package(system, progress=False)[0]


def test_mujocos_task_space_dynamics_are_the_generated_models(system, package):
    plant = MujocoSystemPlant(system, system.theta)
    assert plant.model.nq == 6 + 7 and plant.model.nv == 6 + 6 and plant.model.nu == 6
    check = system_agreement(plant, package, states=6, seed=2)
    assert check["task_inertia"] < 1e-10 and check["task_bias"] < 1e-10, check


def test_the_heavier_object_is_mujocos_free_body(system, package):
    sc = load_coop_scenario(SCENARIO)
    setup = build_coop(replace(sc, comparison=False), progress=False)
    plant = setup.plant()
    body = plant.model.body("object").id
    assert plant.model.body_mass[body] == pytest.approx(1.3 * 2.0, abs=1e-12)
    np.testing.assert_allclose(plant.model.body_ipos[body], [0.05, 0.02, 0.0], atol=1e-12)
    # the generated model with the same (true) parameters is MuJoCo's, not the nominal one
    check = plant_check(setup)
    assert check["task_inertia"] < 1e-10 and check["task_bias"] < 1e-10, check
    from reference import cooperative as coop

    xc = system.object_pose + np.array([0.01, -0.02, 0.03])
    q = package.ik(xc)
    xcd = np.array([0.1, -0.05, 0.2])
    D_mj, b_mj = plant.task_terms(xc, xcd, q)
    # the numpy reference with the same true parameters (simulate/model_error.py's)
    th = setup.theta_true
    np.testing.assert_allclose(D_mj, coop.task_inertia(system, xc, q, th), rtol=0, atol=1e-10)
    np.testing.assert_allclose(b_mj, coop.task_coriolis(system, xc, xcd, q, th) @ xcd
                               + coop.task_gravity(system, xc, q, th), rtol=0, atol=1e-10)
    assert np.abs(D_mj - package.task_inertia(xc, q)).max() > 0.1   # not the nominal bar


def test_the_generated_controller_closes_the_loop_on_mujoco():
    sc = load_coop_scenario(SCENARIO)
    assert sc.plant == "mujoco"
    sc = replace(sc, duration=2.5, comparison=False, failures_spec=[
        {"arm": 1, "joint": 2, "time": 1.0, "mode": "stuck", "value": 4.0}])
    setup = build_coop(sc, progress=False)
    assert setup.impl == "generated"
    res = simulate_coop(setup, setup.adaptive(), "adaptive")
    m = coop_metrics(res, 1e-3, 1.0, 1e-3)
    assert res.finite and m["final_window_ok"], m["final_window"]
    assert res.closure["position"] < 1e-6 and res.closure["rotation"] < 1e-6, res.closure
    assert res.u_act[-1, 1] == 4.0  # the failed MuJoCo actuator holds its stuck value


def test_only_the_object_may_differ_on_mujoco():
    doc = {"robot": "dual_planar3", "plant": "mujoco", "true_parameters": {"scale": 1.1}}
    with pytest.raises(ScenarioError, match="remove scale and values"):
        coop_scenario_from_dict(doc, "x.yaml")


def test_plant_mujoco_from_the_command_line(capsys):
    from simulate.cli import main
    from simulate.system.scenario import default_coop_scenario_path, with_coop_plant

    sc = with_coop_plant(load_coop_scenario(default_coop_scenario_path("dual_planar3")),
                         "mujoco")
    assert sc.plant == "mujoco" and "object" in sc.true_parameters
    assert main(["run", "dual_planar3", "--plant", "reference", "--no-plots"]) == 2
    assert "--plant mujoco only" in capsys.readouterr().err


def test_a_campaign_run_on_mujoco():
    """One run of a cooperative campaign (what each Dask worker does) on the MuJoCo plant."""
    from simulate.campaign.cooperative import run_pattern

    sc = load_coop_scenario(SCENARIO)
    sc = replace(sc, duration=2.5, metrics={**sc.metrics, "final_window": 1.0})
    m = run_pattern(sc, (4,), [1.0], [-2.0])
    assert m["finite"] and m["final_window_ok"], m["final_window"]
    assert m["closure"]["position"] < 1e-6
