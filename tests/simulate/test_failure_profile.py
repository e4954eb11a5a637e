"""Time-varying failures (the general failure model) and the failure basis in closed loop.

The scenario's ``profile:`` of a failure is parsed, checked and applied as a known function
of time at every RK4 stage; in closed loop on planar3, a sine on a stuck actuator's constant
re-converges below 1e-3 rad with the basis given and not without it.
"""

import numpy as np
import pytest

from simulate import fastloop
from simulate.arm.loop import simulate
from simulate.arm.plant import Plant
from simulate.arm.scenario import scenario_from_dict
from simulate.errors import ScenarioError
from simulate.failures import FailureEvent, FailureInjector, parse_failures
from tests.simulate.test_failures import ConstantCommand, DoubleIntegrator, still

BASE = {"joint": 1, "actuator": 1, "time": 0.5, "mode": "stuck", "value": 2.0}


def test_a_profile_is_parsed_and_kept_in_the_event():
    spec = [dict(BASE, profile={"frequencies": [3.0, 7.0], "sin": [1.0, 0.0],
                                "cos": [0.5, -2.0]})]
    (ev,) = parse_failures(spec, (2,))
    assert ev.profile == ((3.0, 1.0, 0.5), (7.0, 0.0, -2.0))
    assert ev.as_dict()["profile"] == {"frequencies": [3.0, 7.0], "sin": [1.0, 0.0],
                                       "cos": [0.5, -2.0]}
    (ev,) = parse_failures([dict(BASE, profile={"frequencies": [3.0], "sin": [1.0]})], (2,))
    assert ev.profile == ((3.0, 1.0, 0.0),)  # cos defaults to zeros
    assert "profile" not in parse_failures([BASE], (2,))[0].as_dict()


@pytest.mark.parametrize("profile, field", [
    ({"sin": [1.0]}, "failures[0].profile.frequencies"),
    ({"frequencies": [0.0], "sin": [1.0]}, "failures[0].profile.frequencies[0]"),
    ({"frequencies": [2.0, 2.0]}, "failures[0].profile.frequencies[1]"),
    ({"frequencies": [2.0], "sin": [1.0, 2.0]}, "failures[0].profile.sin"),
    ({"frequencies": [2.0], "cos": ["x"]}, "failures[0].profile.cos[0]"),
    ({"frequencies": [2.0], "phase": [1.0]}, "failures[0].profile"),
    ([1.0, 2.0], "failures[0].profile"),
])
def test_malformed_profiles_name_the_field(profile, field):
    with pytest.raises(ScenarioError) as err:
        parse_failures([dict(BASE, profile=profile)], (2,), source="s.yaml")
    assert err.value.field == field


def test_weak_takes_no_profile():
    entry = {"joint": 1, "actuator": 1, "time": 0.5, "mode": "weak", "factor": 0.5,
             "profile": {"frequencies": [1.0], "sin": [1.0]}}
    with pytest.raises(ScenarioError, match="takes no profile"):
        parse_failures([entry], (2,))


def test_the_profile_is_added_to_the_constant_at_its_time():
    ev = FailureEvent(1, 1, 0.5, "stuck", 2.0, profile=((3.0, 1.0, 0.5),))
    inj = FailureInjector([ev], (2,))
    assert inj.time_varying
    inj.activate(0.6, None, np.zeros(2))
    for t in (0.6, 1.7):
        assert inj.apply(np.array([9.0, 4.0]), t)[0] == pytest.approx(
            2.0 + np.sin(3.0 * t) + 0.5 * np.cos(3.0 * t), abs=1e-15)
        assert inj.apply(np.array([9.0, 4.0]), t)[1] == 4.0


def test_a_profile_is_integrated_as_a_function_of_time():
    """Double integrator, healthy actuator at u = 0, failed one at c + a sin(w t): the velocity
    is the exact integral (RK4 exact to 4th order on each sub-step)."""
    c, a, w, tf, T = 1.0, 2.0, 5.0, 0.0123, 0.2
    plant = Plant(DoubleIntegrator(), (2,))
    ev = FailureEvent(1, 1, tf, "stuck", c, profile=((w, a, 0.0),))
    res = simulate(plant, ConstantCommand([0.0, 0.0]), still, [ev], T, dt=1e-3, substeps=4,
                   x0=np.zeros(2))
    t = res.t[-1]
    expected = c * (t - tf) + a / w * (np.cos(w * tf) - np.cos(w * t))
    assert res.qd[-1, 0] == pytest.approx(expected, abs=1e-10)
    # a held (zero-order) torque over each period would be off by about a w dt / 2 per period
    assert np.all(res.u_act[res.t > tf, 0] == pytest.approx(
        c + a * np.sin(w * res.t[res.t > tf]), abs=1e-14))


def test_a_scenario_takes_the_basis_and_refuses_a_bad_one():
    doc = {"name": "x", "robot": "planar3", "duration": 1.0, "control_rate": 1000,
           "controller": {"failure_basis": {"frequencies": [6.0]}}}
    sc = scenario_from_dict(doc)
    assert sc.controller["failure_basis"] == {"constant": True, "frequencies": [6.0]}
    doc["controller"]["failure_basis"] = {"frequencies": [-6.0]}
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict(doc)
    assert err.value.field == "controller.failure_basis"


@pytest.mark.skipif(not fastloop.c_available(), reason="no C compiler")
def test_a_sine_on_a_stuck_actuator_reconverges_with_the_basis_only():
    """planar3's default scenario, joint 3's stuck actuator at -5 + 5 sin(6 t) N m from 4.5 s
    (benchmarks/failure_basis.py): final error (last 2 s) below 1e-3 rad with the basis
    {1, sin 6t, cos 6t}, above it with the constant alone (measured 1.3e-4 and 1.6e-3 rad)."""
    from benchmarks.failure_basis import run

    without = run(frequency=6.0, amplitude=5.0, backend="c", basis=False)
    with_basis = run(frequency=6.0, amplitude=5.0, backend="c", basis=True)
    assert with_basis["worst"] < 1e-3 < without["worst"]
    assert with_basis["worst"] < 0.2 * without["worst"]


def test_an_event_comes_back_from_its_plain_data():
    ev = FailureEvent(2, 1, 0.5, "lock", profile=((3.0, 1.0, 0.5),))
    assert FailureEvent(**ev.as_dict()) == ev


def test_the_shipped_sine_scenario_reads():
    from simulate.arm.scenario import load_scenario
    from simulate.scenario_fields import default_scenario_path

    sc = load_scenario(default_scenario_path("planar3", "sine"))
    assert sc.controller["failure_basis"] == {"constant": True, "frequencies": [6.0]}
    ev = sc.failures((2, 2, 2))
    assert ev[1].profile == ((6.0, 5.0, 0.0),)
