"""The closed loop in C (simulate/fastloop.py) against simulate.arm.loop.simulate.

planar3 (generated/planar3), its generated controller with the simulator's default options,
failures of every mode (one inside a sub-step, one at t = 0), measurement noise with encoder
quantisation, an initial offset: the C loop and the Python loop, given the same inputs, must
produce the same states, commands and estimates, and the C loop's per-block reductions must
be the maxima of what the Python loop logs.
"""

import numpy as np
import pytest

from simulate import fastloop
from simulate.failures import FailureEvent
from simulate.arm.loop import simulate
from simulate.noise import MeasurementNoise
from simulate.arm.plant import Plant
from simulate.robots import load_generated, load_robot
from simulate.sweep import default_controller, long_run, random_reference, sweep
from simulate.trajectories import SumOfSines

pytestmark = pytest.mark.skipif(not fastloop.c_available(), reason="no C compiler")

DT = 1e-3
EVENTS = [FailureEvent(1, 1, 0.5003, "stuck", 12.0), FailureEvent(2, 2, 1.00071, "lock"),
          FailureEvent(3, 1, 0.0, "float")]
#: a lock at t = 0 (locks at the first command) and failures on the control grid
EVENTS_GRID = [FailureEvent(1, 2, 0.0, "lock"), FailureEvent(2, 1, 1.0, "stuck", -3.0),
               FailureEvent(3, 2, 2.0, "lock")]
#: loss of effectiveness: one inside a sub-step, one at t = 0, beside a stuck actuator
EVENTS_WEAK = [FailureEvent(1, 2, 0.5003, "weak", factor=0.4),
               FailureEvent(2, 1, 1.0, "stuck", -3.0),
               FailureEvent(3, 1, 0.0, "weak", factor=0.2)]


@pytest.fixture(scope="module")
def setup():
    robot = load_robot("planar3", plant="generated", regressor="generated")
    pkg = load_generated("planar3")
    traj = random_reference(robot, np.random.default_rng(0))
    q0, qd0, _ = traj(0.0)
    x0 = np.concatenate([q0 + 0.01, qd0 - 0.05])
    return robot, pkg, traj, x0


def _noise():
    return MeasurementNoise(q=1e-4, qd=1e-2, quantum=2e-5, seed=3)


def _both(setup, substeps, duration=3.0, events=EVENTS, blocks=None, chunk=20000, **over):
    robot, pkg, traj, x0 = setup
    acts = robot.actuators
    c_ctrl = fastloop.make_controller(pkg, robot, acts, 0.7 * robot.theta_nominal, DT, **over)
    fast = fastloop.run(pkg, c_ctrl, traj, events, duration, DT, substeps, x0=x0,
                        noise=_noise(), log=True, blocks=blocks, chunk=chunk)
    py_ctrl = fastloop.make_controller(pkg, robot, acts, 0.7 * robot.theta_nominal, DT, **over)
    plant = Plant(robot.make_dynamics(robot.theta_nominal), acts)
    res = simulate(plant, py_ctrl, traj, events, duration, DT, substeps, x0=x0, noise=_noise())
    return fast, res


def _assert_same_run(fast, res) -> float:
    """The C loop's run equals the Python loop's: steps, state log, commands and final
    estimates; returns the state scale the state tolerance is relative to."""
    assert fast.steps == res.t.size and fast.finite
    x = np.concatenate([res.q, res.qd], axis=1)
    scale = np.max(np.abs(x))
    assert np.max(np.abs(fast.x_log - x)) <= 1e-10 * scale
    assert np.allclose(fast.u_log, res.u_cmd, rtol=1e-10, atol=1e-10)
    assert np.allclose(fast.theta_hat_final, res.theta_hat_final, rtol=1e-10, atol=1e-12)
    assert np.allclose(fast.p_hat_final, res.p_hat_final, rtol=1e-10, atol=1e-10)
    return scale


@pytest.mark.parametrize("substeps, events", [(1, EVENTS), (3, EVENTS), (2, EVENTS_GRID)])
def test_c_loop_follows_the_python_loop(setup, substeps, events):
    fast, res = _both(setup, substeps, events=events)
    assert res.failed[-1].sum() == len(events)
    scale = _assert_same_run(fast, res)
    assert np.max(np.abs(fast.x_final - res.x_final)) <= 1e-10 * scale
    # the run is not trivial: the noise moves the commands, the failures move the state
    assert np.ptp(res.e[:, 0]) > 1e-3


