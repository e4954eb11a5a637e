"""MuJoCo's own dynamics of an MJCF model at given joint states, the judge of the MJCF tests.

Everything here asks MuJoCo (``mj_fullM``, ``qfrc_bias``, ``qfrc_passive``, ``mj_inverse``,
site and body poses) and nothing of the project, so that a generated package can be held to
it. Joints are addressed by name; joints of the model that are not given stay at ``qpos0`` with
zero velocity and acceleration. Constraints are disabled for ``mj_inverse`` (joint limits at
random states, and ``frictionloss``, which MuJoCo treats as a constraint, not a force).
"""

from __future__ import annotations

import numpy as np

__all__ = ["MujocoOracle"]


class MujocoOracle:
    """MuJoCo dynamics of ``path`` for the joints ``joint_names``, in that order.

    Parameters
    ----------
    path : path-like
        The MJCF file.
    joint_names : sequence of str
        Joints whose ``qpos``/``qvel`` the states give.
    """

    def __init__(self, path, joint_names):
        import mujoco

        self.mj = mujoco
        self.m = mujoco.MjModel.from_xml_path(str(path))
        self.m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONSTRAINT)
        self.d = mujoco.MjData(self.m)
        ids = [self.m.joint(n).id for n in joint_names]
        self.dof = [int(self.m.jnt_dofadr[j]) for j in ids]
        self.qadr = [int(self.m.jnt_qposadr[j]) for j in ids]

    def _full_m(self) -> np.ndarray:
        M = np.zeros((self.m.nv, self.m.nv))
        try:
            self.mj.mj_fullM(self.m, self.d, M)  # mujoco >= 3.3
        except TypeError:
            self.mj.mj_fullM(self.m, M, self.d.qM)
        return M

    def at(self, q, qd, qdd) -> dict:
        """MuJoCo's terms at one state ((n,) each, rad | m and their rates).

        Returns
        -------
        dict
            ``M`` (n, n) mass matrix with armature, ``bias`` (n,) ``C qd + g`` (N m | N),
            ``passive`` (n,) the passive forces (``-damping qd``), ``inverse`` (n,)
            ``mj_inverse``'s generalised force, and ``data`` (MjData, for poses).
        """
        d, idx = self.d, np.ix_(self.dof, self.dof)
        d.qpos[:] = self.m.qpos0
        d.qvel[:] = 0.0
        d.qacc[:] = 0.0
        d.qpos[self.qadr], d.qvel[self.dof], d.qacc[self.dof] = q, qd, qdd
        self.mj.mj_inverse(self.m, d)
        return {"M": self._full_m()[idx], "bias": d.qfrc_bias[self.dof].copy(),
                "passive": d.qfrc_passive[self.dof].copy(),
                "inverse": d.qfrc_inverse[self.dof].copy(), "data": d}

    def pose(self, kind: str, name: str) -> np.ndarray:
        """4x4 world pose of the ``"site"`` or ``"body"`` ``name`` at the last state of
        :meth:`at`."""
        elem = self.d.site(name) if kind == "site" else self.d.body(name)
        T = np.eye(4)
        T[:3, :3] = elem.xmat.reshape(3, 3)
        T[:3, 3] = elem.xpos
        return T
