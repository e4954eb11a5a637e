"""Numeric reference for cooperating systems: arms rigidly holding one object (numpy only).

The oracle of the symbolic task-space model (derive/system/model.py) and the plants of the
simulation. Built on :mod:`reference.spatial` and :mod:`reference.kinematics`; it reads only the
plain data of a :class:`~derive.system.SystemDescription` and shares no code with derive/.
Its inverse kinematics runs the project's one solver, :func:`runtime.kinematics.solve_arm_ik`
(on this module's own tool poses and Jacobians). Definitions in docs/cooperative.md.

Conventions
-----------
- ``xc`` task coordinates, ``(x, y, phi)`` (planar) or ``(x, y, z, roll, pitch, yaw)`` (spatial,
  ``R = Rz(yaw) Ry(pitch) Rx(roll)``), m and rad; ``xcd``, ``xcdd`` their rates.
- ``q`` every arm's joints stacked arm-major, ``(nm,)``; ``tau`` likewise (N m | N).
- ``theta`` the system's parameter vector: each arm's standard vector, then the object's 10;
  default the true values of the description.
- Twists are world-frame ``[v; omega]`` of a frame's origin; wrenches ``[f; n]`` at a frame's
  origin, world coordinates. In a planar task only the rows ``(v_x, v_y, omega_z)`` and
  ``(f_x, f_y, n_z)`` are kept (``n_c = 3``).

Two independent dynamics
------------------------
- Task space: ``D(xc) xcdd + C(xc, xcd) xcd + g(xc) = E^T tau`` with
  ``D = sum E_i^T D_i E_i + D_o``,
  ``C = sum (E_i^T C_i E_i + E_i^T D_i Edot_i) + C_o``, ``g = sum E_i^T g_i + g_o``; the object's
  ``D_o, C_o, g_o`` are those of a virtual chain (planar: slide x, slide y, turn z; spatial:
  slide x, y, z, turn z, y, x) whose last link is the object.
- Closed chain (:func:`closed_chain_forward_dynamics`): each arm's joint-space dynamics, the
  object's Newton-Euler equations in the world, and the grasp constraints at acceleration level
  with their constraint wrenches as Lagrange multipliers.

Exact Christoffel products: the Christoffel symbols ``c_ijk`` are symmetric in ``i, j``, so
``C(q, qd) v = 1/2 (c(qd + v) - c(qd) - c(v))`` with ``c(w) = C(q, w) w`` the Coriolis vector of
the Newton-Euler recursion (no finite differences).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import replace
from itertools import combinations

import numpy as np

from runtime.kinematics import IK_TOL, solve_arm_ik

from .chain import NumericChain, as_chain, skew
from .kinematics import cross, tool_jacobian, tool_jacobian_dot, tool_pose
from .spatial import crba, gravity_torque, rnea

__all__ = ["object_pose", "grasp_poses", "ik", "E", "E_dot", "task_inertia", "task_coriolis",
           "task_gravity", "task_regressor", "task_forward_dynamics", "object_state",
           "closed_chain_forward_dynamics", "internal_force", "slotine_li", "christoffel_product",
           "rate_map", "SINGULAR_COS"]

#: ``|cos(pitch)|`` below which the spatial coordinates are singular (ValueError).
SINGULAR_COS = 1e-6


class _Data:
    """Numeric chains and index maps of a system, built once per description."""

    def __init__(self, system):
        self.system = system
        self.task = system.task
        self.n_c = system.n_c
        self.rows = [0, 1, 5] if system.task == "planar" else list(range(6))
        g = np.asarray(system.gravity, dtype=float)
        self.chains = []
        for mount in system.arms:
            ch = as_chain(mount.description)
            self.chains.append(replace(ch, base=np.asarray(mount.base) @ ch.base, gravity=g))
        cuts = np.cumsum([0] + [ch.n for ch in self.chains])
        self.q_slices = [slice(cuts[i], cuts[i + 1]) for i in range(len(self.chains))]
        cuts = np.cumsum([0] + [ch.n_params for ch in self.chains])
        self.t_slices = [slice(cuts[i], cuts[i + 1]) for i in range(len(self.chains))]
        self.n_params = int(cuts[-1]) + 10
        self.theta0 = np.concatenate([ch.theta0 for ch in self.chains]
                                     + [np.asarray(system.object_params, dtype=float)])
        # virtual chain of the object, coordinates q_o = xc[perm]
        if self.task == "planar":
            axes, rev, self.perm = np.eye(3)[[0, 1, 2]], [False, False, True], [0, 1, 2]
        else:
            axes = np.eye(3)[[0, 1, 2, 2, 1, 0]]
            rev, self.perm = [False] * 3 + [True] * 3, [0, 1, 2, 5, 4, 3]
        k = len(rev)
        self.P = np.eye(k)[self.perm]  # q_o = P xc
        eye = np.tile(np.eye(4), (k, 1, 1))
        self.object_chain = NumericChain(
            n=k, pre=eye, axis=np.array(axes, dtype=float), post=eye.copy(),
            revolute=np.array(rev), base=np.eye(4), tool=np.eye(4), gravity=g,
            extras=((),) * k, theta0=np.zeros(10 * k))

    def theta(self, theta):
        t = self.theta0 if theta is None else np.asarray(theta, dtype=float).reshape(-1)
        if t.shape[0] != self.n_params:
            raise ValueError(f"theta has length {t.shape[0]}, the system needs {self.n_params}")
        return t

    def object_theta(self, t) -> np.ndarray:
        out = np.zeros(10 * self.object_chain.n)
        out[-10:] = t[-10:]
        return out


_CACHE = weakref.WeakKeyDictionary()  # system description -> its _Data


def _data(system) -> _Data:
    hit = _CACHE.get(system)
    if hit is None:
        hit = _CACHE[system] = _Data(system)
    return hit


def _vec(x, n: int, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.shape[0] != n:
        raise ValueError(f"{name} has length {a.shape[0]}, expected {n}")
    return a


# ---------------------------------------------------------------------------------------------
# Task coordinates and closure kinematics
# ---------------------------------------------------------------------------------------------

def _rpy(r, p, y) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), \
        math.cos(y), math.sin(y)
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return Rz @ Ry @ Rx


def object_pose(system, xc) -> np.ndarray:
    """(4, 4) world <- object frame at task coordinates ``xc``."""
    d = _data(system)
    xc = _vec(xc, d.n_c, "xc")
    T = np.eye(4)
    if d.task == "planar":
        T[:3, :3] = _rpy(0.0, 0.0, xc[2])
        T[:2, 3] = xc[:2]
    else:
        T[:3, :3] = _rpy(*xc[3:6])
        T[:3, 3] = xc[:3]
    return T


def rate_map(system, xc, xcd=None):
    """Object twist per task rate: ``V_o = B(xc) xcd`` and, with ``xcd``, ``dB/dt``.

    Returns
    -------
    B : (6, n_c) ndarray
        World twist ``[v; omega]`` of the object-frame origin per unit ``xcd``.
    Bdot : (6, n_c) ndarray
        Only when ``xcd`` is given.
    """
    d = _data(system)
    xc = _vec(xc, d.n_c, "xc")
    B, Bd = np.zeros((6, d.n_c)), np.zeros((6, d.n_c))
    if d.task == "planar":
        B[0, 0] = B[1, 1] = B[5, 2] = 1.0
    else:
        _, p, y = xc[3:6]
        cp, sp, cy, sy = math.cos(p), math.sin(p), math.cos(y), math.sin(y)
        if abs(cp) < SINGULAR_COS:
            raise ValueError(f"pitch {p} is at the singularity (+-pi/2) of the roll-pitch-yaw "
                             "task coordinates")
        B[:3, :3] = np.eye(3)
        B[3:, 3:] = np.array([[cy * cp, -sy, 0.0], [sy * cp, cy, 0.0], [-sp, 0.0, 1.0]])
        if xcd is not None:
            _, pd, yd = _vec(xcd, 6, "xcd")[3:6]
            Bd[3:, 3] = np.array([-cy * sp, -sy * sp, -cp]) * pd \
                + np.array([-sy * cp, cy * cp, 0.0]) * yd
            Bd[3:, 4] = np.array([-cy, -sy, 0.0]) * yd
    return (B, Bd) if xcd is not None else B


def grasp_poses(system, xc) -> np.ndarray:
    """(m, 4, 4) world poses the arms' tool frames must take at ``xc``."""
    To = object_pose(system, xc)
    return np.array([To @ np.asarray(a.grasp) for a in system.arms])


