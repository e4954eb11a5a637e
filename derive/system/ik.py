"""Numeric kinematics of mounted arms (numpy): the object frame, tool poses, inverse kinematics.

Used by the loading checks of :mod:`derive.system.description` (every grasp reachable at the
nominal object pose) and by :class:`derive.system.model.SystemModel` (configurations that hold
the object, for the numeric base-parameter search). The test oracle is reference/.
"""

from __future__ import annotations

import math

import numpy as np

from derive.description import RobotDescription, rpy_matrix

__all__ = ["REACH_TOL", "object_frame", "axis_angle", "ArmKinematics", "pose_error", "solve_ik",
           "ik_seeds"]

#: Tool-pose residual (m and rad) below which a grasp counts as reached.
REACH_TOL = 1e-9


def object_frame(task: str, xc) -> np.ndarray:
    """(4, 4) world <- object frame for task coordinates ``xc``.

    ``planar``: ``Trans(x, y, 0) Rz(phi)``; ``spatial``: ``Trans(x, y, z) Rz(yaw) Ry(pitch)
    Rx(roll)`` (:mod:`derive.system.description`).
    """
    xc = np.asarray(xc, dtype=float)
    T = np.eye(4)
    if task == "planar":
        c, s = math.cos(xc[2]), math.sin(xc[2])
        T[:2, :2] = [[c, -s], [s, c]]
        T[:2, 3] = xc[:2]
    else:
        T[:3, :3] = rpy_matrix(xc[3:6])
        T[:3, 3] = xc[:3]
    return T


def axis_angle(R) -> np.ndarray:
    """Rotation vector of a 3x3 rotation (rad, |.| <= pi)."""
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = 0.5 * np.linalg.norm(w), 0.5 * (np.trace(R) - 1.0)
    angle = math.atan2(s, c)
    if s < 1e-9:
        if c > 0:
            return 0.5 * w
        B = 0.5 * (R + np.eye(3))  # angle near pi: axis from the symmetric part
        k = int(np.argmax(np.diag(B)))
        axis = B[:, k] / math.sqrt(max(B[k, k], 1e-300))
        return angle * axis
    return angle / (2.0 * s) * w


class ArmKinematics:
    """World tool pose and geometric Jacobian of one mounted arm (numpy)."""

    def __init__(self, mount_base: np.ndarray, desc: RobotDescription):
        self.trs = desc.transforms_numeric()
        d = desc.numeric()
        self.base = mount_base @ np.array(d.base, dtype=float)
        self.tool = np.array(d.tool, dtype=float)
        self.revolute = [j.is_revolute for j in d.joints]

    def pose_jacobian(self, q):
        """``(T, J, z)``: world tool pose (4, 4), geometric Jacobian (6, n), joint axes (n, 3)."""
        T = self.base.copy()
        z, o = [], []
        for (pre, axis, post), qi, rev in zip(self.trs, q, self.revolute):
            T = T @ pre
            z.append(T[:3, :3] @ axis)
            o.append(T[:3, 3].copy())
            M = np.eye(4)
            if rev:
                K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                              [-axis[1], axis[0], 0]])
                M[:3, :3] = np.eye(3) + math.sin(qi) * K + (1 - math.cos(qi)) * K @ K
            else:
                M[:3, 3] = axis * qi
            T = T @ M @ post
        T = T @ self.tool
        J = np.zeros((6, len(q)))
        for k, rev in enumerate(self.revolute):
            J[:3, k] = np.cross(z[k], T[:3, 3] - o[k]) if rev else z[k]
            J[3:, k] = z[k] if rev else 0.0
        return T, J, np.array(z)


def pose_error(T, target) -> np.ndarray:
    """``(6,)`` position then rotation-vector error of pose ``T`` against ``target``."""
    return np.concatenate([target[:3, 3] - T[:3, 3], axis_angle(target[:3, :3] @ T[:3, :3].T)])


def solve_ik(kin: ArmKinematics, target, rows, seeds, iterations: int = 100):
    """Levenberg-Marquardt on the selected rows of the pose error; best ``(q, residual)``."""
    best = (None, math.inf)
    for q in seeds:
        q = np.array(q, dtype=float)
        lam = 1e-3
        T, J, _ = kin.pose_jacobian(q)
        err = pose_error(T, target)[rows]
        for _ in range(iterations):
            if np.linalg.norm(err) < 1e-13:
                break
            Jr = J[rows]
            step = np.linalg.solve(Jr.T @ Jr + lam * np.eye(len(q)), Jr.T @ err)
            T2, J2, _ = kin.pose_jacobian(q + step)
            err2 = pose_error(T2, target)[rows]
            if np.linalg.norm(err2) < np.linalg.norm(err):
                q, T, J, err, lam = q + step, T2, J2, err2, max(lam * 0.1, 1e-12)
            else:
                lam *= 10.0
                if lam > 1e8:
                    break
        full = float(np.linalg.norm(pose_error(T, target)))
        if full < best[1]:
            best = (q, full)
        if full < REACH_TOL:
            break
    return best


def ik_seeds(n: int, first=()) -> list:
    """Seeds tried in order: ``first`` (given ones), zeros, then a fixed pseudo-random set."""
    rng = np.random.default_rng(0)
    return [np.asarray(s, dtype=float) for s in first] + [np.zeros(n)] + \
        [rng.uniform(-math.pi, math.pi, n) for _ in range(30)]
