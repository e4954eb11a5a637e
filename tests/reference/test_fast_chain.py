"""The batched recursions used in closed-loop runs equal the clear numeric reference."""

import numpy as np
import pytest

from derive.system import load_system
from reference import cooperative as coop
from reference.cooperative_fast import FastSystem
from reference.fast_chain import FastChain
from reference.spatial import crba, rnea, tool_jacobian, tool_jacobian_dot, tool_pose

SYSTEMS = ["dual_planar3", "dual_puma560"]


@pytest.fixture(scope="module", params=SYSTEMS)
def system(request):
    return load_system(request.param)


def test_chain_recursions(system):
    rng = np.random.default_rng(0)
    d = coop._data(system)
    for ch in d.chains + [d.object_chain]:
        fc = FastChain(ch)
        q, qd, v, vd = (rng.normal(size=ch.n) for _ in range(4))
        th = rng.normal(size=ch.n_params)
        ref = coop.slotine_li(ch, q, qd, v, vd, th)
        np.testing.assert_allclose(fc.regressor(q, qd, v, vd) @ th, ref,
                                   atol=1e-12 * (1 + np.abs(ref).max()))
        D, h, J, Jdq, T = fc.dynamics(q, qd, th)
        np.testing.assert_allclose(D, crba(ch, q, th), atol=1e-12)
        np.testing.assert_allclose(h, rnea(ch, q, qd, np.zeros(ch.n), th), atol=1e-12)
        np.testing.assert_allclose(J, tool_jacobian(ch, q), atol=1e-13)
        np.testing.assert_allclose(Jdq, tool_jacobian_dot(ch, q, qd) @ qd, atol=1e-12)
        np.testing.assert_allclose(T, tool_pose(ch, q), atol=1e-14)


def test_task_regressor_and_closed_chain(system):
    rng = np.random.default_rng(1)
    fs = FastSystem(system)
    xc = system.object_pose + rng.normal(size=system.n_c) * 0.02
    q = coop.ik(system, xc)
    xcd = rng.normal(size=system.n_c) * 0.3
    qd = coop.E(system, xc, q) @ xcd
    vx, vxd = rng.normal(size=system.n_c), rng.normal(size=system.n_c)
    E, Ed = fs.E_and_rate(xc, xcd, q)
    np.testing.assert_allclose(E, coop.E(system, xc, q), atol=1e-13)
    np.testing.assert_allclose(Ed, coop.E_dot(system, xc, xcd, q), atol=1e-12)
    Y = coop.task_regressor(system, xc, xcd, q, vx, vxd)
    np.testing.assert_allclose(fs.task_regressor(xc, xcd, q, vx, vxd), Y,
                               atol=1e-12 * np.abs(Y).max())
    tau = rng.normal(size=system.n_joints) * 3
    th = system.theta * (1 + 0.1 * rng.normal(size=system.theta.size))
    for a, b in zip(coop.closed_chain_forward_dynamics(system, q, qd, tau, th),
                    fs.closed_chain_forward_dynamics(q, qd, tau, th)):
        np.testing.assert_allclose(b, a, atol=1e-11 * (1 + np.abs(a).max()))
