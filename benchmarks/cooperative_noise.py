"""``make noise-coop``: the cooperative controller under measurement noise, defaults, options off.

``python -m benchmarks.cooperative_noise [--system S ...] [--duration S] [--window S] [--levels Q ...]
[--plant P] [--controller C] [--options O ...] [--jobs J] [--json FILE]``: every shipped
cooperating system (``--system``, default both): dual_planar3 from
``simulate/scenarios/dual_planar3_campaign.yaml``, dual_puma560 from its default scenario (its
trajectory and ``max_failures = 2``), each started on the reference with the generated
controller; noise on ``x_c``, ``ẋ_c`` and ``q`` (docs/cooperative.md, "Bounded estimates under
noise") at each level ``Q`` (m, rad on ``x_c`` and ``q``) with the matching rate noise
``100 Q`` (m/s, rad/s: a 1 kHz difference of ``Q``-noisy positions, filtered), one actuator
(arm 1 joint 2) stuck at 0.3 times its failure-free peak torque from 0.5 s. Printed per
window: the largest ``|θ̂|``, ``|ρ̂|``, ``|K̂|`` entries, the drifts ``|θ̂ - θ̂(0)|`` and
``|K̂ - K̂(0)|``, and ``max |e|``; with the defaults (σ-modification, projection boxes, the
delayed velocity error ``vd_delay = 1``, the leaks ``theta_leak`` and ``K_leak``), with them
off (``off``: ``sigma = theta_leak = K_leak = 0``, ``theta_bounds = p_bounds = None``,
``vd_delay = 0``; the ``K̂`` box ``K_max`` stays) or with
only the delay off (``no-delay``), then one Markdown table. The estimates are read every 10 ms (the window maxima are over those
samples, ``max |e|`` over every tick). The default plant is the task-space one evaluated by the
generated package (compiled C): the closed chain (``--plant closed_chain``) costs about 15 times
as much per simulated second. ``--jobs`` runs that many at once (default 1: one core).
Figures, never pass/fail.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

__all__ = ["noisy_run", "table", "main", "SCENARIOS", "OPTIONS"]

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: Scenario of each system (its trajectory, controller keywords and plant settings).
SCENARIOS = {"dual_planar3": os.path.join(ROOT, "simulate", "scenarios",
                                          "dual_planar3_campaign.yaml"),
             "dual_puma560": os.path.join(ROOT, "simulate", "scenarios",
                                          "dual_puma560_default.yaml")}
#: Option sets besides the defaults: ``off`` (σ-modification, projection boxes and the delayed
#: velocity error off; the ``K̂`` box stays) and ``no-delay`` (``vd_delay = 0``, the rest the
#: defaults).
OPTIONS = {"defaults": {},
           "off": {"sigma": 0.0, "theta_leak": 0.0, "K_leak": 0.0, "theta_bounds": None,
                   "p_bounds": None, "vd_delay": 0.0},
           "no-delay": {"vd_delay": 0.0}}
KEYS = ("theta", "rho", "K", "theta_drift", "K_drift", "e")
#: Rate noise per unit of position noise (1/s).
RATE_PER_POSITION = 100.0


def noisy_run(duration: float, window: float, q: float, qd: float, options: str,
              plant: str = "task_space", seed: int = 1, system: str = "dual_planar3",
              impl: str = "generated") -> dict:
    """One run; ``{"options", "noise", "windows", "finite", "wall_s", "sigma", ...}``
    (windows of :func:`simulate.system.loop.simulate_coop`)."""
    from simulate.campaign.cooperative import coop_peak_torque
    from simulate.system.scenario import load_coop_scenario
    from simulate.campaign.cooperative import pattern_events
    from simulate.system.loop import simulate_coop
    from simulate.system.setup import build_coop
    from simulate.noise import MeasurementNoise

    sc = load_coop_scenario(SCENARIOS[system])
    ctrl = {**sc.controller, **OPTIONS[options]}
    sc = replace(sc, duration=float(duration), plant=plant, controller=ctrl, initial_error=None,
                 noise=MeasurementNoise(q, qd, 0.0, seed))
    setup = build_coop(sc, events=[], impl=impl, progress=False)
    peak = coop_peak_torque(setup)
    setup.events = pattern_events((1,), [0.5], [0.3 * float(peak[1])], setup.system.arm_joints)
    c = setup.adaptive()
    t0 = time.perf_counter()
    res = simulate_coop(setup, c, "noise", lyapunov=False, window=window, estimate_every=10)
    wall = time.perf_counter() - t0
    return {"system": system, "options": options, "noise": [q, qd], "windows": res.windows,
            "finite": bool(res.finite), "wall_s": wall,
            "ms_per_simulated_s": 1e3 * wall / duration, "plant": plant, "controller": impl,
            "sigma": float(getattr(c, "sigma", float("nan"))),
            "theta_leak": float(getattr(c, "theta_leak", float("nan"))),
            "K_leak": float(getattr(c, "K_leak", float("nan"))),
            "vd_delay": float(getattr(c, "vd_delay", float("nan"))), "stuck_Nm": 0.3 * float(peak[1])}


def _fmt(xs) -> str:
    return ", ".join(f"{x:.3g}" for x in xs)


def table(runs) -> str:
    """Markdown table of the runs: one row per noise level and options."""
    cols = (("theta_drift", r"\|θ̂ − θ̂(0)\|"), ("rho", r"\|ρ̂\|"),
            ("K_drift", r"\|K̂ − K̂(0)\|"), ("e", r"max \|e\|"))
    lines = ["| system | noise q / qd | options | " + " | ".join(c for _, c in cols) + " |",
             "|---|---|---|" + "---|" * len(cols)]
    for r in runs:
        leak = (f"σ = {r['sigma']:.2g}, theta_leak = {r['theta_leak']:.2g}, K_leak = "
                f"{r['K_leak']:.2g} 1/s, boxes")
        opt = {"defaults": f"defaults ({leak}, vd_delay 1)",
               "no-delay": f"vd_delay 0 ({leak})", "off": "off"}[r["options"]]
        lines.append(f"| {r['system']} | {r['noise'][0]:g} / {r['noise'][1]:g} | {opt} | "
                     + " | ".join(_fmt(r["windows"][k]) for k, _ in cols) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.cooperative_noise")
    p.add_argument("--system", nargs="+", default=tuple(SCENARIOS), choices=tuple(SCENARIOS),
                   help="cooperating systems [all shipped]")
    p.add_argument("--duration", type=float, default=60.0, help="simulated seconds [60]")
    p.add_argument("--window", type=float, default=10.0, help="window length (s) [10]")
    p.add_argument("--levels", type=float, nargs="+", default=(1e-5,), metavar="Q",
                   help="std of x_c and q (m, rad); the rate noise is 100 Q [1e-5]")
    p.add_argument("--plant", default="task_space", choices=("closed_chain", "task_space"))
    p.add_argument("--controller", default="generated", choices=("generated", "oracle"))
    p.add_argument("--options", nargs="+", default=("defaults", "off"),
                   choices=tuple(OPTIONS), help="which runs per level [defaults off]")
    p.add_argument("--jobs", type=int, default=1, help="runs at once [1]")
    p.add_argument("--json", help="also write the figures to this file")
    a = p.parse_args(argv)
    args = [(a.duration, a.window, q, RATE_PER_POSITION * q, o, a.plant, 1, system,
             a.controller) for system in a.system for q in a.levels for o in OPTIONS
            if o in a.options]
    if a.jobs > 1:
        with ProcessPoolExecutor(a.jobs) as pool:
            runs = list(pool.map(noisy_run, *zip(*args)))
    else:
        runs = [noisy_run(*x) for x in args]
    print(f"{a.duration:g} s on {a.plant} ({a.controller} controller), windows of "
          f"{a.window:g} s, arm 1 joint 2 stuck at 0.3 times its peak torque from 0.5 s")
    for r in runs:
        print(f"-- {r['system']}, noise {r['noise'][0]:g} / {r['noise'][1]:g}, {r['options']} "
              f"(sigma {r['sigma']:.3g}, theta_leak {r['theta_leak']:.3g}, K_leak "
              f"{r['K_leak']:.3g}), stuck at "
              f"{r['stuck_Nm']:.3g} N m, finite {r['finite']}, wall {r['wall_s']:.0f} s "
              f"({r['ms_per_simulated_s']:.0f} ms per simulated s)")
        for k in KEYS:
            print(f"   max |{k}| per window: {_fmt(r['windows'][k])}")
    print(table(runs))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"args": vars(a), "runs": runs}, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
