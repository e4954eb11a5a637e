"""MuJoCo as the plant (scenario key ``plant: mujoco``, simulate/arm/mujoco_plant.py): its
dynamics agree with the generated model, failures act on its actuators, and the concurrent
controller closes the loop on it (a CI-sized run of robots/mjarm)."""

import numpy as np
import pytest

pytest.importorskip("mujoco")

from codegen import load  # noqa: E402
from derive.arm import load_description  # noqa: E402
from simulate.arm.mujoco_plant import MujocoPlant, agreement  # noqa: E402
from simulate.arm.run import build, run_once  # noqa: E402
from simulate.arm.scenario import load_scenario, scenario_from_dict  # noqa: E402
from simulate.errors import ScenarioError  # noqa: E402
from simulate.robots import load_robot  # noqa: E402
from simulate.scenario_fields import default_scenario_path  # noqa: E402


@pytest.fixture(scope="module")
def mjarm(generated_package):
    return load(generated_package("mjarm"))


@pytest.mark.parametrize("name", ["mjarm", "arm6"])  # an MJCF file, and a URDF in MuJoCo
def test_mujocos_mass_matrix_and_bias_are_the_generated_models(name, generated_package):
    plant = MujocoPlant(load_description(name))
    check = agreement(plant, load(generated_package(name)), states=6)
    assert check["mass_matrix"] < 1e-10 and check["bias"] < 1e-10, check


def test_one_motor_per_actuator_each_driving_its_joint():
    plant = MujocoPlant(load_description("mjarm"))
    assert plant.model.nu == plant.n_act == 6 and plant.model.nq == 4
    u = np.array([1.0, 2.0, -3.0, 0.5, 4.0, -7.0])
    plant.rhs(np.zeros(8), u)
    np.testing.assert_allclose(plant.data.actuator_force, u)
    np.testing.assert_allclose(plant.data.qfrc_actuator, [3.0, -2.5, 4.0, -7.0])


def test_the_acceleration_is_mujocos_forward_dynamics(mjarm):
    import mujoco

    plant = MujocoPlant(load_description("mjarm"))
    rng = np.random.default_rng(5)
    q, qd = rng.uniform(-0.5, 0.5, (2, 4)) * np.array([1.0, 1.0, 1.0, 0.05])  # slide: m
    u = rng.uniform(-5, 5, 6)
    tau = np.bincount(plant.joint_of, weights=u, minlength=4)
    x = np.concatenate([q, qd])
    # inside the ranges and moving, MuJoCo's frictionloss constraint acts roughly as the
    # model's Coulomb friction (its bound, opposing qd; softened by the constraint solver)
    qdd = plant.rhs(x, u)[4:]
    model = mjarm.forward_dynamics(q, qd, tau)
    assert np.all(np.isfinite(qdd)) and np.abs(qdd - model).max() < 0.05 * np.abs(model).max()
    # without it, the rest is the model's forward dynamics exactly
    plant.model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS)
    theta = np.array(mjarm.THETA)
    theta[[i for i, n in enumerate(mjarm.PARAM_NAMES) if n.startswith("fc_")]] = 0.0
    np.testing.assert_allclose(plant.rhs(x, u)[4:], mjarm.forward_dynamics(q, qd, tau, theta),
                               rtol=0, atol=1e-9)


def test_the_controller_closes_the_loop_on_mujoco(mjarm):
    sc = load_scenario(default_scenario_path("mjarm"))
    assert sc.plant == "mujoco"
    from dataclasses import replace
    sc = replace(sc, duration=1.5, failures_spec=[
        {"joint": 1, "actuator": 1, "time": 0.5, "mode": "stuck", "value": 10.0}])
    setup = build(sc, load_robot("mjarm", package=mjarm))
    assert isinstance(setup.plant, MujocoPlant)
    assert setup.plant_check["mass_matrix"] < 1e-10 and setup.plant_check["bias"] < 1e-10
    res = run_once(setup, setup.adaptive("generated", mjarm))
    assert np.all(np.isfinite(res.e))
    assert np.abs(res.e[res.t > 1.0]).max() < 1e-3
    assert res.u_act[-1, 0] == 10.0  # the failed MuJoCo actuator holds its stuck value


