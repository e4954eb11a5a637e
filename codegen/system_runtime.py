"""Run-time helpers of a generated cooperating-system package (numpy only; copied verbatim).

The inverse kinematics of the package: each arm's tool pose is driven to its grasp pose by
Levenberg-Marquardt steps on the generated ``tool_poses`` / ``tool_jacobians`` functions. The
error is the tool position error and the rotation vector of ``R_target R^T`` (world frame), in
the task's rows; convergence is then checked on the full pose, so a planar arm whose tool is off
the plane is reported rather than silently accepted. See docs/cooperative.md.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["solve_ik", "rotation_vector", "IK_TOL"]

#: Full tool-pose residual (m and rad) accepted as a closed grasp.
IK_TOL = 1e-10


def rotation_vector(R) -> np.ndarray:
    """Rotation vector (axis times angle, ``|.| <= pi``) of a 3x3 rotation matrix."""
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = 0.5 * np.linalg.norm(w), 0.5 * (np.trace(R) - 1.0)
    if s < 1e-9:
        if c > 0:
            return 0.5 * w
        B = 0.5 * (R + np.eye(3))
        k = int(np.argmax(np.diag(B)))
        return math.pi * B[:, k] / math.sqrt(max(B[k, k], 1e-300))
    return math.atan2(s, c) / (2.0 * s) * w


def _pose_error(T, target) -> np.ndarray:
    return np.concatenate([target[:3, 3] - T[:3, 3],
                           rotation_vector(target[:3, :3] @ T[:3, :3].T)])


def solve_ik(targets, tool_poses, tool_jacobians, arm_joints, rows, seeds,
             iterations: int = 200) -> np.ndarray:
    """Joint positions putting every tool frame on its target pose.

    Parameters
    ----------
    targets : sequence of (4, 4) array_like
        World pose each arm's tool must take (``grasp_poses(xc)``).
    tool_poses : callable
        ``q (nm,) -> sequence of (4, 4)`` world tool poses.
    tool_jacobians : callable
        ``q (nm,) -> sequence of (n_c, n_i)`` tool Jacobians, the task's rows.
    arm_joints : sequence of int
        Joints per arm (``q`` is stacked arm-major).
    rows : sequence of int
        Rows of ``[dp; drot]`` the task controls (planar ``[0, 1, 5]``).
    seeds : sequence of (nm,) array_like
        Tried in order until every arm converges; an arm keeps the first seed that works.
    iterations : int
        Levenberg-Marquardt iterations per seed.

    Returns
    -------
    (nm,) ndarray

    Raises
    ------
    ValueError
        Naming the arm that no seed brings within :data:`IK_TOL` of its grasp.
    """
    cuts = np.cumsum([0] + list(arm_joints))
    seeds = [np.asarray(s, dtype=float).reshape(-1) for s in seeds]
    q = seeds[0].copy()
    for i in range(len(arm_joints)):
        sl = slice(cuts[i], cuts[i + 1])
        best, best_q = math.inf, None
        for seed in seeds:
            qq = q.copy()
            qq[sl] = seed[sl]
            lam = 1e-6
            err = _pose_error(np.asarray(tool_poses(qq)[i]), targets[i])
            for _ in range(iterations):
                if np.linalg.norm(err[rows]) < 1e-12:
                    break
                J = np.asarray(tool_jacobians(qq)[i])
                step = np.linalg.solve(J.T @ J + lam * np.eye(J.shape[1]), J.T @ err[rows])
                trial = qq.copy()
                trial[sl] += step
                err2 = _pose_error(np.asarray(tool_poses(trial)[i]), targets[i])
                if np.linalg.norm(err2[rows]) < np.linalg.norm(err[rows]):
                    qq, err, lam = trial, err2, max(lam / 10.0, 1e-14)
                else:
                    lam *= 10.0
                    if lam > 1e6:
                        break
            res = float(np.linalg.norm(err))
            if res < best:
                best, best_q = res, qq[sl].copy()
            if res < IK_TOL:
                break
        if best > IK_TOL:
            raise ValueError(f"arm {i + 1} cannot reach its grasp pose (closest residual "
                             f"{best:.3g} m/rad); the object pose is out of reach")
        q[sl] = best_q
    return q
