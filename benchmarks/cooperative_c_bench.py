"""Generated cooperative controller: C step cost and state size against ``max_failures``.

``python -m benchmarks.cooperative_c_bench [--systems dual_planar3 dual_puma560] [--quick]``. For each
system: generate its package into a scratch directory (compiled, to choose the patterns at the
nominal pose with the package's own ``E`` and ``ik``), write a C harness that initialises
``<system>_cooperative_state`` with the patterns of each bound and times
``<system>_cooperative_step`` on inputs that change every iteration, and, for comparison, the
model functions the step evaluates (``E`` and ``task_base_regressor``: the controller runs on
the task-space base parameters, ``p`` = the package's ``<SYSTEM>_CO_NP``). Best of five repeats of
process CPU time (the machine may be shared),
compiled with the package's flags (``-O3``) and, for comparison, with ``-march=native`` added.
Figures only.
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np

import codegen
from runtime import build
from codegen.pipeline import c_sources, generate
from codegen.controllers import controller_spec

from .table import print_table

__all__ = ["bench_coop_c", "TARGETS_US"]

#: Targets of issue 11 (µs per step): all 42 patterns of dual_planar3, dual_puma560 at 2.
TARGETS_US = {("dual_planar3", 3): 10.0, ("dual_puma560", 2): 100.0}
BOUNDS = {"dual_planar3": (1, 2, 3), "dual_puma560": (1, 2, 3)}

_HEAD = """\
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "{robot}.h"
#include "{robot}_cooperative.h"
static double now(void) {{
    struct timespec t; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}}
