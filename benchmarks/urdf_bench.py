"""UR5 from a ROS-style URDF, with its right angles kept as written or taken as exact, beside the
same arm as a DH table: operation counts of the derived programs and C ns per call.

The URDF (tests/data/urdf_ros/ur5_style.urdf) writes pi/2 as ``1.57079632679``, so without
snapping ``cos(1.57079632679) = 4.9e-12`` survives in the generated code; the DH table
(benchmarks/data/ur5_dh.yaml) is the same arm (identical dynamics to 1e-14) written with exact
``pi/2``. See docs/urdf.md, "Angles".
"""

from __future__ import annotations

from pathlib import Path

from derive.arm import LoadOptions, load_description
from derive.arm.model import Model

from .c_bench import bench_c

__all__ = ["VARIANTS", "FUNCTIONS", "bench_urdf"]

_ROOT = Path(__file__).resolve().parents[1]
_URDF = _ROOT / "tests" / "data" / "urdf_ros" / "ur5_style.urdf"
_DH = _ROOT / "benchmarks" / "data" / "ur5_dh.yaml"

#: label -> (file, load options)
VARIANTS = {
    "URDF, angles as written": (_URDF, LoadOptions(name="ur5_lit", tip="tool0",
                                                   urdf_friction=False, keep_angles=True)),
    "URDF, angles snapped": (_URDF, LoadOptions(name="ur5_urdf", tip="tool0",
                                                urdf_friction=False)),
    "DH table": (_DH, LoadOptions()),
}
#: Functions reported.
FUNCTIONS = ("inverse_dynamics", "inertia", "coriolis", "regressor")


def bench_urdf(iters: int = 200_000, rounds: int = 3) -> dict:
    """``{variant: {"ops": {fn: count}, "ns": {fn: ns per call}}}`` for :data:`VARIANTS`.

    The variants are timed in turn, ``rounds`` times over, and each figure is the best round
    (on a shared machine the load changes between runs).
    """
    models = {label: Model(load_description(path, options))
              for label, (path, options) in VARIANTS.items()}
    out = {label: {"ops": {fn: m.program(fn).op_count() for fn in FUNCTIONS},
                   "ns": {fn: float("inf") for fn in FUNCTIONS}}
           for label, m in models.items()}
    for _ in range(rounds):
        for label, model in models.items():
            ns = bench_c(model, iters=iters, controller=False)
            for fn in FUNCTIONS:
                out[label]["ns"][fn] = min(out[label]["ns"][fn], ns[fn])
    return out
