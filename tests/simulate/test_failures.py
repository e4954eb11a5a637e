"""Failure injection: modes, timing inside a control period, admissibility checks."""

import numpy as np
import pytest

from simulate.errors import ScenarioError
from simulate.failures import FailureEvent, FailureInjector, actuator_index, parse_failures
from simulate.arm.loop import simulate
from simulate.arm.plant import Plant


class DoubleIntegrator:
    """``qdd = tau`` for one joint: integrates exactly with RK4 for piecewise-constant tau."""

    n = 1

    def forward_dynamics(self, q, qd, tau):
        return np.asarray(tau, dtype=float).copy()

    def mass_matrix(self, q):
        return np.eye(1)


class ConstantCommand:
    """A stand-in controller commanding fixed actuator torques."""

    def __init__(self, u):
        self.u = np.asarray(u, dtype=float)
        self.lam = 1.0

    def step(self, q, qd, q_ref, qd_ref, qdd_ref):
        return self.u.copy()

    @property
    def theta_hat(self):
        return np.zeros((self.u.size, 1))

    @property
    def p_hat(self):
        return np.zeros(self.u.size)


def still(t):
    return np.zeros(1), np.zeros(1), np.zeros(1)


def test_actuator_index_is_joint_major():
    assert [actuator_index((2, 3, 1), i, j) for i, j in
            ((1, 1), (1, 2), (2, 1), (2, 3), (3, 1))] == [0, 1, 2, 4, 5]


def test_modes_apply_the_right_torque():
    ev = [FailureEvent(1, 1, 0.5, "stuck", 7.0), FailureEvent(2, 2, 0.5, "lock"),
          FailureEvent(3, 1, 0.5, "float")]
    inj = FailureInjector(ev, (2, 2, 2))
    cmd = np.arange(1.0, 7.0)
    assert np.array_equal(inj.apply(cmd), cmd)
    inj.activate(0.4, cmd, cmd)
    assert not inj.failed.any()
    before = cmd * 10  # torques applied just before the instant
    assert inj.activate(0.5, before, cmd)
    out = inj.apply(cmd + 100)
    assert out[0] == 7.0          # stuck at the given value
    assert out[3] == before[3]    # locked at the torque it had just before
    assert out[4] == 0.0          # floating
    assert np.array_equal(out[[1, 2, 5]], (cmd + 100)[[1, 2, 5]])


def test_lock_at_time_zero_takes_first_command():
    inj = FailureInjector([FailureEvent(1, 2, 0.0, "lock")], (2,))
    inj.activate(0.0, None, np.array([3.0, 4.0]))
    assert inj.apply(np.array([9.0, 9.0])).tolist() == [9.0, 4.0]


@pytest.mark.parametrize("mode,value", [("stuck", -3.0), ("lock", None), ("float", None)])
def test_failure_inside_a_substep_takes_effect_at_its_instant(mode, value):
    """Velocity of a double integrator after a failure at a time off the integration grid."""
    u, T, tf = 2.0, 0.05, 0.012345
    plant = Plant(DoubleIntegrator(), (2,))
    res = simulate(plant, ConstantCommand([u, u]), still, [FailureEvent(1, 1, tf, mode, value)],
                   T, dt=1e-3, substeps=4, x0=np.zeros(2))
    stuck = {"stuck": value, "lock": u, "float": 0.0}[mode]
    # applied torque logged at the ticks: healthy before, failed after
    assert np.all(res.u_act[res.t < tf, 0] == u)
    assert np.all(res.u_act[res.t > tf, 0] == stuck)
    # qd at the last logged tick t_N-1 = T - dt, compare with the exact integral
    t_last = res.t[-1]
    expected = 2 * u * tf + (u + stuck) * (t_last - tf)
    assert res.qd[-1, 0] == pytest.approx(expected, abs=1e-12)


def test_too_many_failures_on_a_joint_is_rejected_with_file_and_field():
    spec = [{"joint": 2, "actuator": 1, "time": 1.0, "value": 1.0},
            {"joint": 2, "actuator": 2, "time": 2.0, "value": 1.0}]
    with pytest.raises(ScenarioError) as err:
        parse_failures(spec, (2, 2), source="scen.yaml")
    msg = str(err.value)
    assert "scen.yaml" in msg and "'failures'" in msg and "joint 2" in msg


