"""The numeric reference of cooperating systems against finite differences, energies and the
independent closed-chain dynamics."""

from __future__ import annotations

import logging
import math

import numpy as np
import pytest

import reference.cooperative as rc
from derive.system import load_system
from reference.finite_diff import derivative
from reference.spatial import kinetic_energy, potential_energy
from tests.shipped import SHIPPED_SYSTEMS

logging.getLogger("derive.system").setLevel(logging.ERROR)

#: Offsets from the nominal pose kept inside the well-conditioned region of each system.
AMPLITUDE = {"planar": np.array([0.05, 0.05, 0.1]),
             "spatial": np.array([0.03, 0.03, 0.03, 0.06, 0.06, 0.06])}


@pytest.fixture(scope="module", params=SHIPPED_SYSTEMS)
def system(request):
    return load_system(request.param)


def _states(s, count=3, seed=0):
    """Random ``(xc, xcd, q)`` near the nominal pose, ``q`` on the closure."""
    rng = np.random.default_rng(seed)
    amp = AMPLITUDE[s.task]
    q = None
    for _ in range(count):
        xc = s.object_pose + rng.uniform(-1, 1, s.n_c) * amp
        xcd = rng.uniform(-1, 1, s.n_c) * 4 * amp
        q = rc.ik(s, xc, q)
        yield xc, xcd, q


def _closure(s, q_seed):
    """``xc -> q`` on the branch of ``q_seed`` (the inverse kinematics of the reference)."""
    return lambda xc: rc.ik(s, xc, q_seed)


def _object_kinetic_energy(s, xc, xcd, theta_o):
    """``1/2 m |v_c|^2 + 1/2 w^T I_c w`` from the pose and its finite-difference rate."""
    T = rc.object_pose(s, xc)
    Td = derivative(lambda h: rc.object_pose(s, xc + h * xcd))
    R, Rd = T[:3, :3], Td[:3, :3]
    W = Rd @ R.T
    w = np.array([W[2, 1], W[0, 2], W[1, 0]])
    m, c = theta_o[0], theta_o[1:4] / theta_o[0]
    P = theta_o[4:]
    Io = np.array([[P[0], P[1], P[3]], [P[1], P[2], P[4]], [P[3], P[4], P[5]]])
    Ic = Io - m * (c @ c * np.eye(3) - np.outer(c, c))
    vc = Td[:3, 3] + np.cross(w, R @ c)
    return 0.5 * m * vc @ vc + 0.5 * w @ (R @ Ic @ R.T) @ w


def _kinetic_energy(s, xc, xcd, q_seed, theta):
    """Total kinetic energy with joint rates from differentiating the closure (no ``E``)."""
    ik = _closure(s, q_seed)
    q = ik(xc)
    qd = derivative(lambda h: ik(xc + h * xcd))
    parts = s.split_theta(theta)
    total = _object_kinetic_energy(s, xc, xcd, parts[-1])
    k = 0
    for mount, th in zip(s.arms, parts):  # in the arm's own frame: the energy is frame-free
        total += kinetic_energy(mount.description, q[k:k + mount.n], qd[k:k + mount.n], th)
        k += mount.n
    return total


def _potential_energy(s, xc, q_seed, theta):
    q = rc.ik(s, xc, q_seed)
    parts = s.split_theta(theta)
    T = rc.object_pose(s, xc)
    th = parts[-1]
    P = -s.gravity @ (th[0] * T[:3, 3] + T[:3, :3] @ th[1:4])
    k = 0
    for mount, th in zip(s.arms, parts):  # arm frame: differs from the world's by a constant
        P += potential_energy(mount.description, q[k:k + mount.n], th)
        k += mount.n
    return P


def _random_theta(s, seed):
    rng = np.random.default_rng(seed)
    return s.theta * rng.uniform(0.5, 1.5, s.n_params)


def test_grasp_poses_and_ik_close_the_chain(system):
    s = system
    for xc, _, q in _states(s):
        targets = rc.grasp_poses(s, xc)
        for i, ch in enumerate(rc._data(s).chains):
            sl = rc._data(s).q_slices[i]
            from reference.kinematics import tool_pose

            np.testing.assert_allclose(tool_pose(ch, q[sl]), targets[i], atol=1e-11)
        xc2, *_ = rc.object_state(s, q, np.zeros(s.n_joints))
        np.testing.assert_allclose(xc2, xc, atol=1e-11)


def test_ik_out_of_reach_is_a_value_error(system):
    far = system.object_pose.copy()
    far[0] += 5.0
    with pytest.raises(ValueError, match="cannot reach"):
        rc.ik(system, far)


