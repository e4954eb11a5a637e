"""Time a generated package: C per call, Python (ctypes) per call, and plain ``casadi.Function``.

``python -m benchmarks.c_harness generated/planar3 [--reps N]`` writes a small C timing program
for the package into a temporary directory, compiles it with the package sources at ``-O3``,
runs it, then times the same functions from Python through the package and through the
serialized CasADi functions. The Python overhead of a call is its time minus the C time.
Numbers are the best of several rounds (the least disturbed by other load on the machine).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
import timeit
from pathlib import Path

import numpy as np

__all__ = ["harness_source", "time_c", "time_python", "main"]

_PRELUDE = """#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "{robot}.h"

static double now(void)
{{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}}

int main(int argc, char **argv)
{{
  long reps = argc > 1 ? atol(argv[1]) : 100000, r;
  int round;
  volatile double sink = 0.0;
  double t0, best;
"""


def harness_source(robot: str, signatures: dict) -> str:
    """C source timing every function of ``signatures`` (the package's ``_SIGNATURES``)."""
    lines = [_PRELUDE.format(robot=robot)]
    for name, (inputs, outputs) in signatures.items():
        lines.append("  {")
        args = []
        for k, (arg, size) in enumerate(inputs):
            if arg == "theta":
                args.append(f"{robot}_nominal_theta")
                continue
            vals = ", ".join(repr(round(0.3 + 0.1 * ((j + k) % 7), 3)) for j in range(size))
            lines.append(f"    static const double in{k}[{size}] = {{{vals}}};")
            args.append(f"in{k}")
        for k, (_, rows, cols) in enumerate(outputs):
            lines.append(f"    static double out{k}[{rows * cols}];")
            args.append(f"out{k}")
        call = f"{robot}_{name}({', '.join(args)})"
        lines += [
            "    best = 1e30;",
            "    for (round = 0; round < 5; ++round) {",
            "      t0 = now();",
            f"      for (r = 0; r < reps; ++r) {{ if ({call}) return 1; sink += out0[0]; }}",
            "      if (now() - t0 < best) best = now() - t0;",
            "    }",
            f'    printf("{name} %.1f\\n", 1e9 * best / (double)reps);',
            "  }",
        ]
    lines += ["  (void)sink;", "  return 0;", "}", ""]
    return "\n".join(lines)


def time_c(package_dir, pkg, reps: int = 100000) -> dict:
    """Nanoseconds per call of each C function, ``{name: ns}``."""
    cc = shutil.which("cc")
    if cc is None:
        raise RuntimeError("no C compiler")
    package_dir = Path(package_dir)
    robot = pkg.ROBOT
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "harness.c"
        src.write_text(harness_source(robot, pkg._SIGNATURES))
        exe = Path(tmp) / "harness"
        subprocess.run([cc, "-O3", "-std=c99", "-I", str(package_dir), str(src),
                        str(package_dir / f"{robot}.c"), str(package_dir / f"{robot}_api.c"),
                        "-o", str(exe), "-lm"], check=True, capture_output=True)
        out = subprocess.run([str(exe), str(reps)], check=True, capture_output=True, text=True)
    return {ln.split()[0]: float(ln.split()[1]) for ln in out.stdout.splitlines()}


def time_python(package_dir, pkg, number: int = 20000) -> dict:
    """Microseconds per single-state call, ``{name: (package, casadi.Function)}``."""
    import casadi

    blob = (Path(package_dir) / f"{pkg.ROBOT}_functions.casadi").read_text()
    fns = {f.name(): f for f in casadi.StringDeserializer(blob).unpack()}
    rng = np.random.default_rng(0)
    out = {}
    for name, (inputs, _) in pkg._SIGNATURES.items():
        args = [pkg.THETA if a == "theta" else rng.uniform(-1, 1, size) for a, size in inputs]
        f = getattr(pkg, name)
        g = fns[f"{pkg.ROBOT}_{name}_casadi"]
        f(*args)
        t_pkg = min(timeit.repeat(lambda: f(*args), number=number, repeat=7)) / number
        t_ca = min(timeit.repeat(lambda: g(*args), number=number // 20,
                                 repeat=5)) / (number // 20)
        out[name] = (1e6 * t_pkg, 1e6 * t_ca)
    return out


def main(argv=None) -> int:
    """Print the table for one package directory."""
    p = argparse.ArgumentParser(prog="python -m benchmarks.c_harness")
    p.add_argument("package", type=Path, help="generated package directory")
    p.add_argument("--reps", type=int, default=100000, help="C calls per timing round")
    args = p.parse_args(argv)
    import codegen

    pkg = codegen.load(args.package)
    c = time_c(args.package, pkg, args.reps)
    py = time_python(args.package, pkg)
    print(f"{pkg.ROBOT}: per-call times (best of rounds), backend {pkg.backend()}")
    print(f"{'function':<18s} {'C [us]':>8s} {'ctypes [us]':>12s} {'overhead [us]':>14s} "
          f"{'casadi.Function [us]':>21s}")
    for name, (t_pkg, t_ca) in py.items():
        t_c = c[name] / 1000.0
        print(f"{name:<18s} {t_c:8.3f} {t_pkg:12.2f} {t_pkg - t_c:14.2f} {t_ca:21.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
