"""Generated code of every shipped robot against the independent numeric reference.

Each robot's package is generated and compiled once; its Python callables (backed by the C
library) are compared with tests/reference (numpy spatial-vector RNEA, CRBA, finite-difference
Christoffel symbols, world-frame kinematics) at random states and random parameter vectors.
"""

from __future__ import annotations

import numpy as np
import pytest

import codegen
from derive.arm import load_description
from reference import spatial as ref
from tests.reference.random_robots import random_theta
from tests.shipped import SHIPPED_ROBOTS


@pytest.fixture(scope="module", params=SHIPPED_ROBOTS)
def robot(request, generated_package):
    desc = load_description(request.param)
    pkg = codegen.load(generated_package(request.param))
    assert pkg.backend() == "c"
    return desc, pkg


def _rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.abs(a - b).max() / max(1.0, np.abs(b).max())


def test_dynamics_match_reference(robot):
    desc, pkg = robot
    chain = ref.as_chain(desc)
    rng = np.random.default_rng(7)
    n = desc.n
    for _ in range(4):
        q = rng.uniform(-np.pi, np.pi, n)
        qd, qdd, v, vd = (rng.uniform(-2, 2, n) for _ in range(4))
        th = random_theta(rng, desc, physical=True)
        tau = ref.rnea(chain, q, qd, qdd, th)
        assert _rel(pkg.inverse_dynamics(q, qd, qdd, th), tau) < 1e-10
        assert _rel(pkg.inertia(q, th), ref.crba(chain, q, th)) < 1e-10
        assert _rel(pkg.gravity(q, th), ref.gravity_torque(chain, q, th)) < 1e-10
        assert _rel(pkg.coriolis(q, qd, th), ref.coriolis_christoffel(chain, q, qd, th)) < 1e-10
        assert _rel(pkg.forward_dynamics(q, qd, tau, th), qdd) < 1e-10
        assert _rel(pkg.regressor(q, qd, qd, qdd) @ th, tau) < 1e-10
        assert _rel(pkg.regressor(q, qd, v, vd) @ th,
                    ref.rnea_slotine_li(chain, q, qd, v, vd, th)) < 1e-10
        assert _rel(pkg.base_regressor(q, qd, v, vd) @ pkg.base_params(th),
                    pkg.regressor(q, qd, v, vd) @ th) < 1e-10
        assert _rel(pkg.fk(q), ref.tool_pose(chain, q)) < 1e-12
        assert _rel(pkg.jacobian(q), ref.tool_jacobian(chain, q)) < 1e-12


def test_nominal_parameters_and_batches(robot):
    desc, pkg = robot
    chain = ref.as_chain(desc)
    np.testing.assert_array_equal(pkg.THETA, desc.standard_params())
    rng = np.random.default_rng(8)
    N, n = 25, desc.n
    Q, QD, QDD = (rng.uniform(-1, 1, (N, n)) for _ in range(3))
    taus = pkg.inverse_dynamics(Q, QD, QDD)
    assert taus.shape == (N, n)
    for k in range(N):
        assert _rel(taus[k], ref.rnea(chain, Q[k], QD[k], QDD[k])) < 1e-10