def ik(system, xc, q0=None) -> np.ndarray:
    """Joint positions closing every grasp at ``xc`` (Levenberg-Marquardt per arm).

    Parameters
    ----------
    xc : (n_c,) array_like
    q0 : (nm,) array_like, optional
        Seed; default each arm's ``q0`` from the file, else zeros. Further fixed seeds are tried
        when the first one does not converge.

    Returns
    -------
    (nm,) ndarray
        Tool poses match :func:`grasp_poses` to ~1e-12.

    Raises
    ------
    ValueError
        When some arm cannot reach its grasp (residual above 1e-10 m/rad).
    """
    d = _data(system)
    targets = grasp_poses(system, xc)
    rng = np.random.default_rng(12345)
    out = np.zeros(system.n_joints)
    for i, (ch, mount, sl) in enumerate(zip(d.chains, system.arms, d.q_slices)):
        seeds = []
        if q0 is not None:
            seeds.append(_vec(q0, system.n_joints, "q0")[sl])
        seeds.append(np.zeros(ch.n) if mount.q0 is None else np.asarray(mount.q0, dtype=float))
        seeds += [rng.uniform(-math.pi, math.pi, ch.n) for _ in range(20)]
        q, res = solve_arm_ik(lambda qq, ch=ch: tool_pose(ch, qq),
                              lambda qq, ch=ch: tool_jacobian(ch, qq)[d.rows], targets[i],
                              d.rows, seeds)
        if res > IK_TOL:
            raise ValueError(f"arm {i + 1} ({mount.description.name}) cannot reach its grasp at "
                             f"xc = {np.round(np.asarray(xc, dtype=float), 6).tolist()} "
                             f"(residual {res:.3g} m/rad)")
        out[sl] = q
    return out


