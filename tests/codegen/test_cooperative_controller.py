"""The generated cooperative controller of ``dual_planar3`` against the independent numpy oracle.

Three implementations must agree step for step (commands, the three estimate arrays, the
number of patterns the online guard damps) and in the continuous-time right-hand side, with
every option on: the compiled C controller of the package, the package's numpy fallback (the
same kernels printed as numpy, no compiler) and
``reference.cooperative_controller.NumpyCooperativeController`` on the numeric reference model
(``reference/cooperative.py``, no generated code). All three run on the task-space base
parameters; the oracle is handed the independent columns and the map ``K`` as data (from the
symbolic model's base parameters) and selects those columns of its own ``Y_x``.
"""

from __future__ import annotations

import ctypes
import logging
import re
import shutil
import subprocess

import numpy as np
import pytest

import codegen
import derive
from derive.system import load_system
from runtime import patterns as pat
from reference.cooperative_controller import NumpyCooperativeController, ReferenceSystemModel

logging.getLogger("derive.system").setLevel(logging.ERROR)
CC = shutil.which("cc")
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]


@pytest.fixture(scope="module")
def model():
    return derive.load("dual_planar3")


@pytest.fixture(scope="module")
def generated(generated_package):
    return generated_package("dual_planar3")


@pytest.fixture(scope="module")
def pkg(generated):
    return codegen.load(generated)


@pytest.fixture
def fallback_pkg(generated, tmp_path, monkeypatch):
    """A copy of the package without a library and without a compiler."""
    dst = tmp_path / "dual_planar3"
    shutil.copytree(generated, dst, ignore=shutil.ignore_patterns("build", "__pycache__"))
    monkeypatch.setenv("CC", "no-such-compiler-for-this-test")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    mod = codegen.load(dst)
    with pytest.warns(RuntimeWarning, match="CasADi"):
        assert mod.backend() == "casadi"
    return mod


@pytest.fixture(scope="module")
def ref_model(model):
    ref = ReferenceSystemModel(load_system("dual_planar3"))
    ref.base = {"base_columns": list(model.base.independent), "base_map": model.base.K}
    return ref


def _oracle(ref_model, **opts):
    """The oracle on the base parameters (their columns and map as data)."""
    return NumpyCooperativeController(ref_model, **ref_model.base, **opts)


def _cond_max(ref_model):
    """Just above the worst pattern at the nominal pose: every pattern is kept, and some are
    damped by the online guard at the perturbed states of :func:`_states`."""
    xc = ref_model.system.object_pose
    E = ref_model.E(xc, ref_model.ik(xc))
    masks = pat.pattern_masks(pat.enumerate_patterns(6, 3), 6)
    return 1.01 * float(np.max(pat.gram_condition(E, masks)))


def _options(ref_model, p):
    rng = np.random.default_rng(3)
    return dict(lam=[4.0, 5.0, 6.0], K=[30.0, 40.0, 5.0],
                Gamma=rng.uniform(0.5, 2.0, (6, p)) * 1e-2,
                Gamma_rho=rng.uniform(0.5, 2.0, (6, 6)) * 1e2,
                gamma=rng.uniform(1.0, 3.0, (6, 3)) * 3e3,
                pattern_weights=rng.uniform(0.5, 1.5, 42), theta0=None, dt=2e-3,
                max_failures=3, xc0=ref_model.system.object_pose,
                cond_max=_cond_max(ref_model), theta_bounds=(-1e-3, 30.0),
                p_bounds=(-np.full(6, 0.02), np.full(6, 0.03)), K_max=1.5, sigma=0.2,
                deadzone=0.02, u_max=np.array([30.0, 20.0, 10.0, 30.0, 20.0, 10.0]),
                vd_delay=0.6, theta_leak=0.7, K_leak=0.9)


def _states(ref_model, steps, seed=11):
    rng = np.random.default_rng(seed)
    x0 = ref_model.system.object_pose
    q = None
    for k in range(steps):
        xc = x0 + rng.uniform(-1, 1, 3) * [0.12, 0.12, 0.3]
        q = ref_model.ik(xc, q)
        scale = 0.01 if k % 4 == 0 else 1.0       # every fourth state inside the dead-zone
        xcd = rng.normal(size=3) * 0.3 * scale
        ref = (xc + rng.normal(size=3) * 0.05 * scale, xcd + rng.normal(size=3) * 0.3 * scale,
               rng.normal(size=3))
        yield xc, xcd, q, ref


