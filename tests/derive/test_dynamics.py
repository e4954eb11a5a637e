"""The symbolic model against the independent numeric reference and structural properties.

For random robots (hypothesis: 1-7 joints, revolute and prismatic, both DH conventions, random
inertias, extras, base/tool transforms) and every shipped robot:

- ``D = D^T > 0`` and ``D`` equals the reference CRBA;
- ``Y(q, qd, qd, qdd) theta`` and ``inverse_dynamics`` equal the reference RNEA;
- ``Y(q, qd, v, vd) theta = D vd + C v + g (+ extras)`` with the reference's Christoffel ``C``;
- ``dD/dt - 2 C`` is skew-symmetric; ``g = dP/dq``;
- forward dynamics inverts the reference RNEA; tool pose and Jacobian match;
- ``Y_b theta_b = Y theta`` and ``Y_b`` has full column rank over random states.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import derive
from derive.arm import load_description
from derive.base_params import SIG_DIGITS
from derive.arm.model import Model
from reference import spatial as ref
from reference.finite_diff import gradient
from tests.reference.random_robots import random_theta, robots
from tests.shipped import SHIPPED_ROBOTS

RTOL = 1e-9


def _close(a, b, rtol=RTOL, atol_scale=1.0):
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(1.0, np.abs(b).max()) * atol_scale
    err = np.abs(a - b).max() / scale
    assert err <= rtol, f"relative error {err:.3e} > {rtol:.1e}"


def _states(rng, desc, k=3):
    n = desc.n
    for _ in range(k):
        q = rng.uniform(-np.pi, np.pi, n)
        qd, qdd, v, vd = (rng.uniform(-2, 2, n) for _ in range(4))
        yield q, qd, qdd, v, vd


def check_model(desc, seed=0, k=3, base=True):
    """All properties of the module docstring for one description."""
    model = Model(desc)
    f = {name: model.program(name).lambdify()
         for name in ("fk", "jacobian", "jacobian_dot", "link_poses", "inertia", "coriolis",
                      "gravity", "inverse_dynamics", "forward_dynamics", "regressor")}
    rng = np.random.default_rng(seed)
    chain = ref.as_chain(desc)
    for q, qd, qdd, v, vd in _states(rng, desc, k):
        th = random_theta(rng, desc, physical=True)
        (D,) = f["inertia"](q, th)
        assert np.array_equal(D, D.T)
        assert np.linalg.eigvalsh(D).min() > 0
        _close(D, ref.crba(chain, q, th))
        (tau,) = f["inverse_dynamics"](q, qd, qdd, th)
        tau_ref = ref.rnea(chain, q, qd, qdd, th)
        _close(tau[:, 0], tau_ref)
        (Y,) = f["regressor"](q, qd, qd, qdd)
        _close(Y @ th, tau_ref)
        (Y,) = f["regressor"](q, qd, v, vd)
        _close(Y @ th, ref.rnea_slotine_li(chain, q, qd, v, vd, th), rtol=1e-9)
        (C,) = f["coriolis"](q, qd, th)
        _close(C, ref.coriolis_christoffel(chain, q, qd, th), rtol=1e-9)
        (g,) = f["gravity"](q, th)
        _close(g[:, 0], ref.gravity_torque(chain, q, th))
        _close(g[:, 0], gradient(lambda x: ref.potential_energy(chain, x, th), q), rtol=1e-7)
        # structural: dD/dt - 2C skew, with dD/dt from the reference
        N = ref.inertia_dot(chain, q, qd, th) - 2 * C
        _close(N + N.T, np.zeros_like(N), rtol=1e-7, atol_scale=max(1.0, np.abs(C).max()))
        # generic-theta regressor identity Y theta = D vd + C v + g + extras
        th2 = random_theta(rng, desc, physical=False)
        (D2,) = f["inertia"](q, th2)
        (C2,) = f["coriolis"](q, qd, th2)
        (g2,) = f["gravity"](q, th2)
        extras = ref.joint_extras(chain, qd, v, th2)
        _close(Y @ th2, D2 @ vd + C2 @ v + g2[:, 0] + extras)
        (a,) = f["forward_dynamics"](q, qd, tau_ref, th)
        _close(a[:, 0], qdd, rtol=1e-8)
        (T,) = f["fk"](q)
        _close(T, ref.tool_pose(chain, q))
        (J,) = f["jacobian"](q)
        _close(J, ref.tool_jacobian(chain, q))
        (Jd,) = f["jacobian_dot"](q, qd)
        _close(Jd, ref.tool_jacobian_dot(chain, q, qd), rtol=1e-8)
        poses = f["link_poses"](q)
        for T, T_ref in zip(poses, ref.link_transforms(chain, q)):
            _close(T, T_ref)
    if base:
        bp = model.base
        fb = model.program("base_regressor").lambdify()
        Ws, pairs = [], []
        for q, qd, qdd, v, vd in _states(rng, desc, max(6, 3 * bp.count // max(desc.n, 1) + 2)):
            th = random_theta(rng, desc, physical=False)
            (Y,) = f["regressor"](q, qd, v, vd)
            (Yb,) = fb(q, qd, v, vd)
            pairs.append((Yb @ (bp.K @ th), Y @ th))
            Ws.append(Yb)
            # the same state moving the other way: every Coulomb column sign(qd_i) takes both
            # signs, so it is never the offset column over the few states drawn here
            Ws.append(fb(q, -qd, -v, vd)[0])
        W = np.vstack(Ws)
        assert np.linalg.matrix_rank(W) == bp.count
        # the regrouping coefficients are rounded to SIG_DIGITS significant digits; a poorly
        # identifiable base (derive warns) amplifies that rounding by its condition number
        sv = np.linalg.svd(W / np.linalg.norm(W, axis=0), compute_uv=False)
        rtol = max(1e-9, 10.0 ** (1 - SIG_DIGITS) * sv[0] / sv[-1])
        for got, want in pairs:
            _close(got, want, rtol=rtol)
    return model


@settings(max_examples=12)
@given(robots(min_joints=1, max_joints=4), st.integers(0, 2**16))
def test_random_robots_small(desc, seed):
    check_model(desc, seed)


@settings(max_examples=4)
@given(robots(min_joints=5, max_joints=7), st.integers(0, 2**16))
def test_random_robots_large(desc, seed):
    check_model(desc, seed, k=2)


@pytest.mark.parametrize("name", SHIPPED_ROBOTS)
def test_shipped_robot(name):
    check_model(load_description(name), seed=1, k=3)


def test_kinematic_symbols_display_matches_numeric():
    """Symbolic kinematic constants (display derivation) give the same numbers."""
    model = derive.load("puma560")
    if not model.desc.kinematic_symbols:
        pytest.skip("puma560 uses no kinematic symbols")
    disp = model.programs(numeric=False)["inverse_dynamics"]
    vals = {s: v for s, v in model.desc.kinematic_symbols}
    rng = np.random.default_rng(5)
    q, qd, qdd = (rng.uniform(-1, 1, model.n) for _ in range(3))
    th = model.theta_nominal
    sub = dict(vals) | dict(zip(model.symbols.q, q)) | dict(zip(model.symbols.qd, qd)) | \
        dict(zip(model.symbols.qdd, qdd)) | dict(zip(model.symbols.theta, th))
    tau_disp = np.array([float(e.xreplace(sub)) for e in disp.expand()["tau"]])
    (tau_num,) = model.program("inverse_dynamics").lambdify()(q, qd, qdd, th)
    _close(tau_disp, tau_num[:, 0])
    assert any(model.D[0, 0].has(s) for s, _ in model.desc.kinematic_symbols)


def test_planar3_base_parameter_count():
    """A planar 3R arm moving in a vertical plane has 3 base parameters per link."""
    model = derive.load("planar3")
    assert model.base.count == 9
    assert all(nm.startswith(("mx", "my", "Izz")) for nm in model.base.names)
