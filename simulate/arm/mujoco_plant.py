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

A DH table has no file MuJoCo reads: its chain is built from the description
(:func:`simulate.mjspec.add_chain`, body frames the DH link frames, no joint ranges). The
scenario's model error (``true_parameters``: a ``payload``, link mass factors ``links``) is
put into MuJoCo as bodies welded to the links (:func:`simulate.mjspec.add_inertial_body`), not
into the generated model; ``scale`` other than 1 and ``values`` are refused.

MuJoCo then gives the state derivative (``mj_forward``: its mass matrix, bias forces, passive
forces, actuation and constraints: joint limits, ``frictionloss``, ``actuatorfrcrange``); the
project's RK4 integrates it with the failure timing of :mod:`simulate.loop`. ``mujoco`` is
imported lazily.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from ..mjspec import (add_chain, add_inertial_body, full_mass_matrix, import_mujoco,
                      set_joint_extras)
from ..model_error import payload_params
from .plant import Plant, joint_of_actuator

__all__ = ["MujocoPlant", "description_file", "import_mujoco", "agreement", "mujoco_spec"]

def description_file(desc):
    """The MJCF or URDF file a description was read from (a wrapper's ``mjcf``/``urdf``), or
    ``None`` for a DH table (MuJoCo then gets the chain built from the description,
    :func:`simulate.mjspec.add_chain`).

    Raises
    ------
    ValueError
        For a xacro file.
    """
    from derive.sources import REPO_ROOT

    path = Path(desc.source)
    path = path if path.is_absolute() else REPO_ROOT / path
    if path.suffix.lower() in (".yaml", ".yml"):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        key = next((k for k in ("mjcf", "urdf") if isinstance(doc, dict) and k in doc), None)
        if key is None:
            return None
        path = path.parent / doc[key]
    if path.suffix.lower() == ".xacro":
        raise ValueError(f"{path.name}: plant: mujoco reads MJCF and URDF files, not xacro "
                         "(expand it to URDF first)")
    return path


def _file_spec(desc, path: Path):
    """The MjSpec of the robot's own file, changed as the module docstring says, and each
    link's body with the link frame in it: ``[(MjsBody, (4, 4)), ...]``."""
    mujoco = import_mujoco()
    spec = mujoco.MjSpec.from_file(str(path))
    chain = {j.name: j for j in desc.joints}
    for elem in [*spec.actuators, *spec.tendons, *spec.equalities]:
        spec.delete(elem)
    for joint in list(spec.joints):
        if joint.name not in chain:
            spec.delete(joint)
    links = []
    for k, joint in enumerate(desc.joints):
        mj_joint = spec.joint(joint.name)
        set_joint_extras(mj_joint, joint.extras)
        frame = np.eye(4)
        frame[:3, 3] = mj_joint.pos  # MJCF: link frame at the anchor, body axes (docs/mjcf.md)
        later = desc.joints[k + 1:k + 2]
        shared = bool(later) and spec.joint(later[0].name).parent.name == mj_joint.parent.name
        links.append((mj_joint.parent, None if shared else frame))
    return spec, links


def _dh_spec(desc):
    """An MjSpec of a DH table's arm, built from the description (link frame = body frame)."""
    mujoco = import_mujoco()
    spec = mujoco.MjSpec()
    bodies, _ = add_chain(spec, desc)
    return spec, [(b, np.eye(4)) for b in bodies]


def _add_model_error(links, desc, tp: dict) -> None:
    """Bodies for ``true_parameters``' ``payload`` and ``links`` (simulate/model_error.py),
    welded to the links' bodies: a payload as given, a link mass factor ``F > 1`` as a body
    of ``(F - 1)`` times the link's standard parameters."""
    n = desc.n

    def body_of(link: int, field: str):
        body, frame = links[link - 1]
        if frame is None:
            raise ValueError(f"true_parameters.{field}: link {link} shares its MuJoCo body "
                             "with the next joint; put the body on the body's last link")
        return body, frame

    for link, entry in (tp.get("links") or {}).items():
        factor = float(entry["mass"])
        if factor < 1.0:
            raise ValueError(f"true_parameters.links.{link}: plant: mujoco adds the extra mass "
                             f"as a body, so the factor must be >= 1 (got {factor:g})")
        body, frame = body_of(link, f"links.{link}")
        add_inertial_body(body, f"link{link}_extra", (factor - 1.0) *
                          np.asarray(desc.joints[link - 1].inertial, dtype=float), frame)
    if "payload" in tp:
        p = tp["payload"]
        body, frame = body_of(int(p.get("link", n)), "payload")
        add_inertial_body(body, "payload", payload_params(p["mass"], p["com"], p.get("inertia")),
                          frame)


def mujoco_spec(desc, true_parameters=None):
    """The MjSpec of the arm MuJoCo simulates (module docstring), with the model error of
    ``true_parameters`` (``payload``, ``links``) as added bodies."""
    mujoco = import_mujoco()
    path = description_file(desc)
    spec, links = _dh_spec(desc) if path is None else _file_spec(desc, path)
    _add_model_error(links, desc, true_parameters or {})
    for joint in desc.joints:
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
    true_parameters : dict, optional
        The scenario's ``true_parameters`` (``payload`` and ``links`` become bodies).

    Attributes
    ----------
    model, data : mujoco.MjModel, mujoco.MjData
    """

    def __init__(self, desc, true_parameters=None):
        self.mj = import_mujoco()
        self.model = mujoco_spec(desc, true_parameters).compile()
        self.data = self.mj.MjData(self.model)
        self.actuators = tuple(int(m) for m in desc.actuators)
        self.n, self.n_act = desc.n, sum(self.actuators)
        self.dynamics = None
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
        return full_mass_matrix(self.model, self.data)[np.ix_(self.dof, self.dof)]

    def bias(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """MuJoCo's ``qfrc_bias`` ``C(q, qd) qd + g(q)`` (n,)."""
        self._set(q, qd)
        return self.data.qfrc_bias[self.dof].copy()


def agreement(plant: MujocoPlant, package, states: int = 5, seed: int = 0,
              theta=None) -> dict:
    """Largest differences of MuJoCo's mass matrix and bias forces from the generated model's
    ``inertia`` and ``coriolis qd + gravity`` at ``theta`` (default the package's ``THETA``;
    the run passes its true parameters, which a payload's bodies change) at random states
    (``q``, ``qd`` uniform in [-1, 1] rad | m and rad/s | m/s):
    ``{"mass_matrix": ..., "bias": ..., "states": n}``."""
    rng = np.random.default_rng(seed)
    th = np.asarray(package.THETA if theta is None else theta, dtype=float)
    dm = db = 0.0
    for _ in range(states):
        q, qd = rng.uniform(-1.0, 1.0, (2, plant.n))
        dm = max(dm, float(np.abs(plant.mass_matrix(q) - package.inertia(q, th)).max()))
        ours = package.coriolis(q, qd, th) @ qd + package.gravity(q, th)
        db = max(db, float(np.abs(plant.bias(q, qd) - ours).max()))
    return {"mass_matrix": dm, "bias": db, "states": states}
