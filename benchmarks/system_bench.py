"""Cooperating systems: load and derivation time, program sizes, reference evaluation cost.

Figures only. The generation targets (``make gen``, compile included) are dual_planar3 <= 15 s
and the spatial system <= 60 s; the derivation printed here is the part derive/ contributes.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["bench_system", "bench_generation", "SYSTEMS", "GEN_TARGETS"]

#: Targets of ``make gen`` (derivation, generation, compilation), seconds.
GEN_TARGETS = {"dual_planar3": 15, "dual_puma560": 60}

#: Shipped systems benchmarked by default.
SYSTEMS = ("dual_planar3", "dual_puma560")


def bench_system(name: str, repeat: int = 50) -> dict:
    """Load, derive all programs and specs of system ``name``; time the numeric reference.

    Returns
    -------
    dict
        ``{"system", "load_s", "derive_s", "assignments": {spec: count},
        "ref_task_fd_ms", "ref_closed_chain_ms", "programs_eval_ms"}``.
    """
    import logging

    import derive
    import reference.cooperative as rc

    logging.getLogger("derive.system").setLevel(logging.ERROR)
    t0 = time.perf_counter()
    model = derive.load(name)
    t1 = time.perf_counter()
    specs = model.function_specs()
    t2 = time.perf_counter()
    s = model.desc
    xc, xcd = s.object_pose, np.full(s.n_c, 0.1)
    q = rc.ik(s, xc)
    qd, tau = rc.E(s, xc, q) @ xcd, np.ones(s.n_joints)

    def per_call_ms(f):
        f()
        t = time.perf_counter()
        for _ in range(repeat):
            f()
        return 1e3 * (time.perf_counter() - t) / repeat

    return {
        "system": name, "load_s": t1 - t0, "derive_s": t2 - t1,
        "assignments": {f.name: len(f.program.assignments) for f in specs},
        "ref_task_fd_ms": per_call_ms(lambda: rc.task_forward_dynamics(s, xc, xcd, q, tau)),
        "ref_closed_chain_ms": per_call_ms(lambda: rc.closed_chain_forward_dynamics(s, q, qd,
                                                                                    tau)),
        "programs_eval_ms": per_call_ms(lambda: model.evaluate(xc, xcd, q, tau=tau)),
    }


def bench_generation(name: str) -> float:
    """Seconds of ``python -m codegen gen <name>`` into a temporary directory (compile included)."""
    import os
    import subprocess
    import sys
    import tempfile

    with tempfile.TemporaryDirectory(prefix="bench-gen-") as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "codegen", "gen", name, "--out",
                        os.path.join(tmp, name)], check=True, capture_output=True)
        return time.perf_counter() - t0
