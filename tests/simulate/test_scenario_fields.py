"""The scenario field reader both kinds share (simulate/scenario_fields.py) and the one
sampled-loop skeleton (simulate/loop.py)."""

import numpy as np
import pytest

from simulate.arm.scenario import scenario_from_dict
from simulate.errors import ScenarioError
from simulate.loop import sampled_loop
from simulate.scenario_fields import SCENARIO_DIR, common_fields, default_scenario_path
from simulate.system.scenario import coop_scenario_from_dict

COMMON = {"duration": 3.0, "control_rate": 500, "substeps": 2, "initial_error": [0.01, 0.0, 0.0],
          "true_parameters": {"scale": 1.1}, "initial_estimate": {"scale": 0.8},
          "metrics": {"target": 2e-3}, "comparison": False,
          "noise": {"q": 1e-5, "qd": 1e-3, "seed": 3}, "description": "x"}


def test_both_kinds_read_the_common_fields_alike():
    arm = scenario_from_dict({"robot": "planar3", **COMMON})
    system = coop_scenario_from_dict({"robot": "dual_planar3", **COMMON})
    for key, val in common_fields(COMMON, "<memory>").items():
        if key == "noise":
            same = [{k: v for k, v in vars(n).items() if k != "_rng"}
                    for n in (getattr(arm, key), getattr(system, key), val)]
            assert same[0] == same[1] == same[2] and same[0]["q"] == 1e-5
        else:
            assert getattr(arm, key) == getattr(system, key) == val
    assert arm.dt == system.dt == pytest.approx(2e-3) and arm.substeps == system.substeps == 2


@pytest.mark.parametrize("doc, field", [
    ({"robot": "planar3", "plant": "closed_chain"}, "plant"),          # a system's key
    ({"robot": "planar3", "duration": -1}, "duration"),
    ({"robot": "planar3", "metrics": {"target": 0}}, "metrics.target"),
    ({"robot": "planar3", "controller": {"lam": [1, -1, 1]}}, "controller.lam"),
])
def test_arm_fields_are_checked(doc, field):
    with pytest.raises(ScenarioError, match=f"'{field}'"):
        scenario_from_dict(doc, "a.yaml")


@pytest.mark.parametrize("doc, field", [
    ({"robot": "dual_planar3", "backends": {"plant": "generated"}}, "backends"),   # an arm's
    ({"robot": "dual_planar3", "substeps": 0}, "substeps"),
    ({"robot": "dual_planar3", "failures": {"arm": 1}}, "failures"),
    ({"robot": "dual_planar3", "noise": {"sigma": 1}}, "noise.sigma"),
])
def test_system_fields_are_checked(doc, field):
    with pytest.raises(ScenarioError, match=f"'{field}'"):
        coop_scenario_from_dict(doc, "s.yaml")


def test_default_scenario_paths():
    assert default_scenario_path("planar3").endswith("planar3_default.yaml")
    assert default_scenario_path("dual_planar3", "campaign").endswith(
        "dual_planar3_campaign.yaml")
    assert default_scenario_path("planar3", "campaign") == f"{SCENARIO_DIR}/planar3_default.yaml"


class _Recorder:
    """x' = -x + tau on one state; logs every tick; stops after ``stop`` ticks."""

    torque = None

    def __init__(self, stop):
        self.stop, self.log = stop, []

    def settle(self, x):
        return x

    def rhs(self, x, tau):
        return -x + tau

    def observe(self, k, t, x, controller):
        return (x,), (t,)

    def record(self, k, t, x, ref, u, injector):
        self.log.append((k, t, float(x[0]), float(u[0])))
        return k + 1 < self.stop


class _Injector:
    def __init__(self):
        self.calls = []

    def activate(self, t, prev, u):
        self.calls.append(t)

    def apply(self, u):
        return u

    def next_time(self, t):
        return np.inf


class _Hold:
    def step(self, x, t):
        return np.array([1.0])


def test_sampled_loop_order_and_stop():
    rec, inj = _Recorder(stop=10 ** 6), _Injector()
    x = sampled_loop(rec, _Hold(), inj, np.array([0.0]), 50, 0.01, 4)
    assert [k for k, *_ in rec.log] == list(range(50))
    assert np.isclose(x[0], 1.0 - np.exp(-0.5), atol=1e-9)       # RK4 of x' = 1 - x
    assert inj.calls[0] == 0.0 and len(inj.calls) == 50 * (1 + 4)  # tick + each sub-step
    rec = _Recorder(stop=7)
    sampled_loop(rec, _Hold(), _Injector(), np.array([0.0]), 50, 0.01, 4)
    assert len(rec.log) == 7                                       # a false record ends it
