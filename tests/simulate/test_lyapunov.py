"""V (4.7) of docs/algorithms.md: ideal estimates satisfy the matching conditions; V decreases
between failures."""

import numpy as np
import pytest

from simulate.controllers import NumpyConcurrentController, gain_matrix
from simulate.failures import FailureEvent
from simulate.arm.loop import simulate
from simulate.lyapunov import ideal_estimates

from . import standin


def test_ideal_estimates_match():
    act = (2, 3)
    failed = np.array([True, False, False, True, True])
    # joint 2 keeps one of three
    stuck = np.array([4.0, 0, 0, -1.0, 2.5])
    G = gain_matrix([1.0, 2.0, 1.0, 3.0, 2.0], 5, 5)
    gamma = np.array([1.0, 3.0, 1.0, 2.0, 5.0])
    th, p = ideal_estimates(standin.THETA, act, failed, stuck, G, gamma)
    assert np.all(np.isnan(p[failed])) and np.all(np.isnan(th[failed]))
    assert np.allclose(th[[1]].sum(axis=0), standin.THETA)
    assert np.allclose(th[[2]].sum(axis=0), standin.THETA)
    assert p[1] == pytest.approx(-4.0) and p[2] == pytest.approx(-1.5)
    # no failure on a joint: shares proportional to the gains
    th2, p2 = ideal_estimates(standin.THETA, (2,) * 1 + (2,), np.zeros(4, bool), np.zeros(4),
                              gain_matrix([1.0, 3.0, 1.0, 1.0], 4, 5), np.ones(4))
    assert np.allclose(th2[0], standin.THETA / 4) and np.allclose(th2[1], 3 * standin.THETA / 4)
    assert np.allclose(p2, 0)
    with pytest.raises(ValueError):
        ideal_estimates(standin.THETA, (2,), np.ones(2, bool), np.zeros(2), G[:2], gamma[:2])


def test_v_decreases_between_failures_in_continuous_time(plant2, traj2):
    """Small control period (0.1 ms, 2 RK4 sub-steps): V is non-increasing on each segment
    and its decrease matches the integral of sum_{healthy} K_ij r_i^2."""
    dt = 1e-4
    K = np.array([20.0, 30.0, 10.0, 15.0])
    c = NumpyConcurrentController(standin.regressor, standin.ACTUATORS, 0.7 * standin.THETA,
                                  dt, lam=5.0, K=K, Gamma=[20.0, 40.0, 20.0, 10.0],
                                  gamma=[200.0, 100.0, 300.0, 200.0])
    ev = [FailureEvent(1, 1, 0.5, "stuck", 6.0), FailureEvent(2, 2, 1.2, "float")]
    x0 = np.concatenate([traj2(0.0)[0] + [0.05, -0.05], traj2(0.0)[1]])
    res = simulate(plant2, c, traj2, ev, 2.0, dt, 2, x0=x0, theta_true=standin.THETA)
    for a, b in ((0.0, 0.5), (0.5, 1.2), (1.2, 2.0)):
        idx = np.flatnonzero((res.t >= a - 1e-12) & (res.t < b - 1e-12))[1:]
        V = res.V[idx]
        dV = np.diff(V)
        assert dV.max() <= 1e-6 * V[0], (a, dV.max())
        healthy = ~res.failed[idx]
        r_act = res.r[idx][:, [0, 0, 1, 1]]
        rate = np.sum(healthy * K * r_act ** 2, axis=1)
        dissipated = np.sum(0.5 * (rate[1:] + rate[:-1])) * dt
        assert V[0] - V[-1] == pytest.approx(dissipated, rel=0.03)
    # V jumps up at the failures (new ideal estimates)
    for tf in (0.5, 1.2):
        k = int(round(tf / dt))
        assert res.V[k] > res.V[k - 1]