def test_plant_mujoco_refuses_a_scaled_model():
    doc = {"robot": "mjarm", "plant": "mujoco", "true_parameters": {"scale": 1.1}}
    with pytest.raises(ScenarioError, match="remove scale and values"):
        scenario_from_dict(doc, "x.yaml")
    with pytest.raises(ScenarioError, match="expected one of"):
        scenario_from_dict({"robot": "mjarm", "plant": "bullet"}, "x.yaml")


def test_a_dh_table_is_built_in_mujoco_from_its_description(generated_package):
    plant = MujocoPlant(load_description("planar3"))
    assert plant.model.nu == 6 and plant.model.nq == 3
    check = agreement(plant, load(generated_package("planar3")), states=6)
    assert check["mass_matrix"] < 1e-10 and check["bias"] < 1e-10, check


#: A payload off the axes with a full inertia, and a heavier link: the model error of
#: simulate/model_error.py, as bodies added to MuJoCo's model.
MODEL_ERROR = {"payload": {"mass": 0.15, "com": [0.03, 0.02, -0.01],
                           "inertia": [1e-3, 2e-3, 3e-3]},
               "links": {2: {"mass": 1.2}}}


@pytest.mark.parametrize("name", ["planar3", "mjarm", "arm6"])  # DH, MJCF, URDF
def test_a_payload_in_mujoco_is_the_reference_plants_payload(name):
    from simulate.model_error import ARM_KEYS, apply_model_error

    robot = load_robot(name, plant="reference")
    theta = apply_model_error(robot.theta_nominal, robot.param_names, MODEL_ERROR, ARM_KEYS,
                              robot.n)
    reference = robot.make_dynamics(theta)
    plant = MujocoPlant(load_description(name), MODEL_ERROR)
    nominal = MujocoPlant(load_description(name))
    rng = np.random.default_rng(3)
    for _ in range(4):
        q = rng.uniform(-1, 1, robot.n)
        D = reference.mass_matrix(q)
        np.testing.assert_allclose(plant.mass_matrix(q), D, rtol=0, atol=1e-10)
        assert np.abs(nominal.mass_matrix(q) - D).max() > 1e-4   # the bodies matter


def test_a_link_lighter_than_described_is_refused():
    with pytest.raises(ValueError, match="must be >= 1"):
        MujocoPlant(load_description("planar3"), {"links": {2: {"mass": 0.9}}})


def test_the_run_checks_mujoco_at_the_plants_parameters(generated_package):
    """planar3's default scenario has a payload: MuJoCo's model with its body against the
    generated model at the true parameters (not the nominal ones)."""
    from simulate.arm.scenario import with_plant

    sc = with_plant(load_scenario(default_scenario_path("planar3")), "mujoco")
    assert "payload" in sc.true_parameters
    setup = build(sc, load_robot("planar3", package=load(generated_package("planar3"))))
    assert setup.plant_check["mass_matrix"] < 1e-10 and setup.plant_check["bias"] < 1e-10


def test_the_mujoco_benchmark_runs_its_three_loops():
    from benchmarks.mujoco import bench_arm

    rows = bench_arm("planar3", 0.6)
    assert [r[1:3] for r in rows] == [["Python", "mujoco"], ["Python", "model"],
                                      ["C loop", "model"]]
    assert all(float(r[4]) > 0 for r in rows)


def test_the_controller_closes_the_loop_on_a_dh_arm_with_a_payload_body(generated_package):
    from dataclasses import replace

    from simulate.arm.scenario import with_plant

    pkg = load(generated_package("planar3"))
    sc = with_plant(load_scenario(default_scenario_path("planar3")), "mujoco")
    sc = replace(sc, duration=2.0, failures_spec=[
        {"joint": 1, "actuator": 1, "time": 0.5, "mode": "stuck", "value": 20.0}])
    setup = build(sc, load_robot("planar3", package=pkg))
    assert setup.plant.model.body("payload").mass[0] == pytest.approx(0.15)
    res = run_once(setup, setup.adaptive("generated", pkg))
    assert np.all(np.isfinite(res.e)) and np.abs(res.e[res.t > 1.5]).max() < 1e-3
    assert res.u_act[-1, 0] == 20.0
