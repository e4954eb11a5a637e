"""The generated concurrent-actuation controller against an independent numpy implementation.

The C controller of ``generated/planar3`` (through its Python class) and
``simulate.controllers.NumpyConcurrentController`` fed with a regressor built from the numeric
reference (columns ``Y e_k`` by the reference's Slotine-Li torques, no generated code) must
agree step for step: commands, estimates and offsets.
"""

from __future__ import annotations

import numpy as np
import pytest

import codegen
from derive.loaders import load_description
from simulate.controllers import NumpyConcurrentController
from reference import spatial as ref

GEN = "generated/planar3"


@pytest.fixture(scope="module")
def pkg():
    return codegen.load(GEN)


@pytest.fixture(scope="module")
def ref_regressor():
    desc = load_description("planar3")
    chain = ref.as_chain(desc)
    p = len(desc.standard_params())
    eye = np.eye(p)

    def Y(q, qd, v, vd):
        return np.column_stack([ref.rnea_slotine_li(chain, q, qd, v, vd, eye[k])
                                for k in range(p)])

    return Y


def _trajectory(n, steps, seed):
    rng = np.random.default_rng(seed)
    for k in range(steps):
        t = 1e-3 * k
        q = rng.uniform(-1, 1, n)
        qd = rng.uniform(-1, 1, n)
        qr = np.sin(t + np.arange(n))
        qdr = np.cos(t + np.arange(n))
        qddr = -np.sin(t + np.arange(n))
        yield q, qd, qr, qdr, qddr


GAINS = dict(lam=4.0, K=15.0, Gamma=0.3, gamma=2.0)


@pytest.mark.parametrize("options", [
    {},
    {"sigma": 0.05},
    {"deadzone": 0.5},
    {"u_max": 20.0},
])
def test_c_controller_matches_numpy_reference(pkg, ref_regressor, options):
    theta0 = 0.7 * pkg.THETA
    c = pkg.ConcurrentController(theta0=theta0, dt=1e-3, **GAINS, **options)
    assert pkg.backend() == "c"
    kw = {"sigma": options.get("sigma", 0.0), "deadzone": options.get("deadzone", 0.0),
          "saturation": options.get("u_max")}
    r = NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, theta0, 1e-3, **GAINS, **kw)
    for state in _trajectory(pkg.N_JOINTS, 60, seed=1):
        u_c = c.step(*state)
        u_r = r.step(*state)
        np.testing.assert_allclose(u_c, u_r, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(c.theta_hat, r.theta_hat, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(c.p_hat, r.p_hat, rtol=1e-9, atol=1e-12)


def test_projection_keeps_estimates_in_bounds(pkg, ref_regressor):
    theta0 = pkg.THETA
    m = np.repeat(pkg.ACTUATORS, pkg.ACTUATORS)[:, None]
    lo = np.minimum(0.9, 1.1) * np.abs(theta0) / 2 * 0 - 0.05
    hi = np.abs(theta0) + 0.05
    c = pkg.ConcurrentController(theta0=theta0, dt=1e-3, bounds=(lo, hi), p_bounds=(-1, 1),
                                 lam=4.0, K=15.0, Gamma=50.0, gamma=50.0)
    r = NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, theta0, 1e-3, lam=4.0, K=15.0,
                                  Gamma=50.0, gamma=50.0, theta_bounds=(lo, hi),
                                  p_bounds=(-1.0, 1.0))
    for state in _trajectory(pkg.N_JOINTS, 40, seed=2):
        np.testing.assert_allclose(c.step(*state), r.step(*state), rtol=1e-9, atol=1e-9)
    th = c.theta_hat
    assert np.all(th >= lo - 1e-15) and np.all(th <= hi + 1e-15)
    assert np.all(np.abs(c.p_hat) <= 1.0)
    assert m.shape[0] == th.shape[0]


def test_initial_shares_and_rhs_consistent_with_step(pkg):
    theta0 = 0.8 * pkg.THETA
    c = pkg.ConcurrentController(theta0=theta0, dt=2e-3, **GAINS)
    m = np.repeat(pkg.ACTUATORS, pkg.ACTUATORS)
    np.testing.assert_allclose(c.theta_hat, theta0[None, :] / m[:, None])
    np.testing.assert_array_equal(c.p_hat, 0.0)
    state = next(_trajectory(pkg.N_JOINTS, 1, seed=3))
    u, dth, dp = c.rhs(*state)
    before_t, before_p = c.theta_hat, c.p_hat
    u2 = c.step(*state)
    np.testing.assert_allclose(u2, u, rtol=1e-12)
    np.testing.assert_allclose(c.theta_hat, before_t + 2e-3 * dth, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(c.p_hat, before_p + 2e-3 * dp, rtol=1e-12, atol=1e-15)
    # every actuator of a joint gets the same command while the estimates are equal
    for i, j in ((0, 1), (2, 3), (4, 5)):
        assert u[i] == pytest.approx(u[j])


def test_base_parameter_variant_matches_numpy(pkg, ref_regressor):
    # independent columns of the base regressor: each base parameter's leading standard one
    leaders = [nm[:-1] if nm not in pkg.PARAM_NAMES else nm for nm in pkg.BASE_PARAM_NAMES]
    cols = [pkg.PARAM_NAMES.index(nm) for nm in leaders]

    def Yb(q, qd, v, vd):
        return ref_regressor(q, qd, v, vd)[:, cols]

    theta_b0 = 0.7 * pkg.base_params(pkg.THETA)
    c = pkg.ConcurrentController(theta0=theta_b0, dt=1e-3, use_base=True, **GAINS)
    r = NumpyConcurrentController(Yb, pkg.ACTUATORS, theta_b0, 1e-3, **GAINS)
    for state in _trajectory(pkg.N_JOINTS, 40, seed=4):
        np.testing.assert_allclose(c.step(*state), r.step(*state), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(c.theta_hat, r.theta_hat, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("bad", [{"K": -1.0}, {"gamma": 0.0}, {"lam": -2.0}, {"Gamma": 0.0},
                                 {"dt": 0.0}, {"Gamma": np.ones(7)}])
def test_invalid_gains_are_refused(pkg, bad):
    kw = dict(GAINS)
    kw.update(bad)
    with pytest.raises(ValueError):
        pkg.ConcurrentController(**kw)