def _arm_terms(d, xc, q, xcd=None):
    """Per arm ``(J, A, E)`` and, with ``xcd``, ``(J, A, E, Jdot, Adot, Edot, qd)``."""
    system = d.system
    To = object_pose(system, xc)
    if xcd is None:
        B, Bd = rate_map(system, xc), None
    else:
        B, Bd = rate_map(system, xc, xcd)
        w = (B @ xcd)[3:]
    out = []
    for ch, mount, sl in zip(d.chains, system.arms, d.q_slices):
        qi = q[sl]
        r = (To @ np.asarray(mount.grasp))[:3, 3] - To[:3, 3]
        G = np.eye(6)
        G[:3, 3:] = -skew(r)
        J = tool_jacobian(ch, qi)[d.rows]
        A = (G @ B)[d.rows]
        Ei = np.linalg.solve(J, A)
        if xcd is None:
            out.append((J, A, Ei))
            continue
        Gd = np.zeros((6, 6))
        Gd[:3, 3:] = -skew(cross(w, r))
        Ad = (Gd @ B + G @ Bd)[d.rows]
        qdi = Ei @ xcd
        Jd = tool_jacobian_dot(ch, qi, qdi)[d.rows]
        Edi = np.linalg.solve(J, Ad - Jd @ Ei)
        out.append((J, A, Ei, Jd, Ad, Edi, qdi))
    return out


def E(system, xc, q) -> np.ndarray:
    """(nm, n_c) ``E = [E_1; ...; E_m]``, ``E_i = J_i^-1 A_i``, so ``qd = E xcd``."""
    d = _data(system)
    q = _vec(q, system.n_joints, "q")
    return np.vstack([t[2] for t in _arm_terms(d, _vec(xc, d.n_c, "xc"), q)])


def E_dot(system, xc, xcd, q) -> np.ndarray:
    """(nm, n_c) time derivative of :func:`E` along ``xcd`` (``q`` on the closure)."""
    d = _data(system)
    xc, xcd = _vec(xc, d.n_c, "xc"), _vec(xcd, d.n_c, "xcd")
    return np.vstack([t[5] for t in _arm_terms(d, xc, _vec(q, system.n_joints, "q"), xcd)])


# ---------------------------------------------------------------------------------------------
# Joint-space pieces (exact)
# ---------------------------------------------------------------------------------------------

