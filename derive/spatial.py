"""Symbolic spatial-vector algebra on plain lists (Featherstone's notation).

Motion vectors are ``[w_x, w_y, w_z, v_x, v_y, v_z]`` (angular first), force vectors
``[n_x, n_y, n_z, f_x, f_y, f_z]``, both as lists of six sympy expressions in one link frame.
A transform ``X = (E, r)`` maps motion vectors from a parent frame to a child frame: ``E`` is
the 3x3 rotation taking parent coordinates to child coordinates and ``r`` the child origin in
parent coordinates. Lists, not ``sympy.Matrix``, keep the inner loops cheap.
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "cross3", "Transform", "transform_from_homogeneous", "motion_cross", "force_cross",
    "inertia_regressor", "inertia_times", "add", "scale",
]


def cross3(a, b):
    """3-vector cross product ``a x b`` of lists."""
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _matvec(E, x):
    return [E[i][0] * x[0] + E[i][1] * x[1] + E[i][2] * x[2] for i in range(3)]


def _matTvec(E, x):
    return [E[0][i] * x[0] + E[1][i] * x[1] + E[2][i] * x[2] for i in range(3)]


def add(*vs):
    """Element-wise sum of equally long lists."""
    return [sp.Add(*parts) for parts in zip(*vs)]


def scale(c, v):
    """``c * v`` for a scalar ``c`` and a list ``v``."""
    return [c * x for x in v]


class Transform:
    """Plucker motion transform ``X = (E, r)`` from a parent to a child frame.

    Parameters
    ----------
    E : 3x3 nested list
        Rotation, parent coordinates to child coordinates.
    r : list of 3
        Child origin relative to the parent origin (m), in parent coordinates, or in child
        coordinates when ``in_child``. Whichever of the two is constant (child coordinates for
        standard DH, parent coordinates for modified DH and URDF joints) gives the cheaper
        products.
    in_child : bool
    """

    __slots__ = ("E", "r", "in_child", "bind")

    def __init__(self, E, r, in_child: bool = False, bind=None):
        self.E = E
        self.r = r
        self.in_child = in_child
        self.bind = bind or (lambda x: x)

    def apply(self, m):
        """``X m`` for a parent-frame motion vector; result in child coordinates."""
        w, v = m[:3], m[3:]
        w2 = _matvec(self.E, w)
        if self.in_child:
            w2 = [self.bind(x) for x in w2]
            return w2 + [a - b for a, b in zip(_matvec(self.E, v), cross3(self.r, w2))]
        vv = [v[i] - c for i, c in enumerate(cross3(self.r, w))]
        return w2 + _matvec(self.E, vv)

    def apply_transpose(self, f):
        """``X^T f`` for a child-frame force; result in parent coordinates."""
        n, fl = f[:3], f[3:]
        fp = _matTvec(self.E, fl)
        if self.in_child:
            nn = [self.bind(a + b) for a, b in zip(n, cross3(self.r, fl))]
            return _matTvec(self.E, nn) + fp
        n_p = [a + b for a, b in zip(_matTvec(self.E, n), cross3(self.r, fp))]
        return n_p + fp


def transform_from_homogeneous(T, r_child=None, bind=None) -> Transform:
    """Motion transform from the 4x4 pose ``T = [R p; 0 1]`` of a child frame in its parent.

    ``r_child`` (3), when given, is ``R^T p`` (the child origin offset in child coordinates),
    typically a constant the caller knows in closed form.
    """
    E = [[T[j, i] for j in range(3)] for i in range(3)]  # R^T
    if r_child is not None:
        return Transform(E, list(r_child), in_child=True, bind=bind)
    r = [T[0, 3], T[1, 3], T[2, 3]]
    return Transform(E, r)


def motion_cross(a, b):
    """Spatial motion cross product ``a x b``."""
    w, v, w2, v2 = a[:3], a[3:], b[:3], b[3:]
    return cross3(w, w2) + [x + y for x, y in zip(cross3(w, v2), cross3(v, w2))]


def force_cross(a, f):
    """Spatial force cross product ``a x* f`` (motion ``a``, force ``f``)."""
    w, v, n, fl = a[:3], a[3:], f[:3], f[3:]
    return [x + y for x, y in zip(cross3(w, n), cross3(v, fl))] + cross3(w, fl)


def inertia_regressor(a):
    """6x10 matrix ``Phi(a)`` with ``I(theta) a = Phi(a) theta`` for one link.

    ``theta = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz]`` with the inertia
    about the link origin, ``a`` a motion vector in the link frame.
    """
    wx, wy, wz, vx, vy, vz = a
    z = 0
    return [
        [z, z, vz, -vy, wx, wy, z, wz, z, z],
        [z, -vz, z, vx, z, wx, wy, z, wz, z],
        [z, vy, -vx, z, z, z, z, wx, wy, wz],
        [vx, z, -wz, wy, z, z, z, z, z, z],
        [vy, wz, z, -wx, z, z, z, z, z, z],
        [vz, -wy, wx, z, z, z, z, z, z, z],
    ]


def inertia_times(theta, a):
    """Spatial inertia with parameters ``theta`` (10) applied to motion vector ``a``."""
    m, hx, hy, hz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz = theta
    wx, wy, wz, vx, vy, vz = a
    return [
        Ixx * wx + Ixy * wy + Ixz * wz + hy * vz - hz * vy,
        Ixy * wx + Iyy * wy + Iyz * wz + hz * vx - hx * vz,
        Ixz * wx + Iyz * wy + Izz * wz + hx * vy - hy * vx,
        m * vx + wy * hz - wz * hy,
        m * vy + wz * hx - wx * hz,
        m * vz + wx * hy - wy * hx,
    ]
