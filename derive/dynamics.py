"""Joint-space dynamics by a two-velocity recursive Newton-Euler formulation (sympy).

This recursion (with Echeandia and Wensing's body-level factorisation of the Coriolis
terms) computes, for the Christoffel ``C``::

    tau = D(q) vd + C(q, qd) v + g(q)        (+ joint extras: Ia vd + fv v + fc sign(qd) + off)

Forward, in link frames (``V`` from ``qd``, ``Vr`` from ``v``)::

    V_j  = X_j V_{j-1}  + S_j qd_j
    Vr_j = X_j Vr_{j-1} + S_j v_j
    Ar_j = X_j Ar_{j-1} + S_j vd_j + V_j x (S_j v_j),     Ar_0 = -gravity

Backward::

    f_j = I_j Ar_j + B_j Vr_j + X_{j+1}^T f_{j+1},   tau_j = S_j^T f_j
    B_j Vr = 1/2 (V x* (I Vr) + Vr x* (I V) - I (V x Vr))

Everything is linear in the link inertias ``I_j``, so the regressor columns come out of the same
recursion without differentiating anything with respect to the parameters: link ``j``'s own
force is a 6x10 block ``K_j theta_j``, and row ``i <= j`` of its columns is ``S_i^(j) . K_j``
with ``S_i^(j)`` joint ``i``'s axis carried forward into frame ``j`` (one motion transform per
pair, instead of carrying ten force columns back). ``C`` is obtained column by column from
the same recursion with unit ``v`` and ``D`` by the composite-rigid-body algorithm; unused work
is pruned from the program.
"""

from __future__ import annotations

import sympy as sp

from .kinematics import Chain
from .program import ProgramBuilder
from .spatial import (add, force_cross, inertia_regressor, inertia_times, motion_cross,
                      scale)
from .symbols import RobotSymbols

__all__ = ["Recursion", "joint_extras", "ldlt_solve"]


def _vec_equal(a, b) -> bool:
    return all(x == y for x, y in zip(a, b))


