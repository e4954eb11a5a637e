"""Function specs and metadata of a model: what code generation receives from derive/.

Units per joint type: revolute joints in rad, rad/s, rad/s^2, N m; prismatic in m, m/s, m/s^2,
N. Matrices are stored column-major in the generated C (CasADi convention).
"""

from __future__ import annotations


from derive.contract import PackageMetadata
from derive.program import Arg, FunctionSpec

__all__ = ["build_specs", "build_metadata", "SPEC_ORDER"]

#: Generation order of the robot functions.
SPEC_ORDER = ("fk", "jacobian", "inertia", "coriolis", "gravity", "inverse_dynamics",
              "forward_dynamics", "regressor", "base_regressor")


def build_specs(model) -> list:
    """The :class:`FunctionSpec` list of ``model``, in :data:`SPEC_ORDER`."""
    n, p = model.n, len(model.params)
    pb = model.base.count
    progs = model._numeric_programs
    pos = Arg("q", (n, 1), "joint positions", "rad | m")
    vel = Arg("qd", (n, 1), "joint velocities", "rad/s | m/s")
    acc = Arg("qdd", (n, 1), "joint accelerations", "rad/s^2 | m/s^2")
    th = Arg("theta", (p, 1), "standard dynamic parameters, order of PARAM_NAMES",
             "kg, kg m, kg m^2, ...")
    v = Arg("v", (n, 1), "reference velocity of the Slotine-Li regressor", "rad/s | m/s")
    vd = Arg("vd", (n, 1), "derivative of v", "rad/s^2 | m/s^2")
    tau = Arg("tau", (n, 1), "joint torques / forces", "N m | N")
    table = {
        "fk": ("Tool pose in the world frame, homogeneous 4x4.",
               [pos], [Arg("T", (4, 4), "world <- tool homogeneous transform", "m")]),
        "jacobian": ("Geometric Jacobian of the tool-frame origin in world coordinates, rows "
                     "[linear velocity; angular velocity].",
                     [pos], [Arg("J", (6, n), "tool Jacobian", "m/rad | 1")]),
        "inertia": ("Joint-space inertia matrix D(q), symmetric positive definite.",
                    [pos, th], [Arg("D", (n, n), "inertia matrix", "kg m^2 | kg")]),
        "coriolis": ("Coriolis/centrifugal matrix C(q, qd), Christoffel form: dD/dt - 2C is "
                     "skew-symmetric.",
                     [pos, vel, th], [Arg("C", (n, n), "Coriolis matrix", "N m s")]),
        "gravity": ("Gravity torques g(q) = dP/dq.",
                    [pos, th], [Arg("g", (n, 1), "gravity torques", "N m | N")]),
        "inverse_dynamics": ("Inverse dynamics tau = D qdd + C qd + g + joint friction terms.",
                             [pos, vel, acc, th], [tau]),
        "forward_dynamics": ("Forward dynamics qdd = D^-1 (tau - C qd - g - friction), by an "
                             "unrolled LDL^T factorisation.",
                             [pos, vel, tau, th], [acc]),
        "regressor": ("Slotine-Li regressor: Y(q, qd, v, vd) theta = D vd + C v + g + friction.",
                      [pos, vel, v, vd], [Arg("Y", (n, p), "regressor", "mixed")]),
        "base_regressor": ("Base regressor: Yb theta_b = Y theta with theta_b = BASE_MAP theta.",
                           [pos, vel, v, vd], [Arg("Yb", (n, pb), "base regressor", "mixed")]),
    }
    specs = []
    for name in SPEC_ORDER:
        doc, ins, outs = table[name]
        specs.append(FunctionSpec(name, doc, ins, outs, progs[name]))
    return specs


def build_metadata(model) -> PackageMetadata:
    """The package metadata of the model (names, nominal values, base parameters)."""
    from derive.symbols import param_latex

    desc = model.desc
    base = model.base
    return PackageMetadata(
        robot=desc.name,
        n=desc.n,
        convention=desc.convention,
        source=desc.source.replace("\\", "/").rsplit("/", 1)[-1],
        notes=desc.notes,
        joint_names=[j.name for j in desc.joints],
        joint_types=[j.type for j in desc.joints],
        actuators=list(desc.actuators),
        gravity=[float(x) for x in desc.gravity],
        param_names=model.param_names,
        param_latex=[param_latex(nm) for nm in model.param_names],
        theta=[float(x) for x in model.theta_nominal],
        base_param_names=list(base.names),
        base_map=[[float(x) for x in row] for row in base.K],
        base_param_expressions=base.expression_strings(),
        theta_base=[float(x) for x in base.K @ model.theta_nominal],
        limits=[_limits(j) for j in desc.joints],
        payload=dict(desc.payload) or None,
        uncertainty=desc.uncertainty,
    )


def _limits(joint) -> dict:
    """The joint's limits for ``params.json``, with ``actuator_effort`` (one per actuator,
    N m or N: the description's, else the joint's effort split equally) where limited."""
    out = {k: float(v) for k, v in sorted(joint.limits.items())}
    per = joint.actuator_limits()
    if per is not None:
        out["actuator_effort"] = [float(v) for v in per]
    return out


