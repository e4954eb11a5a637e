"""The generated package of a cooperating system against the numeric reference."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import codegen
import reference.cooperative as rc
from derive.system import load_system

logging.getLogger("derive.system").setLevel(logging.ERROR)
ROOT = Path(__file__).resolve().parents[2]


#: The environment of this session (numeric library settings included), the repository first.
_ENV = {**os.environ, "PYTHONPATH": str(ROOT)}


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    out = tmp_path_factory.mktemp("sys") / "dual_planar3"
    r = subprocess.run([sys.executable, "-m", "codegen", "gen", "dual_planar3", "--out",
                        str(out)], capture_output=True, text=True, timeout=600,
                       env=_ENV)
    assert r.returncode == 0, r.stderr
    return codegen.load(out), load_system("dual_planar3"), out


def _states(s, count=3):
    rng = np.random.default_rng(5)
    q = None
    for _ in range(count):
        xc = s.object_pose + rng.uniform(-0.05, 0.05, 3)
        q = rc.ik(s, xc, q)
        yield xc, rng.normal(size=3), q, rng


def test_constants(package):
    pkg, s, out = package
    assert pkg.backend() == "c"
    assert (pkg.N_ARMS, pkg.N_TASK, pkg.N_JOINTS, tuple(pkg.ARM_JOINTS)) == (2, 3, 6, (3, 3))
    assert list(pkg.PARAM_NAMES) == s.param_names
    np.testing.assert_array_equal(pkg.THETA, s.theta)
    np.testing.assert_array_equal(pkg.OBJECT_POSE, s.object_pose)
    meta = json.loads((out / "params.json").read_text())
    assert meta["system"]["n_arms"] == 2 and meta["actuators"] == [1] * 6


def test_functions_match_the_reference(package):
    pkg, s, _ = package
    for xc, xcd, q, rng in _states(s):
        theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
        vx, vxd, tau = rng.normal(size=3), rng.normal(size=3), rng.normal(size=6) * 5
        pairs = [
            (pkg.E(xc, q), rc.E(s, xc, q)),
            (pkg.E_dot(xc, xcd, q), rc.E_dot(s, xc, xcd, q)),
            (pkg.task_inertia(xc, q, theta), rc.task_inertia(s, xc, q, theta)),
            (pkg.task_coriolis(xc, xcd, q, theta), rc.task_coriolis(s, xc, xcd, q, theta)),
            (pkg.task_gravity(xc, q, theta), rc.task_gravity(s, xc, q, theta)),
            (pkg.task_regressor(xc, xcd, q, vx, vxd), rc.task_regressor(s, xc, xcd, q, vx, vxd)),
            (pkg.task_forward_dynamics(xc, xcd, q, tau, theta),
             rc.task_forward_dynamics(s, xc, xcd, q, tau, theta)),
            (pkg.grasp_poses(xc), rc.grasp_poses(s, xc)),
        ]
        for got, want in pairs:
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * max(1, np.abs(want).max()))
        np.testing.assert_allclose(pkg.task_gravity(xc, q), rc.task_gravity(s, xc, q),
                                   atol=1e-10)  # theta defaults to THETA


def test_batched_calls(package):
    pkg, s, _ = package
    states = list(_states(s))
    X = np.array([x for x, *_ in states])
    Q = np.array([q for _, _, q, _ in states])
    assert pkg.E(X, Q).shape == (3, 6, 3) and pkg.grasp_poses(X).shape == (3, 2, 4, 4)
    for k, (xc, _, q, _) in enumerate(states):
        np.testing.assert_allclose(pkg.E(X, Q)[k], pkg.E(xc, q), atol=0)


def test_ik(package):
    pkg, s, _ = package
    for xc, _, q, _ in _states(s):
        np.testing.assert_allclose(pkg.ik(xc), q, atol=1e-9)  # same branch from Q0
        np.testing.assert_allclose(pkg.ik(xc, q0=q), q, atol=1e-9)
    with pytest.raises(ValueError, match="cannot reach"):
        pkg.ik(s.object_pose + np.array([3.0, 0, 0]))


def test_spatial_package_through_the_casadi_fallback(tmp_path, monkeypatch):
    """dual_puma560 generated without the compile step, evaluated by the serialized CasADi
    functions (the C build of this package is timed by `make bench`)."""
    import warnings

    out = tmp_path / "dual_puma560"
    r = subprocess.run([sys.executable, "-m", "codegen", "gen", "dual_puma560", "--out",
                        str(out), "--no-compile"], capture_output=True, text=True, timeout=900,
                       env=_ENV)
    assert r.returncode == 0, r.stderr
    monkeypatch.setenv("CC", "/nonexistent/cc")
    pkg = codegen.load(out)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert pkg.backend() == "casadi"
    s = load_system("dual_puma560")
    assert (pkg.N_ARMS, pkg.N_TASK, pkg.N_JOINTS) == (2, 6, 12)
    rng = np.random.default_rng(2)
    xc = s.object_pose + rng.uniform(-0.02, 0.02, 6)
    xcd, vx, vxd = (rng.normal(size=6) * 0.3 for _ in range(3))
    q = pkg.ik(xc)
    np.testing.assert_allclose(q, rc.ik(s, xc), atol=1e-9)
    tau = rng.normal(size=12)
    pairs = [(pkg.E_dot(xc, xcd, q), rc.E_dot(s, xc, xcd, q)),
             (pkg.task_coriolis(xc, xcd, q), rc.task_coriolis(s, xc, xcd, q)),
             (pkg.task_regressor(xc, xcd, q, vx, vxd), rc.task_regressor(s, xc, xcd, q, vx, vxd)),
             (pkg.task_base_regressor(xc, xcd, q, vx, vxd),
              rc.task_regressor(s, xc, xcd, q, vx, vxd)[:, pkg.CooperativeController._cfg[
                  "base_columns"]]),
             (pkg.task_forward_dynamics(xc, xcd, q, tau),
              rc.task_forward_dynamics(s, xc, xcd, q, tau))]
    for got, want in pairs:
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * max(1, np.abs(want).max()))


def test_base_regressor_is_the_independent_columns(package):
    """task_base_regressor = the reference's Y_x at the independent columns, and with
    theta_b = BASE_MAP theta it reproduces Y_x theta; the controller runs on those columns."""
    import derive

    pkg, s, _ = package
    base = derive.load("dual_planar3").base
    cols = list(base.independent)
    assert pkg.CooperativeController._cfg["base_columns"] == cols
    # BASE_MAP comes from sampled regressors: its last digits follow the numeric libraries'
    # kernels (a subprocess with another OpenBLAS core type differs near 1e-14)
    np.testing.assert_allclose(pkg.BASE_MAP, base.K, rtol=0, atol=1e-12)
    for xc, xcd, q, rng in _states(s):
        vx, vxd = rng.normal(size=3), rng.normal(size=3)
        Y = rc.task_regressor(s, xc, xcd, q, vx, vxd)
        Yb = pkg.task_base_regressor(xc, xcd, q, vx, vxd)
        assert Yb.shape == (3, len(cols))
        np.testing.assert_allclose(Yb, Y[:, cols], rtol=0, atol=1e-10 * max(1, np.abs(Y).max()))
        theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
        np.testing.assert_allclose(Yb @ (np.asarray(pkg.BASE_MAP) @ theta), Y @ theta,
                                   rtol=0, atol=1e-10 * max(1, np.abs(Y @ theta).max()))