class Recursion:
    """Forward and backward passes of the two-velocity RNE on one chain.

    Parameters
    ----------
    chain : Chain
        Kinematics (and builder) of the robot.
    """

    def __init__(self, chain: Chain):
        self.chain = chain
        self.b: ProgramBuilder = chain.b
        self.n = len(chain.X)

    def _bind(self, vec):
        return [self.b.bind(x) for x in vec]

    def forward(self, qd, v, vd, gravity: bool):
        """Link velocities and reference accelerations: lists ``V, Vr, Ar`` of 6-vectors."""
        z6 = [sp.Integer(0)] * 6
        V_prev, Vr_prev = z6, z6
        if gravity:
            g0 = self.chain.gravity_in_frame0()
            A_prev = [sp.Integer(0)] * 3 + [-x for x in g0]
        else:
            A_prev = z6
        Vs, Vrs, Ars = [], [], []
        for j in range(self.n):
            X, S = self.chain.X[j], self.chain.S[j]
            V = self._bind(add(X.apply(V_prev), scale(qd[j], S)))
            if _vec_equal(qd, v):
                Vr = V
            else:
                Vr = self._bind(add(X.apply(Vr_prev), scale(v[j], S)))
            Ar = self._bind(add(X.apply(A_prev), scale(vd[j], S),
                                motion_cross(V, scale(v[j], S))))
            Vs.append(V)
            Vrs.append(Vr)
            Ars.append(Ar)
            V_prev, Vr_prev, A_prev = V, Vr, Ar
        return Vs, Vrs, Ars

    def torques(self, theta_blocks, qd, qdd, gravity=True):
        """``D qdd + C qd + g`` (no extras) with symbolic link parameters, list of n expressions.

        The one-velocity recursion (``v = qd``): the link forces reduce to
        ``I A + V x* (I V)``. ``C`` with a second velocity is :meth:`coriolis_columns`.
        """
        Vs, _, Ars = self.forward(qd, qd, qdd, gravity)
        tau = [sp.Integer(0)] * self.n
        f_next = None
        for j in reversed(range(self.n)):
            th, V, Ar = theta_blocks[j], Vs[j], Ars[j]
            f = add(inertia_times(th, Ar), force_cross(V, self._bind(inertia_times(th, V))))
            if f_next is not None:
                f = add(f, self.chain.X[j + 1].apply_transpose(f_next))
            f = self._bind(f)
            S = self.chain.S[j]
            tau[j] = self.b.bind(sp.Add(*[s * x for s, x in zip(S, f)]))
            f_next = f
        return tau

    def _inertia_to_parent(self, X, th):
        """Link inertia parameters ``th`` (10, child frame) expressed in the parent frame."""
        m, hx, hy, hz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz = th
        E = X.E  # parent -> child; R = E^T maps child coordinates to parent ones
        h = [hx, hy, hz]
        I = [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]
        p = X.r
        if X.in_child:  # shift in child coordinates (p constant there), then rotate
            pg = sum(a * b for a, b in zip(p, h))
            pp = sum(a * a for a in p)
            S = [[self.b.bind(I[i][j] + m * ((pp if i == j else 0) - p[i] * p[j])
                              + (2 * pg if i == j else 0) - p[i] * h[j] - h[i] * p[j])
                  for j in range(3)] for i in range(3)]
            hc = [self.b.bind(h[i] + m * p[i]) for i in range(3)]
            hp = [self.b.bind(sum(E[k][i] * hc[k] for k in range(3))) for i in range(3)]
            Ip = self._rotate_sym(E, S)
        else:  # rotate, then shift in parent coordinates (p constant there)
            g = [self.b.bind(sum(E[k][i] * h[k] for k in range(3))) for i in range(3)]
            R = self._rotate_sym(E, I)
            pg = sum(a * b for a, b in zip(p, g))
            pp = sum(a * a for a in p)
            Ip = [[self.b.bind(R[i][j] + m * ((pp if i == j else 0) - p[i] * p[j])
                               + (2 * pg if i == j else 0) - p[i] * g[j] - g[i] * p[j])
                   for j in range(3)] for i in range(3)]
            hp = [self.b.bind(g[i] + m * p[i]) for i in range(3)]
        return [m, *hp, Ip[0][0], Ip[0][1], Ip[1][1], Ip[0][2], Ip[1][2], Ip[2][2]]

    def _rotate_sym(self, E, S):
        """``E^T S E`` for symmetric 3x3 ``S`` (bound), as a nested list."""
        T = [[self.b.bind(sum(S[i][k] * E[k][j] for k in range(3))) for j in range(3)]
             for i in range(3)]  # S E
        out = [[None] * 3 for _ in range(3)]
        for i in range(3):
            for j in range(i, 3):
                out[i][j] = out[j][i] = self.b.bind(sum(E[k][i] * T[k][j] for k in range(3)))
        return out

    def inertia_matrix(self, theta_blocks):
        """``D(q)`` (nested list n x n, no rotor inertia) by the composite-rigid-body algorithm.

        Composite inertias are carried towards the base as 10-parameter sets (each transform is
        a rotation ``E^T S E`` plus a parallel-axis shift by the constant joint offset); then
        ``D_kk = S_k . Ic_k S_k`` and the force ``Ic_k S_k`` is carried down to fill column
        ``k`` above the diagonal.
        """
        n = self.n
        comp = [None] * n
        comp[n - 1] = list(theta_blocks[n - 1])
        for j in reversed(range(n - 1)):
            moved = self._inertia_to_parent(self.chain.X[j + 1], comp[j + 1])
            comp[j] = [self.b.bind(a + b) for a, b in zip(theta_blocks[j], moved)]
        D = [[None] * n for _ in range(n)]
        for k in range(n):
            S = self.chain.S[k]
            F = self._bind(inertia_times(comp[k], S))
            D[k][k] = self.b.bind(sp.Add(*[a * b for a, b in zip(S, F)]))
            for j in reversed(range(k)):
                F = self._bind(self.chain.X[j + 1].apply_transpose(F))
                D[j][k] = D[k][j] = self.b.bind(
                    sp.Add(*[a * b for a, b in zip(self.chain.S[j], F)]))
        return D

    def carried_axes(self) -> list:
        """``axes[j][i]`` = joint ``i``'s axis expressed in frame ``j`` (``i <= j``), bound."""
        if getattr(self, "_axes", None) is None:
            axes, cur = [], []
            for j in range(self.n):
                cur = [self._bind(self.chain.X[j].apply(a)) for a in cur] + [self.chain.S[j]]
                axes.append(cur)
            self._axes = axes
        return self._axes

    def coriolis_columns(self, theta_blocks, qd):
        """Christoffel ``C(q, qd)`` as a nested list ``n x n``.

        Column ``k`` is the recursion with ``v = e_k``, ``vd = 0`` and no gravity; instead of
        carrying each link's force back to the base, row ``l`` is summed as
        ``sum_{j >= max(l, k)} S_l^(j) . f_j^(k)`` with the carried axes.
        """
        n = self.n
        zero = [sp.Integer(0)] * n
        Vs, _, _ = self.forward(qd, qd, zero, False)
        axes = self.carried_axes()
        IV = [self._bind(inertia_times(theta_blocks[j], Vs[j])) for j in range(n)]
        # twice the link forces, 2 f = I (2 psi - V x s) + V x* I s + s x* I V, halved at the end
        C = [[sp.Integer(0)] * n for _ in range(n)]
        for k in range(n):
            psi2 = None
            for j in range(k, n):
                th, V, s = theta_blocks[j], Vs[j], axes[j][k]
                u = self._bind(motion_cross(V, s))
                if j == k:  # psi = V_k x S_k = u
                    a = u
                    psi2 = self._bind([2 * x for x in u]) if k < n - 1 else None
                else:
                    psi2 = self._bind(self.chain.X[j].apply(psi2))
                    a = self._bind([x - y for x, y in zip(psi2, u)])
                Is = self._bind(inertia_times(th, s))
                f2 = self._bind(add(inertia_times(th, a), force_cross(V, Is),
                                    force_cross(s, IV[j])))
                for l in range(j + 1):
                    C[l][k] = C[l][k] + sp.Add(*[x * y for x, y in zip(axes[j][l], f2)])
        half = sp.Rational(1, 2)
        C = [[half * self.b.bind(e) for e in row] for row in C]
        return [[self.b.bind(e) for e in row] for row in C]

    def regressor(self, qd, v, vd, gravity=True):
        """Regressor of the link parameters: nested list ``n x 10n``, columns per link block."""
        Vs, Vrs, Ars = self.forward(qd, v, vd, gravity)
        n = self.n
        Y = [[sp.Integer(0)] * (10 * n) for _ in range(n)]
        axes = self.carried_axes()
        for j in range(n):
            V, Vr, Ar = Vs[j], Vrs[j], Ars[j]
            if Vr is V:
                Phi_A, Phi_V = inertia_regressor(Ar), inertia_regressor(V)
                cols = [add([Phi_A[r][c] for r in range(6)],
                            force_cross(V, [Phi_V[r][c] for r in range(6)]))
                        for c in range(10)]
            else:
                half = sp.Rational(1, 2)
                a = [x - half * y for x, y in zip(Ar, motion_cross(V, Vr))]
                Phi_a, Phi_V, Phi_Vr = inertia_regressor(a), inertia_regressor(V), \
                    inertia_regressor(Vr)
                cols = []
                for c in range(10):
                    cv = [Phi_V[r][c] for r in range(6)]
                    cvr = [Phi_Vr[r][c] for r in range(6)]
                    cols.append(add([Phi_a[r][c] for r in range(6)],
                                    scale(half, add(force_cross(V, cvr), force_cross(Vr, cv)))))
            cols = [self._bind(col) for col in cols]
            # joint axes i <= j expressed in frame j (columns of link j's body Jacobian)
            for i, a in enumerate(axes[j]):
                for c in range(10):
                    Y[i][10 * j + c] = self.b.bind(sp.Add(*[s * x for s, x in zip(a, cols[c])]))
        return Y


