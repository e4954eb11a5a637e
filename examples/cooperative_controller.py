"""Two planar3 arms holding a bar: the generated system package and its cooperative controller.

Generates ``dual_planar3`` (``robots/dual_planar3.yaml``) into a temporary directory (about
5 s with the compile; ``make gen ROBOT=dual_planar3`` writes ``generated/dual_planar3/``),
then builds the ``CooperativeController`` with the gains the system gives it and computes one
command at a pose 1 cm off the reference. Run from the project root:

    .venv/bin/python examples/cooperative_controller.py
"""

import tempfile
from pathlib import Path

import numpy as np

import codegen
from codegen.cli import main as codegen_main

with tempfile.TemporaryDirectory() as tmp:
    out = Path(tmp) / "dual_planar3"
    if codegen_main(["gen", "dual_planar3", "--out", str(out)]) != 0:
        raise SystemExit("generation failed")
    sysm = codegen.load(out)
    xc_ref = np.asarray(sysm.OBJECT_POSE, dtype=float)    # (3,): x, y (m), phi (rad)
    q = sysm.ik(xc_ref)                                    # (6,) joint angles, arm-major
    D = sysm.task_inertia(xc_ref, q)                       # (3, 3), theta defaults to THETA
    ctrl = sysm.CooperativeController(dt=1e-3, reference=np.tile(xc_ref, (50, 1)))
    xc = xc_ref + np.array([0.01, 0.0, 0.0])               # 1 cm off in x
    zero = np.zeros(3)
    u = ctrl.step(xc, zero, sysm.ik(xc), xc_ref, zero, zero)   # (6,) N m, arm-major
    print(f"task inertia at the reference: diag {np.array2string(np.diag(D), precision=3)}")
    print(f"{len(ctrl.patterns)} failure patterns, theta_hat {np.shape(ctrl.theta_hat)}")
    print(f"u = {np.array2string(u, precision=3)} N m")