def _pair(package, ref_model, **override):
    opts = _options(ref_model, len(package.BASE_PARAM_NAMES))
    opts["theta0"] = 0.7 * package.THETA
    opts.update(override)
    return package.CooperativeController(**opts), _oracle(ref_model, **opts)


def _close(a, b, tol=1e-9):
    a, b = np.asarray(a), np.asarray(b)
    scale = max(1.0, float(np.max(np.abs(b))))
    assert np.max(np.abs(a - b)) <= tol * scale, np.max(np.abs(a - b)) / scale


def _step_for_step(c, o, ref_model, steps=25, acting=True):
    guarded, dz, sat, boxed = 0, 0, 0, set()
    for xc, xcd, q, ref in _states(ref_model, steps):
        u_c, u_o = c.step(xc, xcd, q, *ref), o.step(xc, xcd, q, *ref)
        _close(u_c, u_o)
        sat += np.any(np.abs(u_o) == o.u_max)
        if acting:
            for name, x, lo, hi in (("rho", o.rho_hat, *o.p_bounds),
                                    ("K", o.K_hat, -o.K_max, o.K_max),
                                    ("theta", o.theta_hat, *o.theta_bounds)):
                if np.any(x == lo) or np.any(x == hi):
                    boxed.add(name)
        _close(c.theta_hat, o.theta_hat)
        _close(c.rho_hat, o.rho_hat)
        _close(c.K_hat, o.K_hat)
        assert c.guarded == int(np.sum(o.guarded))
        guarded += c.guarded
        dz += np.max(np.abs(xcd - ref[1] + c.lam * (xc - ref[0]))) < c.deadzone
    if acting:
        assert sat > 0                              # the saturation acted
        assert boxed == {"rho", "K", "theta"}       # the boxes acted
    return guarded, dz


def _rhs_agrees(c, o, ref_model, seed: int) -> None:
    """C's ``rhs`` at one random state equals the oracle's command and rates."""
    xc, xcd, q, ref = next(_states(ref_model, 1, seed=seed))
    u, *rates = c.rhs(xc, xcd, q, *ref)
    _close(u, o.command(xc, xcd, q, *ref))
    for a, b in zip(rates, o.rhs(xc, xcd, q, *ref)):
        _close(a, b)


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_matches_the_oracle_with_every_option(pkg, ref_model):
    c, o = _pair(pkg, ref_model)
    assert c.backend() == "c"
    assert c.patterns == o.patterns and len(c.patterns) == 42
    guarded, dz = _step_for_step(c, o, ref_model)
    assert guarded > 0 and dz > 0                  # the guard and the dead-zone acted


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_rhs_matches_the_oracle(pkg, ref_model):
    c, o = _pair(pkg, ref_model)
    for xc, xcd, q, ref in _states(ref_model, 6, seed=2):
        u, dth, drho, dK = c.rhs(xc, xcd, q, *ref)
        _close(u, o.command(xc, xcd, q, *ref))
        for a, b in zip((dth, drho, dK), o.rhs(xc, xcd, q, *ref)):
            _close(a, b)
        c.step(xc, xcd, q, *ref)
        o.step(xc, xcd, q, *ref)


def test_fallback_matches_the_oracle_with_every_option(fallback_pkg, ref_model):
    c, o = _pair(fallback_pkg, ref_model)
    assert c.backend() == "numpy"
    guarded, dz = _step_for_step(c, o, ref_model, steps=12)
    assert guarded > 0 and dz > 0
    _rhs_agrees(c, o, ref_model, seed=4)


