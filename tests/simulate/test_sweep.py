"""Short robustness sweep and noisy run of the default controller (docs/controller_defaults.md).

The full versions are ``make sweep`` and ``make noise``. Here: planar3 with the numeric
reference as the plant (spatial-vector forward dynamics, no generated dynamics in the loop),
the robot's default gains at 1 kHz, ``theta0 = 0.7 theta``, one random reference, initial
offsets 0 and 0.1 rad per joint from rest, without failures and with three stuck actuators
on distinct joints.
"""

import numpy as np
import pytest

from runtime.concurrent_gains import RULE, RULE_NOISY, default_bounds
from simulate.gains import robot_defaults
from simulate.noise import MeasurementNoise
from simulate.robots import load_robot
from simulate.sweep import long_run, summarize, sweep


@pytest.fixture(scope="module")
def planar3_reference():
    robot = load_robot("planar3", plant="reference", regressor="generated")
    assert robot.plant_backend == "reference"
    return robot


def test_short_sweep_on_the_reference_plant(planar3_reference):
    robot = planar3_reference
    rows = sweep(robot, duration=8.0, references=1, draws=1, offsets=(0.0, 0.1), seed=3,
                 substeps=1)
    assert len(rows) == 4 and sum(bool(r["failures"]) for r in rows) == 2
    assert all(len(r["failures"]) == 3 for r in rows if r["failures"])
    for r in rows:
        assert r["finite"], r
    # every estimate inside the default projection box
    b = robot_defaults(robot, 1e-3)
    hi = np.max(np.abs(np.asarray(b["theta_bounds"])))
    assert max(r["theta_abs_max"] for r in rows) <= hi
    assert max(r["p_abs_max"] for r in rows) <= np.max(np.abs(b["p_bounds"]))
    summary = {s["failures"]: s for s in summarize(rows)}
    assert summary["none"]["diverged"] == summary["stuck"]["diverged"] == 0
    # 8 s runs are short of full convergence (make sweep runs 30 s): regressions, not targets
    assert summary["none"]["worst_final"] < 5e-3, summary["none"]
    assert summary["stuck"]["worst_final"] < 5e-3, summary["stuck"]


def test_short_noisy_run_keeps_the_estimates_flat():
    """Noise 1e-5 rad / 1e-3 rad/s, one stuck actuator, 40 s in 10 s windows (generated plant):
    with the defaults the estimates settle; the box bounds them whatever happens."""
    robot = load_robot("planar3")
    out = long_run(robot, MeasurementNoise(q=1e-5, qd=1e-3, seed=2), duration=40.0,
                   window=10.0)
    assert len(out["theta"]) == 4 and np.all(np.isfinite(out["theta"]))
    box = default_bounds(robot.theta_nominal, robot.param_names, robot.actuators,
                         robot_defaults(robot, 1e-3)["rule"]["torque_scale"])
    assert max(out["theta"]) <= np.max(np.abs(box["theta_bounds"]))
    assert max(out["p"]) <= np.max(np.abs(box["p_bounds"]))
    # flat: the last window's largest parameter estimate within 5 % of the previous one's
    # (p_hat, driven by gamma times the noise, jitters more from window to window)
    assert out["theta"][-1] <= 1.05 * out["theta"][-2]
    assert max(out["e"][1:]) < 5e-4


def test_delayed_velocity_error_keeps_the_estimates_off_the_box_at_high_noise():
    """Noise 1e-4 rad / 1e-2 rad/s, one stuck actuator, 60 s in 10 s windows (generated plant):
    with the default options (``vd_delay = 1``) the estimates stay flat and inside the box,
    tracking within 2e-3 rad; with ``vd_delay = 0`` the noise bias of ``Y^T r`` drives them out
    to the box (docs/controller_defaults.md). The rate noise is stated to the gain rule
    (``velocity_noise``), which then takes its constants for noisy rates (``RULE_NOISY``)."""
    robot = load_robot("planar3")
    box = default_bounds(robot.theta_nominal, robot.param_names, robot.actuators,
                         robot_defaults(robot, 1e-3)["rule"]["torque_scale"])
    face = np.max(np.abs(box["theta_bounds"]))
    runs = {}
    for delay in (1.0, 0.0):
        runs[delay] = long_run(robot, MeasurementNoise(q=1e-4, qd=1e-2, seed=3),
                               duration=60.0, window=10.0, options={"vd_delay": delay},
                               rule={"velocity_noise": 1e-2})
    on, off = runs[1.0], runs[0.0]
    assert np.all(np.isfinite(on["theta"])) and np.all(np.isfinite(off["theta"]))
    assert max(on["theta"]) < 0.6 * face
    assert on["theta"][-1] <= 1.05 * on["theta"][-2]
    assert max(on["e"][1:]) < 2e-3
    # without the delay the estimates leave their level after 20-30 s (the boxes from a
    # physical set hold them longer than the former ones did) and reach the box
    assert max(off["theta"]) > 2.0 * max(on["theta"])


