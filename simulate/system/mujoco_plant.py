"""MuJoCo as the plant of a cooperating system (scenario key ``plant: mujoco``, docs/mjcf.md).

One MuJoCo model holds the whole system:

- each arm as MuJoCo bodies built from its description (:func:`simulate.mjspec.add_chain`),
  mounted at its ``base``, joints named ``arm<k>_<joint>``, one ``motor`` per joint (gear 1,
  no limits; the commands are MuJoCo's ``ctrl``, a failure acts on that actuator), and a site
  ``arm<k>_grasp`` on its last link where the object frame sits when held
  (``tool grasp^-1``);
- the object, a free body (``object``) with the plant's object parameters (the ``obj_*`` block
  of the true parameters: a heavier object or one with its COM moved, simulate/model_error.py,
  is this body's mass, COM and inertia, not a change of the generated model), its frame a site;
- per arm a ``weld`` equality between its grasp site and the object's site: the rigid grasp,
  with :data:`WELD_SOLREF`, :data:`WELD_SOLIMP` and :data:`WELD_INVWEIGHT_SCALE`
  (docs/mjcf.md, "A cooperating system", says why and what closure they hold);
- contacts off, gravity the system's.

The state is MuJoCo's ``(qpos, qvel)``: arm-major joints, then the object's position and
quaternion; ``mj_forward`` gives the accelerations (with the weld constraint forces) and the
project's RK4 integrates them (the quaternion by ``q̇ = q (0, ω) / 2``, renormalised every
tick by :meth:`MujocoSystemPlant.project`, which also records the closure residual). The
object pose and rates the controller reads are the free body's.
"""

from __future__ import annotations

import numpy as np

from ..mjspec import add_chain, full_mass_matrix, import_mujoco, quat, set_inertial
from .plant import object_coordinates

__all__ = ["MujocoSystemPlant", "system_agreement", "system_spec", "WELD_SOLREF",
           "WELD_SOLIMP", "WELD_INVWEIGHT_SCALE"]

#: Weld ``solref`` (time constant s, damping ratio): the grasp error decays critically damped
#: with this time constant, small against the motion and well above the RK4 step's stability
#: bound at 1 ms.
WELD_SOLREF = (0.005, 1.0)
#: Weld ``solimp`` (d0, dwidth, width, midpoint, power): impedance 0.9999 whatever the
#: violation, MuJoCo's largest (its regularisation ``R = (1 - d) / d * diagApprox``).
WELD_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
#: Factor on ``body_invweight0`` after compiling. ``diagApprox`` of a weld's rows is the two
#: bodies' ``invweight0``, for rotation the mean of the inverse principal inertias: a bar's
#: small axial inertia (1e-4 kg m^2) makes it 3.3e3, so turns in the plane, where the true
#: ``A_ii`` is 6.8, get ``R = 0.34`` (impedance 0.95, grasp rotations of 2e-3 rad). With
#: ``d`` capped at 0.9999 this factor is what makes the welds hard (docs/mjcf.md).
WELD_INVWEIGHT_SCALE = 1e-4


def system_spec(system, object_params):
    """The MjSpec of the system (module docstring) with the object's 10 standard parameters
    ``object_params`` (about the object frame, kg, kg m, kg m^2)."""
    mujoco = import_mujoco()
    spec = mujoco.MjSpec()
    spec.option.gravity = np.asarray(system.gravity, dtype=float)
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    spec.option.tolerance = 1e-12
    for k, arm in enumerate(system.arms, 1):
        desc = arm.description
        bodies, _ = add_chain(spec, desc, arm.base, f"arm{k}_")
        T = np.array(desc.numeric().tool, dtype=float) @ np.linalg.inv(arm.grasp)
        bodies[-1].add_site(name=f"arm{k}_grasp", pos=T[:3, 3], quat=quat(T[:3, :3]))
        for joint in desc.joints:
            motor = spec.add_actuator(name=f"arm{k}_{joint.name}", target=f"arm{k}_{joint.name}",
                                      trntype=mujoco.mjtTrn.mjTRN_JOINT)
            motor.gear[0] = 1.0
    obj = spec.worldbody.add_body(name="object")
    obj.add_freejoint(name="object")
    set_inertial(obj, object_params)
    obj.add_site(name="object_frame")
    for k in range(1, len(system.arms) + 1):
        spec.add_equality(name=f"grasp{k}", type=mujoco.mjtEq.mjEQ_WELD,
                          objtype=mujoco.mjtObj.mjOBJ_SITE, name1=f"arm{k}_grasp",
                          name2="object_frame", solref=list(WELD_SOLREF),
                          solimp=list(WELD_SOLIMP),
                          data=[0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0])
    return spec


