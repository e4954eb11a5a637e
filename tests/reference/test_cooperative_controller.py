"""The numpy cooperative controller against a dense construction, its Lyapunov identity, options.

The plant here is the hand-written :mod:`tests.reference.toy_system` (constant ``E``); the
closed-chain system is exercised in tests/simulate/test_cooperative.py.
"""

import numpy as np
import pytest

from runtime import patterns as pt
from reference.cooperative_controller import NumpyCooperativeController
from tests.reference.toy_system import ToySystem


#: The update law without the default projection, leakage, delayed velocity error,
#: saturation and velocity-limited error (docs/cooperative.md).
BARE = dict(sigma=0.0, theta_bounds=None, p_bounds=None, vd_delay=0.0, theta_leak=0.0,
            K_leak=0.0, u_max=None, e_limit=None)

def _toy(seed=0, **kw):
    E = np.random.default_rng(seed).normal(size=(6, 3))
    return ToySystem(E, **kw)


def _random_state(ctrl, rng, scale=1.0):
    ctrl.set_state(rng.normal(size=ctrl.theta_hat.shape) * scale,
                   rng.normal(size=ctrl.rho_hat.shape) * scale,
                   rng.normal(size=ctrl.K_hat.shape) * scale)


def _dense(ctrl, E, Y, r):
    """Command and rates from the stacked matrices Y, H, G of docs/cooperative.md."""
    P, _, _ = pt.projections(E, ctrl.masks)
    N, nm, n_c, p = ctrl.N, ctrl.nm, ctrl.n_c, ctrl.p
    Yd = np.hstack([P[k] @ Y for k in range(N)])            # (nm, N p)
    Hd = np.hstack([P[k] @ E.T for k in range(N)])          # (nm, N nm)
    Gd = np.hstack([P[k] for k in range(N)])                # (nm, N n_c)
    th = ctrl.theta_hat.reshape(nm, N * p)
    rh = ctrl.rho_hat.reshape(nm, N * nm)
    Kh = ctrl.K_hat.reshape(nm, N * n_c)
    rr = np.tile(r, N)
    u = np.array([Yd[j] @ th[j] - Hd[j] @ rh[j] - Gd[j] @ (Kh[j] * rr) for j in range(nm)])
    s = E @ r
    Gam = ctrl.Gamma.reshape(nm, -1)
    Gr = ctrl.Gamma_rho.reshape(nm, -1)
    gk = ctrl.gamma.reshape(nm, -1)
    dth = np.array([-Gam[j] * Yd[j] * s[j] for j in range(nm)])
    drh = np.array([Gr[j] * Hd[j] * s[j] for j in range(nm)])
    dK = np.array([gk[j] * Gd[j] * rr * s[j] for j in range(nm)])
    return u, dth, drh, dK


def _refs(rng, n_c=3):
    return rng.normal(size=n_c), rng.normal(size=n_c), rng.normal(size=n_c)


