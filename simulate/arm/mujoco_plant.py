"""MuJoCo as the plant of a single-arm run (scenario key ``plant: mujoco``, docs/mjcf.md).

The robot's own file (the MJCF or URDF its description was read from, a YAML wrapper's
``mjcf``/``urdf``) is loaded into MuJoCo (``mujoco.MjSpec``) and changed to be the arm the
controller drives:

- every actuator, tendon and equality is removed, and every joint off the chain (fingers) is
  deleted, which welds its body where ``qpos0`` puts it (the derived model's locking);
- one ``motor`` (gear 1, no limits of its own) per actuator of the description, joint-major,
  named ``<joint>_a<k>``; a failure acts on that MuJoCo actuator (its ``ctrl``);
- the chain joints take the description's rotor inertia, viscous and Coulomb friction as
  ``armature``, ``damping`` and ``frictionloss`` (0 where the description has none; a URDF
  wrapper's ``friction`` reaches the plant this way);
- contacts are disabled and gravity is the description's.

MuJoCo then gives the state derivative (``mj_forward``: its mass matrix, bias forces, passive
forces, actuation and constraints: joint limits, ``frictionloss``, ``actuatorfrcrange``); the
project's RK4 integrates it with the failure timing of :mod:`simulate.loop`. ``mujoco`` is
imported lazily.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from .plant import Plant

__all__ = ["MujocoPlant", "description_file", "import_mujoco", "agreement"]

#: Description extras (derive.description.EXTRA_PARAM_KINDS) and their MuJoCo joint attributes.
_EXTRA_ATTRIBUTES = {"Ia": "armature", "fv": "damping", "fc": "frictionloss"}


def import_mujoco():
    """The ``mujoco`` module, or an ImportError saying how to install it."""
    try:
        import mujoco
    except ImportError:
        raise ImportError("plant: mujoco needs the mujoco package; install it with 'pip "
                          "install mujoco' (or pip install -e '.[mujoco]')") from None
    return mujoco


def description_file(desc) -> Path:
    """The MJCF or URDF file a description was read from (a wrapper's ``mjcf``/``urdf``).

    Raises
    ------
    ValueError
        For a DH table (no file MuJoCo can read).
    """
    from derive.sources import REPO_ROOT

    path = Path(desc.source)
    path = path if path.is_absolute() else REPO_ROOT / path
    if path.suffix.lower() in (".yaml", ".yml"):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        key = next((k for k in ("mjcf", "urdf") if isinstance(doc, dict) and k in doc), None)
        if key is None:
            raise ValueError(f"{desc.source} is a DH table; plant: mujoco needs a robot "
                             "described by an MJCF or URDF file")
        path = path.parent / doc[key]
    if path.suffix.lower() == ".xacro":
        raise ValueError(f"{path.name}: plant: mujoco reads MJCF and URDF files, not xacro "
                         "(expand it to URDF first)")
    return path


def _spec(desc, path: Path):
    """The MjSpec of the arm as the module docstring changes it."""
    mujoco = import_mujoco()
    spec = mujoco.MjSpec.from_file(str(path))
    chain = {j.name: j for j in desc.joints}
    for elem in [*spec.actuators, *spec.tendons, *spec.equalities]:
        spec.delete(elem)
    for joint in list(spec.joints):
        if joint.name not in chain:
            spec.delete(joint)
    for joint in desc.joints:
        mj_joint = spec.joint(joint.name)
        for kind, attr in _EXTRA_ATTRIBUTES.items():
            value = float(joint.extras.get(kind, 0.0))
            if np.ndim(getattr(mj_joint, attr)):  # mujoco >= 3.4: polynomial coefficients
                coefficients = np.zeros(np.shape(getattr(mj_joint, attr)))
                coefficients[0] = value
                setattr(mj_joint, attr, coefficients)
            else:
                setattr(mj_joint, attr, value)
        for k in range(joint.actuators):
            motor = spec.add_actuator(name=f"{joint.name}_a{k + 1}", target=joint.name,
                                      trntype=mujoco.mjtTrn.mjTRN_JOINT)
            motor.gear[0] = 1.0
    spec.option.gravity = np.asarray(desc.gravity, dtype=float)
    spec.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    return spec


class MujocoPlant(Plant):
    """The :class:`~simulate.arm.plant.Plant` interface over a MuJoCo model.

    Parameters
    ----------
    desc : RobotDescription
        The arm (joint names, actuator counts, extras, gravity; ``source`` its file).

    Attributes
    ----------
    model, data : mujoco.MjModel, mujoco.MjData
    """

    def __init__(self, desc):
        self.mj = import_mujoco()
        self.model = _spec(desc, description_file(desc)).compile()
        self.data = self.mj.MjData(self.model)
        self.actuators = tuple(int(m) for m in desc.actuators)
        self.n, self.n_act = desc.n, sum(self.actuators)
        self.dynamics = None
        from .plant import joint_of_actuator
        self.joint_of = joint_of_actuator(self.actuators)
        ids = [self.model.joint(j.name).id for j in desc.joints]
        self.qadr = np.array([int(self.model.jnt_qposadr[j]) for j in ids])
        self.dof = np.array([int(self.model.jnt_dofadr[j]) for j in ids])
        if self.model.nq != self.n or self.model.nu != self.n_act:
            raise ValueError(f"{desc.source}: MuJoCo's model has {self.model.nq} position "
                             f"coordinates and {self.model.nu} actuators, the arm {self.n} "
                             f"joints and {self.n_act} actuators (a free body in the file?)")

    def joint_torque(self, u: np.ndarray) -> np.ndarray:
        """The applied actuator torques themselves: MuJoCo's motors sum them per joint."""
        return np.asarray(u, dtype=float)

    def _set(self, q, qd, ctrl=None) -> None:
        d = self.data
        d.qpos[self.qadr], d.qvel[self.dof] = q, qd
        d.ctrl[:] = 0.0 if ctrl is None else ctrl
        self.mj.mj_forward(self.model, d)

    def rhs(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """``[qd, qdd]`` for state ``x = [q, qd]`` and applied actuator torques ``u`` (M,)."""
        q, qd = x[: self.n], x[self.n:]
        self._set(q, qd, u)
        return np.concatenate([qd, self.data.qacc[self.dof]])

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """MuJoCo's ``M(q)`` (n, n), armature included."""
        self._set(q, np.zeros(self.n))
        M = np.zeros((self.model.nv, self.model.nv))
        try:
            self.mj.mj_fullM(self.model, self.data, M)  # mujoco >= 3.3
        except TypeError:
            self.mj.mj_fullM(self.model, M, self.data.qM)
        return M[np.ix_(self.dof, self.dof)]

    def bias(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """MuJoCo's ``qfrc_bias`` ``C(q, qd) qd + g(q)`` (n,)."""
        self._set(q, qd)
        return self.data.qfrc_bias[self.dof].copy()


def agreement(plant: MujocoPlant, package, states: int = 5, seed: int = 0) -> dict:
    """Largest differences of MuJoCo's mass matrix and bias forces from the generated model's
    ``inertia`` and ``coriolis qd + gravity`` at random states (``q``, ``qd`` uniform in
    [-1, 1] rad | m and rad/s | m/s): ``{"mass_matrix": ..., "bias": ..., "states": n}``."""
    rng = np.random.default_rng(seed)
    dm = db = 0.0
    for _ in range(states):
        q, qd = rng.uniform(-1.0, 1.0, (2, plant.n))
        dm = max(dm, float(np.abs(plant.mass_matrix(q) - package.inertia(q)).max()))
        ours = package.coriolis(q, qd) @ qd + package.gravity(q)
        db = max(db, float(np.abs(plant.bias(q, qd) - ours).max()))
    return {"mass_matrix": dm, "bias": db, "states": states}
