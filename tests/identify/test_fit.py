"""Least-squares identification recovers the reference plant's base parameters: exactly from
noise-free data, within the stated standard deviations from noisy positions-only data."""

import numpy as np
import pytest

from identify import fit
from identify.signals import prepare

from .plant import measurements, package, true_base


@pytest.fixture(scope="module", params=["planar3", "puma560"])
def pkg(request, generated_package):
    return package(generated_package, request.param)


def test_noise_free_data_give_the_base_parameters(pkg):
    meas = measurements(pkg, seconds=5.0, rate=200.0)
    ident = fit(pkg, meas, progress=False)
    truth = true_base(pkg)
    scale = np.abs(truth).max()
    assert ident.prepared.cutoff is None                      # nothing filtered
    np.testing.assert_allclose(ident.ols.theta, truth, rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(ident.theta_base, truth, rtol=0, atol=1e-8 * scale)
    assert ident.residual_rms.max() < 1e-9 * np.abs(meas.tau).max()


def test_noisy_positions_only_within_four_standard_deviations(pkg):
    meas = measurements(pkg, seconds=10.0, rate=1000.0, noise=0.02, counts=2.0 ** 20,
                        positions_only=True)
    ident = fit(pkg, meas, progress=False)
    assert ident.prepared.derived == ["qd", "qdd"] and ident.prepared.cutoff == pytest.approx(50)
    z = (ident.theta_base - true_base(pkg)) / ident.theta_base_std
    assert np.abs(z).max() < 4.0
    # the deviations are not inflated: the errors use them
    assert np.sqrt(np.mean(z ** 2)) > 0.3


def test_weights_follow_each_joints_noise(generated_package):
    pkg = package(generated_package, "planar3")
    meas = measurements(pkg, seconds=10.0, rate=200.0, noise=np.array([0.2, 0.002, 0.02]))
    ident = fit(pkg, meas, progress=False)
    w = ident.wls.joint_weights
    assert w[1] > 20 * w[0] and w[2] > 3 * w[0]
    assert np.all(ident.wls.std <= ident.ols.std * 1.01)
    assert np.median(ident.wls.std / ident.ols.std) < 0.5
    z = (ident.theta_base - true_base(pkg)) / ident.theta_base_std
    assert np.abs(z).max() < 4.0


def test_filtered_derivatives_follow_the_trajectory_without_lag(generated_package):
    pkg = package(generated_package, "planar3")
    exact = measurements(pkg, seconds=5.0, rate=1000.0)
    for counts, tol in ((0.0, (1e-7, 1e-4, 1e-3)), (2.0 ** 20, (1e-5, 1e-3, 3e-2))):
        pr = prepare(measurements(pkg, seconds=5.0, rate=1000.0, counts=counts,
                                  positions_only=True))
        keep = np.searchsorted(exact.t, pr.t)
        assert pr.decimation == 10 and pr.t[0] == pytest.approx(0.04)
        for got, want, bound in zip((pr.q, pr.qd, pr.qdd), (exact.q, exact.qd, exact.qdd), tol):
            assert np.abs(got - want[keep]).max() / np.abs(want).max() < bound
        # the torques went through the same zero-phase filter: unchanged where smooth
        np.testing.assert_allclose(pr.tau, exact.tau[keep], atol=1e-5 * np.abs(exact.tau).max())
    # and it removes white noise above the cut-off (a tenth of the Nyquist band passes)
    noisy = measurements(pkg, seconds=5.0, rate=1000.0, noise=0.05, positions_only=True)
    pr = prepare(noisy)
    keep = np.searchsorted(exact.t, pr.t)
    before = np.std(noisy.tau - exact.tau, axis=0)
    after = np.std(pr.tau - exact.tau[keep], axis=0)
    np.testing.assert_array_less(after, 0.45 * before)
    np.testing.assert_array_less(0.2 * before, after)


def test_friction_columns_where_the_description_has_none(generated_package):
    pkg = package(generated_package, "planar3")
    meas = measurements(pkg, seconds=5.0, rate=200.0)
    fv, fc = np.array([0.5, 0.3, 0.1]), np.array([1.0, 0.4, 0.2])
    meas.tau = meas.tau + fv * meas.qd + fc * np.sign(meas.qd)
    ident = fit(pkg, meas, friction=True, progress=False)
    assert ident.base_param_names[-6:] == ["fv_1", "fc_1", "fv_2", "fc_2", "fv_3", "fc_3"]
    np.testing.assert_allclose(ident.theta_base[-6:], np.ravel(np.column_stack([fv, fc])),
                               atol=1e-8)
    np.testing.assert_allclose(ident.theta_base[:-6], true_base(pkg), atol=1e-8)
    np.testing.assert_allclose(ident.consistent.theta_base, ident.theta_base, atol=1e-6)


def test_parallel_filtering_is_exact_for_coulomb_friction(generated_package):
    # positions only, no noise: the regressor is filtered as the torques, so the
    # discontinuous sign(qd) of Coulomb friction is fitted without bias
    pkg = package(generated_package, "planar3")
    exact = measurements(pkg, seconds=10.0, rate=1000.0)
    fc = np.array([1.0, 0.4, 0.2])
    meas = measurements(pkg, seconds=10.0, rate=1000.0, positions_only=True)
    meas.tau = meas.tau + fc * np.sign(exact.qd)
    ident = fit(pkg, meas, friction=True, progress=False)
    coulomb = [k for k, s in enumerate(ident.base_param_names) if s.startswith("fc_")]
    np.testing.assert_allclose(ident.theta_base[coulomb], fc, rtol=2e-3)
    np.testing.assert_allclose(ident.theta_base[:len(pkg.BASE_PARAM_NAMES)], true_base(pkg),
                               rtol=0, atol=2e-3 * np.abs(true_base(pkg)).max())
