"""``make bench``: derivation times, C ns per call, Python overhead, ``make gen`` time, campaigns,
the cooperative controller (generated C and numpy oracle).

Figures only, never pass/fail: the targets are printed beside them for reading.
Run ``python -m benchmarks [--robots planar3 puma560 ...] [--quick]``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

from derive.arm import load_description
from derive.arm.model import Model

from .c_bench import bench_c
from .campaign_bench import bench_campaign
from . import cooperative_c_bench, cooperative_controller_bench
from .derive_bench import bench_derivation
from .py_bench import bench_python
from .urdf_bench import FUNCTIONS as URDF_FUNCTIONS
from .urdf_bench import bench_urdf
from .system_bench import GEN_TARGETS, SYSTEMS, bench_generation, bench_system
from .table import print_table

ROBOTS = ("planar3", "puma560", "arm6", "panda")
C_TARGETS = {"inverse_dynamics": 150, "regressor": 250, "inertia": 120, "coriolis": 400,
             "concurrent_step": 1000}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    ap.add_argument("--robots", nargs="*", default=list(ROBOTS))
    ap.add_argument("--quick", action="store_true", help="fewer iterations")
    ap.add_argument("--campaign-only", action="store_true",
                    help="only the campaign figures (Dask engine, PUMA 560 subset)")
    args = ap.parse_args(argv)
    if args.campaign_only:
        bench_campaign(quick=args.quick)
        return 0
    iters = 20_000 if args.quick else 200_000

    print("== Derivation (s): full model D, C, g, tau, forward dynamics, Y, base parameters")
    print("   targets: PUMA 560 and arm6 <= 3 s, 7-joint arm <= 6 s\n")
    rows = []
    for name in args.robots:
        r = bench_derivation(name)
        st = r["stages"]
        rows.append([name, r["n"], r["p"], r["pb"], f"{st['load']:.2f}",
                     f"{st['kinematics'] + st['inverse dynamics, g, D']:.2f}",
                     f"{st['C']:.2f}", f"{st['forward dynamics']:.2f}",
                     f"{st['regressor']:.2f}", f"{st['base parameters']:.2f}",
                     f"{r['total_s']:.2f}", r["ops_tau"], r["ops_Y"]])
    print_table(rows, ["robot", "n", "p", "pb", "load", "kin+tau+g+D", "C", "fwd dyn", "Y",
                  "base", "total", "ops(Y theta)", "ops(Y)"])

    print("== Generated C, ns per call (best of 5, -O3)")
    print("   targets (6 joints): " + ", ".join(f"{k} <= {v}" for k, v in C_TARGETS.items())
          + "\n")
    c_results = {}
    for name in args.robots:
        model = Model(load_description(name))
        c_results[name] = (model, bench_c(model, iters=iters))
    fns = list(next(iter(c_results.values()))[1].keys())
    rows = [[fn] + [f"{c_results[r][1].get(fn, float('nan')):.0f}" for r in args.robots]
            for fn in fns]
    print_table(rows, ["function"] + list(args.robots))

    print("== UR5 from a ROS-style URDF (right angles as written, or taken as exact) beside the "
          "same arm as a DH table")
    print("   operations of the derived program / C ns per call (best of 5, -O3)\n")
    u = bench_urdf(iters=iters)
    rows = [[fn] + [f"{u[v]['ops'][fn]} / {u[v]['ns'][fn]:.0f}" for v in u]
            for fn in URDF_FUNCTIONS]
    print_table(rows, ["function"] + list(u))

    print("== Python per-call cost of inverse_dynamics (us)")
    print("   target: overhead <= 3 us for a 6-joint arm\n")
    rows = []
    for name in args.robots:
        model, cres = c_results[name]
        r = bench_python(model, cres.get("inverse_dynamics"),
                         number=2_000 if args.quick else 20_000)
        rows.append([name, f"{r['package_us']:.2f}", f"{r['overhead_us']:.2f}",
                     f"{r['casadi_function_us']:.2f}", f"{r['batch_per_state_us']:.3f}"])
    print_table(rows, ["robot", "package call", "overhead", "casadi.Function", "batched per state"])

    print("== End-to-end `make gen` (derivation, generation, compilation), s; target <= 20 s\n")
    rows = []
    for name in ("planar3", "puma560"):
        with tempfile.TemporaryDirectory(prefix="bench-gen-") as tmp:
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "codegen", "gen", name, "--out",
                            os.path.join(tmp, name)], check=True, capture_output=True)
            rows.append([name, f"{time.perf_counter() - t0:.1f}"])
    print_table(rows, ["robot", "seconds"])
    bench_campaign(quick=args.quick)

    print("== Cooperating systems: load (with reachability IK) and derivation of every program")
    print("   (s), largest program (assignments), numeric reference and program evaluation (ms)\n")
    rows = []
    for name in SYSTEMS:
        r = bench_system(name, repeat=10 if args.quick else 50)
        big = max(r["assignments"], key=r["assignments"].get)
        rows.append([name, f"{r['load_s']:.2f}", f"{r['derive_s']:.2f}",
                     f"{big} {r['assignments'][big]}", f"{r['ref_task_fd_ms']:.2f}",
                     f"{r['ref_closed_chain_ms']:.2f}", f"{r['programs_eval_ms']:.2f}"])
    print_table(rows, ["system", "load", "derive", "largest program", "ref task fwd dyn",
                  "ref closed chain", "programs (numpy)"])

    print("== `make gen` of the cooperating systems, s; targets "
          + ", ".join(f"{k} <= {v}" for k, v in GEN_TARGETS.items()) + "\n")
    print_table([[name, f"{bench_generation(name):.1f}"] for name in SYSTEMS], ["system", "seconds"])

    cooperative_c_bench.report(quick=args.quick)
    cooperative_controller_bench.main([])
    return 0


if __name__ == "__main__":
    sys.exit(main())