def christoffel_product(ch, q, qd, v, theta=None) -> np.ndarray:
    """``C(q, qd) v`` of the Christoffel matrix, from three Coriolis vectors (exact)."""
    def c(w):
        return rnea(ch, q, w, np.zeros(ch.n), theta, gravity=False, extras=False)

    return 0.5 * (c(qd + v) - c(qd) - c(v))


def _christoffel_matrix(ch, q, qd, theta) -> np.ndarray:
    return np.column_stack([christoffel_product(ch, q, qd, e, theta) for e in np.eye(ch.n)])


def slotine_li(ch, q, qd, v, vd, theta=None) -> np.ndarray:
    """``D(q) vd + C(q, qd) v + g(q)`` of one chain (no friction), exact."""
    return crba(ch, q, theta) @ vd + christoffel_product(ch, q, qd, v, theta) \
        + gravity_torque(ch, q, theta)


def _state(d, xc, q, xcd=None):
    xc = _vec(xc, d.n_c, "xc")
    q = _vec(q, d.system.n_joints, "q")
    return (xc, q) if xcd is None else (xc, q, _vec(xcd, d.n_c, "xcd"))


# ---------------------------------------------------------------------------------------------
# Task-space dynamics
# ---------------------------------------------------------------------------------------------

def task_inertia(system, xc, q, theta=None) -> np.ndarray:
    """(n_c, n_c) ``D(xc) = sum_i E_i^T D_i(q_i) E_i + D_o(xc)``."""
    d = _data(system)
    xc, q = _state(d, xc, q)
    t = d.theta(theta)
    D = d.P.T @ crba(d.object_chain, d.P @ xc, d.object_theta(t)) @ d.P
    for (_, _, Ei), ch, sq, st in zip(_arm_terms(d, xc, q), d.chains, d.q_slices, d.t_slices):
        D += Ei.T @ crba(ch, q[sq], t[st]) @ Ei
    return D


def task_coriolis(system, xc, xcd, q, theta=None) -> np.ndarray:
    """(n_c, n_c) ``C = sum_i (E_i^T C_i E_i + E_i^T D_i Edot_i) + C_o`` (Christoffel of ``D``)."""
    d = _data(system)
    xc, q, xcd = _state(d, xc, q, xcd)
    t = d.theta(theta)
    C = d.P.T @ _christoffel_matrix(d.object_chain, d.P @ xc, d.P @ xcd, d.object_theta(t)) @ d.P
    for terms, ch, sq, st in zip(_arm_terms(d, xc, q, xcd), d.chains, d.q_slices, d.t_slices):
        _, _, Ei, _, _, Edi, qdi = terms
        C += Ei.T @ (_christoffel_matrix(ch, q[sq], qdi, t[st]) @ Ei
                     + crba(ch, q[sq], t[st]) @ Edi)
    return C


def task_gravity(system, xc, q, theta=None) -> np.ndarray:
    """(n_c,) ``g = sum_i E_i^T g_i(q_i) + g_o(xc)``."""
    d = _data(system)
    xc, q = _state(d, xc, q)
    t = d.theta(theta)
    g = d.P.T @ gravity_torque(d.object_chain, d.P @ xc, d.object_theta(t))
    for (_, _, Ei), ch, sq, st in zip(_arm_terms(d, xc, q), d.chains, d.q_slices, d.t_slices):
        g += Ei.T @ gravity_torque(ch, q[sq], t[st])
    return g


def task_regressor(system, xc, xcd, q, vx, vxd) -> np.ndarray:
    """(n_c, p) ``Y_x`` with ``Y_x theta = D vxd + C vx + g``, column by column.

    Arm ``i``'s columns are ``E_i^T Y_i(q_i, qd_i, E_i vx, E_i vxd + Edot_i vx)`` and the object's
    ``Y_o(xc, xcd, vx, vxd)``; each column is the Slotine-Li product with a unit parameter
    vector (everything is linear in theta).
    """
    d = _data(system)
    xc, q, xcd = _state(d, xc, q, xcd)
    vx, vxd = _vec(vx, d.n_c, "vx"), _vec(vxd, d.n_c, "vxd")
    Y = np.zeros((d.n_c, d.n_params))
    for terms, ch, sq, st in zip(_arm_terms(d, xc, q, xcd), d.chains, d.q_slices, d.t_slices):
        _, _, Ei, _, _, Edi, qdi = terms
        v, vd = Ei @ vx, Ei @ vxd + Edi @ vx
        for k, e in enumerate(np.eye(ch.n_params)):
            Y[:, st.start + k] = Ei.T @ slotine_li(ch, q[sq], qdi, v, vd, e)
    oc = d.object_chain
    for k in range(10):
        e = np.zeros(10 * oc.n)
        e[10 * (oc.n - 1) + k] = 1.0
        Y[:, d.n_params - 10 + k] = d.P.T @ slotine_li(oc, d.P @ xc, d.P @ xcd, d.P @ vx,
                                                       d.P @ vxd, e)
    return Y


