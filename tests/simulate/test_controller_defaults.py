"""Default gains, step-ratio limit, anti-windup and measurement noise (docs/controller_defaults.md)."""

import numpy as np
import pytest

import generated.planar3 as robot
from simulate.default_gains import default_bounds, default_gains
from simulate.noise import MeasurementNoise


def _gains(dt=1e-3):
    return default_gains(robot.inertia, robot.regressor, robot.THETA, robot.ACTUATORS, dt,
                         [-np.pi] * 3, [np.pi] * 3, [40.0, 20.0, None])


def test_default_gains_follow_the_rule():
    g = _gains()
    m = np.repeat(robot.ACTUATORS, robot.ACTUATORS)
    d_eff = np.repeat(g["D_eff"], robot.ACTUATORS)
    kappa = g["kappa"]
    assert kappa == pytest.approx(min(0.3e3, 0.4e3 / g["mu"]))
    assert np.allclose(np.array(g["K"]) * m / d_eff, kappa)
    assert g["lam"] == pytest.approx(kappa / 5)
    # step ratio at the reference motion is s_nom, split half and half
    y2 = np.repeat(g["Y2"], robot.ACTUATORS)
    s = 1e-3 * (np.array(g["Gamma"]) * y2 + np.array(g["gamma"])) * m / (kappa * d_eff)
    assert np.allclose(s, 0.2)
    assert g["u_max"] == [40.0, 40.0, 20.0, 20.0, np.inf, np.inf]
    # D_eff is the smallest 1 / (D^-1)_ii met: never above the value at any configuration
    for q in np.random.default_rng(3).uniform(-np.pi, np.pi, (20, 3)):
        assert np.all(np.array(g["D_eff"]) <= 1 / np.diag(np.linalg.inv(robot.inertia(q)))
                      * (1 + 0.05))
    # halving dt doubles the feedback bandwidth while the first bound is the active one
    assert _gains(2e-3)["kappa"] == pytest.approx(kappa / 2)


def test_default_bounds_contain_every_ideal_share():
    g = _gains()
    b = default_bounds(robot.THETA, robot.PARAM_NAMES, robot.ACTUATORS, g["torque_scale"])
    lo, hi = map(np.asarray, b["theta_bounds"])
    for share in (robot.THETA / 2, robot.THETA):
        assert np.all(lo <= share) and np.all(share <= hi)
    assert np.all(lo[[0, 10, 20]] == 0)  # masses stay non-negative


def test_measurement_noise_statistics_and_quantisation():
    nz = MeasurementNoise(q=1e-3, qd=1e-2, seed=4)
    draws = np.array([np.concatenate(nz.measure(np.zeros(3), np.ones(3)))
                      for _ in range(4000)])
    assert np.std(draws[:, :3]) == pytest.approx(1e-3, rel=0.05)
    assert np.mean(draws[:, 3:]) == pytest.approx(1.0, abs=1e-3)
    assert np.std(draws[:, 3:]) == pytest.approx(1e-2, rel=0.05)
    nz.reset()
    assert np.array_equal(nz.measure(np.zeros(3), np.ones(3))[0], draws[0, :3])
    enc = MeasurementNoise(quantum=1e-3)
    q, _ = enc.measure(np.array([0.00149, -0.0021, 0.5]), np.zeros(3))
    assert np.allclose(q, [0.001, -0.002, 0.5])
    with pytest.raises(ValueError):
        MeasurementNoise(q=-1.0)
