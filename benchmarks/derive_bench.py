"""Derivation benchmark: per robot and stage, seconds, and operation counts of the programs.

The operation count is sympy's ``count_ops`` over the straight-line program (common
subexpressions are already shared by the derivation), for ``tau = Y theta`` (inverse dynamics
with symbolic parameters) and for the regressor ``Y``.
"""

from __future__ import annotations

import time

from derive.arm import load_description
from derive.arm.model import Model

__all__ = ["bench_derivation"]


def bench_derivation(name: str) -> dict:
    """Derive the full model (D, C, g, tau, forward dynamics, Y, base parameters) of ``name``.

    Returns
    -------
    dict
        ``{"robot", "n", "p", "pb", "stages": {stage: s}, "total_s", "ops_tau", "ops_Y"}``.
    """
    t0 = time.perf_counter()
    desc = load_description(name)
    t_load = time.perf_counter() - t0
    model = Model(desc)
    model.numeric  # noqa: B018 - triggers the derivation
    model.base  # noqa: B018
    total = time.perf_counter() - t0
    stages = {"load": t_load, **model.timings}
    return {
        "robot": name, "n": desc.n, "p": len(model.params), "pb": model.base.count,
        "stages": stages, "total_s": total,
        "ops_tau": model.program("inverse_dynamics").op_count(),
        "ops_Y": model.program("regressor").op_count(),
    }