def task_forward_dynamics(system, xc, xcd, q, tau, theta=None) -> np.ndarray:
    """(n_c,) ``xcdd = D^-1 (E^T tau - C xcd - g)`` (``q`` the arms' joints on the closure)."""
    d = _data(system)
    xc, q, xcd = _state(d, xc, q, xcd)
    tau = _vec(tau, system.n_joints, "tau")
    t = d.theta(theta)
    oc, ot = d.object_chain, d.object_theta(t)
    D = d.P.T @ crba(oc, d.P @ xc, ot) @ d.P
    rhs = -d.P.T @ rnea(oc, d.P @ xc, d.P @ xcd, np.zeros(oc.n), ot)
    for terms, ch, sq, st in zip(_arm_terms(d, xc, q, xcd), d.chains, d.q_slices, d.t_slices):
        _, _, Ei, _, _, Edi, qdi = terms
        D += Ei.T @ crba(ch, q[sq], t[st]) @ Ei
        rhs += Ei.T @ (tau[sq] - rnea(ch, q[sq], qdi, Edi @ xcd, t[st]))
    return np.linalg.solve(D, rhs)


# ---------------------------------------------------------------------------------------------
# Closed-chain dynamics (independent of the task-space derivation)
# ---------------------------------------------------------------------------------------------

def _coordinates(d, R, p):
    if d.task == "planar":
        return np.array([p[0], p[1], math.atan2(R[1, 0], R[0, 0])])
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    return np.array([p[0], p[1], p[2], math.atan2(R[2, 1], R[2, 2]), pitch,
                     math.atan2(R[1, 0], R[0, 0])])


def object_state(system, q, qd):
    """Object pose and rates carried by arm 1's grasp: ``(xc, xcd, T, twist (6,))``.

    The pose is ``T_tool1 grasp_1^-1``; the twist is arm 1's tool twist moved to the object
    origin. Angles: ``phi`` (planar) and roll, yaw (spatial) in ``(-pi, pi]``.
    """
    d = _data(system)
    q, qd = _vec(q, system.n_joints, "q"), _vec(qd, system.n_joints, "qd")
    ch, sl = d.chains[0], d.q_slices[0]
    Tt = tool_pose(ch, q[sl])
    To = Tt @ np.linalg.inv(np.asarray(system.arms[0].grasp))
    Vt = tool_jacobian(ch, q[sl]) @ qd[sl]
    w = Vt[3:]
    V = np.concatenate([Vt[:3] - cross(w, Tt[:3, 3] - To[:3, 3]), w])
    xc = _coordinates(d, To[:3, :3], To[:3, 3])
    B = rate_map(system, xc)
    xcd = np.linalg.lstsq(B, V, rcond=None)[0] if d.task == "spatial" else V[d.rows]
    return xc, xcd, To, V