def test_default_gains_and_patterns_follow_the_reference_rule(pkg, ref_model):
    x0 = ref_model.system.object_pose
    ref = x0 + np.outer(np.sin(np.linspace(0, 6, 9)), [0.05, -0.04, 0.1])
    c = pkg.CooperativeController(dt=1e-3, reference=ref)
    o = _oracle(ref_model, dt=1e-3, reference=ref)
    assert c.patterns == o.patterns and c.excluded_patterns == o.excluded_patterns
    for name in ("lam", "K", "pattern_weights", "sigma"):
        _close(getattr(c, name), getattr(o, name), 1e-8)
    _close(c.Gamma, o.Gamma[:, 0, :] / o.pattern_weights[0], 1e-8)
    _close(c.gamma, o.gamma[:, 0, :] / o.pattern_weights[0], 1e-8)
    _close(c.theta_min, o.theta_bounds[0], 1e-12)
    _close(c.theta_max, o.theta_bounds[1], 1e-12)
    pb = len(pkg.BASE_PARAM_NAMES)
    assert pb < len(pkg.THETA)
    assert c.theta_hat.shape == (6, 42, pb)
    _close(c.theta_hat[:, 0, :], np.asarray(pkg.BASE_MAP) @ pkg.THETA, 1e-14)
    assert c.rho_hat.shape == (6, 42, 6) and c.K_hat.shape == (6, 42, 3)
    assert c.state_size == o.state_size == 6 * 42 * (pb + 6 + 3)
    # a tight bound excludes patterns, listed with their worst condition number
    tight = pkg.CooperativeController(dt=1e-3, reference=ref, cond_max=20.0)
    assert tight.excluded_patterns and all(cnd > 20.0 for _, cnd in tight.excluded_patterns)
    assert len(tight.patterns) + len(tight.excluded_patterns) == 42


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_init_rejects_bad_gains(pkg, ref_model):
    c, _ = _pair(pkg, ref_model)
    c._values["dt"] = -1.0
    with pytest.raises(ValueError, match="rejected"):
        c.reset()
    with pytest.raises(ValueError, match="positive"):
        _pair(pkg, ref_model, K=[1.0, -1.0, 1.0])


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_controller_compiles_strictly_and_runs_clean(generated, tmp_path):
    """-std=c99 -Wall -Wextra -Werror -pedantic, and a run under the sanitizers."""
    src = generated / "dual_planar3_cooperative.c"
    r = subprocess.run([CC, *STRICT, "-c", str(src), "-I", str(generated), "-o",
                        str(tmp_path / "c.o")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    main = tmp_path / "main.c"
    main.write_text("""
#include <stdio.h>
#include "dual_planar3_cooperative.h"
int main(void) {
    static dual_planar3_cooperative_gains g; static dual_planar3_cooperative_state s;
    static double store[4000], h[2 * 6], w[2] = {1.0, 1.0}, th0[DUAL_PLANAR3_CO_NP], u[6];
    double xc[3] = {1.0, 0.8, 0.0}, z[3] = {0.0, 0.0, 0.0};
    double q[6] = {0.3, 1.2, -1.5, 2.8, -1.2, 1.5};
    int i;
    for (i = 0; i < 12; ++i) h[i] = (i == 6) ? 0.0 : 1.0;
    g.dt = 1e-3; g.K_max = 4.0; g.cond_max = 1e3;
    for (i = 0; i < 3; ++i) { g.lam[i] = 1.0; g.K[i] = 1.0; }
    for (i = 0; i < 6 * DUAL_PLANAR3_CO_NP; ++i) g.Gamma[i] = 1.0;
    for (i = 0; i < DUAL_PLANAR3_CO_NP; ++i) th0[i] = 0.1 * i;
    for (i = 0; i < 36; ++i) g.Gamma_rho[i] = 1.0;
    for (i = 0; i < 18; ++i) g.gamma[i] = 1.0;
    for (i = 0; i < DUAL_PLANAR3_CO_NP; ++i) { g.theta_min[i] = -1e9; g.theta_max[i] = 1e9; }
    for (i = 0; i < 6; ++i) { g.p_min[i] = -1e9; g.p_max[i] = 1e9; g.u_max[i] = 1e9; }
    if (dual_planar3_cooperative_store_size(2) > 4000) return 3;
    if (dual_planar3_cooperative_init(&s, &g, 2, h, w, th0, store, 10) != -1) return 4;
    if (dual_planar3_cooperative_init(&s, &g, 2, h, w, th0, store, 4000) != 0) return 1;
    if (dual_planar3_cooperative_step(&s, xc, z, q, z, z, z, u) != 0) return 2;
    printf("%g\\n", u[0]);
    return 0;
}
""")
    exe = tmp_path / "main"
    r = subprocess.run([CC, *STRICT, "-O0", "-g", "-fsanitize=address,undefined",
                        "-fno-sanitize-recover=all", "-I", str(generated), "-o", str(exe),
                        str(main), str(src), str(generated / "dual_planar3.c"),
                        str(generated / "dual_planar3_api.c"), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert np.isfinite(float(run.stdout))


def test_state_struct_layout(pkg, ref_model):
    c, _ = _pair(pkg, ref_model)
    if c.backend() == "c":
        size = getattr(pkg._LIB._cdll, "dual_planar3_cooperative_state_size")
        size.restype = ctypes.c_long
        assert size() == ctypes.sizeof(c._State)


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_without_leakage_skips_failed_rows_exactly(pkg, ref_model):
    """sigma = theta_leak = K_leak = 0: the C step skips the blocks of actuators a pattern
    counts as failed once every estimate is boxed; the results stay those of the oracle, also
    after set_state puts estimates outside the boxes."""
    c, o = _pair(pkg, ref_model, sigma=0.0, theta_leak=0.0, K_leak=0.0)
    _step_for_step(c, o, ref_model, steps=10)
    rng = np.random.default_rng(8)
    state = [x + rng.normal(size=x.shape) for x in (o.theta_hat, o.rho_hat, o.K_hat)]
    c.set_state(*state)
    o.set_state(*state)
    _step_for_step(c, o, ref_model, steps=6)
    _rhs_agrees(c, o, ref_model, seed=9)


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_matches_the_oracle_with_the_velocity_limited_error(pkg, ref_model):
    """e_limit on (the states' errors partly beyond it): C, the fallback's kernels and the
    oracle step for step, and the rates."""
    cap = np.array([0.03, 0.02, 0.05])
    c, o = _pair(pkg, ref_model, e_limit=cap)
    beyond = inside = 0
    for xc, _, _, ref in _states(ref_model, 25):
        beyond += int(np.any(np.abs(xc - ref[0]) > cap))
        inside += int(np.all(np.abs(xc - ref[0]) < cap))
    assert beyond and inside
    _step_for_step(c, o, ref_model)
    _rhs_agrees(c, o, ref_model, seed=12)
    # fresh controllers: the cap changes the command only where an error is beyond it
    capped, free = _pair(pkg, ref_model, e_limit=cap)[0], _pair(pkg, ref_model)[0]
    for xc, xcd, q, ref in _states(ref_model, 25):
        d = np.max(np.abs(capped.command(xc, xcd, q, *ref) - free.command(xc, xcd, q, *ref)))
        assert (d > 1e-9) == bool(np.any(np.abs(xc - ref[0]) > cap)), d


def test_fallback_matches_the_oracle_with_the_velocity_limited_error(fallback_pkg, ref_model):
    c, o = _pair(fallback_pkg, ref_model, e_limit=np.array([0.03, 0.02, 0.05]))
    assert c.backend() == "numpy"
    _step_for_step(c, o, ref_model, steps=12)
    _rhs_agrees(c, o, ref_model, seed=4)


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_c_matches_the_oracle_with_the_options_off(pkg, ref_model):
    """The loops specialised for the options off (no boxes, leakage, dead-zone, saturation)."""
    c, o = _pair(pkg, ref_model, theta_bounds=None, p_bounds=None, sigma=0.0, deadzone=0.0,
                 u_max=None, K_max=None, vd_delay=0.0, theta_leak=0.0, K_leak=0.0)
    _step_for_step(c, o, ref_model, steps=10, acting=False)
    _rhs_agrees(c, o, ref_model, seed=6)


@pytest.mark.skipif(CC is None, reason="no C compiler")
@pytest.mark.parametrize("delay", [0.0, 1.0])
def test_c_matches_the_oracle_with_and_without_the_delayed_velocity_error(pkg, ref_model,
                                                                          delay):
    """``vd_delay`` at 1 (the default) and 0 (off): C and oracle step for step, and the rhs
    after some steps (which reads the last step's velocity error kept in the state)."""
    c, o = _pair(pkg, ref_model, vd_delay=delay)
    assert c.vd_delay == o.vd_delay == delay
    _step_for_step(c, o, ref_model, steps=10)
    _rhs_agrees(c, o, ref_model, seed=12)
    c.reset()
    o.reset()
    _step_for_step(c, o, ref_model, steps=3, acting=False)   # reset clears the kept error


def test_delayed_velocity_error_is_on_by_default_and_changes_the_estimates(pkg, ref_model):
    """The package's default is ``vd_delay = 1``; with it the estimates after two steps differ
    from those with the option off (the option reaches the compiled loops)."""
    opts = _options(ref_model, len(pkg.BASE_PARAM_NAMES))
    opts.pop("vd_delay")
    on, off = pkg.CooperativeController(**opts), pkg.CooperativeController(**opts,
                                                                            vd_delay=0.0)
    assert on.vd_delay == 1.0
    states = list(_states(ref_model, 3, seed=5))[1:]
    for xc, xcd, q, ref in states:
        on.step(xc, xcd, q, *ref)
        off.step(xc, xcd, q, *ref)
    assert np.max(np.abs(on.theta_hat - off.theta_hat)) > 1e-9


def test_theta0_standard_or_base(pkg, ref_model):
    """theta0 as the standard vector (mapped by BASE_MAP) or as the base vector gives the same
    controller, with the default gains computed at the same inertia."""
    K = np.asarray(pkg.BASE_MAP)
    theta = 0.8 * np.asarray(pkg.THETA)
    a = pkg.CooperativeController(dt=1e-3, theta0=theta, max_failures=1)
    b = pkg.CooperativeController(dt=1e-3, theta0=K @ theta, max_failures=1)
    o = _oracle(ref_model, dt=1e-3, theta0=K @ theta, max_failures=1,
                xc0=ref_model.system.object_pose)
    for name in ("theta_hat", "K", "Gamma", "gamma", "Gamma_rho", "theta_min", "theta_max"):
        _close(getattr(a, name), getattr(b, name), 1e-10)
    _close(a.theta_hat, o.theta_hat, 1e-14)
    _close(a.K, o.K, 1e-10)
    with pytest.raises(ValueError, match="theta0"):
        pkg.CooperativeController(dt=1e-3, theta0=np.ones(5), max_failures=1)


def _gcc() -> bool:
    if CC is None:
        return False
    r = subprocess.run([CC, "--version"], capture_output=True, text=True)
    return "gcc" in r.stdout.lower() or "free software foundation" in r.stdout.lower()


@pytest.mark.skipif(not _gcc(), reason="needs gcc's -fopt-info")
def test_c_loops_vectorise(generated, tmp_path):
    """The parameter loops of the blocks of working actuators (those that form ``PY``) are
    loops the compiler vectorises at -O3."""
    src = generated / "dual_planar3_cooperative.c"
    r = subprocess.run([CC, "-O3", "-std=c99", "-fopt-info-vec-optimized", "-c", str(src),
                        "-I", str(generated), "-o", str(tmp_path / "c.o")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = src.read_text().splitlines()
    loops = {int(m.group(1)) for m in re.finditer(rf"{src.name}:(\d+):\d+: optimized: loop "
                                                  rf"vectorized", r.stderr)}
    param = [n + 1 for n, line in enumerate(lines) if "for (p = 0; p < NP; ++p) {" in line
             and any("PY_ = " in x for x in lines[n + 1:n + 10])]
    assert len(param) == 8                          # 4 option variants in step and in rhs
    assert set(param) <= loops, (sorted(set(param) - loops), r.stderr[-2000:])


def test_the_bound_class_is_documented_and_finds_kernels_by_name(pkg):
    cls = pkg.CooperativeController
    assert cls.__name__ == "CooperativeController"
    assert cls.__doc__.startswith("dual_planar3: ") and "Gamma_rho" in cls.__doc__
    names = [k["name"] for k in cls._cfg["kernels"]]
    assert names == ["task", "actuator", "theta", "rho", "gain", "command"]


@pytest.mark.parametrize("bad", [{"dt": 0.0}, {"cond_max": 1.0}, {"K_max": 0.5},
                                 {"sigma": -1.0}, {"deadzone": -0.1}, {"vd_delay": -1.0},
                                 {"u_max": -1.0}, {"theta_leak": "fast"},
                                 {"Gamma": np.ones((2, 2))}, {"pattern_weights": np.zeros(42)}])
def test_one_keyword_resolution_for_the_class_and_the_oracle(pkg, ref_model, bad):
    """The generated class and the oracle resolve their keywords by one function
    (runtime/cooperative_options.py): the same values are refused with the same message."""
    opts = _options(ref_model, len(pkg.BASE_PARAM_NAMES))
    opts.update(bad)
    with pytest.raises(ValueError) as generated:
        pkg.CooperativeController(**opts)
    with pytest.raises(ValueError) as oracle:
        _oracle(ref_model, **opts)
    assert str(generated.value) == str(oracle.value)