static volatile double sink;
static const double xc0[{nc}] = {{ {xc} }};
static const double q0[{nm}] = {{ {q} }};
static const double th0[{p}] = {{ {theta} }};
int main(void) {{
    static {robot}_cooperative_gains g;
    static {robot}_cooperative_state s;
    double xc[{nc}], xcd[{nc}], q[{nm}], ref[{nc}], zero[{nc}] = {{0}}, u[{nm}];
    double E[{nm} * {nc}], Y[{nc} * {p}];
    long k, it; int i, rep; double best, t0, t;
    g.dt = 1e-3; g.sigma = 0.0; g.deadzone = 0.0; g.K_max = 4.0; g.cond_max = 1e3;
    for (i = 0; i < {nc}; ++i) {{ g.lam[i] = 5.0; g.K[i] = 10.0; }}
    for (i = 0; i < {nm} * {p}; ++i) g.Gamma[i] = 1e-3;   /* p: the base parameters */
    for (i = 0; i < {nm} * {nm}; ++i) g.Gamma_rho[i] = 1e-3;
    for (i = 0; i < {nm} * {nc}; ++i) g.gamma[i] = 1e-3;
    for (i = 0; i < {p}; ++i) {{ g.theta_min[i] = -1e9; g.theta_max[i] = 1e9; }}
    for (i = 0; i < {nm}; ++i) {{ g.p_min[i] = -1e9; g.p_max[i] = 1e9; g.u_max[i] = 1e9; }}
    for (i = 0; i < {nc}; ++i) {{ xc[i] = xc0[i]; xcd[i] = 0.01; ref[i] = xc0[i] + 1e-3; }}
    for (i = 0; i < {nm}; ++i) q[i] = q0[i];
"""

_CASE = """\
    {{
        static const double h[{nk} * {nm}] = {{ {masks} }};
        static double w[{nk}], store[{store}];
        for (i = 0; i < {nk}; ++i) w[i] = 1.0;
        if ({robot}_cooperative_init(&s, &g, {nk}, h, w, th0, store, {store}) != 0) return 1;
        best = 1e30;
        for (rep = 0; rep < 5; ++rep) {{
            t0 = now();
            for (it = 0; it < {iters}; ++it) {{
                xcd[it % {nc}] += 1e-9;
                {robot}_cooperative_step(&s, xc, xcd, q, ref, zero, zero, u); sink = u[0];
            }}
            t = (now() - t0) / {iters}; if (t < best) best = t;
        }}
        printf("step %d %.3f\\n", {mf}, best * 1e6);
    }}
"""

_MODEL = """\
    best = 1e30;
    for (rep = 0; rep < 5; ++rep) {{
        t0 = now();
        for (k = 0; k < {iters}; ++k) {{
            xcd[k % {nc}] += 1e-9;
            {robot}_E(xc, q, E); {robot}_{regressor}(xc, xcd, q, xcd, zero, Y);
            sink = E[0] + Y[0];
        }}
        t = (now() - t0) / {iters}; if (t < best) best = t;
    }}
    printf("model 0 %.3f\\n", best * 1e6);
    return 0;
}}
"""


def _list(x) -> str:
    return ", ".join(repr(float(v)) for v in np.asarray(x).reshape(-1))


def bench_coop_c(system: str, bounds=(1, 2, 3), quick: bool = False) -> list:
    """Rows ``[system, max_failures, patterns, p, state, step µs (package flags), step µs
    (package flags and -march=native), model µs, target]`` (``p``: estimated parameters per
    block, the base ones)."""
    import derive
    from runtime import patterns as pat

    model = derive.load(system)
    with tempfile.TemporaryDirectory(prefix="bench-coop-") as tmp:
        out = Path(tmp) / system
        generate(model, out)
        pkg = codegen.load(out)
        cfg = pkg.CooperativeController._cfg          # the controller's sizes
        nm, nc, p = int(cfg["nm"]), int(cfg["n_c"]), int(cfg["p"])
        theta0 = pkg.CooperativeController.base_map @ np.asarray(pkg.THETA, dtype=float)
        xc = np.asarray(pkg.OBJECT_POSE, dtype=float)
        q = pkg.ik(xc)
        E = np.asarray(pkg.E(xc, q), dtype=float)
        src = _HEAD.format(robot=system, nc=nc, nm=nm, p=p, xc=_list(xc), q=_list(q),
                           theta=_list(theta0))
        sizes = {"p": p}
        for mf in bounds:
            kept, _ = pat.select_patterns([E], mf, 1e3)
            masks = pat.pattern_masks(kept, nm)
            nk = len(kept)
            sizes[mf] = (nk, nm * nk * (p + nm + nc))
            steps = max(20, int((2e4 if not quick else 2e3) / nk))
            src += _CASE.format(robot=system, nk=nk, nm=nm, nc=nc, mf=mf, iters=steps,
                                masks=_list(masks), store=nk * (nm * (p + nm + nc) + nm + 1))
        src += _MODEL.format(robot=system, nc=nc, iters=2000 if quick else 20000,
                             regressor=cfg["regressor"])
        (out / "bench_coop.c").write_text(src)
        names = c_sources(system, [controller_spec(law.name) for law in model.controller_laws()])
        times = {}
        for flavour, extra in (("", []), ("native", ["-march=native"])):
            exe = out / f"bench_coop{flavour}"
            subprocess.run([*build.find_compiler(), *[f for f in build.CFLAGS if f != "-fPIC"],
                            *extra, "-I", str(out), "-o", str(exe), str(out / "bench_coop.c"),
                            *[str(s) for s in build.sources(out, names)], "-lm"], check=True,
                           capture_output=True, text=True)
            res = subprocess.run([str(exe)], check=True, capture_output=True, text=True)
            for line in res.stdout.splitlines():
                kind, mf, us = line.split()
                times[(kind + flavour, int(mf))] = float(us)
    model_us = times[("model", 0)]
    rows = []
    for mf in bounds:
        nk, state = sizes[mf]
        target = TARGETS_US.get((system, mf))
        rows.append([system, mf, nk, sizes["p"], state, f"{times[('step', mf)]:.1f}",
                     f"{times[('stepnative', mf)]:.1f}", f"{model_us:.1f}",
                     "" if target is None else f"<= {target:g}"])
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.cooperative_c_bench")
    ap.add_argument("--systems", nargs="*", default=list(BOUNDS))
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    report(args.systems, args.quick)
    return 0


def report(systems=tuple(BOUNDS), quick: bool = False) -> None:
    """Print the table (see the module docstring)."""

    rows = []
    for name in systems:
        rows += bench_coop_c(name, BOUNDS.get(name, (1, 2)), quick)
    print("== Generated cooperative controller in C, us per step (best of 5, -O3); the model")
    print("   functions E and task_base_regressor it evaluates, alone, for comparison\n")
    print_table(rows, ["system", "max_failures", "patterns", "p", "state", "step",
                  "step -march=native", "E + Y_b", "target"])


if __name__ == "__main__":
    raise SystemExit(main())
