"""MuJoCo models built from the project's descriptions (``mujoco.MjSpec``), for both kinds.

What the MuJoCo plants of an arm (:mod:`simulate.arm.mujoco_plant`) and of a cooperating
system (:mod:`simulate.system.mujoco_plant`) share:

- :func:`import_mujoco`, the lazy import with its install hint;
- :func:`add_chain`, an arm as MuJoCo bodies from its :class:`~derive.description.
  RobotDescription` (a DH table has no file MuJoCo could read): body ``i`` carries link
  ``i``'s frame, so ``T_{i-1,i}(q) = pre_i M(axis_i, q_i) post_i`` becomes the body pose
  ``pre_i post_i`` with the joint at ``post_i^-1``'s origin along ``R_post^T axis_i``;
- :func:`add_inertial_body`, a rigid body given by 10 standard parameters (about the origin of
  the frame it is fixed to, docs/conventions.md) welded to a MuJoCo body: how a payload or a
  heavier link is put into the plant (simulate/model_error.py's structural error, never by
  editing the generated model);
- :func:`full_mass_matrix`, ``mj_fullM`` across MuJoCo versions, and :func:`quat`.
"""

from __future__ import annotations

import numpy as np

from derive.description import com_from_standard_params

__all__ = ["import_mujoco", "add_chain", "add_inertial_body", "set_inertial", "full_mass_matrix",
           "quat", "set_joint_extras", "EXTRA_ATTRIBUTES"]

#: Description extras (derive.description.EXTRA_PARAM_KINDS) and their MuJoCo joint attributes.
EXTRA_ATTRIBUTES = {"Ia": "armature", "fv": "damping", "fc": "frictionloss"}
#: Mass (kg) and principal inertia (kg m^2) below which MuJoCo's compiler refuses a moving body;
#: a link of zero mass (PUMA 560's first) gets this much (its contribution is below 1e-12).
_FLOOR = 1e-12


def import_mujoco():
    """The ``mujoco`` module, or an ImportError saying how to install it."""
    try:
        import mujoco
    except ImportError:
        raise ImportError("plant: mujoco needs the mujoco package; install it with 'pip "
                          "install mujoco' (or pip install -e '.[mujoco]')") from None
    return mujoco


def quat(R) -> np.ndarray:
    """MuJoCo quaternion ``(w, x, y, z)`` of a rotation matrix ``R`` (3, 3)."""
    mujoco = import_mujoco()
    out = np.zeros(4)
    mujoco.mju_mat2Quat(out, np.ascontiguousarray(R, dtype=float).reshape(9))
    return out


def set_inertial(body, params, spin_axis=None) -> bool:
    """Give a MuJoCo body (MjsBody) the rigid body of 10 standard parameters ``params``
    (``[m, m c, I about the body origin]``, body frame; kg, kg m, kg m^2).

    ``spin_axis`` (3,): the body only ever turns about this fixed axis (the first link of an
    arm on a fixed base), so only its inertia about that axis acts; where the inertia about the
    COM breaks MuJoCo's triangle inequality (PUMA 560's first link states only ``Iyy``), the
    axes perpendicular to it get that much more, which changes no torque. A massless body
    gets :data:`_FLOOR` kg (MuJoCo refuses a moving body without mass). Returns whether the
    inertia still breaks the triangle inequality (no rigid body has it; MuJoCo's
    ``balanceinertia`` then changes it, so the plant differs from the description there).
    """
    m, c, Ic = com_from_standard_params(np.asarray(params, dtype=float))
    m = max(m, _FLOOR)
    lam = np.linalg.eigvalsh(Ic)
    if spin_axis is not None and lam[0] + lam[1] < lam[2] * (1 - 1e-9):
        a = np.asarray(spin_axis, dtype=float) / np.linalg.norm(spin_axis)
        Ic = Ic + (a @ Ic @ a) * (np.eye(3) - np.outer(a, a))
    if np.linalg.eigvalsh(Ic)[0] < _FLOOR:
        Ic = Ic + _FLOOR * np.eye(3)
    body.explicitinertial = True
    body.mass, body.ipos = float(m), np.asarray(c, dtype=float)
    body.fullinertia = [Ic[0, 0], Ic[1, 1], Ic[2, 2], Ic[0, 1], Ic[0, 2], Ic[1, 2]]
    lam = np.linalg.eigvalsh(Ic)
    return bool(lam[0] + lam[1] < lam[2] * (1 - 1e-9))


