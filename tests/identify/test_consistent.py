"""The physically consistent fit: realisable standard parameters where least squares gives
unrealisable base parameters, and the least-squares fit itself where it is realisable."""

import numpy as np
import pytest

from identify import fit, validate
from identify.consistent import from_pseudo_inertia, min_eigenvalues, pseudo_inertia

from .plant import measurements, package, true_base


@pytest.fixture(scope="module")
def planar3(generated_package):
    return package(generated_package, "planar3")


def test_pseudo_inertia_round_trip():
    p = np.array([2.0, 0.1, -0.2, 0.3, 0.5, 0.01, 0.4, -0.02, 0.03, 0.6])
    np.testing.assert_allclose(from_pseudo_inertia(pseudo_inertia(p)), p, atol=1e-15)
    # a point mass at c: J = m [c; 1][c; 1]^T
    m, c = 1.5, np.array([0.1, -0.2, 0.3])
    point = np.r_[m, m * c, m * (c @ c - c[0] ** 2), -m * c[0] * c[1], m * (c @ c - c[1] ** 2),
                  -m * c[0] * c[2], -m * c[1] * c[2], m * (c @ c - c[2] ** 2)]
    np.testing.assert_allclose(pseudo_inertia(point), m * np.outer(np.r_[c, 1], np.r_[c, 1]),
                               atol=1e-15)


@pytest.fixture(scope="module")
def poor_fit(planar3):
    """A fit from 1 s of slow motion in a tenth of the range with heavy torque noise."""
    meas = measurements(planar3, seconds=1.0, rate=1000.0, seed=1, noise=0.3, harmonics=2,
                        frequency=0.5, share=0.1)
    return fit(planar3, meas, progress=False)


def test_poor_excitation_gives_unrealisable_ls_and_a_consistent_fit(planar3, poor_fit):
    ident = poor_fit
    K, theta_d = np.asarray(planar3.BASE_MAP), np.asarray(planar3.THETA)
    # least squares in standard parameters (the description plus the minimum-norm change
    # that gives the LS base parameters) is no rigid body
    nearest = theta_d + np.linalg.pinv(K) @ (ident.theta_base - K @ theta_d)
    assert min_eigenvalues(nearest, 3).min() < -1e-3
    # the consistent fit is, and had to leave the LS estimate to get there (misfit in χ²)
    assert ident.consistent.min_eigenvalues.min() >= 0.0
    assert np.all(np.linalg.eigvalsh(np.array(
        [pseudo_inertia(p) for p in ident.theta[:30].reshape(3, 10)])) >= -1e-12)
    np.testing.assert_allclose(K @ ident.theta, ident.consistent.theta_base, atol=1e-12)
    assert ident.consistent.misfit > 1.0
    # and is nearer the truth than the unrealisable fit
    err_ls = ident.theta_base - true_base(planar3)
    err_c = ident.consistent.theta_base - true_base(planar3)
    assert np.linalg.norm(err_c) < np.linalg.norm(err_ls)


def test_consistent_prediction_no_worse_on_validation_data(planar3, poor_fit):
    # a fresh trajectory over 90 % of the range with 2 % torque noise, unseen by the fit:
    # each joint's torque prediction error of the consistent base parameters is at most
    # 1.05 times that of the (unrealisable) least-squares ones
    rec = poor_fit.as_dict()
    consistent = dict(rec, theta_base=poor_fit.consistent.theta_base.tolist())
    for seed in (5, 6, 11):
        val = measurements(planar3, seconds=5.0, rate=1000.0, seed=seed, noise=0.02,
                           noise_seed=7)
        ls, cons = validate(planar3, rec, val), validate(planar3, consistent, val)
        np.testing.assert_array_less(cons.rms_error, 1.05 * ls.rms_error)


def test_realisable_ls_is_kept(planar3):
    meas = measurements(planar3, seconds=5.0, rate=200.0, noise=0.01)
    ident = fit(planar3, meas, progress=False)
    assert ident.consistent.misfit < 1e-6
    np.testing.assert_allclose(ident.consistent.theta_base, ident.theta_base,
                               atol=1e-3 * np.asarray(ident.theta_base_std).min())
    assert ident.consistent.min_eigenvalues.min() >= 0.0
