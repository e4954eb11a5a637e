"""Batched recursions of one serial chain for closed-loop simulation (numpy only).

The functions of :mod:`reference.spatial` and :mod:`reference.cooperative` are written for
clarity and cost milliseconds per call (a regressor column by column, ``np.cross`` on 3-vectors);
a 20 s closed-loop run calls them some 10⁵ times. :class:`FastChain` computes the same
quantities from one forward pass over the links, in the same link-frame spatial-vector
conventions (``[ω; v]``, :func:`reference.chain.spatial_inertia`), and is checked against them to
machine precision (tests/reference/test_fast_chain.py):

- :meth:`FastChain.regressor`: the Slotine–Li regressor ``Y(q, q̇, v, v̇)`` with the exact
  Christoffel ``C``, from ``D v̇ + g`` (one pass with ``v̇`` and gravity) and
  ``C(q, q̇) v = ½ (c(q̇ + v) - c(q̇) - c(v))``, ``c(w) = C(q, w) w`` (three passes, no gravity);
  every link force is linear in the link's 10 parameters, so each pass gives a ``6 × 10`` block
  per link and one backward pass carries all columns. Rotor-inertia columns are ``v̇_i``.
- :meth:`FastChain.dynamics`: ``D(q)`` (composite rigid bodies), the bias ``h = C q̇ + g``,
  the tool Jacobian ``J`` (world ``[v; ω]`` of the tool origin) and ``J̇ q̇``.
"""

from __future__ import annotations

import numpy as np

from .chain import as_chain, spatial_inertia

__all__ = ["FastChain"]

_UNIT = np.array([spatial_inertia(e) for e in np.eye(10)])      # (10, 6, 6)


