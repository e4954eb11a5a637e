"""The cooperative controller's default saturation and its anti-windup (docs/cooperative.md,
"Torque and speed limits").

- The generated package carries the arms' effort limits (the joint's, and a per-actuator one
  where an arm drives the joint with one actuator of a stated limit), and the generated class
  and the oracle saturate at them by default, with the same numbers; where a description
  states none, both apply the protective rule (five single-failure torque scales).
- Anti-windup: while an actuator's last unsaturated command is beyond its limit and
  ``s_j = E_(j) r`` would push it further out, its gradient terms are held, in the C
  controller and in the oracle alike.
"""

from __future__ import annotations

import logging
import shutil

import numpy as np
import pytest

import codegen
import derive
from derive.system import load_system
from reference.cooperative_controller import NumpyCooperativeController, ReferenceSystemModel
from tests.limited_system import limited_system

logging.getLogger("derive.system").setLevel(logging.ERROR)
CC = shutil.which("cc")


@pytest.fixture(scope="module")
def pkg(generated_package):
    return codegen.load(generated_package("dual_planar3"))


@pytest.fixture(scope="module")
def ref_model():
    model = derive.load("dual_planar3")
    ref = ReferenceSystemModel(load_system("dual_planar3"))
    ref.base = {"base_columns": list(model.base.independent), "base_map": model.base.K}
    return ref


@pytest.fixture(scope="module")
def limited(tmp_path_factory):
    """``(package, reference model)`` of the system with effort limits."""
    from codegen.pipeline import generate
    root = tmp_path_factory.mktemp("limited")
    path = limited_system(root / "robots")
    model = derive.load(str(path))
    generate(model, root / "pkg" / model.name)
    ref = ReferenceSystemModel(load_system(str(path)))
    ref.base = {"base_columns": list(model.base.independent), "base_map": model.base.K}
    return codegen.load(root / "pkg" / model.name), ref


def _reference(ref_model):
    x0 = np.asarray(ref_model.system.object_pose, dtype=float)
    return x0 + np.outer(np.sin(np.linspace(0, 6, 9)), [0.05, -0.04, 0.1])


def _single_failure_scale(model, ref) -> np.ndarray:
    """Largest |P_k Y_x θ| per actuator over no failure and every single one, along ``ref``
    (the rule's torque scale, computed here from the projections' definition)."""
    nm = model.N_JOINTS
    masks = np.vstack([np.ones(nm), 1.0 - np.eye(nm)])
    out, q = np.zeros(nm), None
    for xc in ref:
        q = model.ik(xc, q)
        E = np.asarray(model.E(xc, q), dtype=float)
        w = np.asarray(model.task_regressor(xc, np.zeros(3), q, np.zeros(3), np.zeros(3)),
                       dtype=float) @ np.asarray(model.THETA, dtype=float)
        for h in masks:
            Eb = E * h[:, None]
            out = np.maximum(out, np.abs(Eb @ np.linalg.solve(Eb.T @ Eb, w)))
    return out


def test_package_carries_the_arms_effort_limits(limited):
    package, ref = limited
    np.testing.assert_array_equal(package.EFFORT_LIMITS, [120.0, 60.0, np.inf] * 2)
    assert package.ACTUATOR_EFFORT == ([100.0], None, None) * 2
    np.testing.assert_array_equal(package.VELOCITY_LIMITS, [2.0, 2.0, 2.0] * 2)
    np.testing.assert_array_equal(ref.VELOCITY_LIMITS, package.VELOCITY_LIMITS)
    np.testing.assert_array_equal(ref.EFFORT_LIMITS, package.EFFORT_LIMITS)
    assert ref.ACTUATOR_EFFORT == list(package.ACTUATOR_EFFORT)


def test_default_saturation_at_the_stated_limits_in_package_and_oracle(limited):
    """Stated limits where given (the per-actuator one first), five single-failure torque
    scales where not; the generated class and the oracle alike."""
    package, ref = limited
    x = _reference(ref)
    c = package.CooperativeController(dt=1e-3, reference=x)
    o = NumpyCooperativeController(ref, dt=1e-3, reference=x, **ref.base)
    scale = _single_failure_scale(ref, x)
    want = np.array([100.0, 60.0, 5.0 * scale[2], 100.0, 60.0, 5.0 * scale[5]])
    np.testing.assert_allclose(o.u_max, want, rtol=1e-9)
    np.testing.assert_allclose(c.u_max, o.u_max, rtol=1e-9)
    np.testing.assert_allclose(c.p_max, c.u_max, rtol=1e-12)    # ρ̂ box at the saturation
    off = package.CooperativeController(dt=1e-3, reference=x, u_max=None)
    assert np.all(np.isinf(off.u_max))
    assert NumpyCooperativeController(ref, dt=1e-3, reference=x, u_max=None,
                                      **ref.base).u_max is None


