"""Nanoseconds per call of the generated C functions, measured by a C harness.

For one robot: generate its package into a scratch directory, write a harness that calls every
flat function ``<robot>_<fn>`` (and the concurrent controller's step when present) on inputs
that change every iteration (so nothing is hoisted out of the loop), compile it with the
package's own flags and report the best of several repeats.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from runtime import build
from codegen.controllers import controller_spec
from codegen.pipeline import c_sources, generate

__all__ = ["bench_c"]

_HARNESS_HEAD = """\
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "{robot}.h"
{extra_include}
static double now(void) {{
    struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec;
}}
static double in[8][{size}];
static double out[4][{size}];
static volatile double sink;
int main(void) {{
    long k, N; int i, rep; double best, t0, t;
    for (i = 0; i < 8; ++i) for (k = 0; k < {size}; ++k) in[i][k] = 0.1 + 0.37 * k - 0.11 * i;
"""

_TIME_ONE = """\
    N = {iters}; best = 1e30;
    for (rep = 0; rep < 5; ++rep) {{
        t0 = now();
        for (k = 0; k < N; ++k) {{ in[0][k % {n}] += 1e-7; {call}; sink = out[0][0]; }}
        t = (now() - t0) / N; if (t < best) best = t;
    }}
    printf("%s %.1f\\n", {label}, best * 1e9);
"""


def _calls(robot: str, specs) -> list:
    calls = []
    for s in specs:
        args = [f"in[{i}]" for i in range(len(s.inputs))]
        args += [f"out[{i}]" for i in range(len(s.outputs))]
        calls.append((s.name, f"{robot}_{s.name}({', '.join(args)})"))
    return calls


def bench_c(model, iters: int = 200_000, controller: bool = True) -> dict:
    """``{function: ns per call}`` for the generated C of ``model``.

    With ``controller``, also ``concurrent_step`` and ``concurrent_step_base`` (the concurrent
    controller with standard and base parameters) when the package has the controller.
    """
    specs = model.function_specs()
    robot = model.name
    n = model.n
    with tempfile.TemporaryDirectory(prefix="bench-") as tmp:
        pkg = Path(tmp) / robot
        generate(model, pkg, compile_check=False)
        has_ctrl = controller and (pkg / f"{robot}_concurrent.h").exists()
        size = 4096
        src = _HARNESS_HEAD.format(robot=robot, size=size,
                                   extra_include=(f'#include "{robot}_concurrent.h"'
                                                  if has_ctrl else ""))
        for name, call in _calls(robot, specs):
            src += _TIME_ONE.format(iters=iters, n=n, call=call, label=f'"{name}"')
        if has_ctrl:
            src += _controller_code(robot, model, iters)
        src += "    return 0;\n}\n"
        (pkg / "bench.c").write_text(src)
        cc = build.find_compiler()
        names = c_sources(robot, [controller_spec(law.name) for law in model.controller_laws()])
        sources = [str(p) for p in build.sources(pkg, names)]  # controllers included
        exe = pkg / "bench"
        subprocess.run([*cc, *[f for f in build.CFLAGS if f != "-fPIC"], "-o", str(exe),
                        str(pkg / "bench.c"), *sources, "-lm"], check=True,
                       capture_output=True, text=True)
        res = subprocess.run([str(exe)], check=True, capture_output=True, text=True)
    out = {}
    for line in res.stdout.splitlines():
        name, val = line.split()
        out[name] = float(val)
    return out


def _controller_code(robot: str, model, iters: int) -> str:
    na = sum(model.desc.actuators)
    p, pb = len(model.params), model.base.count
    code = [f"    {{ static {robot}_concurrent_state s; static {robot}_concurrent_gains g; "
            f"static double th0[{max(p, pb)}]; int a, j, base;",
            "      for (base = 0; base < 2; ++base) {",
            "        g.use_base = base; g.dt = 1e-3;",
            f"        for (j = 0; j < {model.n}; ++j) g.lam[j] = 5.0;",
            f"        for (a = 0; a < {na}; ++a) {{ g.K[a] = 10.0; g.gamma[a] = 1.0; "
            f"for (j = 0; j < {max(p, pb)}; ++j) g.Gamma[a * {max(p, pb)} + j] = 0.1; }}",
            f"        for (j = 0; j < {max(p, pb)}; ++j) th0[j] = 0.1 * (j + 1);",
            f"        if ({robot}_concurrent_init(&s, &g, th0) != 0) return 1;"]
    code.append(_TIME_ONE.format(
        iters=iters, n=model.n,
        call=f"{robot}_concurrent_step(&s, in[0], in[1], in[2], in[3], in[4], out[0])",
        label='base ? "concurrent_step_base" : "concurrent_step"'))
    code.append("      } }")
    return "\n".join(code) + "\n"
