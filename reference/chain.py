"""Numeric view of a robot description and the spatial-vector algebra (numpy only).

This module is the only place where the test reference reads a
:class:`derive.description.RobotDescription`. It turns the description into plain numpy arrays
(:class:`NumericChain`) once, so the numeric algorithms never touch sympy, and it provides the
6D (Plücker) algebra those algorithms use.

Spatial-vector conventions (Featherstone)
-----------------------------------------
- Motion vectors (twists, spatial accelerations) are ``[omega; v]`` (rad/s; m/s), ``v`` the
  velocity of the body point that coincides with the origin of the frame of expression.
- Force vectors (wrenches) are ``[n; f]`` (N m about the frame origin; N).
- ``motion_transform(T)`` with ``T`` the pose of frame B in frame A gives the (6, 6) matrix
  ``X`` mapping A coordinates of a motion vector to B coordinates. Forces go the other way with
  ``X^T`` (B coordinates to A coordinates).
- The spatial inertia of a link, in its own frame, from the 10 standard parameters
  ``[m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`` (``h = m c``, ``I`` about the
  link-frame origin) is ``[[I, [h]x], [[h]x^T, m 1]]``. It is linear in the parameters, so any
  vector (physically consistent or not) is accepted.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "NumericChain",
    "as_chain",
    "skew",
    "motion_transform",
    "crm",
    "crf",
    "spatial_inertia",
    "joint_motion",
    "EXTRA_KINDS",
]

#: Per-joint extra parameters, in parameter-vector order (mirrors the description contract).
EXTRA_KINDS = ("Ia", "fv", "fc", "off")


@dataclass(frozen=True)
class NumericChain:
    """Plain numpy data of a serial chain, read once from a description.

    Attributes
    ----------
    n : int
        Number of moving joints.
    pre, post : (n, 4, 4) ndarray
        Constant transforms around each joint motion (m for translations).
    axis : (n, 3) ndarray
        Unit joint axes, in the frame reached after ``pre``.
    revolute : (n,) ndarray of bool
        ``True`` for revolute joints (``q`` in rad), ``False`` for prismatic (``q`` in m).
    base : (4, 4) ndarray
        Pose of frame 0 in the world.
    tool : (4, 4) ndarray
        Pose of the tool frame in the last link frame.
    gravity : (3,) ndarray
        Gravitational acceleration in the world frame (m/s^2).
    extras : tuple of tuple of str
        Per joint, the extra parameter kinds present, in :data:`EXTRA_KINDS` order.
    theta0 : (p,) ndarray
        Nominal parameter vector of the description (model order).
    """

    n: int
    pre: np.ndarray
    axis: np.ndarray
    post: np.ndarray
    revolute: np.ndarray
    base: np.ndarray
    tool: np.ndarray
    gravity: np.ndarray
    extras: tuple
    theta0: np.ndarray

    @property
    def n_params(self) -> int:
        """Length of the parameter vector: ``10 n`` plus the number of joint extras."""
        return 10 * self.n + sum(len(e) for e in self.extras)

    @property
    def motion_subspace(self) -> np.ndarray:
        """(n, 6) joint motion subspaces ``S_i`` expressed in link frame ``i``.

        The joint moves the frame ``pre_i M(q_i)`` with twist ``[axis; 0]`` (revolute) or
        ``[0; axis]`` (prismatic) in its own coordinates; the link frame sits ``post_i`` further
        on, so ``S_i = X(post_i) [axis; 0 or 0; axis]``, constant in ``q``.
        """
        S = np.zeros((self.n, 6))
        for i in range(self.n):
            s = np.zeros(6)
            if self.revolute[i]:
                s[:3] = self.axis[i]
            else:
                s[3:] = self.axis[i]
            S[i] = motion_transform(self.post[i]) @ s
        return S

    def split_theta(self, theta=None):
        """Per-link parameter blocks and per-joint extras of a parameter vector.

        Parameters
        ----------
        theta : (p,) array_like, optional
            Parameter vector in model order; default the nominal :attr:`theta0`.

        Returns
        -------
        links : (n, 10) ndarray
            Standard inertial parameters of each link.
        extras : dict of str -> (n,) ndarray
            For each kind in :data:`EXTRA_KINDS`, the per-joint values (0 where absent).
        """
        t = self.theta0 if theta is None else np.asarray(theta, dtype=float).reshape(-1)
        if t.shape[0] != self.n_params:
            raise ValueError(f"theta has length {t.shape[0]}, the model needs {self.n_params} "
                             f"(10 per link plus {self.n_params - 10 * self.n} joint extras)")
        links = t[:10 * self.n].reshape(self.n, 10)
        extras = {k: np.zeros(self.n) for k in EXTRA_KINDS}
        pos = 10 * self.n
        for i, kinds in enumerate(self.extras):
            for k in kinds:
                extras[k][i] = t[pos]
                pos += 1
        return links, extras

    def joint_transform(self, i: int, qi: float) -> np.ndarray:
        """(4, 4) pose of link frame ``i`` in its parent frame: ``pre_i M(axis_i, q_i) post_i``."""
        return self.pre[i] @ joint_motion(self.axis[i], qi, self.revolute[i]) @ self.post[i]


def as_chain(desc) -> NumericChain:
    """The :class:`NumericChain` of a description (returned unchanged if it already is one).

    Parameters
    ----------
    desc : RobotDescription or NumericChain

    Returns
    -------
    NumericChain
    """
    if isinstance(desc, NumericChain):
        return desc
    d = desc.numeric()
    trs = desc.transforms_numeric()
    n = len(trs)
    pre = np.array([t[0] for t in trs], dtype=float).reshape(n, 4, 4)
    axis = np.array([t[1] for t in trs], dtype=float).reshape(n, 3)
    post = np.array([t[2] for t in trs], dtype=float).reshape(n, 4, 4)
    norms = np.linalg.norm(axis, axis=1)
    if np.any(np.abs(norms - 1.0) > 1e-9):
        raise ValueError(f"joint axes must be unit vectors, norms are {norms}")
    revolute = np.array([j.type == "revolute" for j in d.joints], dtype=bool)
    for j in d.joints:
        if j.type not in ("revolute", "prismatic"):
            raise ValueError(f"joint '{j.name}' has unsupported type '{j.type}'")
    extras = tuple(tuple(k for k in EXTRA_KINDS if k in j.extras) for j in d.joints)
    return NumericChain(
        n=n, pre=pre, axis=axis, post=post, revolute=revolute,
        base=np.array(d.base, dtype=float), tool=np.array(d.tool, dtype=float),
        gravity=np.asarray(d.gravity, dtype=float).reshape(3), extras=extras,
        theta0=np.asarray(desc.standard_params(), dtype=float))


def skew(w) -> np.ndarray:
    """(3, 3) cross-product matrix: ``skew(w) @ x == np.cross(w, x)``."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def joint_motion(axis, qi: float, revolute: bool) -> np.ndarray:
    """(4, 4) joint motion ``M``: rotation by ``qi`` (rad) about, or translation by ``qi`` (m)
    along, the unit vector ``axis``."""
    M = np.eye(4)
    k = np.asarray(axis, dtype=float)
    if revolute:
        K = skew(k)
        M[:3, :3] = np.eye(3) + np.sin(qi) * K + (1.0 - np.cos(qi)) * (K @ K)
    else:
        M[:3, 3] = k * qi
    return M