def _quat_rate(qt, w_local) -> np.ndarray:
    """``dq/dt = q ⊗ (0, ω) / 2`` for body-frame angular velocity ``ω`` (rad/s)."""
    w, v = qt[0], qt[1:]
    return 0.5 * np.concatenate([[-v @ w_local], w * w_local + np.cross(v, w_local)])


class MujocoSystemPlant:
    """The system plant interface (simulate/system/plant.py) over one MuJoCo model.

    Parameters
    ----------
    system : SystemDescription
    theta : (p,) array_like
        True parameters; the object's block (``obj_m`` on) gives the free body.
    model : object, optional
        Not used (the interface of the other plants).

    Attributes
    ----------
    model, data : mujoco.MjModel, mujoco.MjData
    closure : dict
        Largest grasp residuals seen at the control ticks: ``position`` (m), ``rotation``
        (rad), over every arm.
    """

    kind = "mujoco"

    def __init__(self, system, theta, model=None):
        from reference import cooperative as coop
        self.mj, self.system, self.c = import_mujoco(), system, coop
        self.theta = np.asarray(theta, dtype=float)
        k = list(system.param_names).index("obj_m")
        self.model = system_spec(system, self.theta[k:k + 10]).compile()
        self.model.body_invweight0[:] *= WELD_INVWEIGHT_SCALE
        self.data = self.mj.MjData(self.model)
        self.n_c, self.nm = system.n_c, system.n_joints
        if self.model.nq != self.nm + 7 or self.model.nu != self.nm:
            raise ValueError(f"{system.source}: MuJoCo's model has {self.model.nq} position "
                             f"coordinates, expected {self.nm} joints and a free body")
        self.rows = [0, 1, 5] if system.task == "planar" else list(range(6))
        self.sites = [self.model.site(f"arm{k}_grasp").id for k in range(1, len(system.arms) + 1)]
        self.obj_site = self.model.site("object_frame").id
        self.closure = {"position": 0.0, "rotation": 0.0}
        self._last_xc = None

    def _set(self, y, ctrl=None, forward: bool = True) -> None:
        nq, d = self.model.nq, self.data
        d.qpos[:], d.qvel[:] = y[:nq], y[nq:]
        d.qpos[nq - 4:] /= np.linalg.norm(d.qpos[nq - 4:])
        d.ctrl[:] = 0.0 if ctrl is None else ctrl
        (self.mj.mj_forward if forward else self.mj.mj_kinematics)(self.model, d)

    def initial_state(self, xc, xcd) -> np.ndarray:
        """``(qpos, qvel)`` on the closure: joints by inverse kinematics, ``q̇ = E ẋ_c``, the
        free body at ``x_c`` with the twist ``B(x_c) ẋ_c``."""
        xc, xcd = np.asarray(xc, dtype=float), np.asarray(xcd, dtype=float)
        q = np.asarray(self.c.ik(self.system, xc), dtype=float)
        qd = np.asarray(self.c.E(self.system, xc, q), dtype=float) @ xcd
        T = self.c.object_pose(self.system, xc)
        V = self.c.rate_map(self.system, xc) @ xcd
        self._last_xc = xc
        return np.concatenate([q, T[:3, 3], quat(T[:3, :3]), qd, V[:3], T[:3, :3].T @ V[3:]])

    def rhs(self, y, tau) -> np.ndarray:
        """``[qpos rate, qacc]`` for the state ``y`` and joint torques ``tau`` (nm,)."""
        self._set(y, tau)
        nq, nm = self.model.nq, self.nm
        qvel = y[nq:]
        qt = self.data.qpos[nq - 4:]
        rate = np.concatenate([qvel[:nm + 3], _quat_rate(qt, qvel[nm + 3:])])
        return np.concatenate([rate, self.data.qacc])

    def project(self, y) -> np.ndarray:
        """``y`` with the object's quaternion renormalised; records the grasp residuals."""
        y = np.array(y, dtype=float)
        nq = self.model.nq
        y[nq - 4:nq] /= np.linalg.norm(y[nq - 4:nq])
        self._set(y, forward=False)
        d, po, Ro = self.data, self.data.site_xpos[self.obj_site], \
            self.data.site_xmat[self.obj_site].reshape(3, 3)
        for s in self.sites:
            dp = float(np.linalg.norm(d.site_xpos[s] - po))
            c = (np.trace(Ro.T @ d.site_xmat[s].reshape(3, 3)) - 1.0) / 2.0
            self.closure["position"] = max(self.closure["position"], dp)
            self.closure["rotation"] = max(self.closure["rotation"],
                                           float(np.arccos(np.clip(c, -1.0, 1.0))))
        return y

    def measure(self, y):
        """The free body's ``(x_c, ẋ_c)`` and the joints ``q``."""
        nq, nm = self.model.nq, self.nm
        qt = y[nq - 4:nq] / np.linalg.norm(y[nq - 4:nq])
        R = np.zeros(9)
        self.mj.mju_quat2Mat(R, qt)
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R.reshape(3, 3), y[nm:nm + 3]
        xc = object_coordinates(self.system, T, self._last_xc)
        self._last_xc = xc
        qvel = y[nq:]
        V = np.concatenate([qvel[nm:nm + 3], T[:3, :3] @ qvel[nm + 3:]])
        B = self.c.rate_map(self.system, xc)
        xcd = np.linalg.lstsq(B, V, rcond=None)[0] if self.system.task == "spatial" \
            else V[self.rows]
        return xc, xcd, np.array(y[:nm], dtype=float)

    def joint_rates(self, y) -> np.ndarray:
        """True joint speeds ``q̇`` ``(nm,)`` (rad/s | m/s), part of the state."""
        return np.array(y[self.model.nq:self.model.nq + self.nm], dtype=float)

    def inertia(self, xc, q):
        """MuJoCo's task-space inertia ``Jᵀ M J`` ``(n_c, n_c)`` (for ``V``)."""
        return self.task_terms(xc, np.zeros(self.n_c), q)[0]

    def internal_force(self, y, tau):
        return None

    def task_terms(self, xc, xcd, q):
        """MuJoCo's task-space inertia ``Jᵀ M J`` and bias ``Jᵀ (M J̇ ẋ_c + qfrc_bias)``
        ``((n_c, n_c), (n_c,))`` at a state on the closure, ``J`` mapping ``ẋ_c`` to
        ``qvel`` (``E`` for the joints, the free body's twist)."""
        c, s = self.c, self.system
        B, Bd = c.rate_map(s, xc, xcd)
        T = c.object_pose(s, xc)
        R = T[:3, :3]
        G = np.vstack([B[:3], R.T @ B[3:]])
        J = np.vstack([c.E(s, xc, q), G])
        Gd = np.vstack([Bd[:3], R.T @ Bd[3:]])  # d/dt (R^T w) = R^T w', as R'^T w = 0
        Jd_xcd = np.concatenate([c.E_dot(s, xc, xcd, q) @ xcd, Gd @ xcd])
        y = np.concatenate([q, T[:3, 3], quat(R), J @ xcd])
        self._set(y)
        M = full_mass_matrix(self.model, self.data)
        return J.T @ M @ J, J.T @ (M @ Jd_xcd + self.data.qfrc_bias)


