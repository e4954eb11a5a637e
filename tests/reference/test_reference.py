"""Self-checks of the numeric reference against facts independent of it.

- Closed forms written by hand: the planar 2R arm of Spong, Hutchinson & Vidyasagar ("Robot
  Modeling and Control", two-link planar arm with centres of mass at ``lc_i``), an RP polar arm
  with a point mass, a vertical prismatic joint with every extra.
- Structural properties on random robots: ``D`` symmetric positive definite, kinetic energy
  link by link, ``g = dP/dq``, ``dD/dt - 2C`` skew, energy balance, linearity in ``theta``,
  invariance under a base rotation with gravity rotated along, tool Jacobian against finite
  differences of the tool pose.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, strategies as st

from derive.description import Joint, RobotDescription, rot_x, standard_params_from_com, trans
from reference import spatial as ref
from reference.chain import as_chain
from reference.finite_diff import derivative, gradient
from tests.reference.random_robots import random_state, random_theta, robots

SEEDS = st.integers(0, 2**32 - 1)
G0 = 9.81


def _close(a, b, tol, scale=1.0):
    np.testing.assert_allclose(a, b, rtol=0, atol=tol * max(1.0, scale))


# ---------------------------------------------------------------------------------------------
# Hand-written closed forms
# ---------------------------------------------------------------------------------------------

def _planar_2r(convention, l1, l2, lc1, lc2, m1, m2, Izz1, Izz2):
    """2R arm in the world x-y plane, gravity -y, both link COMs on the link x axis."""
    def inertial(m, com, izz):
        return tuple(standard_params_from_com(m, com, np.diag([0.3 * izz, 0.8 * izz, izz])))

    if convention == "standard":  # link frame at the distal joint
        rows = [(sp.eye(4), trans(x=l1), (lc1 - l1, 0, 0)),
                (sp.eye(4), trans(x=l2), (lc2 - l2, 0, 0))]
    else:  # link frame at the proximal joint
        rows = [(sp.eye(4), sp.eye(4), (lc1, 0, 0)), (trans(x=l1), sp.eye(4), (lc2, 0, 0))]
    joints = tuple(
        Joint(name=f"q{i + 1}", type="revolute", pre=pre, axis=(0.0, 0.0, 1.0), post=post,
              inertial=inertial(m, com, izz))
        for i, ((pre, post, com), m, izz) in enumerate(zip(rows, (m1, m2), (Izz1, Izz2))))
    return RobotDescription(name="planar2r", joints=joints, gravity=(0.0, -G0, 0.0),
                            convention=convention)


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_planar_2r_matches_textbook(convention):
    rng = np.random.default_rng(1)
    for _ in range(10):
        l1, l2 = rng.uniform(0.3, 1.5, 2)
        lc1, lc2 = rng.uniform(0.1, 1.0, 2) * (l1, l2)
        m1, m2 = rng.uniform(0.5, 5.0, 2)
        I1, I2 = rng.uniform(0.01, 0.5, 2)
        desc = _planar_2r(convention, l1, l2, lc1, lc2, m1, m2, I1, I2)
        q, qd, qdd = random_state(rng, 2)
        c2, s2 = np.cos(q[1]), np.sin(q[1])
        D = np.array([
            [m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2,
             m2 * (lc2**2 + l1 * lc2 * c2) + I2],
            [m2 * (lc2**2 + l1 * lc2 * c2) + I2, m2 * lc2**2 + I2]])
        h = -m2 * l1 * lc2 * s2
        C = np.array([[h * qd[1], h * (qd[0] + qd[1])], [-h * qd[0], 0.0]])
        c1, c12 = np.cos(q[0]), np.cos(q[0] + q[1])
        g = np.array([(m1 * lc1 + m2 * l1) * G0 * c1 + m2 * lc2 * G0 * c12, m2 * lc2 * G0 * c12])
        _close(ref.crba(desc, q), D, 1e-12)
        _close(ref.coriolis_christoffel(desc, q, qd), C, 1e-10)
        _close(ref.gravity_torque(desc, q), g, 1e-11)
        _close(ref.rnea(desc, q, qd, qdd), D @ qdd + C @ qd + g, 1e-11)
        tip = np.array([l1 * c1 + l2 * c12, l1 * np.sin(q[0]) + l2 * np.sin(q[0] + q[1])])
        if convention == "standard":
            _close(ref.tool_pose(desc, q)[:2, 3], tip, 1e-14)


def test_rp_polar_arm_matches_closed_form():
    """Revolute base joint, prismatic radial joint carrying a point mass at distance ``r``."""
    m1, I1, m2 = 2.0, 0.3, 1.5
    sphere = tuple(standard_params_from_com(m1, (0, 0, 0), I1 * np.eye(3)))
    point = tuple(standard_params_from_com(m2, (0, 0, 0), np.zeros((3, 3))))
    joints = (Joint("q1", "revolute", sp.eye(4), (0.0, 0.0, 1.0), rot_x(sp.pi / 2), sphere),
              Joint("q2", "prismatic", sp.eye(4), (0.0, 0.0, 1.0), sp.eye(4), point))
    desc = RobotDescription(name="rp", joints=joints, gravity=(0.0, -G0, 0.0))
    rng = np.random.default_rng(2)
    for _ in range(10):
        q, qd, qdd = random_state(rng, 2)
        r = q[1]
        D = np.diag([I1 + m2 * r**2, m2])
        C = np.array([[m2 * r * qd[1], m2 * r * qd[0]], [-m2 * r * qd[0], 0.0]])
        g = np.array([m2 * G0 * r * np.sin(q[0]), -m2 * G0 * np.cos(q[0])])
        _close(ref.crba(desc, q), D, 1e-12)
        _close(ref.coriolis_christoffel(desc, q, qd), C, 1e-10)
        _close(ref.gravity_torque(desc, q), g, 1e-12)
        _close(ref.potential_energy(desc, q), -m2 * G0 * r * np.cos(q[0]), 1e-12)


def test_vertical_prismatic_with_all_extras():
    m, Ia, fv, fc, off = 3.0, 0.4, 0.7, 0.2, -0.3
    joint = Joint("q1", "prismatic", sp.eye(4), (0.0, 0.0, 1.0), sp.eye(4),
                  tuple(standard_params_from_com(m, (0.1, -0.2, 0.05), 0.01 * np.eye(3))),
                  extras={"Ia": Ia, "fv": fv, "fc": fc, "off": off})
    desc = RobotDescription(name="lift", joints=(joint,))
    for qd in (-1.3, 0.0, 0.8):
        tau = ref.rnea(desc, [0.4], [qd], [2.0])
        _close(tau, [m * (2.0 + G0) + Ia * 2.0 + fv * qd + fc * np.sign(qd) + off], 1e-12)
        sl = ref.rnea_slotine_li(desc, [0.4], [qd], [0.5], [2.0])
        _close(sl, [(m + Ia) * 2.0 + m * G0 + fv * 0.5 + fc * np.sign(qd) + off], 1e-12)
    _close(ref.gravity_torque(desc, [0.4]), [m * G0], 1e-12)
    _close(ref.crba(desc, [0.4]), [[m + Ia]], 1e-12)


def test_wrong_theta_length_is_rejected():
    desc = _planar_2r("standard", 1, 1, 0.5, 0.5, 1, 1, 0.1, 0.1)
    with pytest.raises(ValueError, match="length 19"):
        ref.crba(desc, [0.0, 0.0], np.zeros(19))
    with pytest.raises(ValueError, match="q has length 3"):
        ref.crba(desc, [0.0, 0.0, 0.0])


# ---------------------------------------------------------------------------------------------
# Properties on random robots
# ---------------------------------------------------------------------------------------------

def _setup(desc, seed, physical=True):
    rng = np.random.default_rng(seed)
    ch = as_chain(desc)
    q, qd, qdd = random_state(rng, ch.n)
    return ch, rng, q, qd, qdd, random_theta(rng, desc, physical=physical)


@given(robots(), SEEDS)
def test_inertia_symmetric_positive_definite(desc, seed):
    ch, _, q, *_ , th = _setup(desc, seed)
    for theta in (None, th):
        D = ref.crba(ch, q, theta)
        _close(D, D.T, 1e-13, np.abs(D).max())
        assert np.linalg.eigvalsh(D).min() > 0.0


@given(robots(), SEEDS, st.booleans())
def test_kinetic_energy_link_by_link_equals_quadratic_form(desc, seed, physical):
    ch, _, q, qd, _, th = _setup(desc, seed, physical)
    D = ref.crba(ch, q, th)
    _close(ref.kinetic_energy(ch, q, qd, th), 0.5 * qd @ D @ qd, 1e-12, np.abs(D).max())


@given(robots(), SEEDS, st.booleans())
def test_newton_euler_equals_christoffel_form(desc, seed, physical):
    ch, _, q, qd, qdd, th = _setup(desc, seed, physical)
    tau = ref.rnea(ch, q, qd, qdd, th)
    sl = ref.rnea_slotine_li(ch, q, qd, qd, qdd, th)
    _close(sl, tau, 1e-10, np.abs(tau).max())


@given(robots(), SEEDS)
def test_gravity_is_gradient_of_potential(desc, seed):
    ch, _, q, *_, th = _setup(desc, seed)
    g = ref.gravity_torque(ch, q, th)
    _close(gradient(lambda x: ref.potential_energy(ch, x, th), q), g, 1e-10, np.abs(g).max())


@given(robots(), SEEDS)
def test_inertia_dot_minus_twice_coriolis_is_skew(desc, seed):
    ch, _, q, qd, _, th = _setup(desc, seed)
    C = ref.coriolis_christoffel(ch, q, qd, th)
    Dd = ref.inertia_dot(ch, q, qd, th)
    N = Dd - 2.0 * C
    scale = np.abs(ref.crba(ch, q, th)).max() * np.abs(qd).max()
    _close(N + N.T, np.zeros_like(N), 1e-10, scale)
    _close(Dd, C + C.T, 1e-10, scale)


@given(robots(), SEEDS)
def test_energy_balance(desc, seed):
    """``d/dt (T + P) = qd^T (tau - fv qd - fc sign(qd) - off)`` along the forward dynamics."""
    ch, rng, q, qd, _, th = _setup(desc, seed)
    tau = rng.uniform(-5.0, 5.0, ch.n)
    qdd = ref.forward_dynamics(ch, q, qd, tau, th)
    _close(ref.rnea(ch, q, qd, qdd, th), tau, 1e-9, np.abs(tau).max())

    def energy(t):
        qt, qdt = q + qd * t + 0.5 * qdd * t**2, qd + qdd * t
        return ref.kinetic_energy(ch, qt, qdt, th) + ref.potential_energy(ch, qt, th)

    power = qd @ (tau - ref.joint_extras(ch, qd, theta=th))
    scale = abs(qd @ tau) + np.abs(qd).max() * np.abs(ref.crba(ch, q, th) @ qdd).max()
    rate = max(1.0, np.abs(qd).max(), np.sqrt(np.abs(qdd).max()))  # time scale of the motion
    _close(derivative(energy, 1e-3 / rate), power, 1e-9, scale)


@given(robots(max_joints=5), SEEDS)
def test_dynamics_linear_in_theta(desc, seed):
    ch, rng, q, qd, qdd, _ = _setup(desc, seed)
    ta, tb = random_theta(rng, desc, physical=False), random_theta(rng, desc, physical=False)
    v, vd = rng.standard_normal(ch.n), rng.standard_normal(ch.n)
    for f in (lambda t: ref.rnea(ch, q, qd, qdd, t),
              lambda t: ref.rnea_slotine_li(ch, q, qd, v, vd, t)):
        fa, fb = f(ta), f(tb)
        _close(f(ta - 2.0 * tb), fa - 2.0 * fb, 1e-9, np.abs(fa).max() + np.abs(fb).max())


@given(robots(), SEEDS)
def test_extras_follow_the_description(desc, seed):
    """The extra torques use the values stored per joint, in Ia, fv, fc, off order."""
    ch, _, q, qd, qdd, _ = _setup(desc, seed)
    expected = np.array([
        j.extras.get("Ia", 0.0) * qdd[i] + j.extras.get("fv", 0.0) * qd[i]
        + j.extras.get("fc", 0.0) * np.sign(qd[i]) + j.extras.get("off", 0.0)
        for i, j in enumerate(desc.joints)])
    got = ref.rnea(ch, q, qd, qdd) - ref.rnea(ch, q, qd, qdd, extras=False)
    _close(got, expected, 1e-11, np.abs(ref.rnea(ch, q, qd, qdd)).max())


@given(robots(max_joints=4), SEEDS)
def test_base_rotation_with_gravity_leaves_torques_unchanged(desc, seed):
    ch, rng, q, qd, qdd, _ = _setup(desc, seed)
    B = np.eye(4)
    B[:3, :3] = np.linalg.qr(rng.standard_normal((3, 3)))[0]
    B[:3, 3] = rng.uniform(-1, 1, 3)
    g = np.asarray(desc.gravity, dtype=float)
    R_old = np.array(desc.numeric().base, dtype=float)[:3, :3]
    moved = replace(desc, base=sp.Matrix(B), gravity=tuple(B[:3, :3] @ R_old.T @ g))
    tau = ref.rnea(ch, q, qd, qdd)
    _close(ref.rnea(moved, q, qd, qdd), tau, 1e-11, np.abs(tau).max())
    poses, moved_poses = ref.link_transforms(ch, q), ref.link_transforms(moved, q)
    shift = B @ np.linalg.inv(ch.base)
    _close(moved_poses[-1], shift @ poses[-1], 1e-12)


@given(robots(), SEEDS)
def test_tool_jacobian_against_finite_differences(desc, seed):
    ch, _, q, qd, *_ = _setup(desc, seed)
    T = ref.tool_pose(ch, q)
    _close(ref.link_transforms(ch, q)[-1] @ ch.tool, T, 1e-14)
    dT = gradient(lambda x: ref.tool_pose(ch, x), q)  # dT[i] = dT/dq_i
    J_fd = np.zeros((6, ch.n))
    for i in range(ch.n):
        W = dT[i][:3, :3] @ T[:3, :3].T  # skew(angular velocity per unit rate)
        J_fd[:3, i] = dT[i][:3, 3]
        J_fd[3:, i] = (W[2, 1], W[0, 2], W[1, 0])
    J = ref.tool_jacobian(ch, q)
    _close(J, J_fd, 1e-10)
    rate = max(1.0, np.abs(qd).max())
    Jd_fd = derivative(lambda s: ref.tool_jacobian(ch, q + s * qd), 1e-3 / rate)
    _close(ref.tool_jacobian_dot(ch, q, qd), Jd_fd, 1e-10, rate * np.abs(J).max())
