"""Numeric reference for manipulator kinematics and dynamics (numpy only).

An oracle for the symbolic derivation and the generated code: it shares no code with them and
reads only the data of a :class:`~derive.description.RobotDescription` (through
:func:`reference.chain.as_chain`). Every function accepts either a description or an
already converted :class:`~reference.chain.NumericChain` (faster in loops).

Conventions
-----------
- ``q, qd, qdd`` are ``(n,)`` joint positions (rad or m), velocities and accelerations.
- ``theta`` is a ``(p,)`` parameter vector in model order (10 standard parameters per link,
  then per joint its extras among ``Ia, fv, fc, off``); default the description's nominal
  values. Any vector is accepted, physically consistent or not: every quantity is linear in it.
- Poses are world-frame (4, 4) homogeneous matrices, m for translations.
- Joint space dynamics: ``tau = D(q) qdd + C(q, qd) qd + g(q) + Ia qdd`` is folded as follows:
  :func:`crba` returns ``D`` *including* the rotor inertias ``Ia`` on the diagonal; the remaining
  extras are ``fv qd + fc sign(qd) + off`` (:func:`joint_extras`). :func:`gravity_torque` is the
  pure gravity term, without friction or offset, so that ``g = dP/dq`` holds exactly.

Algorithms
----------
- :func:`rnea`: recursive Newton-Euler with 6D vectors in link frames (Featherstone).
- :func:`crba`: composite rigid body algorithm.
- :func:`coriolis_christoffel`, :func:`inertia_dot`: Christoffel symbols and ``dD/dt`` from
  finite differences of :func:`crba` (see :mod:`reference.finite_diff` for accuracy).
- :func:`kinetic_energy`, :func:`potential_energy`, :func:`tool_jacobian`,
  :func:`tool_jacobian_dot`: world-frame kinematics (joint axes and points), no 6D algebra, so
  they are independent checks of the recursions.
"""

from __future__ import annotations

import numpy as np

from .chain import as_chain, crf, crm, motion_transform, spatial_inertia
from .finite_diff import derivative
from .kinematics import (as_vector, link_transforms, point_jacobian, tool_jacobian,
                         tool_jacobian_dot, tool_pose, world_geometry)

__all__ = [
    "as_chain",
    "link_transforms",
    "tool_pose",
    "tool_jacobian",
    "tool_jacobian_dot",
    "rnea",
    "crba",
    "coriolis_christoffel",
    "inertia_dot",
    "gravity_torque",
    "joint_extras",
    "rnea_slotine_li",
    "forward_dynamics",
    "kinetic_energy",
    "potential_energy",
]


# ---------------------------------------------------------------------------------------------
# Recursive dynamics in link frames (6D vectors)
# ---------------------------------------------------------------------------------------------

def _gravity_frame0(ch):
    """Gravity in frame 0 coordinates: ``R_base^T g`` (m/s^2)."""
    return ch.base[:3, :3].T @ ch.gravity


def joint_extras(desc, qd, v=None, theta=None) -> np.ndarray:
    """Friction and offset torques ``fv v + fc sign(qd) + off`` (rotor inertia excluded).

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    qd : (n,) array_like
        Joint velocities; the Coulomb term uses ``sign(qd)`` (0 at rest).
    v : (n,) array_like, optional
        Reference velocity multiplying ``fv`` (default ``qd``).
    theta : (p,) array_like, optional

    Returns
    -------
    (n,) ndarray
        N m (revolute) or N (prismatic).
    """
    ch = as_chain(desc)
    qd = as_vector(qd, ch.n, "qd")
    v = qd if v is None else as_vector(v, ch.n, "v")
    _, ex = ch.split_theta(theta)
    return ex["fv"] * v + ex["fc"] * np.sign(qd) + ex["off"]


