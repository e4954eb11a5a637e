"""``make noise-coop``: the cooperative controller under measurement noise, defaults, options off.

``python -m benchmarks.coop_noise [--duration S] [--window S] [--noise Q QD] [--plant P]``:
dual_planar3 (``simulate/scenarios/dual_planar3_campaign.yaml``: closed-chain plant, started on
the reference), noise on ``x_c``, ``ẋ_c`` and ``q`` (docs/cooperative.md, "Bounded estimates
under noise"), one actuator (arm 1 joint 2) stuck at 0.3 times its failure-free peak torque
from 0.5 s. Printed per window: the largest ``|θ̂|``, ``|ρ̂|``, ``|K̂|`` entries, the drifts
``|θ̂ - θ̂(0)|`` and ``|K̂ - K̂(0)|``, and ``max |e|``; with the default σ-modification and
projection boxes and with them off (``sigma = 0``, ``theta_bounds = p_bounds = None``; the
``K̂`` box ``K_max`` stays). The two runs go to two processes. Figures, never pass/fail.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "simulate", "scenarios", "dual_planar3_campaign.yaml")
OFF = {"sigma": 0.0, "theta_bounds": None, "p_bounds": None}
KEYS = ("theta", "rho", "K", "theta_drift", "K_drift", "e")


def noisy_run(duration: float, window: float, q: float, qd: float, off: bool,
              plant: str = "closed_chain", seed: int = 1, scenario: str = SCENARIO) -> dict:
    """One run; ``{"options", "windows", "finite", "wall_s", "sigma"}`` (windows of
    :func:`simulate.cooperative.simulate_coop`)."""
    import numpy as np

    from simulate.campaign.cooperative import coop_peak_torque
    from simulate.coop_scenario import load_coop_scenario
    from simulate.cooperative import build_coop, pattern_events, simulate_coop
    from simulate.noise import MeasurementNoise

    sc = load_coop_scenario(scenario)
    ctrl = {**sc.controller, **(OFF if off else {})}
    sc = replace(sc, duration=float(duration), plant=plant, controller=ctrl,
                 noise=MeasurementNoise(q, qd, 0.0, seed))
    setup = build_coop(sc, events=[])
    peak = coop_peak_torque(setup)
    setup.events = pattern_events((1,), [0.5], [0.3 * float(peak[1])], setup.system.arm_joints)
    c = setup.adaptive()
    t0 = time.perf_counter()
    res = simulate_coop(setup, c, "noise", lyapunov=False, window=window)
    return {"options": "off" if off else "defaults", "windows": res.windows,
            "finite": bool(res.finite), "wall_s": time.perf_counter() - t0,
            "sigma": float(getattr(c, "sigma", float("nan"))), "stuck_Nm": 0.3 * float(peak[1])}


def _fmt(xs) -> str:
    return ", ".join(f"{x:.3g}" for x in xs)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.coop_noise")
    p.add_argument("--duration", type=float, default=60.0, help="simulated seconds [60]")
    p.add_argument("--window", type=float, default=10.0, help="window length (s) [10]")
    p.add_argument("--noise", type=float, nargs=2, default=(1e-5, 1e-3),
                   metavar=("Q", "QD"), help="std of x_c, q (m, rad) and of x_c rate [1e-5 1e-3]")
    p.add_argument("--plant", default="closed_chain", choices=("closed_chain", "task_space"))
    p.add_argument("--json", help="also write the figures to this file")
    a = p.parse_args(argv)
    args = [(a.duration, a.window, a.noise[0], a.noise[1], off, a.plant) for off in (False, True)]
    with ProcessPoolExecutor(2) as pool:
        runs = list(pool.map(noisy_run, *zip(*args)))
    print(f"dual_planar3, noise {a.noise[0]:g} / {a.noise[1]:g}, {a.duration:g} s on "
          f"{a.plant}, windows of {a.window:g} s, arm 1 joint 2 stuck at "
          f"{runs[0]['stuck_Nm']:.3g} N m from 0.5 s")
    for r in runs:
        print(f"-- {r['options']} (sigma {r['sigma']:.3g}), finite {r['finite']}, "
              f"wall {r['wall_s']:.0f} s")
        for k in KEYS:
            print(f"   max |{k}| per window: {_fmt(r['windows'][k])}")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"args": vars(a), "runs": runs}, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
