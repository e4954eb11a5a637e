# generated from runtime/kinematics.py, do not edit
"""Inverse kinematics of the arms of a cooperating system, and the rotation vector it uses.

The one solver of the project's numeric side: a generated system package's ``ik`` (with its
generated ``tool_frames`` / ``tool_jacobians``) and the numeric reference
(``reference.cooperative.ik``, with its own kinematics) both call it. Each arm's tool pose is
driven to its grasp pose by Levenberg-Marquardt steps: the error is the tool position error
and the rotation vector of ``R_target Rᵀ`` (world frame) in the task's rows; convergence is
then checked on the full pose, so a planar arm whose tool is off the plane is reported, not
accepted. Numpy and the standard library only.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["IK_TOL", "rotation_vector", "pose_error", "solve_arm_ik", "solve_ik"]

#: Full tool-pose residual (m and rad) accepted as a closed grasp.
IK_TOL = 1e-10
#: Residual in the task's rows at which the iterations of one seed stop.
_STEP_TOL = 1e-12


def rotation_vector(R) -> np.ndarray:
    """Rotation vector (axis times angle, rad, ``|.| <= pi``) of a rotation matrix.

    Parameters
    ----------
    R : (3, 3) array_like
        Rotation matrix.

    Returns
    -------
    (3,) ndarray
    """
    R = np.asarray(R, dtype=float)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = 0.5 * np.linalg.norm(w), 0.5 * (np.trace(R) - 1.0)
    if s < 1e-9:
        if c > 0:
            return 0.5 * w
        B = 0.5 * (R + np.eye(3))  # angle near pi: axis from the symmetric part
        k = int(np.argmax(np.diag(B)))
        return math.pi * B[:, k] / math.sqrt(max(B[k, k], 1e-300))
    return math.atan2(s, c) / (2.0 * s) * w


def pose_error(T, target) -> np.ndarray:
    """``[p_target - p; rotation_vector(R_target Rᵀ)]`` (m, rad), world frame.

    Parameters
    ----------
    T, target : (4, 4) array_like
        Current and wanted homogeneous pose.

    Returns
    -------
    (6,) ndarray
    """
    T, target = np.asarray(T, dtype=float), np.asarray(target, dtype=float)
    return np.concatenate([target[:3, 3] - T[:3, 3],
                           rotation_vector(target[:3, :3] @ T[:3, :3].T)])


def solve_arm_ik(pose, jacobian, target, rows, seeds, iterations: int = 200):
    """Joint positions of one arm putting its tool frame on ``target``.

    Parameters
    ----------
    pose : callable
        ``q (n,) -> (4, 4)`` world tool pose.
    jacobian : callable
        ``q (n,) -> (len(rows), n)`` tool Jacobian, the task's rows of ``[v; omega]``.
    target : (4, 4) array_like
        Wanted world tool pose.
    rows : sequence of int
        Rows of the pose error the task controls (planar ``[0, 1, 5]``).
    seeds : sequence of (n,) array_like
        Tried in order until one comes within :data:`IK_TOL` (on the full pose).
    iterations : int
        Levenberg-Marquardt iterations per seed.

    Returns
    -------
    q : (n,) ndarray or None
        The best solution found (``None`` without seeds).
    residual : float
        Its full pose residual (m and rad).
    """
    rows = list(rows)
    best, best_q = math.inf, None
    for seed in seeds:
        q = np.array(seed, dtype=float).reshape(-1)
        lam = 1e-6
        err = pose_error(pose(q), target)
        for _ in range(iterations):
            if np.linalg.norm(err[rows]) < _STEP_TOL:
                break
            J = np.asarray(jacobian(q), dtype=float)
            step = np.linalg.solve(J.T @ J + lam * np.eye(J.shape[1]), J.T @ err[rows])
            trial = q + step
            err2 = pose_error(pose(trial), target)
            if np.linalg.norm(err2[rows]) < np.linalg.norm(err[rows]):
                q, err, lam = trial, err2, max(lam / 10.0, 1e-14)
            else:
                lam *= 10.0
                if lam > 1e6:
                    break
        res = float(np.linalg.norm(err))
        if res < best:
            best, best_q = res, q.copy()
        if res < IK_TOL:
            break
    return best_q, best


def solve_ik(targets, tool_poses, tool_jacobians, arm_joints, rows, seeds,
             iterations: int = 200) -> np.ndarray:
    """Joint positions putting every tool frame of a system on its target pose.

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

        def with_arm(qa, sl=sl):
            qq = q.copy()
            qq[sl] = qa
            return qq

        qa, best = solve_arm_ik(lambda qa: np.asarray(tool_poses(with_arm(qa))[i]),
                                lambda qa: tool_jacobians(with_arm(qa))[i], targets[i], rows,
                                [s[sl] for s in seeds], iterations)
        if best > IK_TOL:
            raise ValueError(f"arm {i + 1} cannot reach its grasp pose (closest residual "
                             f"{best:.3g} m/rad); the object pose is out of reach")
        q[sl] = qa
    return q