def motion_transform(T) -> np.ndarray:
    """(6, 6) Plücker transform of motion vectors from frame A to frame B.

    Parameters
    ----------
    T : (4, 4) array_like
        Pose of frame B in frame A (rotation ``R``, origin ``p`` in A coordinates, m).

    Returns
    -------
    (6, 6) ndarray
        ``[[R^T, 0], [-R^T [p]x, R^T]]``.
    """
    R = T[:3, :3]
    Rt = R.T
    X = np.zeros((6, 6))
    X[:3, :3] = Rt
    X[3:, 3:] = Rt
    X[3:, :3] = -Rt @ skew(T[:3, 3])
    return X


def crm(v) -> np.ndarray:
    """(6, 6) motion cross product ``v x``: ``crm(v) @ m`` is the derivative of motion ``m``
    carried along with twist ``v``."""
    out = np.zeros((6, 6))
    W = skew(v[:3])
    out[:3, :3] = W
    out[3:, 3:] = W
    out[3:, :3] = skew(v[3:])
    return out


def crf(v) -> np.ndarray:
    """(6, 6) force cross product ``v x*`` = ``-crm(v)^T``."""
    return -crm(v).T


def spatial_inertia(p) -> np.ndarray:
    """(6, 6) spatial inertia in the link frame from the 10 standard parameters ``p``.

    Parameters
    ----------
    p : (10,) array_like
        ``[m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`` (kg, kg m, kg m^2),
        inertia about the link-frame origin.

    Returns
    -------
    (6, 6) ndarray
        ``[[I, [h]x], [[h]x^T, m 1]]`` acting on ``[omega; v]``.
    """
    m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz = (float(x) for x in p)
    H = skew((hx, hy, hz))
    out = np.zeros((6, 6))
    out[:3, :3] = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]
    out[:3, 3:] = H
    out[3:, :3] = H.T
    out[3:, 3:] = m * np.eye(3)
    return out
