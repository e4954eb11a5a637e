"""Function specs and metadata of a cooperating system: what code generation receives.

Units: task coordinates m and rad (``x, y[, z]`` m; angles rad), their rates per second;
joints as for single robots (rad | m); torques N m | N. Matrices are column-major in C.
``q`` and ``tau`` stack every arm's joints arm-major. See docs/cooperative.md.
"""

from __future__ import annotations

import numpy as np

from derive.contract import PackageMetadata
from derive.program import Arg, FunctionSpec

__all__ = ["build_system_specs", "build_system_metadata", "SYSTEM_SPEC_ORDER"]

#: Generation order of the system functions.
SYSTEM_SPEC_ORDER = ("E", "E_dot", "task_inertia", "task_coriolis", "task_gravity",
                     "task_regressor", "task_base_regressor", "task_forward_dynamics",
                     "grasp_frames", "tool_frames", "tool_jacobians")


def build_system_specs(model) -> list:
    """The :class:`FunctionSpec` list of a :class:`~derive.system.model.SystemModel`."""
    s = model.desc
    nc, nm, p, pb = s.n_c, s.n_joints, s.n_params, model.base.count
    coords = "x, y, phi" if s.task == "planar" else "x, y, z, roll, pitch, yaw"
    xc = Arg("xc", (nc, 1), f"object pose ({coords}), world frame", "m | rad")
    xcd = Arg("xcd", (nc, 1), "rates of xc", "m/s | rad/s")
    q = Arg("q", (nm, 1), "every arm's joint positions, arm-major, on the closure", "rad | m")
    th = Arg("theta", (p, 1), "system parameters: the arms' standard vectors, then the "
                              "object's 10 (order of PARAM_NAMES)", "kg, kg m, kg m^2, ...")
    vx = Arg("vx", (nc, 1), "reference velocity of the task-space regressor", "m/s | rad/s")
    vxd = Arg("vxd", (nc, 1), "derivative of vx", "m/s^2 | rad/s^2")
    tau = Arg("tau", (nm, 1), "joint torques, arm-major", "N m | N")
    table = {
        "E": ("Closure map E = [E_1; ...; E_m], E_i = J_i^-1 A_i: joint rates per object rate.",
              [xc, q], [Arg("E", (nm, nc), "qd = E xcd", "mixed")]),
        "E_dot": ("Time derivative of E along xcd.", [xc, xcd, q],
                  [Arg("E_dot", (nm, nc), "dE/dt", "mixed")]),
        "task_inertia": ("Task-space inertia D(xc) = sum E_i^T D_i E_i + D_o.", [xc, q, th],
                         [Arg("D", (nc, nc), "symmetric positive definite", "kg | kg m^2")]),
        "task_coriolis": ("Task-space Coriolis matrix C = sum (E_i^T C_i E_i + E_i^T D_i "
                          "Edot_i) + C_o; dD/dt - 2C is skew-symmetric.", [xc, xcd, q, th],
                          [Arg("C", (nc, nc), "Christoffel form", "mixed")]),
        "task_gravity": ("Task-space gravity g = sum E_i^T g_i + g_o.", [xc, q, th],
                         [Arg("g", (nc, 1), "generalised gravity force", "N | N m")]),
        "task_regressor": ("Task-space regressor: Y theta = D vxd + C vx + g.",
                           [xc, xcd, q, vx, vxd], [Arg("Y", (nc, p), "regressor", "mixed")]),
        "task_base_regressor": ("Task-space base regressor: Yb theta_b = Y theta with theta_b = "
                                "BASE_MAP theta (the independent columns of Y).",
                                [xc, xcd, q, vx, vxd],
                                [Arg("Yb", (nc, pb), "base regressor", "mixed")]),
        "task_forward_dynamics": ("Object acceleration xcdd = D^-1 (E^T tau - C xcd - g).",
                                  [xc, xcd, q, tau, th],
                                  [Arg("xcdd", (nc, 1), "acceleration of xc",
                                       "m/s^2 | rad/s^2")]),
        "grasp_frames": ("World poses the arms' tool frames take at xc (homogeneous 4x4 each).",
                        [xc], [Arg(f"T{i + 1}", (4, 4), f"world <- tool frame of arm {i + 1}",
                                   "m") for i in range(s.n_arms)]),
        "tool_frames": ("World poses of the arms' tool frames at joint positions q (forward "
                       "kinematics of each mounted arm; inverse kinematics uses it).", [q],
                       [Arg(f"T{i + 1}", (4, 4), f"world <- tool frame of arm {i + 1}", "m")
                        for i in range(s.n_arms)]),
        "tool_jacobians": ("Each arm's tool Jacobian, world frame, the task's rows (planar: "
                           "v_x, v_y, omega_z; spatial: [v; omega]).", [q],
                           [Arg(f"J{i + 1}", (nc, a.n), f"tool Jacobian of arm {i + 1}",
                                "m/rad | 1") for i, a in enumerate(s.arms)]),
    }
    progs = model.programs
    return [FunctionSpec(name, *table[name], progs[name]) for name in SYSTEM_SPEC_ORDER]


def _joint_limits(joint) -> dict:
    """One joint's limits for ``params.json``: the description's, and ``actuator_effort``
    (one value) when the arm drives the joint with one actuator of a stated limit. A joint
    of an arm with several actuators per joint is one actuator of the system, limited by
    the joint's ``effort``."""
    out = {k: float(v) for k, v in sorted(joint.limits.items())}
    if joint.actuators == 1 and joint.actuator_effort:
        out["actuator_effort"] = [float(joint.actuator_effort[0])]
    return out


def build_system_metadata(model) -> PackageMetadata:
    """The package record of a system: its joints arm-major, the task-space base parameters."""
    from derive.system.latex import latex_names

    s, base = model.desc, model.base
    names = latex_names(model)
    joints = [j for a in s.arms for j in a.description.joints]
    q0 = np.concatenate([a.q0 if a.q0 is not None else np.zeros(a.n) for a in s.arms])
    return PackageMetadata(
        robot=s.name, n=s.n_joints, convention=f"cooperating system, {s.task} task",
        source=s.source.replace("\\", "/").rsplit("/", 1)[-1],
        joint_names=[f"arm{i + 1}_{j.name}" for i, a in enumerate(s.arms)
                     for j in a.description.joints],
        joint_types=[j.type for j in joints], actuators=[1] * s.n_joints,
        gravity=[float(x) for x in s.gravity], param_names=list(s.param_names),
        param_latex=[names[t] for t in model.theta], theta=[float(x) for x in s.theta],
        base_param_names=list(base.names), base_map=[[float(x) for x in r] for r in base.K],
        base_param_expressions=base.expression_strings(),
        limits=[_joint_limits(j) for j in joints],
        theta_base=[float(x) for x in base.K @ s.theta], notes=s.notes,
        system={"task": s.task, "n_task": s.n_c, "n_arms": s.n_arms,
                "arm_joints": list(s.arm_joints),
                "arm_robots": [a.description.name for a in s.arms], "rows": list(model.rows),
                "object_pose": [float(x) for x in s.object_pose],
                "q0": [float(x) for x in q0], "max_failures": int(s.max_failures)})
