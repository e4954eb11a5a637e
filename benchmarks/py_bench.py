"""Per-call cost from Python: generated package (ctypes on the C library) vs casadi.Function."""

from __future__ import annotations

import tempfile
import timeit
from pathlib import Path

import numpy as np

import codegen
from codegen.pipeline import generate
from codegen.sympy_to_casadi import program_to_function

__all__ = ["bench_python"]


def _best_us(fn, number: int) -> float:
    return min(timeit.repeat(fn, number=number, repeat=5)) / number * 1e6


def bench_python(model, c_ns: float | None = None, number: int = 20_000) -> dict:
    """Microseconds per ``inverse_dynamics`` call: generated package, plain casadi.Function.

    ``overhead_us`` subtracts the C function's own time ``c_ns`` when given.
    """
    n = model.n
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-1, 1, n) for _ in range(3))
    with tempfile.TemporaryDirectory(prefix="bench-py-") as tmp:
        pkg_dir = Path(tmp) / model.name
        generate(model, pkg_dir, compile_check=True)
        pkg = codegen.load(pkg_dir)
        th = pkg.THETA
        pkg.inverse_dynamics(q, qd, qdd, th)
        t_pkg = _best_us(lambda: pkg.inverse_dynamics(q, qd, qdd, th), number)
        Q = rng.uniform(-1, 1, (1000, n))
        t_batch = _best_us(lambda: pkg.inverse_dynamics(Q, Q, Q, th), 50) / 1000
    f = program_to_function("id", model.program("inverse_dynamics"))
    t_casadi = _best_us(lambda: f(q, qd, qdd, th), number // 4)
    out = {"package_us": t_pkg, "casadi_function_us": t_casadi, "batch_per_state_us": t_batch}
    if c_ns is not None:
        out["overhead_us"] = t_pkg - c_ns * 1e-3
    return out
