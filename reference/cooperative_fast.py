"""Faster evaluation of two cooperative-system functions for closed-loop simulation.

:func:`reference.cooperative.task_regressor` builds ``Y_x`` column by column and
:func:`reference.cooperative.closed_chain_forward_dynamics` calls the clear but slow kinematics of
:mod:`reference.kinematics`; together they would cost minutes per simulated second.
:class:`FastSystem` evaluates the same two functions from :class:`reference.fast_chain.FastChain`
(one batched pass per arm) with the same equations and conventions, and is held to them at
machine precision by tests/reference/test_fast_chain.py.
"""

from __future__ import annotations

import numpy as np

from . import cooperative as _coop
from .chain import skew
from .fast_chain import FastChain, _cross

__all__ = ["FastSystem"]


class FastSystem:
    """Task regressor and closed-chain dynamics of one system (module docstring).

    Parameters
    ----------
    system : SystemDescription
    """

    def __init__(self, system):
        self.system = system
        d = _coop._data(system)
        self.d = d
        self.arms = [FastChain(ch) for ch in d.chains]
        self.obj = FastChain(d.object_chain)
        self.grasp_inv = np.linalg.inv(np.asarray(system.arms[0].grasp, dtype=float))

    def E_and_rate(self, xc, xcd, q):
        """``(E, Ė)``, each ``(nm, n_c)``, as :func:`reference.cooperative.E` and ``E_dot``."""
        s, d = self.system, self.d
        xc, xcd, q = (np.asarray(x, dtype=float) for x in (xc, xcd, q))
        To = _coop.object_pose(s, xc)
        B, Bd = _coop.rate_map(s, xc, xcd)
        w = (B @ xcd)[3:]
        E, Ed = np.zeros((s.n_joints, d.n_c)), np.zeros((s.n_joints, d.n_c))
        for fc, mount, sq in zip(self.arms, s.arms, d.q_slices):
            r = (To @ np.asarray(mount.grasp))[:3, 3] - To[:3, 3]
            G = np.eye(6)
            G[:3, 3:] = -skew(r)
            Gd = np.zeros((6, 6))
            Gd[:3, 3:] = -skew(_cross(w, r))
            A = (G @ B)[d.rows]
            Ad = (Gd @ B + G @ Bd)[d.rows]
            J = fc.jacobian_and_rate(q[sq], np.zeros(fc.n), np.zeros((fc.n, 1)))[0][d.rows]
            Ei = np.linalg.solve(J, A)
            _, JdE, _ = fc.jacobian_and_rate(q[sq], Ei @ xcd, Ei)
            E[sq], Ed[sq] = Ei, np.linalg.solve(J, Ad - JdE[d.rows])
        return E, Ed

    def task_regressor(self, xc, xcd, q, vx, vxd, E=None, E_dot=None) -> np.ndarray:
        """``(n_c, p)`` ``Y_x``, as :func:`reference.cooperative.task_regressor`.

        ``E`` and ``E_dot`` may be passed when the caller has them already.
        """
        s, d = self.system, self.d
        xc, xcd, q = (np.asarray(x, dtype=float) for x in (xc, xcd, q))
        vx, vxd = np.asarray(vx, dtype=float), np.asarray(vxd, dtype=float)
        if E is None or E_dot is None:
            E, Ed = self.E_and_rate(xc, xcd, q)
        else:
            Ed = E_dot
        Y = np.zeros((d.n_c, d.n_params))
        for fc, sq, st in zip(self.arms, d.q_slices, d.t_slices):
            Ei, Edi = E[sq], Ed[sq]
            Y[:, st] = Ei.T @ fc.regressor(q[sq], Ei @ xcd, Ei @ vx, Ei @ vxd + Edi @ vx)
        P = d.P
        Yo = self.obj.regressor(P @ xc, P @ xcd, P @ vx, P @ vxd)
        Y[:, d.n_params - 10:] = P.T @ Yo[:, -10:]
        return Y

    def closed_chain_forward_dynamics(self, q, qd, tau, theta=None):
        """``(qdd, xcdd, wrenches)`` as ``reference.cooperative.closed_chain_forward_dynamics``."""
        s, d = self.system, self.d
        q, qd, tau = (np.asarray(x, dtype=float) for x in (q, qd, tau))
        t = d.theta(theta)
        rows, nc, nm, k = d.rows, d.n_c, s.n_joints, s.n_arms
        arm = [fc.dynamics(q[sq], qd[sq], t[st])
               for fc, sq, st in zip(self.arms, d.q_slices, d.t_slices)]
        # object state through arm 1's grasp
        D1, h1, J1, Jd1, Tt = arm[0]
        To = Tt @ self.grasp_inv
        Vt = J1 @ qd[d.q_slices[0]]
        w = Vt[3:]
        V = np.concatenate([Vt[:3] - _cross(w, Tt[:3, 3] - To[:3, 3]), w])
        R = To[:3, :3]
        m, hb, P6 = t[-10], t[-9:-6], t[-6:]
        Ib = np.array([[P6[0], P6[1], P6[3]], [P6[1], P6[2], P6[4]], [P6[3], P6[4], P6[5]]])
        h, Iw = R @ hb, R @ Ib @ R.T
        g = np.asarray(s.gravity, dtype=float)
        M = np.zeros((6, 6))
        M[:3, :3], M[:3, 3:], M[3:, :3], M[3:, 3:] = m * np.eye(3), -skew(h), skew(h), Iw
        bias = np.concatenate([_cross(w, _cross(w, h)), _cross(w, Iw @ w)])
        wg = np.concatenate([m * g, _cross(h, g)])
        size = nm + nc + k * nc
        K, rhs = np.zeros((size, size)), np.zeros(size)
        ia, iw = slice(nm, nm + nc), nm + nc
        K[ia, ia] = M[np.ix_(rows, rows)]
        rhs[ia] = (wg - bias)[rows]
        for i, ((Di, hi, Ji, Jdi, Ti), sq) in enumerate(zip(arm, d.q_slices)):
            r = Ti[:3, 3] - To[:3, 3]
            G = np.eye(6)
            G[:3, 3:] = -skew(r)
            Gs = G[np.ix_(rows, rows)]
            J = Ji[rows]
            W = slice(iw + i * nc, iw + (i + 1) * nc)
            K[sq, sq] = Di
            K[sq, W] = J.T
            rhs[sq] = tau[sq] - hi
            K[ia, W] = -Gs.T
            K[W, sq] = J
            K[W, ia] = -Gs
            rhs[W] = np.concatenate([_cross(w, _cross(w, r)), np.zeros(3)])[rows] - Jdi[rows]
        sol = np.linalg.solve(K, rhs)
        qdd, a, wrenches = sol[:nm], sol[ia], sol[iw:].reshape(k, nc)
        if d.task == "planar":
            xcdd = a
        else:
            xc = _coop._coordinates(d, R, To[:3, 3])
            B = _coop.rate_map(s, xc)
            xcd = np.linalg.lstsq(B, V, rcond=None)[0]
            B, Bd = _coop.rate_map(s, xc, xcd)
            xcdd = np.concatenate([a[:3], np.linalg.solve(B[3:, 3:], a[3:] - Bd[3:, 3:] @ xcd[3:])])
        return qdd, xcdd, wrenches
