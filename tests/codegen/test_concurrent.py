"""The generated concurrent-actuation controller against the independent numpy oracle.

Three implementations must agree step for step (commands, estimates, offsets) and in the
continuous-time right-hand side, with every option on: the compiled C glue around the
generated law, the package's fallback (the same law evaluated from the serialized CasADi
functions, no compiler) and ``reference.concurrent.NumpyConcurrentController`` fed with a
regressor built from the numeric reference (columns ``Y e_k`` by the reference's Slotine-Li
torques, no generated code).
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest

import codegen
from derive.arm import load_description
from reference.concurrent import NumpyConcurrentController, tracking_errors

GEN = "generated/planar3"


@pytest.fixture(scope="module")
def pkg():
    return codegen.load(GEN)


@pytest.fixture
def fallback_pkg(tmp_path, monkeypatch):
    """A copy of the package without a library and without a compiler: CasADi fallback."""
    dst = tmp_path / "planar3"
    shutil.copytree(GEN, dst, ignore=shutil.ignore_patterns("build", "__pycache__"))
    monkeypatch.setenv("CC", "no-such-compiler-for-this-test")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    mod = codegen.load(dst)
    with pytest.warns(RuntimeWarning, match="CasADi"):
        assert mod.backend() == "casadi"
    return mod


@pytest.fixture(scope="module")
def ref_regressor():
    """planar3's regressor from the independent numpy recursions (reference.fast_chain, one
    pass over the links; equal to reference.spatial column by column, tests/reference)."""
    from reference.fast_chain import FastChain

    return FastChain(load_description("planar3")).regressor


def _trajectory(n, steps, seed, scale=1.0):
    rng = np.random.default_rng(seed)
    for k in range(steps):
        t = 1e-3 * k
        q = np.sin(t + np.arange(n)) + scale * rng.uniform(-1, 1, n)
        qd = np.cos(t + np.arange(n)) + scale * rng.uniform(-1, 1, n)
        qr = np.sin(t + np.arange(n))
        qdr = np.cos(t + np.arange(n))
        qddr = -np.sin(t + np.arange(n))
        yield q, qd, qr, qdr, qddr


GAINS = dict(lam=4.0, K=15.0, Gamma=0.3, gamma=2.0)


def _every_option(theta0):
    lo = -np.abs(theta0) - 0.02
    hi = np.abs(theta0) + 0.02
    return {"sigma": 0.05, "deadzone": 0.4, "theta_bounds": (lo, hi), "p_bounds": (-0.5, 0.4),
            "u_max": 6.0, "step_limit": 0.004, "vd_delay": 0.6, "leak": 0.7,
            "e_limit": np.array([0.4, 0.5, 0.6]), "adapt_limit": np.array([0.8, 1.0, 1.2])}


def _controllers(pkg, ref_regressor, options, use_base=False, **gains):
    gains = {**GAINS, **gains}
    if use_base:
        # independent columns of the base regressor: each base parameter's leading standard one
        leaders = [nm[:-1] if nm not in pkg.PARAM_NAMES else nm for nm in pkg.BASE_PARAM_NAMES]
        cols = [pkg.PARAM_NAMES.index(nm) for nm in leaders]
        theta0 = 0.7 * pkg.base_params(pkg.THETA)

        def Y(q, qd, v, vd):
            return ref_regressor(q, qd, v, vd)[:, cols]
    else:
        theta0, Y = 0.7 * pkg.THETA, ref_regressor
    c = pkg.ConcurrentController(theta0=theta0, dt=1e-3, use_base=use_base, defaults="law",
                                 **gains, **options)
    r = NumpyConcurrentController(Y, pkg.ACTUATORS, theta0, 1e-3, **gains, **options)
    return c, r


def _agree(c, r, steps, seed):
    """Step both along a trajectory; return how often each option was active."""
    active = {"deadzone": 0, "saturation": 0, "step_limit": 0, "windup": 0, "e_limit": 0,
              "adapt_limit": 0}
    for state in _trajectory(len(r.actuators), steps, seed):
        u_c, dth_c, dp_c = c.rhs(*state)
        u_r, dth_r, dp_r = r.rhs(*state)
        np.testing.assert_allclose(u_c, u_r, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(dth_c, dth_r, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(dp_c, dp_r, rtol=1e-10, atol=1e-10)
        r_i = tracking_errors(r.lam, *state)[2]
        active["deadzone"] += int(np.any(np.abs(r_i) <= r.deadzone))
        if r.e_limit is not None:
            active["e_limit"] += int(np.any(np.abs(np.asarray(state[0]) - state[2]) > r.e_limit))
        if r.adapt_limit is not None:
            _, rr = r._evaluate(*state)
            active["adapt_limit"] += int(np.any(np.abs(rr) > r.adapt_limit))
        if r.u_max is not None:
            active["saturation"] += int(np.any(np.abs(u_r) == r.u_max))
        Y, rr = r._evaluate(*state)
        h = r.step_lengths(Y, rr)
        active["windup"] += int(np.any(h == 0))
        active["step_limit"] += int(np.any((h > 0) & (h < r.dt)))
        np.testing.assert_allclose(c.step(*state), u_r, rtol=1e-10, atol=1e-10)
        r.step(*state)
        np.testing.assert_allclose(c.theta_hat, r.theta_hat, rtol=1e-10, atol=1e-13)
        np.testing.assert_allclose(c.p_hat, r.p_hat, rtol=1e-10, atol=1e-13)
    return active


@pytest.mark.parametrize("options", [
    {},
    {"sigma": 0.05},
    {"deadzone": 0.4},
    {"u_max": 6.0},
    {"step_limit": 0.004},
    {"vd_delay": 1.0},
    {"leak": 0.5},
    {"e_limit": 0.5},
    {"adapt_limit": 0.5},
    "every",
])
def test_c_controller_matches_the_oracle(pkg, ref_regressor, options):
    if options == "every":
        options = _every_option(0.7 * pkg.THETA)
    c, r = _controllers(pkg, ref_regressor, options)
    assert c.backend() == "c"
    active = _agree(c, r, 30, seed=1)
    if "deadzone" in options:
        assert active["deadzone"] > 0
    if "u_max" in options:
        assert active["saturation"] > 0 and active["windup"] > 0
    if "step_limit" in options:
        assert active["step_limit"] > 0
    if "e_limit" in options:
        assert active["e_limit"] > 0
    if "adapt_limit" in options:
        assert active["adapt_limit"] > 0


def test_fallback_matches_the_oracle_with_every_option(fallback_pkg, ref_regressor):
    options = _every_option(0.7 * fallback_pkg.THETA)
    c, r = _controllers(fallback_pkg, ref_regressor, options)
    assert c.backend() == "casadi"
    active = _agree(c, r, 30, seed=5)
    assert active["deadzone"] > 0 and active["saturation"] > 0
    assert active["windup"] > 0 and active["step_limit"] > 0


@pytest.mark.parametrize("use_base", [False, True])
def test_c_and_fallback_agree_bit_for_bit_in_spirit(pkg, fallback_pkg, ref_regressor,
                                                    use_base):
    """C and the fallback evaluate the same law: agreement far below the oracle tolerance."""
    options = {"sigma": 0.02, "deadzone": 0.3, "p_bounds": (-0.5, 0.5), "u_max": 8.0,
               "step_limit": 0.004, "vd_delay": 1.0, "leak": 0.3}
    c, _ = _controllers(pkg, ref_regressor, options, use_base=use_base)
    f, _ = _controllers(fallback_pkg, ref_regressor, options, use_base=use_base)
    for state in _trajectory(pkg.N_JOINTS, 30, seed=6):
        np.testing.assert_allclose(c.step(*state), f.step(*state), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(c.theta_hat, f.theta_hat, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(c.p_hat, f.p_hat, rtol=1e-13, atol=1e-15)


def test_vd_delay_feeds_the_last_steps_velocity_error(ref_regressor, pkg):
    """With ``vd_delay = 1`` the regressor sees ``vd = qdd_ref - lam e_dot`` of the previous
    step (0 before the first step and after a reset); rhs does not advance it."""
    seen = []

    def Y(q, qd, v, vd):
        seen.append(np.array(vd, dtype=float))
        return ref_regressor(q, qd, v, vd)

    lam = 4.0
    r = NumpyConcurrentController(Y, pkg.ACTUATORS, 0.7 * pkg.THETA, 1e-3, lam=lam, K=15.0,
                                  vd_delay=1.0)
    states = list(_trajectory(pkg.N_JOINTS, 4, seed=8))
    ed = [np.asarray(s[1]) - s[3] for s in states]
    r.step(*states[0])
    np.testing.assert_allclose(seen[-1], states[0][4], atol=1e-14)  # e_dot_last = 0 first
    r.rhs(*states[1])
    np.testing.assert_allclose(seen[-1], states[1][4] - lam * ed[0], rtol=1e-14, atol=1e-14)
    r.step(*states[1])
    r.step(*states[2])
    np.testing.assert_allclose(seen[-1], states[2][4] - lam * ed[1], rtol=1e-14, atol=1e-14)
    r.reset()
    r.step(*states[3])
    np.testing.assert_allclose(seen[-1], states[3][4], atol=1e-14)


def test_projection_keeps_estimates_in_bounds(pkg, ref_regressor):
    theta0 = pkg.THETA
    lo = theta0 - 0.05 * np.abs(theta0) - 1e-3
    hi = theta0 + 0.05 * np.abs(theta0) + 1e-3
    gains = dict(lam=4.0, K=15.0, Gamma=50.0, gamma=50.0)
    c = pkg.ConcurrentController(theta0=theta0, dt=1e-3, theta_bounds=(lo, hi),
                                 p_bounds=(-1, 1), defaults="law", **gains)
    r = NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, theta0, 1e-3,
                                  theta_bounds=(lo, hi), p_bounds=(-1.0, 1.0), **gains)
    hits = 0
    for state in _trajectory(pkg.N_JOINTS, 40, seed=2):
        np.testing.assert_allclose(c.step(*state), r.step(*state), rtol=1e-9, atol=1e-9)
        th = c.theta_hat
        hits += int(np.any(th == lo) or np.any(th == hi))
        assert np.all(th >= lo) and np.all(th <= hi)
        assert np.all(np.abs(c.p_hat) <= 1.0)
    assert hits > 0  # the bounds were reached, so the projection was exercised


def test_p_bounds_apply_without_theta_bounds(pkg, ref_regressor):
    """Drifted copy fixed: p_hat is projected whether or not theta_bounds is given."""
    c, r = _controllers(pkg, ref_regressor, {"p_bounds": (-0.01, 0.01)}, gamma=500.0)
    for state in _trajectory(pkg.N_JOINTS, 20, seed=7):
        c.step(*state)
        r.step(*state)
    assert np.max(np.abs(c.p_hat)) == pytest.approx(0.01)
    np.testing.assert_allclose(c.p_hat, r.p_hat, rtol=1e-12)


def test_initial_shares_and_rhs_consistent_with_step(pkg):
    theta0 = 0.8 * pkg.THETA
    c = pkg.ConcurrentController(theta0=theta0, dt=2e-3, defaults="law", **GAINS)
    m = np.repeat(pkg.ACTUATORS, pkg.ACTUATORS)
    np.testing.assert_allclose(c.theta_hat, theta0[None, :] / m[:, None])
    np.testing.assert_array_equal(c.p_hat, 0.0)
    state = next(_trajectory(pkg.N_JOINTS, 1, seed=3))
    u, dth, dp = c.rhs(*state)
    before_t, before_p = c.theta_hat, c.p_hat
    u2 = c.step(*state)
    np.testing.assert_allclose(u2, u, rtol=1e-12)
    np.testing.assert_allclose(c.theta_hat, before_t + 2e-3 * dth, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(c.p_hat, before_p + 2e-3 * dp, rtol=1e-12, atol=1e-15)
    # every actuator of a joint gets the same command while the estimates are equal
    for i, j in ((0, 1), (2, 3), (4, 5)):
        assert u[i] == pytest.approx(u[j])


def test_base_parameter_variant_matches_the_oracle(pkg, ref_regressor):
    c, r = _controllers(pkg, ref_regressor, _every_option(0.7 * pkg.base_params(pkg.THETA)),
                        use_base=True)
    _agree(c, r, 30, seed=4)


def test_defaults_are_the_oracles(pkg, ref_regressor):
    """Drifted copy fixed: the package and the oracle share their defaults (gamma = 1)."""
    theta0 = 0.7 * pkg.THETA
    c = pkg.ConcurrentController(theta0=theta0, defaults="law")
    r = NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, theta0, 1e-3)
    _agree(c, r, 10, seed=8)


def test_deadzone_boundary_is_inclusive(pkg, ref_regressor):
    """Drifted copy fixed: no adaptation at |r_i| == deadzone exactly (``<=``)."""
    q = np.array([0.1, 0.2, 0.3])
    zero = np.zeros(3)
    c = pkg.ConcurrentController(lam=2.0, deadzone=0.25, defaults="law")
    r = NumpyConcurrentController(ref_regressor, pkg.ACTUATORS, pkg.THETA, 1e-3, lam=2.0,
                                  deadzone=0.25)
    # r = qd - qd_ref + lam (q - q_ref) = 2 * 0.125 = 0.25 on joint 1, larger elsewhere
    q_ref = q - np.array([0.125, 0.5, 0.5])
    _, dth, dp = c.rhs(q, zero, q_ref, zero, zero)
    _, dth_r, dp_r = r.rhs(q, zero, q_ref, zero, zero)
    assert np.all(dp[:2] == 0.0) and np.all(dth[:2] == 0.0)
    assert np.all(dp[2:] != 0.0)
    np.testing.assert_allclose(dp, dp_r, rtol=1e-12)


def test_leak_pulls_towards_the_initial_shares(pkg):
    """With the leak alone (no error: r = 0) theta_hat_ij relaxes towards theta0 / m_i and
    p_hat_ij towards 0 at the rate leak, unscaled by the gains, in C as in the oracle."""
    theta0 = 0.8 * pkg.THETA
    c = pkg.ConcurrentController(theta0=theta0, dt=1e-3, defaults="law", leak=0.25,
                                 Gamma=40.0, gamma=40.0)
    m = np.repeat(pkg.ACTUATORS, pkg.ACTUATORS)
    share = theta0[None, :] / m[:, None]
    q = np.array([0.1, 0.2, 0.3])
    zero = np.zeros(3)
    _, dth, dp = c.rhs(q, zero, q, zero, zero)
    np.testing.assert_allclose(dth, 0.0, atol=1e-15)
    np.testing.assert_allclose(dp, 0.0, atol=1e-15)
    # move the estimates away through a tracking error, then let the leak act alone
    for _ in range(50):
        c.step(q + 0.05, zero, q, zero, zero)
    th, ph = c.theta_hat, c.p_hat
    assert np.max(np.abs(th - share)) > 1e-4 and np.max(np.abs(ph)) > 1e-4
    _, dth, dp = c.rhs(q, zero, q, zero, zero)
    np.testing.assert_allclose(dth, -0.25 * (th - share), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(dp, -0.25 * ph, rtol=1e-12, atol=1e-15)
    c.reset(theta0)  # reset restores the target with the estimates
    np.testing.assert_allclose(c.theta_hat, share)


@pytest.mark.parametrize("bad", [{"K": -1.0}, {"gamma": 0.0}, {"lam": -2.0}, {"Gamma": 0.0},
                                 {"dt": 0.0}, {"Gamma": np.ones(7)}, {"sigma": -1.0},
                                 {"u_max": 0.0}, {"leak": -0.1}, {"e_limit": 0.0},
                                 {"adapt_limit": -1.0}])
def test_invalid_gains_are_refused(pkg, bad):
    kw = dict(GAINS)
    kw.update(bad)
    with pytest.raises(ValueError):
        pkg.ConcurrentController(**kw)


def test_unknown_option_is_refused(pkg):
    with pytest.raises(TypeError, match="saturation"):
        pkg.ConcurrentController(saturation=3.0)


def test_the_bound_class_is_documented_and_backend_is_a_method(pkg):
    cls = pkg.ConcurrentController
    assert cls.__name__ == "ConcurrentController" and cls.__doc__.startswith("planar3: ")
    assert "Parameters" in cls.__doc__ and "theta0" in cls.__doc__
    assert pkg.backend() == cls().backend() == "c"


def test_velocity_limited_error_is_the_law_inside_and_its_vd_the_derivative_of_v():
    """(5.5) on the oracle, against finite differences: along ``e(t) = A sin(w t)`` crossing
    ``e_limit / 2`` and going well beyond the cap, the ``vd`` handed to the regressor is
    ``dv/dt`` (no jump anywhere), ``|v - qd_ref| < lam e_limit``, and inside half the cap the
    controller is the law without the option."""
    seen = []

    def spy(q, qd, v, vd):
        seen.append((np.array(v, float), np.array(vd, float)))
        return np.zeros((3, 30))

    lam, cap, A, w, h = 4.0, 0.1, 0.5, 3.0, 1e-6
    ctrl = NumpyConcurrentController(spy, (2, 2, 2), np.zeros(30), 1e-3, lam=lam, K=15.0,
                                     e_limit=cap)
    plain = NumpyConcurrentController(spy, (2, 2, 2), np.zeros(30), 1e-3, lam=lam, K=15.0)
    zero = np.zeros(3)
    for t in np.linspace(0.0, 2.0, 157):
        vs = []
        for tk in (t - h, t, t + h):
            e = A * np.sin(w * tk) * np.array([1.0, 0.3, 0.05])
            ed = A * w * np.cos(w * tk) * np.array([1.0, 0.3, 0.05])
            seen.clear()
            ctrl.rhs(e, ed, zero, zero, zero)
            vs.append(seen[-1])
            if tk == t:
                seen.clear()
                u_plain = plain.rhs(e, ed, zero, zero, zero)[0]
                u = ctrl.rhs(e, ed, zero, zero, zero)[0]
        v_dot = (vs[2][0] - vs[0][0]) / (2 * h)
        np.testing.assert_allclose(vs[1][1], v_dot, rtol=1e-5, atol=1e-6)
        assert np.all(np.abs(vs[1][0]) < lam * cap)
        inside = np.abs(A * np.sin(w * t) * np.array([1.0, 0.3, 0.05])) <= cap / 2
        if inside.all():
            np.testing.assert_allclose(u, u_plain, rtol=0, atol=1e-12)