def test_stated_rate_noise_selects_the_constants_for_noisy_rates():
    """``velocity_noise`` at or above ``noisy_above`` applies ``RULE_NOISY`` (save what the
    caller gives); below it, or unstated, the rule's own constants."""
    robot = load_robot("planar3")
    quiet = robot_defaults(robot, 1e-3)
    low = robot_defaults(robot, 1e-3, velocity_noise=0.5 * RULE["noisy_above"])
    noisy = robot_defaults(robot, 1e-3, velocity_noise=1e-2)
    mixed = robot_defaults(robot, 1e-3, velocity_noise=1e-2, step_limit=0.35)
    assert not quiet["rule"]["noisy"] and not low["rule"]["noisy"] and noisy["rule"]["noisy"]
    assert low["lam"] == quiet["lam"] and low["step_limit"] == RULE["step_limit"]
    assert noisy["step_limit"] == RULE_NOISY["step_limit"] and mixed["step_limit"] == 0.35
    kappa = quiet["rule"]["kappa"]  # lambda = kappa / c_lam, kappa scales with c_K, c_loop
    assert np.isclose(quiet["lam"], kappa / RULE["c_lam"])
    assert noisy["lam"] < quiet["lam"] and np.all(np.asarray(noisy["K"]) < np.asarray(quiet["K"]))


def test_model_error_axis_changes_the_plant_only():
    """A payload share puts that mass on the plant's last link (the controller's model and
    theta0 unchanged): rows per payload, same references and failure draws, different runs."""
    from simulate import fastloop
    from simulate.sweep import payload_theta
    if not fastloop.c_available():
        pytest.skip("no C compiler")
    robot = load_robot("planar3", plant="generated", regressor="generated")
    th, kg = payload_theta(robot, None, 0.5)
    assert kg == pytest.approx(0.5)   # half of link 3's 1 kg
    names = robot.param_names
    assert th[names.index("m_3")] == pytest.approx(1.5)
    assert th[names.index("mz_3")] == pytest.approx(0.5 * 0.05)
    rows = sweep(robot, duration=3.0, references=1, draws=1, offsets=(0.0,), seed=3,
                 substeps=1, backend="c", payloads=(0.0, 0.5))
    assert [r["payload"] for r in rows] == [0.0, 0.0, 0.5, 0.5]
    assert rows[1]["failures"] == rows[3]["failures"]
    assert rows[0]["final_max"] != rows[2]["final_max"]
    assert {(s["payload"], s["failures"]) for s in summarize(rows)} == {
        (0.0, "none"), (0.0, "stuck"), (0.5, "none"), (0.5, "stuck")}


def _c_robot():
    from simulate import fastloop
    if not fastloop.c_available():
        pytest.skip("no C compiler")
    return load_robot("planar3", plant="generated", regressor="generated")


def test_rows_carry_speed_over_limit_and_error_over_offset(monkeypatch):
    """With stated velocity limits (2 rad/s on joint 1, none on joint 2, 1 rad/s on joint 3)
    the row's figures are those of the same run redone here: peak |q_dot| per joint from the
    logged states, its ratio to the limits where there is one, the run's peak error over the
    offset (``nan`` at offset 0)."""
    from simulate import fastloop, sweep as sweep_mod
    robot = _c_robot()
    v_max = np.array([2.0, np.nan, 1.0])
    monkeypatch.setattr(sweep_mod, "robot_velocity_limits", lambda name, n: v_max)
    rows = sweep(robot, duration=1.0, references=1, draws=0, offsets=(0.0, 0.1), seed=5,
                 substeps=1, backend="c", window=0.5)
    assert [r["offset"] for r in rows] == [0.0, 0.1]
    assert np.isnan(rows[0]["error_ratio"]) and rows[0]["peak_speed"] > 0
    traj = sweep_mod.random_reference(robot, np.random.default_rng(5), v_max=v_max)
    # the reference keeps within 70 % of the limits it is given (a bound on sum a_k 2 pi f_k)
    ref_speed = np.abs(np.array([traj(t)[1] for t in np.arange(0.0, 30.0, 0.01)])).max(axis=0)
    assert ref_speed[0] <= 0.7 * 2.0 + 1e-12 and ref_speed[2] <= 0.7 * 1.0 + 1e-12
    free = sweep_mod.random_reference(robot, np.random.default_rng(5))
    assert np.all(free.omega == traj.omega) and ref_speed[1] == pytest.approx(
        np.abs(np.array([free(t)[1][1] for t in np.arange(0.0, 30.0, 0.01)])).max())
    package = fastloop.package_for(robot.name, robot.actuators)
    ctrl = fastloop.make_controller(package, robot, robot.actuators, 0.7 * robot.theta_nominal,
                                    1e-3)
    x0 = np.concatenate([traj(0.0)[0] + 0.1, np.zeros(3)])
    res = fastloop.run(package, ctrl, traj, [], 1.0, 1e-3, 1, x0=x0,
                       theta_true=robot.theta_nominal, log=True)
    speed = np.abs(res.x_log[:, 3:]).max(axis=0)
    q_ref = np.array([traj(1e-3 * k)[0] for k in range(res.x_log.shape[0])])
    peak = np.abs(res.x_log[:, :3] - q_ref).max()
    row = rows[1]
    assert row["peak_speed"] == pytest.approx(speed.max(), rel=1e-9)
    assert row["speed_ratio"] == pytest.approx(max(speed[0] / 2.0, speed[2] / 1.0), rel=1e-9)
    assert row["peak_error"] == pytest.approx(peak, rel=1e-9)
    assert row["error_ratio"] == pytest.approx(peak / 0.1, rel=1e-9)
    summary = {s["failures"]: s for s in summarize(rows)}["none"]
    assert summary["speed_ratio"] == pytest.approx(max(r["speed_ratio"] for r in rows))
    assert summary["error_ratio"] == pytest.approx(row["error_ratio"])
    # no velocity limit on any joint: no ratio
    monkeypatch.setattr(sweep_mod, "robot_velocity_limits", lambda name, n: np.full(n, np.nan))
    rows = sweep(robot, duration=0.2, references=1, draws=0, offsets=(0.1,), seed=5,
                 substeps=1, backend="c", window=0.1)
    assert np.isnan(rows[0]["speed_ratio"]) and rows[0]["peak_speed"] > 0