def test_E_is_the_derivative_of_the_closure(system):
    s = system
    for xc, xcd, q in _states(s):
        ik = _closure(s, q)
        num = np.column_stack([derivative(lambda h: ik(xc + h * e)) for e in np.eye(s.n_c)])
        E = rc.E(s, xc, q)
        np.testing.assert_allclose(E, num, atol=1e-8 * np.abs(E).max())


def test_E_dot_is_the_rate_of_E(system):
    s = system
    for xc, xcd, q in _states(s):
        num = derivative(lambda h: rc.E(s, xc + h * xcd, rc.ik(s, xc + h * xcd, q)))
        Ed = rc.E_dot(s, xc, xcd, q)
        np.testing.assert_allclose(Ed, num, atol=1e-7 * max(np.abs(Ed).max(), 1.0))


def test_D_is_the_kinetic_energy(system):
    s = system
    theta = _random_theta(s, 1)
    for xc, xcd, q in _states(s, 2):
        D = rc.task_inertia(s, xc, q, theta)
        np.testing.assert_allclose(D, D.T, atol=1e-12 * np.abs(D).max())
        assert np.linalg.eigvalsh(D)[0] > 0
        T = _kinetic_energy(s, xc, xcd, q, theta)
        assert math.isclose(0.5 * xcd @ D @ xcd, T, rel_tol=1e-8)
        # every entry, by polarisation of the energy
        for i, j in [(0, 1), (1, 2), (0, s.n_c - 1)]:
            ei, ej = np.eye(s.n_c)[i], np.eye(s.n_c)[j]
            Dij = _kinetic_energy(s, xc, ei + ej, q, theta) - _kinetic_energy(s, xc, ei, q, theta) \
                - _kinetic_energy(s, xc, ej, q, theta)
            assert math.isclose(D[i, j], Dij, rel_tol=1e-7, abs_tol=1e-8 * np.abs(D).max())


def test_C_is_the_christoffel_matrix_of_D_and_skew(system):
    s = system
    theta = _random_theta(s, 2)
    for xc, xcd, q in _states(s, 2):
        ik = _closure(s, q)
        # dD/dx_k by differentiating D along the closure
        G = np.array([derivative(lambda h: rc.task_inertia(s, xc + h * e, ik(xc + h * e), theta))
                      for e in np.eye(s.n_c)])  # G[i, k, j] = dD_kj / dx_i
        C_num = 0.5 * (np.einsum("i,ikj->kj", xcd, G) + np.einsum("i,jki->kj", xcd, G)
                       - np.einsum("i,kij->kj", xcd, G))
        C = rc.task_coriolis(s, xc, xcd, q, theta)
        scale = np.abs(C_num).max()
        np.testing.assert_allclose(C, C_num, atol=1e-7 * scale)
        Dd = np.einsum("i,ikj->kj", xcd, G)
        N = Dd - 2 * C
        np.testing.assert_allclose(N, -N.T, atol=1e-7 * scale)


def test_g_is_the_gradient_of_the_potential_energy(system):
    s = system
    theta = _random_theta(s, 3)
    for xc, _, q in _states(s, 2):
        num = np.array([derivative(lambda h: _potential_energy(s, xc + h * e, q, theta))
                        for e in np.eye(s.n_c)])
        g = rc.task_gravity(s, xc, q, theta)
        np.testing.assert_allclose(g, num, atol=1e-8 * np.abs(g).max())


def test_regressor_reproduces_the_dynamics(system):
    s = system
    rng = np.random.default_rng(4)
    for xc, xcd, q in _states(s, 2):
        Y = rc.task_regressor(s, xc, xcd, q, vx := rng.normal(size=s.n_c),
                              vxd := rng.normal(size=s.n_c))
        assert Y.shape == (s.n_c, s.n_params)
        for theta in (s.theta, _random_theta(s, 5)):
            rhs = rc.task_inertia(s, xc, q, theta) @ vxd \
                + rc.task_coriolis(s, xc, xcd, q, theta) @ vx + rc.task_gravity(s, xc, q, theta)
            np.testing.assert_allclose(Y @ theta, rhs, atol=1e-11 * np.abs(rhs).max())


def test_task_space_and_closed_chain_accelerations_agree(system):
    s = system
    rng = np.random.default_rng(6)
    for xc, xcd, q in _states(s, 3):
        tau = rng.normal(size=s.n_joints) * 10
        qd = rc.E(s, xc, q) @ xcd
        a_task = rc.task_forward_dynamics(s, xc, xcd, q, tau)
        qdd, a_cc, W = rc.closed_chain_forward_dynamics(s, q, qd, tau)
        np.testing.assert_allclose(a_cc, a_task, atol=1e-10 * max(np.abs(a_task).max(), 1))
        # the joints accelerate as the closure demands: qdd = E xcdd + Edot xcd
        np.testing.assert_allclose(qdd, rc.E(s, xc, q) @ a_cc + rc.E_dot(s, xc, xcd, q) @ xcd,
                                   atol=1e-9 * max(np.abs(qdd).max(), 1))
        assert W.shape == (s.n_arms, s.n_c)


