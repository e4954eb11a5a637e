"""Start-up transients of the default concurrent controller: peak joint speed and peak error.

``python -m benchmarks.transient [--robots planar3 puma560 panda] [--offsets 0.02 0.05 0.1
0.2] [--duration 3] [--plain]`` releases each robot at rest ``offset`` rad (or m) away from the start
of the sweep's first random reference on every joint, with the default gains (1 kHz,
``theta0 = 0.7 theta``, closed loop in C, :mod:`simulate.fastloop`), once without failures
and once with one actuator stuck from 0.5 s (the noise benchmark's failure,
:func:`simulate.sweep.feasible_stuck`), and prints per run

- ``speed/limit``: the largest ``|q_dot_i| / v_max,i`` at the control ticks, with ``v_max``
  the description's joint velocity limits (``-`` where the description gives none; the peak
  speed ``|q_dot|`` in rad/s or m/s is printed beside it);
- ``error/offset``: the largest ``max_i |e_i|`` of the run over the initial offset (the error
  should decay without growing past about twice its initial size);
- the final error (max over the last 0.5 s).

Targets (issue 18, item 1): speed/limit <= 1, error/offset <= 2. Figures only, never
pass/fail; docs/controller_defaults.md quotes them.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

__all__ = ["transient_rows", "main"]


def _run(robot, package, acts, traj, events, offset, duration, over):
    from simulate import fastloop

    dt = 1e-3
    ctrl = fastloop.make_controller(package, robot, acts, 0.7 * robot.theta_nominal, dt, **over)
    q0, _, _ = traj(0.0)
    x0 = np.concatenate([q0 + offset, np.zeros(robot.n)])
    with np.errstate(all="ignore"):
        res = fastloop.run(package, ctrl, traj, events, duration, dt, 2, x0=x0,
                           theta_true=robot.theta_nominal, log=True)
    t = dt * np.arange(res.x_log.shape[0])
    q_ref = np.array([traj(tk)[0] for tk in t])
    e = np.abs(res.x_log[:, :robot.n] - q_ref)
    qd = np.abs(res.x_log[:, robot.n:])
    return e, qd, t


def transient_rows(name: str, offsets, duration: float = 3.0, plain: bool = False) -> list:
    """One dict per (failure case, offset): ``speed`` (n,) peak ``|q_dot|``, ``speed_ratio``
    (largest over the joints with a limit, ``nan`` without), ``error_ratio``, ``final``.

    ``plain`` turns the velocity-limited error and the adaptation limit off (the defaults
    before they were part of the rule)."""
    import dataclasses
    import tempfile

    from derive.arm import load_description
    from simulate import fastloop, robots
    from simulate.gains import robot_velocity_limits
    from simulate.sweep import feasible_stuck, random_reference

    acts = tuple(max(2, m) for m in load_description(name).actuators)
    rows = []
    with tempfile.TemporaryDirectory(prefix="transient-") as tmp:
        package = fastloop.package_for(name, acts, root=tmp)
        robot = robots.load_robot(name, plant="generated", regressor="generated",
                                  package=package)
        robot = dataclasses.replace(robot, actuators=acts)
        vmax = robot_velocity_limits(name, robot.n)
        over = {"e_limit": None, "adapt_limit": None} if plain else {}
        traj = random_reference(robot, np.random.default_rng(0), v_max=vmax)
        stuck = dataclasses.replace(feasible_stuck(robot, acts, traj, duration), time=0.5)
        for label, events in (("none", []), ("1 stuck", [stuck])):
            for off in offsets:
                e, qd, t = _run(robot, package, acts, traj, events, off, duration, over)
                speed = qd.max(axis=0)
                ratio = speed / vmax
                rows.append({"robot": name, "failures": label, "offset": float(off),
                             "speed": speed, "peak_speed": float(speed.max()),
                             "speed_ratio": float(np.nanmax(ratio)) if np.any(np.isfinite(
                                 ratio)) else float("nan"),
                             "error_ratio": float(e.max() / off),
                             "final": float(e[t >= t[-1] - 0.5].max())})
    return rows


def _fmt(x: float) -> str:
    return "-" if not np.isfinite(x) else f"{x:.3g}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.transient", description=__doc__)
    ap.add_argument("--robots", nargs="*", default=["planar3", "puma560", "panda"])
    ap.add_argument("--offsets", nargs="*", type=float, default=[0.02, 0.05, 0.1, 0.2])
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--plain", action="store_true",
                    help="the velocity-limited error and the adaptation limit off")
    args = ap.parse_args(argv)
    print("| robot | failures | offset (rad) | peak \\|q̇\\| (rad/s) | speed/limit "
          "| error/offset | final error (rad) |")
    print("|---|---|---|---|---|---|---|")
    for name in args.robots:
        for r in transient_rows(name, args.offsets, args.duration, args.plain):
            print(f"| {r['robot']} | {r['failures']} | {r['offset']:g} | {r['peak_speed']:.3g} "
                  f"| {_fmt(r['speed_ratio'])} | {r['error_ratio']:.3g} | {r['final']:.2g} |",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
