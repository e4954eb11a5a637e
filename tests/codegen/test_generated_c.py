"""Compile and run the generated C; compare it and the Python callables with the sympy programs.

The oracle is each spec's own :meth:`derive.program.Program.lambdify` (numpy evaluation of the
same straight-line program), at random states with perturbed parameters.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import threading
import warnings
from pathlib import Path

import numpy as np
import pytest

import codegen
from codegen import pipeline
from tests.codegen.toy_model import toy_model

CC = shutil.which(os.environ.get("CC", "cc"))
pytestmark = pytest.mark.skipif(CC is None, reason="no C compiler")
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
SANITIZE = ["-O0", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
            "-fno-sanitize-recover=all"]
N_STATES = 3
ROBOTS = ["toy2", "planar3", "puma560"]
SMALL = ["toy2", "planar3"]  # enough for the build and loading mechanics
_CACHE: dict = {}


def _model(name: str):
    if name == "toy2":
        return toy_model()
    import derive

    return derive.load(name)


def _generated(name: str, generated_package):
    """``(model, specs, package directory, loaded package)``, generated once per session."""
    if name not in _CACHE:
        model = _model(name)
        out = generated_package(name)
        _CACHE[name] = model, {s.name: s for s in model.function_specs()}, out, codegen.load(out)
    return _CACHE[name]


@pytest.fixture(scope="module", params=ROBOTS)
def generated(request, generated_package):
    """Every test robot."""
    return _generated(request.param, generated_package)


@pytest.fixture(scope="module", params=SMALL)
def small(request, generated_package):
    """The small test robots."""
    return _generated(request.param, generated_package)


@pytest.fixture(scope="module")
def sanitized(generated, tmp_path_factory):
    """The library's two sources compiled once with strict warnings and sanitizers (objects)."""
    model, _, out, _ = generated
    objs = []
    d = tmp_path_factory.mktemp("asan")
    for src in (f"{model.name}.c", f"{model.name}_api.c"):
        obj = d / (src + ".o")
        proc = subprocess.run([CC, *STRICT, *SANITIZE, "-c", str(out / src), "-I", str(out),
                               "-o", str(obj)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
        objs.append(obj)
    return objs


def _samples(spec, theta, rng, n_states=N_STATES) -> list:
    """Random inputs per argument, shape (n_states, size); theta perturbed around nominal."""
    values = []
    for a in spec.inputs:
        if a.name == "theta":
            values.append(theta * (1 + 0.2 * rng.uniform(-1, 1, (n_states, len(theta)))))
        else:
            values.append(rng.uniform(-1.5, 1.5, (n_states, a.shape[0])))
    return values


def _reference(spec, values) -> list:
    """Each output at each state, shape (n_states, rows, cols), from the sympy program."""
    outs = spec.program.lambdify()(*[v.T for v in values])
    return [np.moveaxis(np.asarray(o, dtype=float), -1, 0) for o in outs]


def _close(actual, expected, rtol=1e-10):
    scale = max(1.0, float(np.max(np.abs(expected))))
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=rtol * scale)


def _compile(out_dir: Path, sources, exe: Path, flags):
    cmd = [CC, *flags, "-I", str(out_dir), *map(str, sources), "-o", str(exe), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def _harness(robot: str, specs: dict, theta, rng) -> tuple:
    """C source calling every function single and batched at random states, and the inputs."""
    lines = ["#include <stdio.h>", f'#include "{robot}.h"', "", "int main(void)", "{",
             "  int s, i;"]
    inputs = {}
    for name, spec in specs.items():
        values = inputs[name] = _samples(spec, theta, rng)
        lines.append("  {")
        for k, (a, v) in enumerate(zip(spec.inputs, values)):
            lit = ", ".join(repr(float(x)) for x in v.ravel())
            lines.append(f"    static const double in{k}[{v.size}] = {{{lit}}};")
        for k, a in enumerate(spec.outputs):
            size = a.shape[0] * a.shape[1] * N_STATES
            lines.append(f"    static double one{k}[{size}], many{k}[{size}];")
        stride = [a.shape[0] for a in spec.inputs]
        osize = [a.shape[0] * a.shape[1] for a in spec.outputs]
        ins1 = [f"in{k} + s * {m}" for k, m in enumerate(stride)]
        outs1 = [f"one{k} + s * {m}" for k, m in enumerate(osize)]
        lines.append(f"    for (s = 0; s < {N_STATES}; ++s)")
        lines.append(f"      if ({robot}_{name}({', '.join(ins1 + outs1)})) return 1;")
        args = [f"in{k}" for k in range(len(stride))] + [f"many{k}" for k in range(len(osize))]
        lines.append(f"    if ({robot}_{name}_batch({N_STATES}, {', '.join(args)})) return 1;")
        for k, a in enumerate(spec.outputs):
            for kind in ("one", "many"):
                lines.append(f'    printf("{name} {a.name} {kind}");')
                lines.append(f"    for (i = 0; i < {osize[k] * N_STATES}; ++i) "
                             f'printf(" %.17g", {kind}{k}[i]);')
                lines.append('    printf("\\n");')
        lines.append("  }")
    lines += ["  return 0;", "}", ""]
    return "\n".join(lines), inputs


def _parse(stdout: str) -> dict:
    out = {}
    for line in stdout.splitlines():
        fn, arg, kind, *nums = line.split()
        out[fn, arg, kind] = np.array([float(x) for x in nums])
    return out


def test_sources_compile_with_strict_warnings(generated, tmp_path):
    model, _, out, _ = generated
    sources = sorted(out.glob("*.c"))
    assert {f"{model.name}.c", f"{model.name}_api.c", "example.c"} <= {s.name for s in sources}
    for src in sources:
        proc = subprocess.run([CC, *STRICT, "-O2", "-c", str(src), "-I", str(out), "-o",
                               str(tmp_path / (src.name + ".o"))], capture_output=True, text=True)
        assert proc.returncode == 0, f"{src.name}:\n{proc.stderr}"


def test_library_exports_only_prefixed_symbols(generated):
    model, specs, out, _ = generated
    lib = out / "build" / f"lib{model.name}.so"
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("no nm")
    proc = subprocess.run([nm, "-D", "--defined-only", str(lib)], capture_output=True,
                          text=True, check=True)
    names = [ln.split()[-1] for ln in proc.stdout.splitlines() if ln.strip()]
    assert names and all(n.startswith(model.name + "_") for n in names), names
    for fn in specs:
        for sfx in ("", "_batch", "_casadi"):
            assert f"{model.name}_{fn}{sfx}" in names


def test_c_harness_under_sanitizers_matches_sympy(generated, sanitized, tmp_path):
    model, specs, out, pkg = generated
    rng = np.random.default_rng(7)
    src, inputs = _harness(model.name, specs, pkg.THETA, rng)
    (tmp_path / "harness.c").write_text(src)
    exe = tmp_path / "harness"
    _compile(out, [tmp_path / "harness.c", *sanitized], exe, STRICT + SANITIZE)
    proc = subprocess.run([str(exe)], capture_output=True, text=True,
                          env=dict(os.environ, ASAN_OPTIONS="detect_leaks=1"))
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    got = _parse(proc.stdout)
    for name, spec in specs.items():
        refs = _reference(spec, inputs[name])
        for a, ref in zip(spec.outputs, refs):
            rows, cols = a.shape
            for kind in ("one", "many"):
                c = got[name, a.name, kind].reshape(N_STATES, cols, rows).transpose(0, 2, 1)
                _close(c, ref)


def test_example_program_runs_clean_and_matches_python(generated, sanitized, tmp_path):
    model, _, out, pkg = generated
    exe = tmp_path / "example"
    _compile(out, [out / "example.c", *sanitized], exe, STRICT + SANITIZE)
    proc = subprocess.run([str(exe)], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    tau = np.array([float(ln.split("=")[1]) for ln in proc.stdout.splitlines()])
    n = pkg.N_JOINTS
    q, qd, qdd = ([(j + 1) / 10 + k / 20 for j in range(n)] for k in range(3))
    _close(tau, pkg.inverse_dynamics(q, qd, qdd), rtol=1e-13)  # -O0 here, -O3 in the library


def test_makefile_builds_library_and_example(small, tmp_path):
    model, _, out, _ = small
    if shutil.which("make") is None:
        pytest.skip("no make")
    work = tmp_path / model.name
    shutil.copytree(out, work, ignore=shutil.ignore_patterns("build"))
    proc = subprocess.run(["make", "-s", "-C", str(work), "all", "run-example"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "tau[0] =" in proc.stdout
    for f in (f"lib{model.name}.a", f"lib{model.name}.so", "example"):
        assert (work / "build" / f).is_file()


def test_cmake_builds_library_and_example(small, tmp_path):
    model, _, out, _ = small
    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("no cmake")
    work = tmp_path / model.name
    shutil.copytree(out, work, ignore=shutil.ignore_patterns("build"))
    for cmd in ([cmake, "-S", str(work), "-B", str(tmp_path / "b")],
                [cmake, "--build", str(tmp_path / "b")]):
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    proc = subprocess.run([str(tmp_path / "b" / f"{model.name}_example")], capture_output=True,
                          text=True)
    assert proc.returncode == 0 and "tau[0] =" in proc.stdout


_STANDALONE = """
import sys
for blocked in ("sympy", "derive", "codegen", "casadi", "jinja2"):
    sys.modules[blocked] = None  # importing any of them now fails
sys.path.insert(0, sys.argv[1])
import json
import {robot} as pkg
n = pkg.N_JOINTS
ctrl = pkg.ConcurrentController(sigma=0.1, u_max=50.0, p_bounds=(-1.0, 1.0))
u = ctrl.step([0.1] * n, [0.0] * n, [0.0] * n, [0.0] * n, [0.0] * n)
print(pkg.backend(), json.dumps([pkg.inverse_dynamics([0.1] * n, [0.0] * n, [0.0] * n).tolist(),
                                 u.tolist(), ctrl.theta_hat.tolist()]))
"""


def test_package_works_standalone_without_the_repository(small, tmp_path):
    model, _, out, pkg = small
    shutil.copytree(out, tmp_path / model.name, ignore=shutil.ignore_patterns("build"))
    proc = subprocess.run([sys.executable, "-c", _STANDALONE.format(robot=model.name),
                           str(tmp_path)], cwd=tmp_path, capture_output=True, text=True,
                          env=dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "cache")))
    assert proc.returncode == 0, proc.stderr
    backend, data = proc.stdout.split(" ", 1)
    tau, u, theta_hat = json.loads(data)
    n = pkg.N_JOINTS
    assert backend == "c"
    np.testing.assert_array_equal(tau, pkg.inverse_dynamics([0.1] * n, [0.0] * n, [0.0] * n))
    ctrl = pkg.ConcurrentController(sigma=0.1, u_max=50.0, p_bounds=(-1.0, 1.0))
    np.testing.assert_array_equal(u, ctrl.step(*[[0.1] * n] + [[0.0] * n] * 4))
    np.testing.assert_array_equal(theta_hat, ctrl.theta_hat)


def test_python_single_and_batched_match_sympy(generated):
    _, specs, _, pkg = generated
    assert pkg.backend() == "c"
    rng = np.random.default_rng(11)
    for name, spec in specs.items():
        values = _samples(spec, pkg.THETA, rng)
        refs = _reference(spec, values)
        fn = getattr(pkg, name)
        batched = fn(*values)
        batched = batched if isinstance(batched, tuple) else (batched,)
        for a, got, ref in zip(spec.outputs, batched, refs):
            expected = ref[:, :, 0] if a.shape[1] == 1 else ref
            assert got.shape == expected.shape and got.flags.c_contiguous
            _close(got, expected)
        for s in range(N_STATES):
            single = fn(*[v[s] for v in values])
            single = single if isinstance(single, tuple) else (single,)
            for a, got, ref in zip(spec.outputs, single, refs):
                _close(got, ref[s, :, 0] if a.shape[1] == 1 else ref[s])
            lists = fn(*[v[s].tolist() for v in values])
            _close(lists if not isinstance(lists, tuple) else lists[0], single[0])


def test_python_defaults_shared_arguments_and_errors(generated):
    _, _, _, pkg = generated
    n = pkg.N_JOINTS
    rng = np.random.default_rng(3)
    Q, QD, QDD = rng.uniform(-1, 1, (3, 5, n))
    tau = pkg.inverse_dynamics(Q, QD, QDD)  # theta defaults to THETA, shared by all states
    for s in range(5):
        np.testing.assert_array_equal(tau[s], pkg.inverse_dynamics(Q[s], QD[s], QDD[s]))
    np.testing.assert_array_equal(pkg.inverse_dynamics(Q, QD[0], QDD)[1],
                                  pkg.inverse_dynamics(Q[1], QD[0], QDD[1]))
    assert pkg.inverse_dynamics(Q[:0], QD[:0], QDD[:0]).shape == (0, n)
    np.testing.assert_allclose(pkg.base_params(), pkg.BASE_MAP @ pkg.THETA)
    assert pkg.THETA.shape == (len(pkg.PARAM_NAMES),) and not pkg.THETA.flags.writeable
    assert pkg.BASE_MAP.shape == (len(pkg.BASE_PARAM_NAMES), len(pkg.PARAM_NAMES))
    assert len(pkg.ACTUATORS) == n
    with pytest.raises(ValueError, match="qdd"):
        pkg.inverse_dynamics(Q[0], QD[0], QDD[0, :-1])
    with pytest.raises(ValueError, match="states"):
        pkg.inverse_dynamics(Q, QD[:2], QDD)
    with pytest.raises(ValueError):
        pkg.inverse_dynamics(1.0, QD[0], QDD[0])
    with pytest.raises(TypeError):
        pkg.inverse_dynamics(Q[0])


def test_python_calls_are_thread_safe(generated):
    _, _, _, pkg = generated
    n = pkg.N_JOINTS
    rng = np.random.default_rng(5)
    states = rng.uniform(-1, 1, (8, 3, n))
    expected = [pkg.inverse_dynamics(*s) for s in states]
    errors = []

    def work(k):
        for _ in range(300):
            if not np.array_equal(pkg.inverse_dynamics(*states[k]), expected[k]):
                errors.append(k)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(states))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors


# -- first use: building, staleness, read-only packages, no compiler ---------------------------
@pytest.fixture
def fresh_copy(small, tmp_path, monkeypatch):
    """A copy of the package without build/, and a private user cache directory."""
    model, specs, out, _ = small
    work = tmp_path / model.name
    shutil.copytree(out, work, ignore=shutil.ignore_patterns("build"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return model, specs, work


def test_library_is_built_on_first_use_and_rebuilt_when_stale(fresh_copy):
    model, _, work = fresh_copy
    pkg = codegen.load(work)
    assert not (work / "build").exists()  # importing does not build
    n = pkg.N_JOINTS
    tau = pkg.inverse_dynamics(np.zeros(n), np.zeros(n), np.zeros(n))
    lib = work / "build" / f"lib{model.name}.so"
    assert lib.is_file() and pkg.backend() == "c"
    stamp = Path(str(lib) + ".digest")
    stamp.write_text("0" * 64 + "\n")
    pkg2 = codegen.load(work)
    np.testing.assert_array_equal(pkg2.inverse_dynamics(np.zeros(n), np.zeros(n), np.zeros(n)),
                                  tau)
    assert stamp.read_text().strip() != "0" * 64


def test_read_only_package_builds_into_the_user_cache(fresh_copy, tmp_path):
    model, _, work = fresh_copy
    pkg = codegen.load(work)
    build = pkg._runtime.build
    original = build.build_shared

    def no_write(package_dir, robot, names, out_dir=None, **kw):
        if Path(out_dir) == work / "build":
            raise PermissionError(f"read-only: {out_dir}")
        return original(package_dir, robot, names, out_dir, **kw)

    build.build_shared = no_write
    assert pkg.backend() == "c"
    assert not (work / "build").exists()
    assert list((tmp_path / "cache").rglob(f"lib{model.name}.so"))


def test_without_a_compiler_the_casadi_fallback_matches(fresh_copy, monkeypatch):
    model, specs, work = fresh_copy
    monkeypatch.setenv("CC", "/nonexistent/cc")
    pkg = codegen.load(work)
    rng = np.random.default_rng(13)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert pkg.backend() == "casadi"
    assert len(caught) == 1 and "CasADi" in str(caught[0].message)
    for name, spec in specs.items():
        values = _samples(spec, pkg.THETA, rng)
        refs = _reference(spec, values)
        fn = getattr(pkg, name)
        for a, ref in zip(spec.outputs, refs):
            expected = ref[:, :, 0] if a.shape[1] == 1 else ref
            _close(fn(*values), expected)
            _close(fn(*[v[1] for v in values]), expected[1])