def add_inertial_body(parent, name: str, params, frame=None):
    """A jointless child of ``parent`` carrying the rigid body ``params`` (10 standard
    parameters about the origin of ``frame``, axes of ``frame``); ``frame`` (4, 4) is that
    frame in ``parent``'s (default the same). MuJoCo welds it to ``parent``."""
    T = np.eye(4) if frame is None else np.asarray(frame, dtype=float)
    body = parent.add_body(name=name, pos=T[:3, 3], quat=quat(T[:3, :3]))
    set_inertial(body, params)
    return body


def set_joint_extras(mj_joint, extras: dict) -> None:
    """A MuJoCo joint's ``armature``, ``damping``, ``frictionloss`` from a description joint's
    extras (0 where absent); mujoco >= 3.4 keeps damping as polynomial coefficients."""
    for kind, attr in EXTRA_ATTRIBUTES.items():
        value = float(extras.get(kind, 0.0))
        if np.ndim(getattr(mj_joint, attr)):
            coefficients = np.zeros(np.shape(getattr(mj_joint, attr)))
            coefficients[0] = value
            setattr(mj_joint, attr, coefficients)
        else:
            setattr(mj_joint, attr, value)


def add_chain(spec, desc, base=None, prefix: str = "") -> tuple:
    """Arm ``desc`` as a chain of MuJoCo bodies in the world of ``spec`` (module docstring).

    Parameters
    ----------
    spec : MjSpec
        The model; its compiler's ``balanceinertia`` is set when a link's inertia is not that
        of a rigid body (:func:`set_inertial`).
    desc : RobotDescription
        Kinematics (``pre``, ``axis``, ``post``, symbols valued), ``base``, link parameters
        and joint extras; joint ``j`` of MuJoCo is named ``prefix + joint name``.
    base : (4, 4) array_like, optional
        ``parent`` <- the frame the description is written in (default identity); the chain
        starts at ``base @ desc.base``.
    prefix : str
        Prefix of every body and joint name (``"arm1_"``), so several arms fit in one model.

    Returns
    -------
    bodies : list of MjsBody
        Body ``i`` carries link ``i`` (its frame is the link frame).
    balanced : list of str
        Joints whose link inertia MuJoCo's ``balanceinertia`` changes (PUMA 560's third).
    """
    mujoco = import_mujoco()
    T = (np.eye(4) if base is None else np.asarray(base, dtype=float)) @ \
        np.array(desc.numeric().base, dtype=float)
    frame0 = spec.worldbody.add_body(name=f"{prefix}frame0", pos=T[:3, 3], quat=quat(T[:3, :3]))
    bodies, balanced, body = [], [], frame0
    for joint, (pre, axis, post) in zip(desc.joints, desc.transforms_numeric()):
        T0, Pinv = pre @ post, np.linalg.inv(post)
        body = body.add_body(name=f"{prefix}link_{joint.name}", pos=T0[:3, 3],
                             quat=quat(T0[:3, :3]))
        kind = mujoco.mjtJoint.mjJNT_HINGE if joint.is_revolute else mujoco.mjtJoint.mjJNT_SLIDE
        mj_joint = body.add_joint(name=prefix + joint.name, type=kind, pos=Pinv[:3, 3],
                                  axis=Pinv[:3, :3] @ axis)
        set_joint_extras(mj_joint, joint.extras)
        first = not bodies and joint.is_revolute
        if set_inertial(body, joint.inertial, Pinv[:3, :3] @ axis if first else None):
            balanced.append(joint.name)
        bodies.append(body)
    if balanced:
        spec.compiler.balanceinertia = True
    return bodies, balanced


def full_mass_matrix(model, data) -> np.ndarray:
    """MuJoCo's dense ``M(q)`` (nv, nv) at ``data``'s last ``mj_forward``."""
    mujoco = import_mujoco()
    M = np.zeros((model.nv, model.nv))
    try:
        mujoco.mj_fullM(model, data, M)  # mujoco >= 3.3
    except TypeError:
        mujoco.mj_fullM(model, M, data.qM)
    return M
