"""MuJoCo as the plant: wall and CPU time per simulated second against the project's own loops.

``python -m benchmarks.mujoco [--duration 3] [--robots mjarm planar3] [--systems dual_planar3]``
(``make mujoco-bench``). Every row runs the robot's default scenario (failures, model error, the
generated C controller at 1 kHz, its substeps) for ``--duration`` seconds:

concurrent (single arms)
    ``mujoco``: the Python loop (simulate/arm/loop.py) on MuJoCo's plant
    (simulate/arm/mujoco_plant.py, one ``mj_forward`` per RK4 stage); ``model``: the same loop
    on the generated package's compiled forward dynamics; ``C loop``: simulate/fastloop.py, the
    whole closed loop in C on the generated forward dynamics (no MuJoCo counterpart);
cooperative (systems)
    the Python loop (simulate/system/loop.py) with the generated C cooperative controller on
    ``mujoco`` (simulate/system/mujoco_plant.py), ``closed_chain`` and ``task_space`` (the
    project has no C loop of the cooperative controller).

Also the cost of one plant evaluation (µs per ``rhs`` call, best of 5). Process CPU time is
given beside the wall time: the machine may be shared. Figures only.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

import numpy as np

from .table import print_table

ROBOTS = ("mjarm", "planar3")
SYSTEMS = ("dual_planar3",)


def _timed(fn):
    """``(result, wall s, CPU s)`` of ``fn()``."""
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def _rhs_us(plant, x, u, calls: int = 2000) -> float:
    """µs per ``plant.rhs(x, u)``, best of 5."""
    best = np.inf
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(calls):
            plant.rhs(x, u)
        best = min(best, (time.perf_counter() - t) / calls)
    return 1e6 * best


def bench_arm(name: str, duration: float) -> list:
    """Rows ``[robot, loop, plant, µs/rhs, ms/s wall, ms/s CPU, max |e| last 0.5 s]``."""
    from simulate import fastloop
    from simulate.arm.run import build, run_once
    from simulate.arm.scenario import load_scenario, with_plant
    from simulate.scenario_fields import default_scenario_path

    sc = replace(load_scenario(default_scenario_path(name)), duration=duration)
    rows = []
    for plant in ("mujoco", "model"):
        setup = build(with_plant(sc, plant))
        ctrl = setup.adaptive("generated")
        u = np.zeros(setup.plant.n_act)
        us = _rhs_us(setup.plant, setup.x0, setup.plant.joint_torque(u))
        res, wall, cpu = _timed(lambda: run_once(setup, ctrl, lyapunov=False))
        err = float(np.abs(res.e[res.t >= duration - 0.5]).max())
        rows.append([name, "Python", plant, f"{us:.1f}", f"{1e3 * wall / duration:.0f}",
                     f"{1e3 * cpu / duration:.0f}", f"{err:.1e}"])
    setup = build(with_plant(sc, "model"))
    package = fastloop.package_for(name, setup.robot.actuators)
    ctrl = setup.adaptive("generated", package)
    res, wall, cpu = _timed(lambda: fastloop.run(
        package, ctrl, setup.trajectory, setup.events, duration, sc.dt, sc.substeps,
        x0=setup.x0, theta_true=setup.theta_true, blocks=[int(round((duration - 0.5) / sc.dt)),
                                                          int(round(duration / sc.dt))]))
    rows.append([name, "C loop", "model", "-", f"{1e3 * wall / duration:.1f}",
                 f"{1e3 * cpu / duration:.1f}", f"{float(np.max(res.e_max[-1])):.1e}"])
    return rows


def bench_system(name: str, duration: float) -> list:
    """Rows as :func:`bench_arm` for a cooperating system on each of its plants."""
    from simulate.system.loop import simulate_coop
    from simulate.system.scenario import load_coop_scenario
    from simulate.scenario_fields import default_scenario_path

    rows = []
    for plant in ("mujoco", "closed_chain", "task_space"):
        sc = load_coop_scenario(default_scenario_path(name, "mujoco" if plant == "mujoco"
                                                      else "default"))
        sc = replace(sc, duration=duration, plant=plant, comparison=False)
        from simulate.system.setup import build_coop
        setup = build_coop(sc, progress=False)
        p = setup.plant()
        y = p.initial_state(setup.xc0, setup.xcd0)
        us = _rhs_us(p, y, np.zeros(p.nm), 500)
        ctrl = setup.adaptive()
        res, wall, cpu = _timed(lambda: simulate_coop(setup, ctrl, "adaptive", lyapunov=False,
                                                      estimate_every=10))
        err = float(np.abs(res.e[res.t >= duration - 0.5]).max())
        rows.append([name, "Python", plant, f"{us:.1f}", f"{1e3 * wall / duration:.0f}",
                     f"{1e3 * cpu / duration:.0f}", f"{err:.1e}"])
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.mujoco", description=__doc__)
    ap.add_argument("--duration", type=float, default=3.0, help="simulated seconds per row")
    ap.add_argument("--robots", nargs="*", default=list(ROBOTS))
    ap.add_argument("--systems", nargs="*", default=list(SYSTEMS))
    args = ap.parse_args(argv)
    print(f"== MuJoCo as the plant: time per simulated second ({args.duration:g} s runs of each "
          "default scenario, generated C controller, 1 kHz)\n")
    rows = [r for name in args.robots for r in bench_arm(name, args.duration)]
    rows += [r for name in args.systems for r in bench_system(name, args.duration)]
    print_table(rows, ["robot", "loop", "plant", "µs/rhs", "wall ms/s", "CPU ms/s",
                       "max|e| last 0.5 s"])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