def _skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def _xb(a, b):
    """Cross products along axis 0 of broadcastable ``(3, ...)`` arrays (no ``np.cross``)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def _crm_batch(v, m):
    """``v × m`` for motion vectors ``v (6, B)`` and ``m (6, B)`` (column-wise)."""
    w, u = v[:3], v[3:]
    mw, mu = m[:3], m[3:]
    return np.concatenate([_xb(w, mw), _xb(w, mu) + _xb(u, mw)])


def _crf_batch(v, f):
    """``v ×* f`` for ``v (6, B)`` and forces ``f (6, B, ...)`` broadcast over trailing axes."""
    w, u = v[:3], v[3:]
    n, fl = f[:3], f[3:]
    if f.ndim == 3:
        w, u = w[:, :, None], u[:, :, None]
    return np.concatenate([_xb(w, n) + _xb(u, fl), _xb(w, fl)])


class FastChain:
    """One chain's recursions (module docstring).

    Parameters
    ----------
    desc : RobotDescription or NumericChain
        Base pose and gravity as the chain carries them (world frame).
    """

    def __init__(self, desc):
        ch = as_chain(desc)
        self.ch = ch
        self.n = ch.n
        self.S = ch.motion_subspace                                   # (n, 6)
        self.n_params = ch.n_params
        self.rotor = [i for i, kinds in enumerate(ch.extras) if "Ia" in kinds]
        other = [k for kinds in ch.extras for k in kinds if k != "Ia"]
        if other:
            raise ValueError(f"FastChain handles rotor inertia only, not {sorted(set(other))}")
        self.g0 = ch.base[:3, :3].T @ np.asarray(ch.gravity, dtype=float)

    # -- kinematics ---------------------------------------------------------------------------
    def _transforms(self, q):
        """Plücker transforms parent -> link ``(n, 6, 6)`` and world poses of the links."""
        ch = self.ch
        Xs, poses = np.zeros((self.n, 6, 6)), []
        T = ch.base
        for i in range(self.n):
            Ti = ch.joint_transform(i, q[i])
            R, p = Ti[:3, :3], Ti[:3, 3]
            Rt = R.T
            Xs[i, :3, :3] = Rt
            Xs[i, 3:, 3:] = Rt
            Xs[i, 3:, :3] = -Rt @ _skew(p)
            T = T @ Ti
            poses.append(T)
        return Xs, poses

    def _forward(self, Xs, w, acc, grav):
        """Link velocities and accelerations ``(n, 6, B)`` for joint rates ``w, acc (n, B)``."""
        B = w.shape[1]
        v = np.zeros((6, B))
        a = np.zeros((6, B))
        a[3:] = -np.outer(self.g0, grav)
        V, A = np.zeros((self.n, 6, B)), np.zeros((self.n, 6, B))
        for i in range(self.n):
            s = self.S[i][:, None]
            vj = s * w[i]
            v = Xs[i] @ v + vj
            a = Xs[i] @ a + s * acc[i] + _crm_batch(v, vj)
            V[i], A[i] = v, a
        return V, A

    # -- regressor -----------------------------------------------------------------------------
    def regressor(self, q, qd, v, vd) -> np.ndarray:
        """``(n, p)`` Slotine–Li regressor with the Christoffel ``C`` (module docstring)."""
        q, qd, v, vd = (np.asarray(x, dtype=float) for x in (q, qd, v, vd))
        Xs, _ = self._transforms(q)
        z = np.zeros(self.n)
        w = np.stack([z, qd + v, qd, v], axis=1)                     # (n, 4)
        acc = np.stack([vd, z, z, z], axis=1)
        grav = np.array([1.0, 0.0, 0.0, 0.0])
        coef = np.array([1.0, 0.5, -0.5, -0.5])
        V, A = self._forward(Xs, w, acc, grav)
        n = self.n
        F = np.zeros((n, 6, 10 * n))                                # accumulated link forces
        for i in range(n):
            IA = np.einsum("kab,bs->aks", _UNIT, A[i])               # (6, 10, 4)
            IV = np.einsum("kab,bs->aks", _UNIT, V[i])
            f = IA + _crf_batch(V[i], np.swapaxes(IV, 1, 2)).swapaxes(1, 2)
            F[i, :, 10 * i:10 * i + 10] = f @ coef
        Y = np.zeros((n, self.n_params))
        for i in range(n - 1, -1, -1):
            Y[i, :10 * n] = self.S[i] @ F[i]
            if i > 0:
                F[i - 1] += Xs[i].T @ F[i]
        for k, j in enumerate(self.rotor):
            Y[j, 10 * n + k] = vd[j]
        return Y

    # -- tool Jacobian and its rate -----------------------------------------------------------
    def jacobian_and_rate(self, q, qd, W):
        """``(J, J̇(q, q̇) W, T_tool)`` for a ``(n, B)`` matrix ``W`` of joint-rate columns.

        With ``V_i`` the link velocities of ``q̇``, the forward recursion
        ``a_i = X_i a_{i-1} + V_i × (S_i w_i)`` gives ``a_n = J̇_b w + V_n × (J_b w)`` in
        last-link coordinates (``J_b`` the body Jacobian); the tool point and world axes follow
        by ``d/dt R = R [ω_b]×``.
        """
        ch = self.ch
        q, qd, W = (np.asarray(x, dtype=float) for x in (q, qd, W))
        Xs, poses = self._transforms(q)
        n, B = self.n, W.shape[1]
        v = np.zeros(6)
        a = np.zeros((6, B))
        for i in range(n):
            v = Xs[i] @ v + self.S[i] * qd[i]
            a = Xs[i] @ a + _crm_batch(v[:, None], self.S[i][:, None] * W[i])
        Jb = np.zeros((6, n))
        X = np.eye(6)
        for i in range(n - 1, -1, -1):
            Jb[:, i] = X @ self.S[i]
            X = X @ Xs[i]
        JbW = Jb @ W
        Jdb = a - _crm_batch(v[:, None], JbW)                       # J̇_b W
        Rn = poses[-1][:3, :3]
        pt = ch.tool[:3, 3]
        P = _skew(pt)
        wb = v[:3][:, None]
        J = np.zeros((6, n))
        J[3:] = Rn @ Jb[:3]
        J[:3] = Rn @ (Jb[3:] - P @ Jb[:3])
        lin = JbW[3:] - P @ JbW[:3]
        Jd = np.zeros((6, B))
        Jd[3:] = Rn @ (_xb(wb, JbW[:3]) + Jdb[:3])
        Jd[:3] = Rn @ (_xb(wb, lin) + Jdb[3:] - P @ Jdb[:3])
        return J, Jd, poses[-1] @ ch.tool

    # -- dynamics and tool kinematics ------------------------------------------------------------
    def _inertias(self, links) -> np.ndarray:
        """Link spatial inertias ``(n, 6, 6)`` of the parameters ``links`` (the last set's are
        kept: a simulation calls with the same true parameters throughout)."""
        key = np.asarray(links, dtype=float).tobytes()
        if getattr(self, "_inertia_key", None) != key:
            self._inertia_key = key
            self._inertia = np.array([spatial_inertia(p) for p in links])
        return self._inertia.copy()

    def dynamics(self, q, qd, theta):
        """``(D, h, J, Jdot_qd, T_tool)`` at ``(q, q̇)``.

        Returns
        -------
        D : (n, n) ndarray
            Inertia matrix (rotor inertias on the diagonal).
        h : (n,) ndarray
            ``C(q, q̇) q̇ + g(q)``.
        J : (6, n) ndarray
            World ``[v; ω]`` Jacobian of the tool-frame origin.
        Jdot_qd : (6,) ndarray
            ``J̇ q̇`` (world, classical acceleration of the tool origin at ``q̈ = 0``).
        T_tool : (4, 4) ndarray
            World pose of the tool frame.
        """
        ch = self.ch
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        links, ex = ch.split_theta(theta)
        Xs, poses = self._transforms(q)
        # pass 0 with gravity (bias forces), pass 1 without (tool acceleration at qdd = 0)
        V, A = self._forward(Xs, np.stack([qd, qd], axis=1), np.zeros((self.n, 2)),
                             np.array([1.0, 0.0]))
        Is = self._inertias(links)
        n = self.n
        IV = np.einsum("iab,ib->ia", Is, V[:, :, 0])
        f = np.einsum("iab,ib->ia", Is, A[:, :, 0]) + _crf_batch(V[:, :, 0].T, IV.T).T
        h = np.zeros(n)
        Ic = Is.copy()
        for i in range(n - 1, -1, -1):
            h[i] = self.S[i] @ f[i]
            if i > 0:
                f[i - 1] += Xs[i].T @ f[i]
                Ic[i - 1] += Xs[i].T @ Ic[i] @ Xs[i]
        D = np.zeros((n, n))
        for i in range(n):
            Fv = Ic[i] @ self.S[i]
            D[i, i] = self.S[i] @ Fv
            for j in range(i - 1, -1, -1):
                Fv = Xs[j + 1].T @ Fv
                D[i, j] = D[j, i] = self.S[j] @ Fv
        D += np.diag(ex["Ia"])
        # tool: body-frame Jacobian of the last link, then the tool point in world axes
        Jb = np.zeros((6, n))
        X = np.eye(6)
        for i in range(n - 1, -1, -1):
            Jb[:, i] = X @ self.S[i]
            X = X @ Xs[i]
        Rn = poses[-1][:3, :3]
        pt = ch.tool[:3, 3]
        w_b, u_b = V[-1, :3, 1], V[-1, 3:, 1]
        wd_b, ud_b = A[-1, :3, 1], A[-1, 3:, 1]
        J = np.zeros((6, n))
        J[3:] = Rn @ Jb[:3]
        J[:3] = Rn @ (Jb[3:] - _skew(pt) @ Jb[:3])
        acc_o = ud_b + _cross(w_b, u_b)
        acc_p = acc_o + _cross(wd_b, pt) + _cross(w_b, _cross(w_b, pt))
        return D, h, J, np.concatenate([Rn @ acc_p, Rn @ wd_b]), poses[-1] @ ch.tool
