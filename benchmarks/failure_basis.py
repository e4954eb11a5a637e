"""A time-varying failure with and without the failure basis (issue 18, item 5).

``python -m benchmarks.failure_basis [--frequency 6] [--amplitude 5] [--failure 1]
[--duration 15] [--backend python|c]`` runs planar3's default scenario
(simulate/scenarios/planar3_default.yaml: default gains at 1 kHz, a payload the controller
does not know) with one failure made time-varying: joint 3's actuator 2 delivers
``-5 + amplitude sin(frequency t)`` N m from 4.5 s on (the general failure model, a sine on a
constant; ``--failure 0``: joint 1's actuator 1, ``20 + amplitude sin(frequency t)`` from 2 s,
instead). The adaptive controller runs twice: with the constant basis alone (the paper's
model (3.5), the default) and with ``failure_basis={"constant": True, "frequencies":
[frequency]}``. Per run it prints the final error (max over the last 2 s of ``|e_i|``, per
joint and the worst) and the settling time after the last failure (below 1e-3 rad for good;
``nan``: not within the run). ``--backend c`` runs the closed loop in C
(:mod:`simulate.fastloop`), ``python`` the Python loop with the generated controller.

Figures only, never pass/fail; docs/controller_defaults.md ("A time-varying failure") quotes
them.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

__all__ = ["scenario", "run", "main"]


def scenario(frequency: float, amplitude: float, duration: float, basis,
             failure: int = 1):
    """planar3's default scenario with the sine on one of its failures (0: joint 1's, 1: joint
    3's); ``basis`` false (the constant alone), true (the constant and ``frequency``) or a
    list of the basis frequencies (rad/s)."""
    from simulate.arm.scenario import default_scenario_path, load_scenario

    sc = load_scenario(default_scenario_path("planar3"))
    spec = [dict(f) for f in sc.failures_spec]
    spec[failure]["profile"] = {"frequencies": [frequency], "sin": [amplitude], "cos": [0.0]}
    sc.failures_spec = spec
    sc.duration = float(duration)
    sc.controller = dict(sc.controller)
    if basis is True:
        basis = [frequency]
    if basis:
        sc.controller["failure_basis"] = {"constant": True, "frequencies": list(basis)}
    return sc


def run(frequency=6.0, amplitude=5.0, duration=15.0, backend="python", basis=True,
        failure=1) -> dict:
    """One run: ``{"final": (n,) rad, "worst": rad, "settle": s or nan}``."""
    from simulate.arm.run import build

    sc = scenario(frequency, amplitude, duration, basis, failure)
    setup = build(sc)
    window = int(round(2.0 / sc.dt))
    ctrl = setup.adaptive("generated")
    if backend == "c":
        from simulate import fastloop

        res = fastloop.run(fastloop.package_for(sc.robot, setup.robot.actuators), ctrl,
                           setup.trajectory, setup.events, sc.duration, sc.dt, sc.substeps,
                           x0=setup.x0, theta_true=setup.theta_true, log=True)
        n = setup.robot.n
        t_ref = np.arange(res.steps) * sc.dt
        q_ref = np.array([setup.trajectory(t)[0] for t in t_ref])
        err = np.abs(res.x_log[:, :n] - q_ref)
    else:
        from simulate.arm.run import run_once

        res = run_once(setup, ctrl, lyapunov=False)
        err = np.abs(res.e)
    final = err[-window:].max(axis=0)
    last = max(e.time for e in setup.events)
    worst = err.max(axis=1)
    start = int(round(last / sc.dt))
    above = np.nonzero(worst[start:] >= 1e-3)[0]
    settle = (float("nan") if final.max() >= 1e-3 else
              (above[-1] + 1) * sc.dt if above.size else 0.0)
    return {"final": final, "worst": float(final.max()), "settle": settle}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.failure_basis",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--frequency", type=float, default=6.0, help="rad/s")
    ap.add_argument("--amplitude", type=float, default=5.0, help="N m")
    ap.add_argument("--failure", type=int, choices=(0, 1), default=1,
                    help="the failure made time-varying: 0 joint 1's (+20 N m from 2 s), "
                         "1 joint 3's (-5 N m from 4.5 s)")
    ap.add_argument("--duration", type=float, default=15.0, help="s")
    ap.add_argument("--basis", type=float, nargs="+", default=None,
                    help="the basis frequencies (rad/s) of the second run [--frequency]")
    ap.add_argument("--backend", choices=("python", "c"), default="python")
    a = ap.parse_args(argv)
    what = ("joint 1 actuator 1 stuck at 20", "from 2 s") if a.failure == 0 else (
        "joint 3 actuator 2 stuck at -5", "from 4.5 s")
    print(f"planar3, {what[0]} + {a.amplitude:g} sin({a.frequency:g} t) N m {what[1]}, "
          f"{a.duration:g} s, backend {a.backend}")
    print(f"{'failure_basis':<32} {'final max |e_i| (rad), last 2 s':<40} {'worst':>9} "
          f"{'settled (s after last failure)':>30}")
    for basis in (False, a.basis or [a.frequency]):
        r = run(a.frequency, a.amplitude, a.duration, a.backend, basis, a.failure)
        name = (f"constant + {', '.join(f'{w:g}' for w in basis)} rad/s" if basis
                else "constant (default)")
        print(f"{name:<32} {' '.join(f'{x:.2e}' for x in r['final']):<40} "
              f"{r['worst']:9.2e} {r['settle']:30.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