@pytest.mark.parametrize("substeps", [1, 3])
def test_c_loop_injects_weak_actuators_as_the_python_loop(setup, substeps):
    fast, res = _both(setup, substeps, events=EVENTS_WEAK)
    _assert_same_run(fast, res)
    # the Python loop applied factor * command to the weak actuators, and only to them
    k = res.t.size - 1
    assert res.u_act[k, 1] == 0.4 * res.u_cmd[k, 1] and res.u_act[k, 4] == 0.2 * res.u_cmd[k, 4]
    assert res.u_act[k, 2] == -3.0 and res.u_act[k, 0] == res.u_cmd[k, 0]
    assert res.u_act[400, 1] == res.u_cmd[400, 1]   # before its failure time


def test_c_loop_follows_the_numpy_controller(setup):
    """The C controller in the C loop against the independent numpy controller in the Python
    loop, same options (robot_defaults, told the rate noise of the run): the same trajectory
    to near rounding."""
    robot, pkg, traj, x0 = setup
    rule = {"velocity_noise": _noise().qd}
    fast, _ = _both(setup, 1, duration=2.0, rule=rule)
    ctrl = default_controller(robot, robot.actuators, 0.7 * robot.theta_nominal, DT, rule=rule)
    plant = Plant(robot.make_dynamics(robot.theta_nominal), robot.actuators)
    res = simulate(plant, ctrl, traj, EVENTS, 2.0, DT, 1, x0=x0, noise=_noise())
    x = np.concatenate([res.q, res.qd], axis=1)
    assert np.max(np.abs(fast.x_log - x)) <= 1e-9 * np.max(np.abs(x))


def test_reductions_are_the_maxima_of_the_logged_signals(setup):
    blocks = [700, 1500, 3000]
    fast, res = _both(setup, 2, blocks=blocks, chunk=333)
    lo = 0
    for b, hi in enumerate(blocks):
        sl = slice(lo, hi)
        assert np.allclose(fast.e_max[b], np.abs(res.e[sl]).max(axis=0), rtol=1e-9)
        assert fast.theta_abs[b] == pytest.approx(res.theta_abs[sl].max(), rel=1e-9)
        assert fast.theta_norm[b] == pytest.approx(res.theta_norm[sl].max(), rel=1e-9)
        assert fast.p_abs[b] == pytest.approx(np.abs(res.p_hat[sl]).max(), rel=1e-9)
        assert fast.u_abs[b] == pytest.approx(np.abs(res.u_cmd[sl]).max(), rel=1e-9)
        lo = hi


def test_chunking_does_not_change_the_run(setup):
    robot, pkg, traj, x0 = setup
    out = []
    for chunk in (10 ** 6, 97):
        ctrl = fastloop.make_controller(pkg, robot, robot.actuators,
                                        0.7 * robot.theta_nominal, DT)
        out.append(fastloop.run(pkg, ctrl, traj, EVENTS, 1.5, DT, 1, x0=x0, noise=_noise(),
                                chunk=chunk))
    assert np.array_equal(out[0].x_final, out[1].x_final)
    assert np.array_equal(out[0].e_max, out[1].e_max)


def test_diverging_run_stops_and_says_so(setup):
    robot, pkg, traj, x0 = setup
    ctrl = fastloop.make_controller(pkg, robot, robot.actuators, 0.7 * robot.theta_nominal,
                                    DT, K=1e6, u_max=None, step_limit=None)
    with np.errstate(all="ignore"):
        fast = fastloop.run(pkg, ctrl, traj, [], 2.0, DT, 1, x0=x0, blocks=[1000, 2000])
    assert not fast.finite and fast.steps < 2000
    assert not np.all(np.isfinite(fast.x_final))


def test_bad_inputs_are_refused(setup):
    robot, pkg, traj, x0 = setup
    ctrl = fastloop.make_controller(pkg, robot, robot.actuators, 0.7 * robot.theta_nominal, DT)
    with pytest.raises(ValueError, match="blocks"):
        fastloop.run(pkg, ctrl, traj, [], 1.0, DT, blocks=[500, 900])
    with pytest.raises(ValueError, match="theta_true"):
        fastloop.run(pkg, ctrl, traj, [], 1.0, DT, theta_true=np.ones(3))