def test_infeasible_draws_are_run_and_counted_apart(monkeypatch):
    """A draw stuck far beyond what the other actuator of its joint can hold is marked
    infeasible by the campaign's rule, counted in ``infeasible`` and left out of the worst
    figures; a feasible draw beside it is not."""
    from simulate import sweep as sweep_mod
    from simulate.failures import FailureEvent
    robot = _c_robot()
    u_max = sweep_mod.controller_limits(robot, robot.actuators, 1e-3)
    draws = iter([[FailureEvent(2, 1, 0.5, "stuck", 3.0 * float(u_max[3]))],
                  [FailureEvent(2, 1, 0.5, "stuck", 0.0)]])
    monkeypatch.setattr(sweep_mod, "random_failures", lambda *a, **k: next(draws))
    rows = sweep(robot, duration=1.5, references=1, draws=2, offsets=(0.0, 0.05), seed=1,
                 substeps=1, backend="c", window=0.5)
    stuck = [r for r in rows if r["failures"]]
    assert [r["feasible"] for r in stuck] == [False, False, True, True]
    assert stuck[0]["infeasible_joints"] == [2] and stuck[2]["infeasible_joints"] == []
    assert all(r["feasible"] for r in rows if not r["failures"])
    s = {x["failures"]: x for x in summarize(rows)}
    assert s["stuck"]["runs"] == 4 and s["stuck"]["infeasible"] == 2
    assert s["none"]["infeasible"] == 0
    # the infeasible runs lose the reference; the worst figure is that of the feasible ones
    assert max(r["final_max"] for r in stuck[:2]) > max(r["final_max"] for r in stuck[2:])
    assert s["stuck"]["worst_final"] == max(r["final_max"] for r in stuck[2:])


def test_sweep_and_campaign_share_one_feasibility_rule(monkeypatch):
    """The sweep's draws and the noise benchmark's stuck actuator are judged by the
    campaign's function, the one of :mod:`simulate.feasibility`."""
    from simulate import feasibility, sweep as sweep_mod
    from simulate.campaign import concurrent
    from simulate.failures import FailureEvent
    assert concurrent.infeasible_joints is feasibility.infeasible_joints
    assert sweep_mod.infeasible_joints is feasibility.infeasible_joints
    assert concurrent.FEASIBLE_HEADROOM == feasibility.FEASIBLE_HEADROOM == 0.9
    robot = load_robot("planar3")
    calls = []

    def spy(*a, **k):
        calls.append(a[0])
        return feasibility.infeasible_joints(*a, **k)
    monkeypatch.setattr(sweep_mod, "infeasible_joints", spy)
    traj = sweep_mod.random_reference(robot, np.random.default_rng(0))
    u_max = np.full(6, 10.0)
    ev = [FailureEvent(1, 2, 1.0, "stuck", 50.0)]
    bad = sweep_mod.draw_infeasible(robot, robot.actuators, ev, traj, robot.theta_nominal,
                                    4.0, u_max)
    times = np.linspace(0.0, 4.0, 400)
    tau = feasibility.model_torques(robot.regressor, robot.theta_nominal, traj, times)
    assert bad == concurrent.infeasible_joints([ev[0].as_dict()], times, tau,
                                               robot.actuators, u_max) == [1]
    assert len(calls) == 1
    sweep_mod.feasible_stuck(robot, robot.actuators, traj, 2.0)
    assert len(calls) == 1 + robot.n
