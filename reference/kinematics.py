"""World-frame kinematics of a serial chain (numpy only): link poses, tool pose, the geometric
tool Jacobian and its time derivative.

Built from joint axes and points expressed in the world frame, without 6D spatial algebra, so
these functions also serve as an independent check of the recursions in
:mod:`reference.spatial` (which re-exports them). Every function accepts a
``RobotDescription`` or a :class:`~reference.chain.NumericChain`.
"""

from __future__ import annotations

import numpy as np

from .chain import as_chain

__all__ = ["link_transforms", "tool_pose", "tool_jacobian", "tool_jacobian_dot", "world_geometry",
           "point_jacobian", "as_vector", "cross"]


def cross(a, b) -> np.ndarray:
    """Cross product of two 3-vectors (``np.cross`` without its axis handling, ~10x faster)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def as_vector(x, n: int, name: str) -> np.ndarray:
    """``x`` as a float ``(n,)`` array; ``ValueError`` (naming ``name``) if its length is wrong."""
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.shape[0] != n:
        raise ValueError(f"{name} has length {a.shape[0]}, the robot has {n} joints")
    return a


def world_geometry(ch, q):
    """Link poses and joint axes/points in the world.

    Parameters
    ----------
    ch : NumericChain
    q : (n,) ndarray
        Joint positions (rad or m).

    Returns
    -------
    poses : list of (4, 4) ndarray
        World pose of each link frame.
    z : (n, 3) ndarray
        World direction of each joint axis.
    o : (n, 3) ndarray
        A world point on each joint axis (origin of the frame after ``pre``), m.
    """
    T = ch.base.copy()
    poses, z, o = [], np.zeros((ch.n, 3)), np.zeros((ch.n, 3))
    for i in range(ch.n):
        Tj = T @ ch.pre[i]
        z[i] = Tj[:3, :3] @ ch.axis[i]
        o[i] = Tj[:3, 3]
        T = T @ ch.joint_transform(i, q[i])
        poses.append(T)
    return poses, z, o


def link_transforms(desc, q) -> list:
    """World poses of the link frames.

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q : (n,) array_like
        Joint positions (rad or m).

    Returns
    -------
    list of n (4, 4) ndarray
        ``base @ T_01(q_1) @ ... @ T_{i-1,i}(q_i)`` for each link ``i``.
    """
    ch = as_chain(desc)
    return world_geometry(ch, as_vector(q, ch.n, "q"))[0]


def tool_pose(desc, q) -> np.ndarray:
    """(4, 4) world pose of the tool frame (last link pose times ``tool``)."""
    ch = as_chain(desc)
    poses = link_transforms(ch, q)
    last = poses[-1] if poses else ch.base
    return last @ ch.tool


def point_jacobian(ch, z, o, p, upto: int) -> np.ndarray:
    """World Jacobian of a point moving with link ``upto``.

    Parameters
    ----------
    ch : NumericChain
    z, o : (n, 3) ndarray
        World joint axes and axis points, from :func:`world_geometry`.
    p : (3,) ndarray
        World position of the point (m).
    upto : int
        Index of the link carrying the point (-1: the base, giving zeros).

    Returns
    -------
    (6, n) ndarray
        ``[v_p; omega]`` per unit joint rate, world coordinates; columns after ``upto`` zero.
    """
    J = np.zeros((6, ch.n))
    for k in range(upto + 1):
        if ch.revolute[k]:
            J[:3, k] = cross(z[k], p - o[k])
            J[3:, k] = z[k]
        else:
            J[:3, k] = z[k]
    return J


def tool_jacobian(desc, q) -> np.ndarray:
    """Geometric Jacobian of the tool frame in the world frame.

    Parameters
    ----------
    desc : RobotDescription or NumericChain
    q : (n,) array_like

    Returns
    -------
    (6, n) ndarray
        Rows 0-2: linear velocity of the tool-frame origin (m/s per joint rate); rows 3-5:
        angular velocity of the tool frame (rad/s per joint rate); both in world coordinates.
    """
    ch = as_chain(desc)
    q = as_vector(q, ch.n, "q")
    poses, z, o = world_geometry(ch, q)
    p = (poses[-1] @ ch.tool)[:3, 3]
    return point_jacobian(ch, z, o, p, ch.n - 1)


def tool_jacobian_dot(desc, q, qd) -> np.ndarray:
    """Time derivative of :func:`tool_jacobian` along the motion with joint rates ``qd``.

    Analytic: the axis of joint ``i`` turns with link ``i-1``, so ``dz_i/dt = w_{i-1} x z_i``
    and its point moves with velocity ``J_{o_i} qd``.

    Returns
    -------
    (6, n) ndarray
        ``dJ/dt`` in world coordinates (same row layout as :func:`tool_jacobian`).
    """
    ch = as_chain(desc)
    q, qd = as_vector(q, ch.n, "q"), as_vector(qd, ch.n, "qd")
    poses, z, o = world_geometry(ch, q)
    p = (poses[-1] @ ch.tool)[:3, 3]
    pdot = point_jacobian(ch, z, o, p, ch.n - 1)[:3] @ qd
    Jd = np.zeros((6, ch.n))
    for i in range(ch.n):
        Ji = point_jacobian(ch, z, o, o[i], i - 1) @ qd  # motion of link i-1 at o_i
        odot, w_prev = Ji[:3], Ji[3:]
        zdot = cross(w_prev, z[i])
        if ch.revolute[i]:
            Jd[:3, i] = cross(zdot, p - o[i]) + cross(z[i], pdot - odot)
            Jd[3:, i] = zdot
        else:
            Jd[:3, i] = zdot
    return Jd
