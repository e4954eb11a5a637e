"""The general failure model (docs/algorithms.md 4.7): a failure basis beyond the constant.

The compiled C, the package's fallback and the independent oracle agree step for step with a
basis of the constant and two frequencies (every option on, the clock started away from 0);
``reset(t0)`` sets the clock; bad ``failure_basis`` values are refused with a clear error; the
constant basis spelled out is the default, bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest

from reference.concurrent import NumpyConcurrentController
from tests.codegen.test_concurrent import (GAINS, _agree, _controllers, _every_option,
                                           _trajectory, fallback_pkg, pkg,  # noqa: F401
                                           ref_regressor)

BASIS = {"constant": True, "frequencies": [3.0, 11.0]}


@pytest.mark.parametrize("options", [{}, "every"])
def test_c_matches_the_oracle_with_a_basis(pkg, ref_regressor, options):
    if options == "every":
        options = _every_option(0.7 * pkg.THETA)
    c, r = _controllers(pkg, ref_regressor, {**options, "failure_basis": BASIS})
    c.reset(0.7 * pkg.THETA, t0=0.25)
    r.reset(0.25)
    assert c.backend() == "c"
    assert c.p_hat.shape == (sum(pkg.ACTUATORS), 5)
    active = _agree(c, r, 400, seed=7)
    if r.step_limit is not None:  # the options acted on the coefficients
        assert active["step_limit"] > 0 and active["windup"] > 0 and active["deadzone"] > 0
    assert c.t == pytest.approx(r.t, abs=1e-15) and c.t == pytest.approx(0.25 + 400e-3)
    assert np.max(np.abs(c.p_hat[:, 1:])) > 1e-4  # the oscillating coefficients adapt


def test_fallback_matches_the_oracle_with_a_basis(fallback_pkg, ref_regressor):
    options = {**_every_option(0.7 * fallback_pkg.THETA), "failure_basis": BASIS}
    c, r = _controllers(fallback_pkg, ref_regressor, options)
    c.reset(0.7 * fallback_pkg.THETA, t0=1.5)
    r.reset(1.5)
    _agree(c, r, 150, seed=3)


def test_c_and_fallback_agree_with_a_basis(pkg, fallback_pkg, ref_regressor):
    options = {**_every_option(0.7 * pkg.THETA), "failure_basis": BASIS}
    c, _ = _controllers(pkg, ref_regressor, options)
    f, _ = _controllers(fallback_pkg, ref_regressor, options)
    for state in _trajectory(3, 200, seed=11):
        np.testing.assert_allclose(c.step(*state), f.step(*state), rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(c.p_hat, f.p_hat, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(c.theta_hat, f.theta_hat, rtol=1e-12, atol=1e-14)


def test_the_rate_of_each_coefficient_is_its_basis_function(pkg):
    """p_hat_ijk' = -gamma_ij f_k(t) r_i with every option off."""
    c = pkg.ConcurrentController(dt=1e-3, defaults="law", gamma=2.0,
                                 failure_basis={"constant": False, "frequencies": [2.0]})
    c.reset(t0=0.3)
    q = np.array([0.1, -0.2, 0.3])
    state = (q, np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))
    _, _, dp = c.rhs(*state)
    r = 5.0 * q  # lam = 5 by the law's default, qd = qd_ref
    f = np.array([np.sin(0.6), np.cos(0.6)])
    J = np.repeat(np.arange(3), pkg.ACTUATORS)
    np.testing.assert_allclose(dp, -2.0 * np.outer(r[J], f), rtol=1e-13)
    c.step(*state)
    np.testing.assert_allclose(c.p_hat, 1e-3 * dp, rtol=1e-13)
    assert c.t == pytest.approx(0.301, abs=1e-15)


def test_reset_sets_the_clock(pkg):
    c = pkg.ConcurrentController(dt=1e-3, defaults="law", failure_basis=BASIS)
    assert c.t == 0.0
    state = next(_trajectory(3, 1, seed=1))
    for _ in range(5):
        c.step(*state)
    assert c.t == pytest.approx(5e-3, abs=1e-15)
    c.reset(t0=2.0)
    assert c.t == 2.0 and np.all(c.p_hat == 0)
    u0 = c.step(*state)
    # the same controller started at t0 = 2 from scratch: the same command and estimates
    d = pkg.ConcurrentController(dt=1e-3, defaults="law", failure_basis=BASIS)
    d.reset(t0=2.0)
    np.testing.assert_array_equal(d.step(*state), u0)
    np.testing.assert_array_equal(d.p_hat, c.p_hat)
    with pytest.raises(ValueError, match="t0"):
        c.reset(t0=float("nan"))


def test_the_spelled_out_constant_basis_is_the_default(pkg):
    opts = {**GAINS, **_every_option(0.7 * pkg.THETA)}
    a = pkg.ConcurrentController(theta0=0.7 * pkg.THETA, dt=1e-3, defaults="law", **opts)
    b = pkg.ConcurrentController(theta0=0.7 * pkg.THETA, dt=1e-3, defaults="law",
                                 failure_basis={"constant": True, "frequencies": []}, **opts)
    for state in _trajectory(3, 100, seed=5):
        np.testing.assert_array_equal(a.step(*state), b.step(*state))
    assert a.p_hat.shape == (a.K.size,)
    np.testing.assert_array_equal(a.p_hat, b.p_hat)
    np.testing.assert_array_equal(a.p_hat_basis[:, 0], a.p_hat)


def test_per_actuator_p_bounds_extend_to_the_coefficients(pkg, ref_regressor):
    c, r = _controllers(pkg, ref_regressor, {"p_bounds": (-0.5, 0.3),
                                             "failure_basis": BASIS})
    assert c.p_min.shape == (6, 5)
    np.testing.assert_array_equal(c.p_min[:, 0], -0.5)
    np.testing.assert_array_equal(c.p_max[:, 1:], 0.4)
    np.testing.assert_array_equal(c.p_min[:, 1:], -0.4)
    np.testing.assert_array_equal(r.p_bounds[0], c.p_min)


@pytest.mark.parametrize("bad, match", [
    ({"frequencies": [-1.0]}, "finite and > 0"),
    ({"frequencies": [0.0]}, "finite and > 0"),
    ({"frequencies": [float("inf")]}, "finite and > 0"),
    ({"frequencies": [2.0, 2.0]}, "twice"),
    ({"frequencies": ["fast"]}, "not a number"),
    ({"frequencies": 3.0}, "list of frequencies"),
    ({"constant": False}, "empty"),
    ({"constant": False, "frequencies": []}, "empty"),
    ({"constant": "yes"}, "True or False"),
    ({"freqs": [1.0]}, "unknown key"),
    ({"frequencies": [1.0, 2.0, 3.0, 4.0, 5.0]}, "at most 4"),
    ("sine", "must be None, 'constant' or a dict"),
])
def test_bad_failure_basis_is_refused(pkg, ref_regressor, bad, match):
    with pytest.raises((ValueError, TypeError), match=match):
        pkg.ConcurrentController(dt=1e-3, defaults="law", failure_basis=bad)
    if "at most" not in match:  # the oracle has no fixed maximum
        with pytest.raises((ValueError, TypeError), match=match):
            NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, pkg.THETA, 1e-3,
                                      failure_basis=bad)


def test_frequencies_are_not_a_gain(pkg):
    with pytest.raises(TypeError, match="failure_basis"):
        pkg.ConcurrentController(dt=1e-3, defaults="law", omega=[1.0])
