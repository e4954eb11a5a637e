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