def test_noise_draws_continue_the_measurement_sequence():
    for q, qd in ((1e-3, 1e-2), (1e-3, 0.0), (0.0, 1e-2)):
        nz = MeasurementNoise(q=q, qd=qd, seed=5)
        meas = [nz.measure(np.zeros(3), np.zeros(3)) for _ in range(40)]
        nz.reset()
        parts = [nz.draws(15, 3), nz.draws(25, 3)]
        for j, std in enumerate((q, qd)):
            got = (np.zeros((40, 3)) if std == 0 else
                   np.concatenate([p[j] for p in parts]))
            assert np.array_equal(got, np.array([m[j] for m in meas]))


def test_sampled_reference_equals_the_pointwise_one():
    traj = SumOfSines([0.1, -0.2], [[0.3, 0.1], [0.2, 0.05]], [[0.5, 1.3], [0.7, 0.2]],
                      [[0.0, 1.0], [2.0, 0.5]])
    times = np.linspace(0.0, 3.0, 31)
    q, qd, qdd = traj.sample(times)
    for k, t in enumerate(times):
        ref = traj(t)
        assert np.allclose(q[k], ref[0], rtol=1e-14, atol=1e-15)
        assert np.allclose(qd[k], ref[1], rtol=1e-14, atol=1e-15)
        assert np.allclose(qdd[k], ref[2], rtol=1e-14, atol=1e-15)
    fallback = fastloop.sample_reference(lambda t: traj(t), times)
    assert np.allclose(fallback, np.concatenate([q, qd, qdd], axis=1), rtol=1e-14, atol=1e-15)


def test_long_run_and_sweep_give_the_same_figures_on_both_backends():
    robot = load_robot("planar3")
    runs = [long_run(robot, MeasurementNoise(q=1e-4, qd=1e-2, seed=3), duration=4.0,
                     window=2.0, backend=b, options={"vd_delay": 0.0},
                     rule={"velocity_noise": 1e-2}) for b in ("c", "python")]
    assert runs[0]["backend"] == "c" and runs[1]["backend"] == "python"
    for key in ("theta", "p", "e"):
        assert np.allclose(runs[0][key], runs[1][key], rtol=1e-8), key
    rows = [sweep(robot, duration=2.0, references=1, draws=1, offsets=(0.05,), seed=1,
                  substeps=1, window=1.0, backend=b) for b in ("c", "python")]
    # C controller in C against the numpy controller in Python: rounding differences grow
    # along 2 s of closed loop from a 0.05 rad start (measured 3e-8 relative)
    for rc, rp in zip(*rows):
        for key in ("final_max", "peak_u", "theta_abs_max", "theta_norm_max", "p_abs_max",
                    "peak_speed", "peak_error", "error_ratio"):
            assert rc[key] == pytest.approx(rp[key], rel=1e-6), key
        assert rc["worst_joint"] == rp["worst_joint"] and rc["finite"] == rp["finite"]


#: a time-varying failure (a sine on a constant, inside a sub-step) beside a constant one
EVENTS_PROFILE = [FailureEvent(1, 1, 0.5003, "stuck", 8.0, profile=((6.0, 3.0, -1.0),)),
                  FailureEvent(2, 2, 1.00071, "lock", profile=((2.5, 0.0, 1.5), (9.0, 1.0, 0.0))),
                  FailureEvent(3, 1, 0.25, "stuck", -2.0)]


@pytest.mark.parametrize("basis", [None, {"constant": True, "frequencies": [6.0, 2.5]}])
def test_c_loop_injects_failure_profiles_as_the_python_loop(setup, basis):
    fast, res = _both(setup, 3, events=EVENTS_PROFILE, failure_basis=basis)
    _assert_same_run(fast, res)
    assert fast.p_abs[0] == pytest.approx(np.abs(res.p_hat).max(), rel=1e-9)
    # the Python loop applied the profile: the stuck torque plus 3 sin 6t - cos 6t
    k = res.t.size - 1
    t = res.t[k]
    assert res.u_act[k, 0] == pytest.approx(8.0 + 3.0 * np.sin(6 * t) - np.cos(6 * t), abs=1e-12)