def _beta_at_rest(model, x, vmax) -> float:
    """The largest task-space error rate that moves no joint faster than half its limit
    ``vmax`` ``(nm,)`` along the samples ``x`` of a reference at rest."""
    beta, q = np.inf, None
    for xc in x:
        q = model.ik(xc, q)
        beta = min(beta, float(np.min(0.5 * vmax / np.sum(np.abs(model.E(xc, q)), axis=1))))
    return beta


def test_default_velocity_limited_error_from_the_arms_velocity_limits(limited):
    """Where the arms state velocity limits: e_limit = β / λ with β the largest task-space
    error rate that moves no joint faster than half its limit (the reference here is at rest:
    β = min 0.5 v_max,j / Σ_c |E_jc|), in the generated class and the oracle alike."""
    package, ref = limited
    x = _reference(ref)
    c = package.CooperativeController(dt=1e-3, reference=x)
    o = NumpyCooperativeController(ref, dt=1e-3, reference=x, **ref.base)
    np.testing.assert_allclose(o.e_limit, _beta_at_rest(ref, x, np.full(6, 2.0)) / o.lam,
                               rtol=1e-9)
    np.testing.assert_allclose(c.e_limit, o.e_limit, rtol=1e-9)
    assert o.e_limit.shape == (3,) and np.all(o.e_limit < 0.01)


def test_default_velocity_limited_error_without_stated_limits(pkg, ref_model):
    """dual_planar3 states no velocity limits: the concurrent rule's v_default (2 rad/s,
    ``concurrent_gains.RULE``, the one constant) for every joint, equal in the generated class
    and the oracle; ``e_limit=None`` turns it off in both."""
    from runtime.concurrent_gains import RULE
    from runtime.cooperative_gains import joint_velocity_limits
    assert RULE["v_default"] == 2.0
    assert np.all(np.isinf(pkg.VELOCITY_LIMITS))
    np.testing.assert_array_equal(joint_velocity_limits(pkg), np.full(6, RULE["v_default"]))
    np.testing.assert_array_equal(joint_velocity_limits(ref_model), joint_velocity_limits(pkg))
    x = _reference(ref_model)
    c = pkg.CooperativeController(dt=1e-3, reference=x)
    o = NumpyCooperativeController(ref_model, dt=1e-3, reference=x, **ref_model.base)
    want = _beta_at_rest(ref_model, x, np.full(6, RULE["v_default"])) / o.lam
    np.testing.assert_allclose(o.e_limit, want, rtol=1e-9)
    np.testing.assert_allclose(c.e_limit, o.e_limit, rtol=1e-9)
    assert np.all(np.isinf(pkg.CooperativeController(dt=1e-3, reference=x,
                                                      e_limit=None).e_limit))
    assert NumpyCooperativeController(ref_model, dt=1e-3, reference=x, e_limit=None,
                                      **ref_model.base).e_limit is None


def test_shipped_system_saturates_by_default_at_the_protective_rule(pkg, ref_model):
    """dual_planar3 states no effort limits: five single-failure torque scales, equal in the
    package and the oracle (before issue 18 the default was no saturation at all)."""
    x = _reference(ref_model)
    c = pkg.CooperativeController(dt=1e-3, reference=x)
    o = NumpyCooperativeController(ref_model, dt=1e-3, reference=x, **ref_model.base)
    assert np.all(np.isinf(pkg.EFFORT_LIMITS))
    np.testing.assert_allclose(o.u_max, 5.0 * _single_failure_scale(ref_model, x), rtol=1e-9)
    np.testing.assert_allclose(c.u_max, o.u_max, rtol=1e-9)
    assert np.all(c.u_max < 200.0)


def _held(c, xc, xcd, q, ref) -> np.ndarray:
    """Actuators whose last unsaturated command is beyond its limit in the direction
    ``s_j = E_(j) r`` pushes (the anti-windup condition; ``r`` with the velocity-limited
    error)."""
    E = np.asarray(c._pkg.E(xc, q), dtype=float)
    e = np.clip(xc - ref[0], -c.e_limit, c.e_limit)       # the velocity-limited error
    s = E @ ((xcd - ref[1]) + c.lam * e)
    u = c._views["u_last"]
    return ((u >= c.u_max) & (s < 0)) | ((u <= -c.u_max) & (s > 0))


