"""Cooperative controller: step cost and state size against ``max_failures`` (numpy oracle).

``python -m benchmarks.cooperative_controller_bench [--systems dual_planar3 dual_puma560]``. Prints, per
system and bound, the number of patterns, the state size ``nm N (p + nm + n_c)``, the cost of one
``step`` of :class:`reference.cooperative_controller.NumpyCooperativeController` with the model
functions evaluated outside (precomputed ``E`` and ``Y_x``: the controller's own arithmetic) and
with them (CPU time, mean of repeated steps). Figures only.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from derive.system import load_system
from reference.cooperative_controller import NumpyCooperativeController, ReferenceSystemModel

from .table import print_table

__all__ = ["bench", "main"]


class _Frozen:
    """The model with ``E`` and ``Y_x`` fixed (isolates the controller's arithmetic)."""

    def __init__(self, model, xc, q):
        self.N_TASK, self.N_JOINTS, self.THETA = model.N_TASK, model.N_JOINTS, model.THETA
        self._E = model.E(xc, q)
        self._Y = model.task_regressor(xc, np.zeros(model.N_TASK), q, np.zeros(model.N_TASK),
                                       np.ones(model.N_TASK))
        self._m = model

    def E(self, xc, q):
        return self._E

    def task_regressor(self, *a):
        return self._Y

    def task_inertia(self, *a):
        return self._m.task_inertia(*a)

    def ik(self, xc, q0=None):
        return self._m.ik(xc, q0)


def _cost(ctrl, xc, q, reps):
    z = np.zeros_like(xc)
    t = time.process_time()
    for _ in range(reps):
        ctrl.step(xc, z, q, xc + 1e-3, z, z)
    return (time.process_time() - t) / reps * 1e6


def bench(system_name: str, bounds, reps: int = 200) -> list:
    sys_ = load_system(system_name)
    model = ReferenceSystemModel(sys_)
    xc = sys_.object_pose
    q = model.ik(xc)
    rows = []
    for mf in bounds:
        gains = dict(lam=5.0, K=1.0, Gamma=1e-3, Gamma_rho=1e-3, gamma=1e-3)
        full = NumpyCooperativeController(model, dt=1e-3, max_failures=mf, xc0=xc, **gains)
        frozen = NumpyCooperativeController(_Frozen(model, xc, q), dt=1e-3, max_failures=mf,
                                            xc0=xc, **gains)
        rows.append([system_name, mf, full.N, full.state_size,
                     f"{_cost(frozen, xc, q, reps):.0f}", f"{_cost(full, xc, q, reps // 4):.0f}"])
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.cooperative_controller_bench")
    ap.add_argument("--systems", nargs="*", default=["dual_planar3", "dual_puma560"])
    args = ap.parse_args(argv)
    bounds = {"dual_planar3": (1, 2, 3), "dual_puma560": (1, 2)}
    rows = []
    for name in args.systems:
        rows += bench(name, bounds.get(name, (1, 2)))
    print("== Cooperative controller (numpy oracle), CPU us per step")
    print_table(rows, ["system", "max_failures", "patterns", "state", "step (E, Y given)",
                  "step (with model)"])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
