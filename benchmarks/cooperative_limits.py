"""Peak joint torques and speeds of the shipped cooperative scenarios, against the arms' limits.

``python -m benchmarks.cooperative_limits [--scenarios dual_planar3 dual_puma560]
[--duration 3] [--controller generated|oracle] [--options KEY=VALUE ...]`` runs the first
``duration`` seconds of each system's default scenario (``simulate/scenarios/<system>_default.yaml``:
the object starts off its reference, the estimates at the description, the first failure
included when it falls in the window) and prints per actuator (arm-major)

- the peak commanded torque ``max |u_j|`` (N m), the controller's saturation ``u_max,j`` and
  the description's effort limit (``-`` where it gives none);
- the peak true joint speed ``max |q̇_j|`` (rad/s) at the control ticks and the description's
  velocity limit (``-`` where none);
- the largest object error ``max |e|`` of the window and over its last second.

Figures only, never pass/fail; docs/cooperative.md ("Torque and speed limits") quotes them.
``--options`` overrides controller keywords (``u_max=None`` turns the saturation off,
``e_limit=None`` the velocity-limited error).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

__all__ = ["limit_rows", "main"]


def _limits(system) -> tuple:
    """``(effort (nm,), velocity (nm,))`` of the arms' joints, arm-major (``nan``: none)."""
    joints = [j for a in system.arms for j in a.description.joints]
    return (np.array([float(j.limits.get("effort", np.nan)) for j in joints]),
            np.array([float(j.limits.get("velocity", np.nan)) for j in joints]))


def _value(text: str):
    """A keyword value from the command line: ``None``, a float or the text itself."""
    if text == "None":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def limit_rows(system: str, duration: float = 3.0, impl: str = "generated",
               options=None) -> dict:
    """One run's peaks (see the module docstring).

    Returns
    -------
    dict
        ``u_peak``, ``u_max``, ``effort``, ``qd_peak``, ``velocity`` ``(nm,)`` and
        ``e_max``, ``e_last`` (floats, m | rad).
    """
    from dataclasses import replace

    from simulate.system.loop import simulate_coop
    from simulate.system.scenario import default_coop_scenario_path, load_coop_scenario
    from simulate.system.setup import build_coop

    sc = load_coop_scenario(default_coop_scenario_path(system))
    sc = replace(sc, duration=float(duration),
                 controller={**sc.controller, **(options or {})})
    setup = build_coop(sc, impl=impl, progress=False)
    ctrl = setup.adaptive()
    res = simulate_coop(setup, ctrl, "adaptive")
    effort, velocity = _limits(setup.system)
    u_max = getattr(ctrl, "u_max", None)
    u_max = np.full(effort.size, np.inf) if u_max is None else np.asarray(u_max, dtype=float)
    e = np.max(np.abs(res.e), axis=1)
    last = res.t >= res.t[-1] - 1.0
    return {"u_peak": np.nanmax(np.abs(res.u_cmd), axis=0), "u_max": u_max, "effort": effort,
            "qd_peak": np.nanmax(np.abs(res.qd), axis=0), "velocity": velocity,
            "e_max": float(np.nanmax(e)), "e_last": float(np.nanmax(e[last])),
            "finite": bool(res.finite)}


def _fmt(x) -> str:
    return "-" if not np.isfinite(x) else f"{x:.3g}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", nargs="+", default=["dual_planar3", "dual_puma560"])
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--controller", default="generated", choices=("generated", "oracle"))
    ap.add_argument("--options", nargs="*", default=[], metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    options = {k: _value(v) for k, v in (o.split("=", 1) for o in args.options)}
    for system in args.scenarios:
        d = limit_rows(system, args.duration, args.controller, options)
        print(f"{system}: {args.duration:g} s, {args.controller}, options {options or '{}'}; "
              f"max |e| {d['e_max']:.3g}, last 1 s {d['e_last']:.3g}, "
              f"finite {d['finite']}")
        print("| actuator | peak \\|u\\| (N m) | u_max | effort | peak \\|q̇\\| (rad/s) | velocity |")
        print("|---|---|---|---|---|---|")
        for j in range(d["u_peak"].size):
            print(f"| {j} | {_fmt(d['u_peak'][j])} | {_fmt(d['u_max'][j])} | "
                  f"{_fmt(d['effort'][j])} | {_fmt(d['qd_peak'][j])} | "
                  f"{_fmt(d['velocity'][j])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