@pytest.mark.parametrize("backend", ["c", "numpy"])
def test_anti_windup_holds_a_saturated_actuators_adaptation(pkg, ref_model, backend):
    """After a step saturated far beyond u_max, the rates of the actuators pushed further
    out are zero (the leakages off), the others' are not, and the oracle agrees; without
    saturation none is held."""
    if backend == "c" and CC is None:
        pytest.skip("no C compiler")
    x0 = np.asarray(ref_model.system.object_pose, dtype=float)
    # e_limit off: the random states' full errors drive every command beyond u_max
    opts = dict(dt=1e-3, xc0=x0, sigma=0.0, theta_leak=0.0, K_leak=0.0, max_failures=1,
                u_max=np.full(6, 0.5), theta0=0.7 * pkg.THETA, e_limit=None)
    c = pkg.CooperativeController(**opts)
    if backend == "numpy":
        c._c = None
        c._library = None
        c._compiled = lambda: False
        c._kernels = [(k["name"], [(o_, compile(code, f"<{o_}>", "eval"), axes)
                                   for o_, code, axes in k["outputs"]])
                      for k in c._cfg["kernels"]]
    o = NumpyCooperativeController(ref_model, **ref_model.base, **opts)
    rng = np.random.default_rng(5)
    held_any, free_any = False, False
    for _ in range(6):
        xc = x0 + rng.uniform(-1, 1, 3) * [0.05, 0.05, 0.1]
        q = ref_model.ik(xc)
        xcd, ref = rng.normal(size=3) * 0.2, (x0, np.zeros(3), np.zeros(3))
        np.testing.assert_allclose(c.step(xc, xcd, q, *ref), o.step(xc, xcd, q, *ref),
                                   rtol=1e-9, atol=1e-9)
        assert np.all(np.abs(c._views["u_last"]) > 0.5)          # every command saturated
        np.testing.assert_allclose(c._views["u_last"], o._u_last, rtol=1e-9, atol=1e-9)
        xc2 = xc + rng.normal(size=3) * 1e-3
        held = _held(c, xc2, xcd, q, ref)
        u, *rates = c.rhs(xc2, xcd, q, *ref)
        for a, b in zip(rates, o.rhs(xc2, xcd, q, *ref)):
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12)
        moving = np.array([max(np.max(np.abs(r[j])) for r in rates) > 0 for j in range(6)])
        np.testing.assert_array_equal(moving, ~held)
        held_any |= bool(np.any(held))
        free_any |= bool(np.any(~held))
    assert held_any and free_any
    plain = pkg.CooperativeController(**{**opts, "u_max": None})
    plain.step(xc, xcd, q, *ref)
    assert all(np.max(np.abs(r[j])) > 0 for r in plain.rhs(xc2, xcd, q, *ref)[1:]
               for j in range(6))


def test_anti_windup_keeps_the_estimates_from_winding_up(pkg, ref_model):
    """On the task-space model from a start 2 cm and 0.03 rad off the reference, with a limit
    that holds every actuator saturated for a while: without the anti-windup rule (the oracle
    with its condition never true) the estimates move further from their initial values."""
    x0 = np.asarray(ref_model.system.object_pose, dtype=float)
    ref = (x0, np.zeros(3), np.zeros(3))
    opts = dict(dt=1e-3, xc0=x0, max_failures=1, u_max=np.full(6, 25.0))
    drift = {}
    for name, hold in (("held", True), ("wound", False)):
        o = NumpyCooperativeController(ref_model, **ref_model.base, **opts)
        if not hold:
            o._u_last = np.zeros(6)
            o.__class__ = type("NoWindup", (NumpyCooperativeController,),
                               {"step": _step_without_windup})
        xc, xcd = x0 + np.array([0.02, -0.015, 0.03]), np.zeros(3)
        q, sat = ref_model.ik(xc), 0
        for _ in range(300):
            u = o.step(xc, xcd, q, *ref)
            sat += int(np.any(np.abs(u) >= 25.0))
            xcdd = ref_model.task_forward_dynamics(xc, xcd, q, u)
            xcd = xcd + 1e-3 * xcdd
            xc = xc + 1e-3 * xcd
            q = ref_model.ik(xc, q)
        assert sat > 20
        drift[name] = float(np.max(np.abs(o.theta_hat - o._theta0)))
    assert drift["held"] < 0.8 * drift["wound"], drift


def _step_without_windup(self, *args):
    """The oracle's step with the anti-windup condition never true (the last command kept
    at zero)."""
    u = NumpyCooperativeController.step(self, *args)
    self._u_last = np.zeros(self.nm)
    return u