def joint_extras(sym: RobotSymbols, qd, v, vd):
    """Per-joint extra terms: ``(torque contributions (n), regressor columns)``.

    Returns
    -------
    tau : list of sympy.Expr, length n
        ``Ia_i vd_i + fv_i v_i + fc_i sign(qd_i) + off_i`` for the extras present.
    columns : list of (row, expr)
        One entry per extra parameter in model order: the row it acts on and its regressor
        entry (``vd_i``, ``v_i``, ``sign(qd_i)``, ``1``).
    """
    n = len(sym.q)
    tau = [sp.Integer(0)] * n
    cols = []
    for i, ex in enumerate(sym.extras):
        for kind, s in ex.items():
            entry = {"Ia": vd[i], "fv": v[i], "fc": sp.sign(qd[i]), "off": sp.Integer(1)}[kind]
            cols.append((i, sp.sympify(entry)))
            tau[i] = tau[i] + s * entry
    return tau, cols


def ldlt_solve(builder: ProgramBuilder, D, b):
    """Solve ``D x = b`` for symmetric positive definite ``D`` by an unrolled LDL^T.

    Parameters
    ----------
    D : sympy.Matrix (n, n) or nested list
        Symmetric, only the lower triangle is read.
    b : list of n expressions

    Returns
    -------
    list of n bound expressions
    """
    n = len(b)
    L = [[None] * n for _ in range(n)]
    dinv = [None] * n
    d = [None] * n
    for j in range(n):
        dj = D[j][j] - sp.Add(*[L[j][k] ** 2 * d[k] for k in range(j)])
        d[j] = builder.bind(dj)
        dinv[j] = builder.bind(1 / d[j])
        for i in range(j + 1, n):
            lij = (D[i][j] - sp.Add(*[L[i][k] * L[j][k] * d[k] for k in range(j)])) * dinv[j]
            L[i][j] = builder.bind(lij)
    y = [None] * n
    for i in range(n):
        y[i] = builder.bind(b[i] - sp.Add(*[L[i][k] * y[k] for k in range(i)]))
    x = [None] * n
    for i in reversed(range(n)):
        x[i] = builder.bind(y[i] * dinv[i] - sp.Add(*[L[k][i] * x[k] for k in range(i + 1, n)]))
    return x
