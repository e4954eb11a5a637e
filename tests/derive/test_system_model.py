"""The symbolic task-space model, evaluated from its programs, against the numeric reference."""

from __future__ import annotations

import logging
import re

import numpy as np
import pytest
import sympy as sp
import yaml

import derive
import reference.cooperative as rc
from reference.kinematics import tool_jacobian
from derive.system import system_from_dict
from derive.system.model import SystemModel
from tests.shipped import ROBOTS_DIR, SHIPPED_SYSTEMS

logging.getLogger("derive.system").setLevel(logging.ERROR)


def _random_planar_systems(count=3):
    """dual_planar3 with the object pose, grasps and object inertia perturbed."""
    base = yaml.safe_load((ROBOTS_DIR / "dual_planar3.yaml").read_text())
    rng = np.random.default_rng(11)
    out = []
    for k in range(count):
        doc = yaml.safe_load(yaml.safe_dump(base))
        doc["object"]["pose"] = [0.9 + rng.uniform(-0.05, 0.05), 1.1 + rng.uniform(-0.05, 0.05),
                                 float(rng.uniform(-0.1, 0.1))]
        doc["object"]["inertial"] = {"mass": float(rng.uniform(1, 3)),
                                     "com": [float(rng.uniform(-0.05, 0.05)),
                                             float(rng.uniform(-0.02, 0.02)), 0.0],
                                     "inertia": {"ixx": 0.001, "iyy": 0.05, "izz": 0.05}}
        for arm in doc["arms"]:
            arm["grasp"]["xyz"][0] *= float(rng.uniform(0.8, 1.2))
        doc["arms"][0]["grasp"]["rpy"][2] = float(-0.5 + rng.uniform(-0.1, 0.1))
        out.append(system_from_dict(doc, f"<random {k}>", ROBOTS_DIR))
    return out


SYSTEMS = [derive.load(name).desc for name in SHIPPED_SYSTEMS] + _random_planar_systems()


@pytest.mark.parametrize("s", SYSTEMS, ids=[f"{s.name}-{s.source}" for s in SYSTEMS])
def test_symbolic_model_matches_the_reference(s):
    model = SystemModel(s)
    rng = np.random.default_rng(3)
    q = None
    for _ in range(2):
        xc = s.object_pose + rng.uniform(-0.02, 0.02, s.n_c)
        xcd, vx, vxd = (rng.normal(size=s.n_c) * 0.3 for _ in range(3))
        tau = rng.normal(size=s.n_joints) * 5
        q = rc.ik(s, xc, q)
        theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
        got = model.evaluate(xc, xcd, q, theta, vx, vxd, tau)
        tools = model._functions["tool_frames"](q)
        jacs = model._functions["tool_jacobians"](q)
        np.testing.assert_allclose(np.array(tools), rc.grasp_poses(s, xc), atol=1e-10)
        d = rc._data(s)
        for J, ch, sl in zip(jacs, d.chains, d.q_slices):
            np.testing.assert_allclose(J, tool_jacobian(ch, q[sl])[d.rows], atol=1e-12)
        want = {"E": rc.E(s, xc, q), "E_dot": rc.E_dot(s, xc, xcd, q),
                "D": rc.task_inertia(s, xc, q, theta), "C": rc.task_coriolis(s, xc, xcd, q, theta),
                "g": rc.task_gravity(s, xc, q, theta),
                "Y": rc.task_regressor(s, xc, xcd, q, vx, vxd),
                "xcdd": rc.task_forward_dynamics(s, xc, xcd, q, tau, theta),
                "T": rc.grasp_poses(s, xc)}
        for key, ref in want.items():
            np.testing.assert_allclose(got[key], ref, rtol=0, err_msg=key,
                                       atol=1e-9 * max(1.0, np.abs(ref).max()))


def test_specs_name_the_programs_inputs_and_outputs():
    from derive.system.specs import SYSTEM_SPEC_ORDER

    model = derive.load("dual_planar3")
    specs = model.function_specs()
    assert [f.name for f in specs] == list(SYSTEM_SPEC_ORDER)
    for f in specs:
        assert [a.name for a in f.inputs] == [g[0] for g in f.program.inputs], f.name
        assert [a.name for a in f.outputs] == [o[0] for o in f.program.outputs], f.name
        for a, (_, M) in zip(f.outputs, f.program.outputs):
            assert tuple(a.shape) == M.shape, f.name
        for a, (_, group) in zip(f.inputs, f.program.inputs):
            assert a.shape == (len(group), 1), f.name
        # no symbolic inverse anywhere: only the unrolled factorisations divide
        assert not any(e.has(sp.Inverse) for _, e in f.program.assignments)
    meta = model.metadata()
    assert meta.n == 6 and meta.system["n_task"] == 3 and len(meta.theta) == 70
    assert meta.param_names == model.desc.param_names and meta.actuators == [1] * 6
    assert meta.joint_names[:2] == ["arm1_q1", "arm1_q2"] and meta.joint_names[3] == "arm2_q1"