def rnea(desc, q, qd, qdd, theta=None, gravity=True, extras=True) -> np.ndarray:
    """Inverse dynamics by the recursive Newton-Euler algorithm.

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q, qd, qdd : (n,) array_like
        Joint positions, velocities, accelerations.
    theta : (p,) array_like, optional
        Parameter vector (default nominal).
    gravity : bool
        Include gravity (base acceleration ``-g`` in frame 0).
    extras : bool
        Add ``Ia qdd + fv qd + fc sign(qd) + off`` for the extras present.

    Returns
    -------
    (n,) ndarray
        Joint torques (N m) / forces (N).
    """
    ch = as_chain(desc)
    q, qd, qdd = (as_vector(x, ch.n, nm) for x, nm in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
    links, ex = ch.split_theta(theta)
    S = ch.motion_subspace
    a = np.zeros(6)
    if gravity:
        a[3:] = -_gravity_frame0(ch)
    v = np.zeros(6)
    Xs, fs = [], []
    for i in range(ch.n):
        X = motion_transform(ch.joint_transform(i, q[i]))
        vj = S[i] * qd[i]
        v = X @ v + vj
        a = X @ a + S[i] * qdd[i] + crm(v) @ vj
        I = spatial_inertia(links[i])
        fs.append(I @ a + crf(v) @ (I @ v))
        Xs.append(X)
    tau = np.zeros(ch.n)
    for i in range(ch.n - 1, -1, -1):
        tau[i] = S[i] @ fs[i]
        if i > 0:
            fs[i - 1] = fs[i - 1] + Xs[i].T @ fs[i]
    if extras:
        tau += ex["Ia"] * qdd + joint_extras(ch, qd, theta=theta)
    return tau


def crba(desc, q, theta=None) -> np.ndarray:
    """Joint-space inertia matrix by the composite rigid body algorithm.

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q : (n,) array_like
    theta : (p,) array_like, optional

    Returns
    -------
    (n, n) ndarray
        ``D(q)`` (kg m^2 / kg / kg m mixed by joint type), rotor inertias ``Ia`` included on the
        diagonal. Symmetric; positive definite for physically consistent parameters.
    """
    ch = as_chain(desc)
    q = as_vector(q, ch.n, "q")
    links, ex = ch.split_theta(theta)
    S = ch.motion_subspace
    Xs = [motion_transform(ch.joint_transform(i, q[i])) for i in range(ch.n)]
    Ic = [spatial_inertia(links[i]) for i in range(ch.n)]
    for i in range(ch.n - 1, 0, -1):
        Ic[i - 1] = Ic[i - 1] + Xs[i].T @ Ic[i] @ Xs[i]
    D = np.zeros((ch.n, ch.n))
    for i in range(ch.n):
        F = Ic[i] @ S[i]
        D[i, i] = S[i] @ F
        for j in range(i - 1, -1, -1):
            F = Xs[j + 1].T @ F
            D[i, j] = D[j, i] = S[j] @ F
    return D + np.diag(ex["Ia"])


def gravity_torque(desc, q, theta=None) -> np.ndarray:
    """Gravity torques ``g(q) = rnea(q, 0, 0)`` with gravity, without friction or offset.

    Returns
    -------
    (n,) ndarray
        N m / N; equals ``dP/dq`` of :func:`potential_energy`.
    """
    ch = as_chain(desc)
    z = np.zeros(ch.n)
    return rnea(ch, q, z, z, theta=theta, gravity=True, extras=False)


def coriolis_christoffel(desc, q, qd, theta=None, h=None) -> np.ndarray:
    """Coriolis/centrifugal matrix from the Christoffel symbols of :func:`crba`.

    ``C_kj = sum_i c_ijk qd_i``, ``c_ijk = 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k)``, with
    ``dD/dq_i`` by a 4th-order central difference of :func:`crba`: with the default step the
    error of ``C qd`` is below ~1e-12 relative to ``max|D| max|qd|^2`` (measured, see
    :mod:`reference.finite_diff`).

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q, qd : (n,) array_like
    theta : (p,) array_like, optional
    h : float, optional
        Finite-difference step (rad or m); default that of ``derivative``.

    Returns
    -------
    (n, n) ndarray
        ``C(q, qd)``; ``dD/dt - 2 C`` is skew-symmetric.
    """
    ch = as_chain(desc)
    q, qd = as_vector(q, ch.n, "q"), as_vector(qd, ch.n, "qd")
    G = np.zeros((ch.n, ch.n, ch.n))  # G[i, k, j] = dD_kj / dq_i
    for i in range(ch.n):
        e = np.zeros(ch.n)
        e[i] = 1.0
        G[i] = derivative(lambda s: crba(ch, q + s * e, theta), h)
    return 0.5 * (np.einsum("i,ikj->kj", qd, G) + np.einsum("i,jki->kj", qd, G)
                  - np.einsum("i,kij->kj", qd, G))


def inertia_dot(desc, q, qd, theta=None, h=None) -> np.ndarray:
    """``dD/dt`` along joint rates ``qd``: finite difference of :func:`crba` along ``qd``.

    The 4th-order stencil steps by ``h`` along the unit vector ``qd / |qd|`` (same accuracy as
    :func:`coriolis_christoffel`).

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q, qd : (n,) array_like
        Joint positions and rates (rad, m; rad/s, m/s).
    theta : (p,) array_like, optional
    h : float, optional
        Step along the unit direction of ``qd``; default that of ``derivative``.

    Returns
    -------
    (n, n) ndarray
        ``sum_i dD/dq_i qd_i`` (zero at rest).
    """
    ch = as_chain(desc)
    q, qd = as_vector(q, ch.n, "q"), as_vector(qd, ch.n, "qd")
    speed = np.linalg.norm(qd)
    if speed == 0.0:
        return np.zeros((ch.n, ch.n))
    u = qd / speed  # unit direction: the step is a distance in q whatever the speed
    return speed * derivative(lambda s: crba(ch, q + s * u, theta), h)


def rnea_slotine_li(desc, q, qd, v, vd, theta=None) -> np.ndarray:
    """Reference value of the Slotine-Li regressor product ``Y(q, qd, v, vd) theta``.

    ``D(q) vd + C(q, qd) v + g(q) + fv v + fc sign(qd) + off``, with ``D`` from :func:`crba`
    (rotor inertia included, so the ``Ia vd`` term is there), ``C`` the Christoffel matrix of
    :func:`coriolis_christoffel` and ``g`` from :func:`gravity_torque`. No recursion trick.

    Returns
    -------
    (n,) ndarray
        N m / N.
    """
    ch = as_chain(desc)
    v, vd = as_vector(v, ch.n, "v"), as_vector(vd, ch.n, "vd")
    return (crba(ch, q, theta) @ vd + coriolis_christoffel(ch, q, qd, theta) @ v
            + gravity_torque(ch, q, theta) + joint_extras(ch, qd, v, theta))


def forward_dynamics(desc, q, qd, tau, theta=None) -> np.ndarray:
    """Joint accelerations solving ``rnea(q, qd, qdd) = tau`` (extras and gravity included).

    Returns
    -------
    (n,) ndarray
        ``qdd`` (rad/s^2 or m/s^2).
    """
    ch = as_chain(desc)
    tau = as_vector(tau, ch.n, "tau")
    bias = rnea(ch, q, qd, np.zeros(ch.n), theta)
    return np.linalg.solve(crba(ch, q, theta), tau - bias)


# ---------------------------------------------------------------------------------------------
# Energies (world-frame kinematics, link by link)
# ---------------------------------------------------------------------------------------------

def kinetic_energy(desc, q, qd, theta=None) -> float:
    """Kinetic energy summed link by link, plus rotor energy ``1/2 Ia qd^2``.

    Each link's twist comes from the world-frame joint axes (no 6D recursion); in link
    coordinates, with ``w`` the angular velocity and ``u`` the velocity of the link origin,
    ``T_i = 1/2 m u.u + u.(w x h) + 1/2 w^T I w`` (``h = m c``, ``I`` about the origin).

    Returns
    -------
    float
        J; equals ``1/2 qd^T crba(q) qd``.
    """
    ch = as_chain(desc)
    q, qd = as_vector(q, ch.n, "q"), as_vector(qd, ch.n, "qd")
    links, ex = ch.split_theta(theta)
    poses, z, o = world_geometry(ch, q)
    total = 0.5 * float(ex["Ia"] @ qd ** 2)
    for i in range(ch.n):
        R, p = poses[i][:3, :3], poses[i][:3, 3]
        tw = point_jacobian(ch, z, o, p, i) @ qd
        u, w = R.T @ tw[:3], R.T @ tw[3:]
        m, h, P = links[i][0], links[i][1:4], links[i][4:]
        I = np.array([[P[0], P[1], P[3]], [P[1], P[2], P[4]], [P[3], P[4], P[5]]])
        total += 0.5 * m * u @ u + u @ np.cross(w, h) + 0.5 * w @ I @ w
    return float(total)


def potential_energy(desc, q, theta=None) -> float:
    """Gravitational potential energy ``P = -sum_i g^T (m_i p_i + R_i h_i)`` (J).

    ``p_i, R_i`` is the world pose of link ``i`` and ``h_i = m_i c_i``, so ``m_i p_i + R_i h_i``
    is ``m_i`` times the world COM. Zero at the world origin; ``g(q) = dP/dq``.
    """
    ch = as_chain(desc)
    q = as_vector(q, ch.n, "q")
    links, _ = ch.split_theta(theta)
    P = 0.0
    for T, p in zip(link_transforms(ch, q), links):
        P -= ch.gravity @ (p[0] * T[:3, 3] + T[:3, :3] @ p[1:4])
    return float(P)
