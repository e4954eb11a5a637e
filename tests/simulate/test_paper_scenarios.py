"""The demonstrations of the concurrent-actuation controller, with an independent plant.

The default planar3 scenario (two actuators per joint, gravity on, a plant with a payload off
the axes of its last link that the description lacks, estimates starting from the description's
values, joint 1 actuator 1 stuck at +20 N m from 2 s, joint 3 actuator 2 stuck at -5 N m from
4.5 s, at 1 kHz, cut to 8 s) is run with the numeric reference (reference/) as the plant (no generated
dynamics in the loop) and the generated C controller: the last 2 s stay below 1e-3 rad on
every joint and the estimates stay bounded. The non-adaptive controller keeps a persistent
error above the target. The PUMA 560 default scenario (three failures on different joints) is
run on its freshly generated package.
"""

from dataclasses import replace

import numpy as np
import pytest

from simulate.robots import load_robot
from simulate.arm.run import build, run_once
from simulate.arm.scenario import default_scenario_path, load_scenario

from .conftest import final_max


@pytest.fixture(scope="module")
def planar3_reference_setup():
    # cut to 8 s (both failures, at 2 and 4.5 s, and the 2 s final window from 6 s); the
    # 15 s run on the generated plant is make sim's, its figures are in the README
    sc = replace(load_scenario(default_scenario_path("planar3")), duration=8.0)
    robot = load_robot("planar3", plant="reference", regressor="generated")
    assert robot.plant_backend == "reference"
    return build(sc, robot)


def test_planar3_default_scenario_on_the_reference_plant(planar3_reference_setup):
    setup = planar3_reference_setup
    # structural model error: the plant is not a scaled description, theta0 is the description
    nominal = setup.robot.theta_nominal
    assert np.array_equal(setup.theta0, nominal)
    ratio = setup.theta_true / np.where(nominal == 0, 1.0, nominal)
    assert np.ptp(ratio[nominal != 0]) > 0.05 and np.any(setup.theta_true[nominal == 0] != 0)
    ctrl = setup.adaptive("generated")
    res = run_once(setup, ctrl, lyapunov=False)
    fin = final_max(res)
    assert np.all(fin < 1e-3), fin
    assert np.all(np.isfinite(res.theta_hat_final)) and np.all(np.isfinite(res.p_hat_final))
    # bounded: no estimate grows beyond a few times the size of the true parameters
    assert res.theta_norm.max() < 5 * np.linalg.norm(setup.theta_true)


def test_planar3_fixed_controller_keeps_a_persistent_error():
    sc = load_scenario(default_scenario_path("planar3"))
    setup = build(sc, load_robot("planar3", plant="generated", regressor="generated"))
    fin_fixed = final_max(run_once(setup, setup.fixed(), lyapunov=False))
    fin_adaptive = final_max(run_once(setup, setup.adaptive("generated"), lyapunov=False))
    assert fin_fixed.max() > 1e-3
    assert np.all(fin_fixed > 5 * fin_adaptive)


def test_puma560_default_scenario(generated_package, monkeypatch):
    """PUMA 560, two actuators per joint, three failures on different joints, 15 s at 1 kHz:
    the generated controller meets the target on every joint, the fixed one does not."""
    from simulate import robots

    out = generated_package("puma560")
    monkeypatch.setattr(robots, "GENERATED_DIR", out.parent)
    sc = load_scenario(default_scenario_path("puma560"))
    assert len({ev["joint"] for ev in sc.failures_spec}) >= 3
    setup = build(sc, load_robot("puma560", plant="generated", regressor="generated"))
    assert np.array_equal(setup.theta0, setup.robot.theta_nominal)
    assert not np.allclose(setup.theta_true, setup.robot.theta_nominal)
    res = run_once(setup, setup.adaptive("generated"), lyapunov=False)
    fin = final_max(res)
    assert np.all(fin < 1e-3), fin
    assert np.all(np.isfinite(res.theta_hat_final))
    fin_fixed = final_max(run_once(setup, setup.fixed(), lyapunov=False))
    assert fin_fixed.max() > 1e-3 and np.all(fin_fixed > 2 * fin)
