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


@pytest.mark.parametrize("robot", ["planar3", "puma560", "arm6", "panda", "scara_mdh"])
def test_single_arm_recursions_equal_the_plain_ones(robot):
    """The simulation's reference plant of a shipped arm (FastChain where it takes the
    description) equals reference.spatial: regressor, D, C q̇ + g, forward dynamics."""
    from derive.arm import load_description
    from reference import spatial
    from simulate.robots import load_robot

    desc = load_description(robot)
    extras = {k for j in desc.joints for k in j.extras}
    try:
        fc = FastChain(desc)
    except ValueError:
        assert extras - {"Ia"}, f"{robot}: FastChain refused rotor inertia alone"
        fc = None          # friction or offsets: the plant is reference.spatial itself
    ch = spatial.as_chain(desc)
    th = desc.standard_params()
    rng = np.random.default_rng(3)
    sim = load_robot(robot, plant="reference", regressor="reference")
    dyn = sim.make_dynamics(th)
    for _ in range(3):
        q, qd, v, vd, tau = (rng.normal(size=desc.n) for _ in range(5))
        ref = spatial.rnea_slotine_li(ch, q, qd, v, vd, th)
        np.testing.assert_allclose(sim.regressor(q, qd, v, vd) @ th, ref,
                                   atol=1e-11 * (1 + np.abs(ref).max()))
        if fc is not None:
            np.testing.assert_allclose(fc.regressor(q, qd, v, vd) @ th, ref,
                                       atol=1e-11 * (1 + np.abs(ref).max()))
            D, h = fc.dynamics(q, qd, th)[:2]
            np.testing.assert_allclose(D, spatial.crba(ch, q, th), atol=1e-11)
            np.testing.assert_allclose(h, spatial.rnea(ch, q, qd, np.zeros(desc.n), th),
                                       atol=1e-10)
        qdd = spatial.forward_dynamics(ch, q, qd, tau, th)
        np.testing.assert_allclose(dyn.forward_dynamics(q, qd, tau), qdd,
                                   atol=1e-9 * (1 + np.abs(qdd).max()))