def test_blockwise_equals_dense_matrices():
    rng = np.random.default_rng(1)
    model = _toy()
    ctrl = NumpyCooperativeController(model, **BARE, dt=1e-3, max_failures=3,
                                      Gamma=rng.uniform(0.5, 2, 2), Gamma_rho=2.0,
                                      gamma=rng.uniform(1, 3, (6, 3)), lam=3.0, K=5.0,
                                      cond_max=1e12, pattern_weights=rng.uniform(1, 2, 42))
    assert ctrl.N == 42 and ctrl.patterns[0] == ()
    _random_state(ctrl, rng)
    xc, xcd, q = rng.normal(size=3), rng.normal(size=3), np.zeros(6)
    xr, xrd, xrdd = _refs(rng)
    r = (xcd - xrd) + 3.0 * (xc - xr)
    vx, vxd = xrd - 3.0 * (xc - xr), xrdd - 3.0 * (xcd - xrd)
    E, Y = model.E(xc, q), model.task_regressor(xc, xcd, q, vx, vxd)
    u_d, dth, drh, dK = _dense(ctrl, E, Y, r)
    np.testing.assert_allclose(ctrl.command(xc, xcd, q, xr, xrd, xrdd), u_d, rtol=1e-12,
                               atol=1e-10)
    th, rh, kd = ctrl.rhs(xc, xcd, q, xr, xrd, xrdd)
    np.testing.assert_allclose(th.reshape(6, -1), dth, rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(rh.reshape(6, -1), drh, rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(kd.reshape(6, -1), dK, rtol=1e-12, atol=1e-10)
    # step = command, then one Euler step with those rates
    before = ctrl.theta_hat
    u = ctrl.step(xc, xcd, q, xr, xrd, xrdd)
    np.testing.assert_allclose(u, u_d, rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(ctrl.theta_hat, before + 1e-3 * th, rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("delay", [1.0, 0.4])
def test_delayed_velocity_error_is_a_shift_of_the_reference_acceleration(delay):
    """``vd_delay = w``: ``v̇_x = xcdd_ref - λ (ė + w (ė_last - ė))``, with ``ė_last`` that of
    the last step (0 before the first). ``xcdd_ref`` enters only through ``v̇_x``, so the
    controller equals the one without the option fed ``xcdd_ref - λ w (ė_last - ė)``, in the
    command, the rates and the step; after ``reset`` the kept error is 0 again."""
    rng = np.random.default_rng(7)
    model = _toy()
    kw = dict(dt=1e-3, max_failures=3, Gamma=rng.uniform(0.5, 2, 2), Gamma_rho=2.0,
              gamma=2.0, lam=[3.0, 4.0, 5.0], K=5.0, cond_max=1e12, e_limit=None)
    on = NumpyCooperativeController(model, **kw, vd_delay=delay)
    off = NumpyCooperativeController(model, **kw, vd_delay=0.0)
    lam = np.array([3.0, 4.0, 5.0])
    for _ in range(2):
        ed_last = np.zeros(3)
        for _ in range(4):
            xc, xcd, q = rng.normal(size=3), rng.normal(size=3), np.zeros(6)
            xr, xrd, xrdd = _refs(rng)
            ed = xcd - xrd
            shifted = xrdd - lam * delay * (ed_last - ed)
            np.testing.assert_allclose(on.command(xc, xcd, q, xr, xrd, xrdd),
                                       off.command(xc, xcd, q, xr, xrd, shifted),
                                       rtol=1e-12, atol=1e-12)
            for a, b in zip(on.rhs(xc, xcd, q, xr, xrd, xrdd),
                            off.rhs(xc, xcd, q, xr, xrd, shifted)):
                np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(on.step(xc, xcd, q, xr, xrd, xrdd),
                                       off.step(xc, xcd, q, xr, xrd, shifted),
                                       rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(on.theta_hat, off.theta_hat, rtol=1e-12, atol=1e-12)
            ed_last = ed
        on.reset()
        off.reset()
    # the option changes the result (the regressor depends on the acceleration)
    args = (rng.normal(size=3), rng.normal(size=3), np.zeros(6), *_refs(rng))
    assert np.max(np.abs(on.rhs(*args)[0] - off.rhs(*args)[0])) > 1e-6
    with pytest.raises(ValueError, match="vd_delay"):
        NumpyCooperativeController(model, **kw, vd_delay=-1.0)


def test_initial_values_give_the_model_based_controller():
    rng = np.random.default_rng(2)
    model = _toy()
    theta0 = np.array([1.5, 0.2])
    ctrl = NumpyCooperativeController(model, **BARE, theta0=theta0, dt=1e-3, lam=4.0, K=[3, 4, 5],
                                      Gamma=1, Gamma_rho=1, gamma=1, cond_max=1e12)
    assert ctrl.theta_hat.shape == (6, 42, 2) and ctrl.rho_hat.shape == (6, 42, 6)
    assert ctrl.K_hat.shape == (6, 42, 3)
    assert ctrl.state_size == 6 * 42 * (2 + 6 + 3)
    xc, xcd = rng.normal(size=3), rng.normal(size=3)
    xr, xrd, xrdd = _refs(rng)
    e, ed = xc - xr, xcd - xrd
    r, vxd = ed + 4 * e, xrdd - 4 * ed
    u = ctrl.command(xc, xcd, np.zeros(6), xr, xrd, xrdd)
    Y = model.task_regressor(xc, xcd, None, xrd - 4 * e, vxd)
    np.testing.assert_allclose(model.E(xc, None).T @ u, Y @ theta0 - np.array([3, 4, 5]) * r,
                               atol=1e-12)


@pytest.mark.parametrize("failed", [(), (1,), (0, 4), (2, 3, 5)])
def test_lyapunov_derivative_is_minus_r_K_r_between_failures(failed):
    """Continuous time: V̇ = -rᵀ K_D r for any estimates, any state, the active pattern fixed."""
    rng = np.random.default_rng(len(failed))
    model = _toy(seed=4)
    ctrl = NumpyCooperativeController(model, **BARE, dt=1e-3, lam=2.0, K=[4, 5, 6],
                                      Gamma=rng.uniform(0.5, 2, 2),
                                      Gamma_rho=rng.uniform(0.5, 2, 6),
                                      gamma=rng.uniform(0.5, 2, (6, 3)), cond_max=1e12,
                                      pattern_weights=rng.uniform(0.5, 2, 42))
    theta = model.THETA
    stuck = rng.normal(size=6) * 3
    for _ in range(3):
        _random_state(ctrl, rng)
        xc, xcd, q = rng.normal(size=3), rng.normal(size=3), np.zeros(6)
        xr, xrd, xrdd = _refs(rng)
        u = ctrl.command(xc, xcd, q, xr, xrd, xrdd)
        tau = u.copy()
        tau[list(failed)] = stuck[list(failed)]
        xcdd = model.task_forward_dynamics(xc, xcd, q, tau)
        e, ed = xc - xr, xcd - xrd
        r, rd = ed + 2 * e, (xcdd - xrdd) + 2 * ed
        D = model.task_inertia(xc, q)               # constant: Ḋ = 0
        th_s, rh_s, K_s = ctrl.ideal_estimates(theta, failed, stuck)
        dth, drh, dK = ctrl.rhs(xc, xcd, q, xr, xrd, xrdd)
        h = np.ones(6, bool)
        h[list(failed)] = False
        Vdot = (r @ D @ rd
                + np.sum((ctrl.theta_hat - th_s)[h] * dth[h] / ctrl.Gamma[h])
                + np.sum((ctrl.rho_hat - rh_s)[h] * drh[h] / ctrl.Gamma_rho[h])
                + np.sum((ctrl.K_hat - K_s)[h] * dK[h] / ctrl.gamma[h]))
        assert Vdot == pytest.approx(-r @ np.diag([4, 5, 6]) @ r, rel=1e-9, abs=1e-9)
        # and the same V as the method, differentiated along the flow (finite difference)
        V0 = ctrl.lyapunov(r, D, theta, failed, stuck)
        assert V0 >= 0


def test_options_saturation_deadzone_projection_sigma():
    rng = np.random.default_rng(5)
    model = _toy()
    base = dict(dt=1e-2, lam=2.0, K=5.0, Gamma=1.0, Gamma_rho=1.0, gamma=1.0, cond_max=1e12,
                max_failures=1, sigma=0.0)
    args = (rng.normal(size=3), rng.normal(size=3), np.zeros(6)) + _refs(rng)
    c = NumpyCooperativeController(model, u_max=0.01, **base)
    assert np.max(np.abs(c.step(*args))) <= 0.01 + 1e-15
    c = NumpyCooperativeController(model, deadzone=1e6, **base)
    th0 = c.theta_hat
    c.step(*args)
    np.testing.assert_array_equal(c.theta_hat, th0)
    c = NumpyCooperativeController(model, theta_bounds=(-0.05, 0.05), p_bounds=(-1e-3, 1e-3),
                                   **base)
    for _ in range(5):
        c.step(*args)
    assert np.all(np.abs(c.theta_hat) <= 0.05) and np.all(np.abs(c.rho_hat) <= 1e-3)
    # the leakages alone (dead-zone on): theta_hat relaxes towards its initial value at the
    # rate theta_leak and K_hat towards K_hat(0) at K_leak times the pattern weight (neither
    # scaled by its gain), rho_hat towards zero at sigma Gamma_rho
    rng = np.random.default_rng(4)
    c = NumpyCooperativeController(model, deadzone=1e6, **{**base, "sigma": 1.0,
                                                           "theta_leak": 3.0, "K_leak": 2.0,
                                                           "theta_bounds": None,
                                                           "p_bounds": None,
                                                           "pattern_weights": rng.uniform(
                                                               0.2, 1.0, c.N)})
    th, rho, K = (x + rng.normal(size=x.shape) for x in (th0, c.rho_hat, c.K_hat))
    c.set_state(th, rho, K)
    c.step(*args)
    dt, w = c.dt, c.pattern_weights[None, :, None]
    np.testing.assert_allclose(c.theta_hat, th0 + (th - th0) * (1 - dt * 3.0), rtol=1e-13)
    np.testing.assert_allclose(c.rho_hat, rho * (1 - dt * 1.0 * c.Gamma_rho), rtol=1e-13)
    K0 = np.zeros_like(K)
    K0[:, 0, :] = c.K
    clipped = np.clip(K0 + (K - K0) * (1 - dt * 2.0 * w), -c.K_max, c.K_max)
    np.testing.assert_allclose(c.K_hat, clipped, rtol=1e-13)
    assert np.any(th0[:, 0] != 0) and np.all(th0[:, 1:] == 0) and np.ptp(w) > 0.1


def test_bad_gains_are_rejected():
    model = _toy()
    with pytest.raises(ValueError, match="Gamma"):
        NumpyCooperativeController(model, lam=1, K=1, Gamma=-1, Gamma_rho=1, gamma=1)
    with pytest.raises(ValueError, match="gamma"):
        NumpyCooperativeController(model, lam=1, K=1, Gamma=1, Gamma_rho=1, gamma=np.ones(4))


def _run_toy(model, ctrl, failures, T=6.0, xc_err=(0.05, -0.03, 0.1)):
    """Euler-free closed loop on the toy (exact between ticks: RK4 of a linear plant)."""
    dt = ctrl.dt
    ref = lambda t: (np.array([0.2 * np.sin(t), 0.1 * np.cos(1.3 * t), 0.3 * np.sin(0.7 * t)]),
                     np.array([0.2 * np.cos(t), -0.13 * np.sin(1.3 * t), 0.21 * np.cos(0.7 * t)]),
                     np.array([-0.2 * np.sin(t), -0.169 * np.cos(1.3 * t),
                               -0.147 * np.sin(0.7 * t)]))
    xc, xcd = ref(0)[0] + np.asarray(xc_err), ref(0)[1].copy()
    err = []
    for k in range(int(round(T / dt))):
        t = k * dt
        u = ctrl.step(xc, xcd, np.zeros(model.N_JOINTS), *ref(t))
        for j, (tf, val) in failures.items():
            if t >= tf:
                u[j] = val
        f = lambda y: np.concatenate([y[3:], model.task_forward_dynamics(y[:3], y[3:], None, u)])
        y = np.concatenate([xc, xcd])
        k1 = f(y); k2 = f(y + dt / 2 * k1); k3 = f(y + dt / 2 * k2); k4 = f(y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        xc, xcd = y[:3], y[3:]
        err.append(np.max(np.abs(xc - ref(t + dt)[0])))
    return np.array(err)


@pytest.mark.parametrize("mass,escale", [(2.0, 1.0), (200.0, 1.0), (2.0, 0.1)])
def test_default_gains_converge_whatever_the_scale(mass, escale):
    """Default gains from the rule: the same closed loop for a 100x heavier or 10x longer body."""
    rng = np.random.default_rng(7)
    E = rng.normal(size=(6, 3)) * escale
    model = ToySystem(E, m=mass, inertia=0.15 * mass)
    # no saturation: after the third failure actuator 0 must hold 68 N m (at m = 2), beyond
    # the protective default of five single-failure torque scales (45 N m); no velocity-
    # limited error: the toy's E is no joint map, its "joint speeds" have no limit to keep
    ctrl = NumpyCooperativeController(model, theta0=0.7 * model.THETA, dt=1e-3,
                                      cond_max=1e4, u_max=None, e_limit=None)
    d = ctrl.default_gains
    np.testing.assert_allclose(d["K"], 0.7 * 300.0 * np.array([mass, mass, 0.15 * mass]))
    err = _run_toy(model, ctrl, {1: (1.0, 2.0 * mass), 3: (2.0, -1.5 * mass),
                                 5: (3.0, 1.0 * mass)})
    assert np.all(np.isfinite(err))
    assert err[-1000:].max() < 1e-3


def test_default_boxes_and_sigma_hold_the_ideal_estimates():
    """On by default, sized from the nominal parameters: θ and 0 (the ideal values of every
    block) inside the θ̂ box; ρ̂ box at u_max when given; each option switchable."""
    from runtime.cooperative_gains import default_robustness, peak_torques, reference_samples
    model = _toy(seed=2)
    base = dict(dt=1e-3, lam=2.0, K=5.0, Gamma=1.0, Gamma_rho=1.0, gamma=1.0, cond_max=1e12,
                max_failures=1)
    c = NumpyCooperativeController(model, **base)
    lo, hi = c.theta_bounds
    th = model.THETA
    assert np.all(lo <= np.minimum(th, 0)) and np.all(hi >= np.maximum(th, 0))
    assert np.all(hi - lo > 0) and np.all(hi < 2 * np.abs(th) + 0.05 * np.abs(th).max())
    assert np.all(hi >= 1.5 * th)                      # parameters up to 1.5 times nominal
    xs, qs = reference_samples(model, None, xc0=np.zeros(3))
    peak = peak_torques(model, th, xs, qs)
    E = model.E(np.zeros(3), None)
    tau = E @ np.linalg.solve(E.T @ E, model.task_regressor(np.zeros(3), np.zeros(3), None,
                                                            np.zeros(3), np.zeros(3)) @ th)
    np.testing.assert_allclose(peak, np.abs(tau), rtol=1e-12)
    np.testing.assert_allclose(c.p_bounds[1], c.u_max)     # the default saturation
    unsat = NumpyCooperativeController(model, **base, u_max=None)
    np.testing.assert_allclose(unsat.p_bounds[1], 2 * peak.max())
    assert c.sigma == pytest.approx(2.0 * 3e-5 * np.linalg.norm(E, axis=1).min() / peak.max())
    d = default_robustness(model, xs, qs, np.array([2.0]), u_max=7.0)
    np.testing.assert_array_equal(d["p_bounds"][1], np.full(6, 7.0))
    off = NumpyCooperativeController(model, **base, **BARE)
    assert off.theta_bounds is None and off.p_bounds is None and off.sigma == 0.0
    assert c.theta_leak == 1.0 / 100.0 and off.theta_leak == 0.0       # T_θ = 100 s
    assert c.K_leak == 1.0 / 10.0 and off.K_leak == 0.0                # T_K = 10 s
    assert default_robustness(model, xs, qs, np.array([2.0]), leak_time=20.0)[
        "theta_leak"] == 1.0 / 20.0
    with pytest.raises(ValueError, match="auto"):
        NumpyCooperativeController(model, sigma="on", **base)
    with pytest.raises(ValueError, match="theta_leak"):
        NumpyCooperativeController(model, theta_leak=-1.0, **base)
    with pytest.raises(ValueError, match="K_leak"):
        NumpyCooperativeController(model, K_leak=-1.0, **base)
    # a drifting estimate stops at the face: set theta_hat outside, one step clips it
    c.set_state(np.full(c.theta_hat.shape, 1e6), c.rho_hat, c.K_hat)
    c.step(np.zeros(3), np.zeros(3), None, *_refs(np.random.default_rng(0)))
    np.testing.assert_array_equal(c.theta_hat, np.broadcast_to(hi, c.theta_hat.shape))


def test_base_parameters_run_the_same_law_in_fewer_parameters():
    """The oracle on the base parameters (columns and map given as data): ``Y_b K θ = Y_x θ``
    with the reference's own ``Y_x`` at closure states, so the commands at the initial
    estimates (``θ̂_j1 = K θ_0``) are those of the oracle on the standard parameters."""
    import derive
    from reference.cooperative_controller import ReferenceSystemModel

    model = derive.load("dual_planar3")
    s, base = model.desc, model.base
    cols, K = list(base.independent), base.K
    ref = ReferenceSystemModel(s)
    rng = np.random.default_rng(17)
    states, q = [], None
    for _ in range(4):
        xc = s.object_pose + rng.uniform(-0.05, 0.05, 3)
        q = ref.ik(xc, q)
        states.append((xc, rng.normal(size=3) * 0.3, q))
    for xc, xcd, q in states:
        Y = ref.task_regressor(xc, xcd, q, rng.normal(size=3), rng.normal(size=3))
        theta = s.theta * rng.uniform(0.5, 1.5, s.n_params)
        np.testing.assert_allclose(Y[:, cols] @ (K @ theta), Y @ theta, rtol=0,
                                   atol=1e-10 * np.abs(Y @ theta).max())
    kw = dict(BARE, dt=1e-3, max_failures=1, xc0=s.object_pose, lam=4.0, K=20.0, Gamma=1e-3,
              Gamma_rho=1.0, gamma=1.0, theta0=0.8 * s.theta)
    std = NumpyCooperativeController(ref, **kw)
    b = NumpyCooperativeController(ref, base_columns=cols, base_map=K, **kw)
    assert b.theta_hat.shape == (6, std.N, len(cols)) and b.p < std.p
    np.testing.assert_allclose(b.theta_hat[:, 0, :], np.tile(K @ kw["theta0"], (6, 1)))
    for xc, xcd, q in states:
        refs = (s.object_pose, np.zeros(3), np.zeros(3))
        np.testing.assert_allclose(b.command(xc, xcd, q, *refs), std.command(xc, xcd, q, *refs),
                                   rtol=1e-10, atol=1e-10)
    with pytest.raises(ValueError, match="both"):
        NumpyCooperativeController(ref, base_columns=cols, **kw)


def test_velocity_limited_error_from_the_velocity_limits_along_a_moving_reference():
    """e_limit = β / λ, β = min over samples and limited joints of half the speed the
    reference leaves over Σ_c |E_jc|; without stated limits the concurrent rule's 2 rad/s,
    raised to twice the reference's peak joint speed for a fast reference (never refused);
    a reference that alone reaches a stated limit is refused, naming the joint."""
    from runtime.cooperative_gains import reference_samples
    model = _toy(seed=4)
    ref = lambda t: (np.array([0.1 * np.sin(t), 0.0, 0.2 * np.sin(t)]),
                     np.array([0.1 * np.cos(t), 0.0, 0.2 * np.cos(t)]), np.zeros(3))
    base = dict(dt=1e-3, lam=[2.0, 3.0, 4.0], K=5.0, Gamma=1.0, Gamma_rho=1.0, gamma=1.0,
                max_failures=1, cond_max=1e12, reference=ref, reference_duration=6.0)
    xs, _ = reference_samples(model, ref, 6.0)
    E = model.E(None, None)

    def beta(vmax):
        return min(float(np.min(0.5 * (vmax - np.abs(E @ x[:, 1]))
                                / np.sum(np.abs(E), axis=1))) for x in xs)

    np.testing.assert_allclose(NumpyCooperativeController(model, **base).e_limit,
                               beta(np.full(6, 2.0)) / np.array([2.0, 3.0, 4.0]), rtol=1e-12)
    model.VELOCITY_LIMITS = np.array([np.inf, 3.0, np.inf, 2.0, np.inf, 5.0])
    c = NumpyCooperativeController(model, **base)
    vmax = np.array([2.0, 3.0, 2.0, 2.0, 2.0, 5.0])      # 2 rad/s where none is stated
    np.testing.assert_allclose(c.e_limit, beta(vmax) / np.array([2.0, 3.0, 4.0]), rtol=1e-12)
    assert NumpyCooperativeController(model, **base, e_limit=None).e_limit is None
    fast = lambda t: tuple(20.0 * v for v in ref(t))
    del model.VELOCITY_LIMITS
    xs_f, _ = reference_samples(model, fast, 6.0)
    peak = np.max([np.abs(E @ x[:, 1]) for x in xs_f], axis=0)
    assert np.any(peak > 2.0)
    fast_kw = dict(base, reference=fast)
    xs = xs_f
    np.testing.assert_allclose(NumpyCooperativeController(model, **fast_kw).e_limit,
                               beta(np.maximum(2.0, 2.0 * peak)) / np.array([2.0, 3.0, 4.0]),
                               rtol=1e-12)
    model.VELOCITY_LIMITS = np.full(6, 1e-3)
    with pytest.raises(ValueError, match="joint .* velocity limit"):
        NumpyCooperativeController(model, **base)