@pytest.mark.parametrize("name", SHIPPED_SYSTEMS)
def test_base_parameters_reproduce_the_regressor(name):
    """Y[:, independent] (K theta) = Y theta at fresh closure states (reference regressor)."""
    model = derive.load(name)
    s, base = model.desc, model.base
    assert 0 < base.count < s.n_params
    rng = np.random.default_rng(21)
    q = None
    for _ in range(3):
        xc = s.object_pose + rng.uniform(-0.03, 0.03, s.n_c)
        xcd, vx, vxd = (rng.normal(size=s.n_c) for _ in range(3))
        q = rc.ik(s, xc, q)
        Y = rc.task_regressor(s, xc, xcd, q, vx, vxd)
        theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
        np.testing.assert_allclose(Y[:, list(base.independent)] @ (base.K @ theta), Y @ theta,
                                   atol=1e-9 * np.abs(Y @ theta).max())


def test_planar_display_matrices():
    model = derive.load("dual_planar3")
    s = model.desc
    xc = s.object_pose + np.array([0.01, -0.02, 0.03])
    q = rc.ik(s, xc)
    E1 = model.E(1)
    subs = dict(zip(model.xc, xc))
    subs.update(zip(model.arm_models[0].symbols.q, q[:3]))
    subs.update(dict(model.arm_models[0].desc.kinematic_symbols))  # l1, l2, l3 kept for display
    num = np.array(E1.xreplace(subs).evalf(), dtype=float)
    np.testing.assert_allclose(num, rc.E(s, xc, q)[:3], atol=1e-12)
    with pytest.raises(ValueError, match="planar"):
        derive.load("dual_puma560").E(1)


@pytest.mark.parametrize("name", SHIPPED_SYSTEMS)
def test_object_terms_and_rendering(name):
    """D_o, C_o, g_o as sympy matrices are the task-space terms of an arm-less system."""
    model = derive.load(name)
    s = model.desc
    rng = np.random.default_rng(8)
    xc = s.object_pose + rng.uniform(-0.02, 0.02, s.n_c)
    xcd = rng.normal(size=s.n_c)
    q = rc.ik(s, xc)
    theta = np.zeros(s.n_params)
    theta[-10:] = s.theta[-10:] * rng.uniform(0.5, 1.5, 10)
    subs = dict(zip(model.xc, xc)) | dict(zip(model.xcd, xcd)) | dict(zip(model.theta, theta))

    def num(M):
        return np.array(M.xreplace(subs).evalf(), dtype=float)

    np.testing.assert_allclose(num(model.D_o), rc.task_inertia(s, xc, q, theta), atol=1e-12)
    np.testing.assert_allclose(num(model.C_o), rc.task_coriolis(s, xc, xcd, q, theta),
                               atol=1e-12)
    np.testing.assert_allclose(num(model.g_o)[:, 0], rc.task_gravity(s, xc, q, theta),
                               atol=1e-12)
    md, tex = model.latex_markdown(), model.latex_tex()
    for title in ("Parameters", "Closure map of arm 1", "Closure map of arm 2", "Object inertia",
                  "Object Coriolis matrix", "Object gravity"):
        assert f"## {title}" in md and title in tex
    assert md.count("$$") % 2 == 0
    assert not re.search(r"_\{[^}]*\}_\{|_[A-Za-z]_\{", md)  # no double subscripts
    assert tex.startswith("\\documentclass") and tex.rstrip().endswith("\\end{document}")


def test_planar_display_totals_match_the_reference():
    model = derive.load("dual_planar3")
    s = model.desc
    rng = np.random.default_rng(9)
    xc = s.object_pose + rng.uniform(-0.02, 0.02, 3)
    xcd = rng.normal(size=3)
    q = rc.ik(s, xc)
    theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
    subs = dict(zip(model.xc, xc)) | dict(zip(model.xcd, xcd)) | dict(zip(model.q, q)) \
        | dict(zip(model.theta, theta))
    for am in model.arm_models:
        subs |= dict(am.desc.kinematic_symbols)
    subs = {k: sp.Float(v) for k, v in subs.items()}

    def num(M):
        f = sp.lambdify(list(subs), M, "numpy", cse=True)
        return np.array(f(*[float(v) for v in subs.values()]), dtype=float)

    np.testing.assert_allclose(num(model.D), rc.task_inertia(s, xc, q, theta), atol=1e-10)
    np.testing.assert_allclose(num(model.g)[:, 0], rc.task_gravity(s, xc, q, theta), atol=1e-9)
    np.testing.assert_allclose(num(model.E_dot(2)), rc.E_dot(s, xc, xcd, q)[3:], atol=1e-10)
    np.testing.assert_allclose(num(model.h(1)), num(model.pi(1)), atol=1e-10)