def test_open_loop_runs_agree_for_five_seconds():
    """Same state, same torque law (joint PD about the nominal pose, the arms' gravity torques
    there, and a sinusoid): the object trajectories of the two dynamics agree to 1e-6 over 5 s."""
    from reference.spatial import gravity_torque

    s = load_system("dual_planar3")
    d = rc._data(s)
    q_nom = rc.ik(s, s.object_pose)
    freq = np.arange(1, s.n_joints + 1) * 0.7

    hold = np.concatenate([gravity_torque(ch, q_nom[sl]) for ch, sl in zip(d.chains,
                                                                           d.q_slices)])

    def torque(t, q, qd):
        return hold + 40.0 * (q_nom - q) - 8.0 * qd + 3.0 * np.sin(freq * t)

    dt, steps = 5e-3, 1000
    xc0 = s.object_pose + np.array([0.02, -0.01, 0.05])
    q_task = rc.ik(s, xc0, q_nom)
    y_task = np.concatenate([xc0, np.zeros(3)])
    y_cc = np.concatenate([q_task, np.zeros(s.n_joints)])
    worst, squeeze = 0.0, []
    clock = {"t": 0.0}

    def f_task(y):
        nonlocal q_task
        xc, xcd = y[:3], y[3:]
        q_task = rc.ik(s, xc, q_task)
        qd = rc.E(s, xc, q_task) @ xcd
        tau = torque(clock["t"], q_task, qd)
        return np.concatenate([xcd, rc.task_forward_dynamics(s, xc, xcd, q_task, tau)])

    def f_cc(y):
        q, qd = y[:6], y[6:]
        qdd = rc.closed_chain_forward_dynamics(s, q, qd, torque(clock["t"], q, qd))[0]
        return np.concatenate([qd, qdd])

    for k in range(steps):
        t0 = k * dt
        # both integrators see the same time at each stage
        for name in ("task", "cc"):
            y = y_task if name == "task" else y_cc
            f = f_task if name == "task" else f_cc
            k1 = (clock.__setitem__("t", t0), f(y))[1]
            k2 = (clock.__setitem__("t", t0 + dt / 2), f(y + dt / 2 * k1))[1]
            k3 = f(y + dt / 2 * k2)
            k4 = (clock.__setitem__("t", t0 + dt), f(y + dt * k3))[1]
            y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            if name == "task":
                y_task = y
            else:
                y_cc = y
        xc_cc, xcd_cc, *_ = rc.object_state(s, y_cc[:6], y_cc[6:])
        worst = max(worst, np.abs(xc_cc - y_task[:3]).max(), np.abs(xcd_cc - y_task[3:]).max())
        if k % 100 == 0:
            q, qd = y_cc[:6], y_cc[6:]
            W = rc.closed_chain_forward_dynamics(s, q, qd, torque(t0 + dt, q, qd))[2]
            squeeze.append(rc.internal_force(s, q, W))
    print(f"\nopen loop 5 s: max |xc_task - xc_closed| = {worst:.2e}; squeezing force "
          f"{min(squeeze):.2f} .. {max(squeeze):.2f} N")
    assert worst < 1e-6
    # the object really moved
    assert np.abs(y_task[:3] - xc0).max() > 1e-3


def test_internal_force_sign():
    """Two arms pushing the bar together at rest (no gravity): positive squeeze."""
    s = load_system("dual_planar3")
    from dataclasses import replace

    s0 = replace(s, gravity=np.zeros(3))
    q = rc.ik(s0, s0.object_pose)
    E = rc.E(s0, s0.object_pose, q)
    p = rc.grasp_poses(s0, s0.object_pose)[:, :2, 3]
    u = (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])
    d = rc._data(s0)
    tau = np.zeros(6)
    from reference.kinematics import tool_jacobian

    for i, (ch, sl) in enumerate(zip(d.chains, d.q_slices)):
        J = tool_jacobian(ch, q[sl])[[0, 1, 5]]
        f = np.array([*(u if i == 0 else -u) * 5.0, 0.0])  # arm i pushes with 5 N
        tau[sl] = J.T @ f
    assert np.abs(E.T @ tau).max() < 1e-12  # no net effect on the object
    qdd, xcdd, W = rc.closed_chain_forward_dynamics(s0, q, np.zeros(6), tau)
    assert np.abs(qdd).max() < 1e-10 and np.abs(xcdd).max() < 1e-10
    assert math.isclose(rc.internal_force(s0, q, W), 5.0, rel_tol=1e-9)