def system_agreement(plant: MujocoSystemPlant, package, states: int = 5, seed: int = 0) -> dict:
    """Largest differences of MuJoCo's task-space inertia and bias
    (:meth:`MujocoSystemPlant.task_terms`) from the generated package's ``task_inertia`` and
    ``task_coriolis ẋ_c + task_gravity`` (with the plant's parameters) at random states near
    the nominal pose (``x_c`` within 2 cm and 0.05 rad, ``ẋ_c`` within 0.2 m/s | rad/s)."""
    rng = np.random.default_rng(seed)
    s, th = plant.system, plant.theta
    dm = db = 0.0
    for _ in range(states):
        xc = s.object_pose + rng.uniform(-1, 1, s.n_c) * np.where(
            np.arange(s.n_c) < (2 if s.task == "planar" else 3), 0.02, 0.05)
        xcd = rng.uniform(-0.2, 0.2, s.n_c)
        q = np.asarray(package.ik(xc), dtype=float)
        M, b = plant.task_terms(xc, xcd, q)
        dm = max(dm, float(np.abs(M - package.task_inertia(xc, q, th)).max()))
        ours = package.task_coriolis(xc, xcd, q, th) @ xcd + package.task_gravity(xc, q, th)
        db = max(db, float(np.abs(b - ours).max()))
    return {"task_inertia": dm, "task_bias": db, "states": states}
