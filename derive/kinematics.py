"""Forward kinematics, joint motion subspaces and geometric Jacobians (sympy).

All quantities are built inside a :class:`~derive.program.ProgramBuilder`, so each entry is an
input, a number or an intermediate symbol; nothing grows with the chain length.

Frames: the world frame, frame 0 (``base`` applied to the world), link frames ``1..n`` and
the tool frame (``tool`` applied to link ``n``). Jacobians are geometric, of a frame's origin,
in world coordinates, rows ``[linear velocity (m/s); angular velocity (rad/s)]``.
"""

from __future__ import annotations

import sympy as sp

from .description import RobotDescription, rotation_about_axis
from .program import ProgramBuilder
from .spatial import transform_from_homogeneous

__all__ = ["Chain", "joint_motion", "motion_subspace"]


def joint_motion(joint, qi) -> sp.Matrix:
    """4x4 motion ``M(axis, q_i)``: rotation about or translation along the joint axis."""
    if joint.is_revolute:
        M = sp.eye(4)
        M[:3, :3] = rotation_about_axis(joint.axis, qi)
        return M
    M = sp.eye(4)
    for k in range(3):
        M[k, 3] = joint.axis[k] * qi
    return M


def motion_subspace(joint) -> list:
    """Constant joint axis ``S`` (6) in the link frame: the link's velocity per unit ``qd``."""
    a = [sp.sympify(x) for x in joint.axis]
    twist = a + [0, 0, 0] if joint.is_revolute else [0, 0, 0] + a
    X = transform_from_homogeneous(joint.post)
    return [sp.expand(s) for s in X.apply(twist)]


def _child_offset(joint, qi):
    """``R^T p`` of ``T_{i-1,i}`` in closed form when ``pre`` is the identity (standard DH).

    With ``T = M(q) post``: a rotation ``M`` about an axis through the origin cancels,
    ``R^T p = R_post^T p_post``, a constant; a translation gives
    ``R_post^T (p_post + axis q)``. Returns ``None`` otherwise (the parent-frame offset is then
    the constant one).
    """
    if joint.pre != sp.eye(4):
        return None
    Rp, pp = joint.post[:3, :3], joint.post[:3, 3]
    if not joint.is_revolute:
        pp = pp + sp.Matrix(list(joint.axis)) * qi
    return [sp.expand(x) for x in Rp.T * pp]


class Chain:
    """Kinematics of a serial chain, bound to a program builder.

    Parameters
    ----------
    desc : RobotDescription
        Kinematic symbols may be present (display) or substituted (code generation).
    q : list of sympy.Symbol
        Joint positions, length ``n``.
    builder : ProgramBuilder
        Receives every intermediate quantity.

    Attributes
    ----------
    local : list of sympy.Matrix (4, 4)
        ``T_{i-1,i}(q_i)``, entries bound.
    X : list of Transform
        Motion transforms from link ``i-1`` to link ``i``.
    S : list of list
        Motion subspaces in link frames.
    """

    def __init__(self, desc: RobotDescription, q, builder: ProgramBuilder):
        self.desc, self.q, self.b = desc, list(q), builder
        self.local, self.X, self.S = [], [], []
        for j, qi in zip(desc.joints, self.q):
            T = j.pre * joint_motion(j, qi) * j.post
            T = self._bind_pose(T)
            self.local.append(T)
            self.X.append(transform_from_homogeneous(T, _child_offset(j, qi), builder.bind))
            self.S.append(motion_subspace(j))
        self._world = None

    # -- helpers -------------------------------------------------------------------------------
    def _bind_pose(self, T):
        T = T.applyfunc(sp.expand)
        out = sp.eye(4)
        for i in range(3):
            for k in range(4):
                out[i, k] = self.b.bind(T[i, k])
        return out

    def _compose(self, A, B):
        """Bound product of two homogeneous transforms (last row kept exact)."""
        R = A[:3, :3] * B[:3, :3]
        p = A[:3, :3] * B[:3, 3] + A[:3, 3]
        out = sp.eye(4)
        for i in range(3):
            for k in range(3):
                out[i, k] = self.b.bind(R[i, k])
            out[i, 3] = self.b.bind(p[i])
        return out

    # -- forward kinematics ----------------------------------------------------------------------
    def world_poses(self) -> list:
        """World poses of frame 0 and links ``1..n``: ``[T_w0, T_w1, ..., T_wn]``."""
        if self._world is None:
            poses = [self.desc.base]
            for T in self.local:
                poses.append(self._compose(poses[-1], T))
            self._world = poses
        return self._world

    def tool_pose(self) -> sp.Matrix:
        """World pose of the tool frame (4, 4)."""
        return self._compose(self.world_poses()[-1], self.desc.tool)

    def gravity_in_frame0(self) -> list:
        """Gravity (m/s^2) in frame-0 coordinates: ``R_base^T g``."""
        g = sp.Matrix([sp.Integer(int(x)) if float(x).is_integer() else sp.Float(x)
                       for x in self.desc.gravity])
        gb = self.desc.base[:3, :3].T * g
        return [sp.expand(x) for x in gb]

    # -- Jacobians -------------------------------------------------------------------------------
    def joint_axes_world(self) -> list:
        """Per joint ``(axis (3,), point (3,))`` in world coordinates."""
        poses = self.world_poses()
        out = []
        for i, j in enumerate(self.desc.joints):
            Tp = self._compose(poses[i], j.pre)
            axis = Tp[:3, :3] * sp.Matrix(list(j.axis))
            out.append(([self.b.bind(sp.expand(a)) for a in axis], list(Tp[:3, 3])))
        return out

    def frame_jacobian(self, T) -> sp.Matrix:
        """Geometric Jacobian (6, n) of the origin of the world pose ``T`` (depends on all q).

        Columns of joints beyond the frame's link must be zero; pass only ``T`` of the tool or
        of the last link.
        """
        return self._jacobian(T, len(self.desc.joints))

    def _jacobian(self, T, upto: int) -> sp.Matrix:
        n = len(self.desc.joints)
        J = sp.zeros(6, n)
        p = [T[0, 3], T[1, 3], T[2, 3]]
        for i, ((z, o), j) in enumerate(zip(self.joint_axes_world(), self.desc.joints)):
            if i >= upto:
                break
            if j.is_revolute:
                d = [p[k] - o[k] for k in range(3)]
                lin = [z[1] * d[2] - z[2] * d[1], z[2] * d[0] - z[0] * d[2],
                       z[0] * d[1] - z[1] * d[0]]
                for k in range(3):
                    J[k, i] = self.b.bind(lin[k])
                    J[3 + k, i] = z[k]
            else:
                for k in range(3):
                    J[k, i] = z[k]
        return J
