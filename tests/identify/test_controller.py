"""An identification as the concurrent controller's start: ``theta0`` from identified.json,
projection boxes from the identified values and standard deviations."""

import json

import numpy as np
import pytest

from identify import controller_start, fit
from identify.report import write_identification

from .plant import measurements, package


@pytest.fixture(scope="module")
def identified(generated_package, tmp_path_factory):
    pkg = package(generated_package, "planar3")
    ident = fit(pkg, measurements(pkg, seconds=5.0, rate=200.0, noise=0.01), progress=False)
    out = tmp_path_factory.mktemp("ident")
    pr = ident.prepared
    tau = (np.asarray(pkg.base_regressor(pr.q, pr.qd, pr.qd, pr.qdd)) @ ident.theta_base)
    write_identification(out, ident, tau)
    return pkg, out / "identified.json"


def test_base_start_and_box_from_the_identification(identified):
    pkg, path = identified
    rec = json.loads(path.read_text())
    start = controller_start(path, use_base=True, package=pkg)
    theta_b = np.asarray(pkg.BASE_MAP) @ np.asarray(rec["theta"])
    np.testing.assert_allclose(start["theta0"], theta_b)
    lo, hi = start["theta_bounds"]
    std = np.asarray(rec["theta_base_std"])
    np.testing.assert_allclose(lo, np.minimum(theta_b, 0) - 4 * std)
    np.testing.assert_allclose(hi, np.maximum(theta_b, 0) + 4 * std)
    ctrl = pkg.ConcurrentController(theta0=str(path), use_base=True, dt=1e-3)
    m = np.repeat(np.asarray(pkg.ACTUATORS), pkg.ACTUATORS)
    np.testing.assert_allclose(ctrl.theta_hat, theta_b[None, :] / m[:, None])
    np.testing.assert_allclose(ctrl.theta_min, np.broadcast_to(lo, ctrl.theta_min.shape))
    np.testing.assert_allclose(ctrl.theta_max, np.broadcast_to(hi, ctrl.theta_max.shape))


def test_standard_start_keeps_the_model_rules_box(identified):
    pkg, path = identified
    rec = json.loads(path.read_text())
    start = controller_start(path, package=pkg)
    np.testing.assert_allclose(start["theta0"], rec["theta"])
    rule_lo, rule_hi = pkg.ConcurrentController.default_gains(1e-3)["theta_bounds"]
    lo, hi = start["theta_bounds"]
    assert np.all(lo <= np.asarray(rule_lo)) and np.all(hi >= np.asarray(rule_hi))
    assert np.all(lo <= np.minimum(rec["theta"], 0)) and np.all(hi >= np.maximum(rec["theta"], 0))
    ctrl = pkg.ConcurrentController(theta0=path, dt=1e-3)
    np.testing.assert_allclose(ctrl.theta_min, np.broadcast_to(lo, ctrl.theta_min.shape))
    u = ctrl.step(np.zeros(3), np.zeros(3), np.full(3, 0.01), np.zeros(3), np.zeros(3))
    assert np.all(np.isfinite(u))