def closed_chain_forward_dynamics(system, q, qd, tau, theta=None):
    """Accelerations and grasp wrenches of the closed chain.

    Unknowns: ``qdd``, the object's acceleration ``a = [a_o; omega_dot]`` (world, origin of the
    object frame) and per arm the wrench ``W_i = [f_i; n_i]`` it applies to the object at its
    tool origin. Equations: ``D_i qdd_i + h_i = tau_i - J_i^T W_i`` (arm ``i``, gravity in
    ``h_i``); the object's Newton-Euler equations about its origin
    ``M_o a + b_o = sum_i G_i^T W_i + w_g``; and the grasps at acceleration level
    ``J_i qdd_i + Jdot_i qd_i = G_i a + [omega x (omega x r_i); 0]`` with
    ``G_i = [[1, -[r_i]x], [0, 1]]``.

    Returns
    -------
    qdd : (nm,) ndarray
    xcdd : (n_c,) ndarray
        Task-coordinate accelerations of the object.
    wrenches : (m, n_c) ndarray
        ``W_i`` (N, N m), world coordinates at each tool origin (planar: ``f_x, f_y, n_z``).
    """
    d = _data(system)
    q, qd = _vec(q, system.n_joints, "q"), _vec(qd, system.n_joints, "qd")
    tau = _vec(tau, system.n_joints, "tau")
    t = d.theta(theta)
    xc, xcd, To, V = object_state(system, q, qd)
    R, w = To[:3, :3], V[3:]
    m, hb = t[-10], t[-9:-6]
    P = t[-6:]
    Ib = np.array([[P[0], P[1], P[3]], [P[1], P[2], P[4]], [P[3], P[4], P[5]]])
    h, Iw = R @ hb, R @ Ib @ R.T  # first moment and inertia about the origin, world axes
    g = np.asarray(system.gravity, dtype=float)
    M = np.zeros((6, 6))
    M[:3, :3], M[:3, 3:], M[3:, :3], M[3:, 3:] = m * np.eye(3), -skew(h), skew(h), Iw
    bias = np.concatenate([cross(w, cross(w, h)), cross(w, Iw @ w)])
    wg = np.concatenate([m * g, cross(h, g)])
    rows, nc, nm, k = d.rows, d.n_c, system.n_joints, system.n_arms
    size = nm + nc + k * nc
    K, rhs = np.zeros((size, size)), np.zeros(size)
    ia, iw = slice(nm, nm + nc), nm + nc
    K[ia, ia] = M[np.ix_(rows, rows)]
    rhs[ia] = (wg - bias)[rows]
    for i, (ch, mount, sq, st) in enumerate(zip(d.chains, system.arms, d.q_slices, d.t_slices)):
        qi, qdi = q[sq], qd[sq]
        r = tool_pose(ch, qi)[:3, 3] - To[:3, 3]
        G = np.eye(6)
        G[:3, 3:] = -skew(r)
        Gs = G[np.ix_(rows, rows)]
        J = tool_jacobian(ch, qi)[rows]
        Jd = tool_jacobian_dot(ch, qi, qdi)[rows]
        W = slice(iw + i * nc, iw + (i + 1) * nc)
        K[sq, sq] = crba(ch, qi, t[st])
        K[sq, W] = J.T
        rhs[sq] = tau[sq] - rnea(ch, qi, qdi, np.zeros(ch.n), t[st])
        K[ia, W] = -Gs.T
        K[W, sq] = J
        K[W, ia] = -Gs
        rhs[W] = np.concatenate([cross(w, cross(w, r)), np.zeros(3)])[rows] - Jd @ qdi
    sol = np.linalg.solve(K, rhs)
    qdd, a, wrenches = sol[:nm], sol[ia], sol[iw:].reshape(k, nc)
    if d.task == "planar":
        xcdd = a
    else:
        B, Bd = rate_map(system, xc, xcd)
        xcdd = np.concatenate([a[:3], np.linalg.solve(B[3:, 3:], a[3:] - Bd[3:, 3:] @ xcd[3:])])
    return qdd, xcdd, wrenches


def internal_force(system, q, wrenches) -> float:
    """Squeezing force (N) in the grasp wrenches of :func:`closed_chain_forward_dynamics`.

    For each pair of arms ``i < j``, ``1/2 (f_i - f_j) . u_ij`` with ``u_ij`` the unit vector
    from tool ``i`` to tool ``j``: positive when the arms push towards each other (compression),
    negative when they pull the object apart; the mean over the pairs is returned.
    """
    d = _data(system)
    q = _vec(q, system.n_joints, "q")
    W = np.asarray(wrenches, dtype=float).reshape(system.n_arms, d.n_c)
    nf = 2 if d.task == "planar" else 3
    p = [tool_pose(ch, q[sl])[:nf, 3] for ch, sl in zip(d.chains, d.q_slices)]
    vals = []
    for i, j in combinations(range(system.n_arms), 2):
        u = (p[j] - p[i]) / np.linalg.norm(p[j] - p[i])
        vals.append(0.5 * (W[i, :nf] - W[j, :nf]) @ u)
    return float(np.mean(vals))