@pytest.mark.parametrize("entry,field", [
    ({"joint": 3, "actuator": 1, "time": 1.0, "value": 1.0}, "failures[0].joint"),
    ({"joint": 1, "actuator": 3, "time": 1.0, "value": 1.0}, "failures[0].actuator"),
    ({"joint": 1, "actuator": 1, "time": -1.0, "value": 1.0}, "failures[0].time"),
    ({"joint": 1, "actuator": 1, "time": 1.0}, "failures[0].value"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "melt"}, "failures[0].mode"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "float", "value": 2}, "failures[0].value"),
    ({"joint": 1, "actuator": 1}, "failures[0].time"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak"}, "failures[0].factor"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak", "factor": 1.0},
     "failures[0].factor"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak", "factor": 0.0},
     "failures[0].factor"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak", "factor": "half"},
     "failures[0].factor"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak", "factor": 0.5, "value": 1.0},
     "failures[0].value"),
    ({"joint": 1, "actuator": 1, "time": 1.0, "value": 1.0, "factor": 0.5},
     "failures[0].factor"),
])
def test_malformed_entries_name_the_field(entry, field):
    with pytest.raises(ScenarioError) as err:
        parse_failures([entry], (2, 2), source="s.yaml")
    assert err.value.field == field and err.value.source == "s.yaml"


def test_same_actuator_twice_is_rejected():
    e = {"joint": 1, "actuator": 1, "time": 1.0, "value": 1.0}
    with pytest.raises(ScenarioError, match="fails twice"):
        parse_failures([e, dict(e, time=2.0)], (3,))


def test_events_come_back_sorted():
    spec = [{"joint": 1, "actuator": 1, "time": 3.0, "value": 1.0},
            {"joint": 2, "actuator": 2, "time": 1.0, "mode": "float"}]
    assert [e.time for e in parse_failures(spec, (2, 2))] == [1.0, 3.0]


def test_weak_actuator_delivers_its_factor_of_the_command():
    ev = parse_failures([{"joint": 1, "actuator": 2, "time": 0.5, "mode": "weak",
                          "factor": 0.25}], (2, 2))
    assert ev == [FailureEvent(1, 2, 0.5, "weak", None, 0.25)]
    assert ev[0].as_dict()["factor"] == 0.25
    inj = FailureInjector(ev, (2, 2))
    cmd = np.array([4.0, -8.0, 1.0, 2.0])
    inj.activate(0.4, cmd, cmd)
    assert np.array_equal(inj.apply(cmd), cmd)
    assert inj.activate(0.5, cmd, cmd)
    assert inj.apply(cmd).tolist() == [4.0, -2.0, 1.0, 2.0]
    assert inj.apply(2 * cmd).tolist() == [8.0, -4.0, 2.0, 4.0]   # follows the command
    assert not inj.failed.any()


def test_weak_counts_towards_the_m_minus_one_rule():
    spec = [{"joint": 1, "actuator": 1, "time": 1.0, "mode": "weak", "factor": 0.5},
            {"joint": 1, "actuator": 2, "time": 2.0, "value": 1.0}]
    with pytest.raises(ScenarioError, match="joint 1"):
        parse_failures(spec, (2,), source="s.yaml")


def test_weak_inside_a_substep_takes_effect_at_its_instant():
    u, T, tf, kappa = 2.0, 0.05, 0.012345, 0.3
    plant = Plant(DoubleIntegrator(), (2,))
    res = simulate(plant, ConstantCommand([u, u]), still,
                   [FailureEvent(1, 1, tf, "weak", factor=kappa)], T, dt=1e-3, substeps=4,
                   x0=np.zeros(2))
    assert np.all(res.u_act[res.t > tf, 0] == kappa * u)
    expected = 2 * u * tf + (u + kappa * u) * (res.t[-1] - tf)
    assert res.qd[-1, 0] == pytest.approx(expected, abs=1e-12)


def test_cooperating_systems_refuse_weak_naming_the_field():
    from simulate.system.scenario import parse_coop_failures
    with pytest.raises(ScenarioError) as err:
        parse_coop_failures([{"arm": 1, "joint": 2, "time": 1.0, "mode": "weak"}], (3, 3),
                            "dual.yaml")
    assert err.value.field == "failures[0].mode" and err.value.source == "dual.yaml"
    with pytest.raises(ScenarioError) as err:
        parse_coop_failures([{"arm": 1, "joint": 2, "time": 1.0, "value": 1.0, "factor": 0.5}],
                            (3, 3), "dual.yaml")
    assert err.value.field == "failures[0]"
