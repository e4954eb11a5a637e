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

``--starts 0.02 0.05 0.1 0.2`` runs instead, per offset, the system released at rest that far
off (m and rad, alternating signs over the task coordinates) from the start of its reference,
no failure, and prints the peak joint speed over the joint's velocity limit (the stated one,
else the default rule's 2 rad/s, :func:`runtime.cooperative_gains.joint_velocity_limits`;
target <= 1), the peak object error over the offset (target <= 2) and the final error (the
last 0.5 s). ``--push A`` adds, per system, a run started on the reference with a torque
pulse of ``A`` N m on one joint (``--push-joint``, arm-major, default 1: arm 1's second
joint) for ``--push-width`` s from ``--push-time`` s: the peak joint speed over its limit
and the peak error after the pulse, and the time after it until the error stays within
``--threshold`` (re-convergence; ``nan``: not within the run).

Figures only, never pass/fail; docs/cooperative.md ("Torque and speed limits") quotes them.
``--options`` overrides controller keywords (``u_max=None`` turns the saturation off,
``e_limit=None`` the velocity-limited error); ``--plant task_space`` runs the faster plant.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

__all__ = ["limit_rows", "start_rows", "push_rows", "Pushed", "main"]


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


class Pushed:
    """A controller whose commands carry an external torque pulse (a push).

    ``step`` returns the wrapped controller's commands plus ``amplitude`` (N m | N) on actuator
    ``joint`` for the ticks in ``[time, time + width)`` (s; ticks of ``dt`` counted from the
    first call); everything else is the wrapped controller's. The plant applies the sum, so
    the pulse acts as an external joint torque the controller is not told of.
    """

    def __init__(self, ctrl, dt: float, joint: int, amplitude: float, time: float,
                 width: float):
        self._ctrl, self._k = ctrl, 0
        self._push = (int(joint), float(amplitude), int(round(time / dt)),
                      int(round((time + width) / dt)))

    def __getattr__(self, name):
        return getattr(self._ctrl, name)

    def step(self, *args):
        u = np.array(self._ctrl.step(*args), dtype=float)
        j, a, k0, k1 = self._push
        if k0 <= self._k < k1:
            u[j] += a
        self._k += 1
        return u


def _run(system, duration, impl, options, plant=None, offset=None, push=None):
    """One run of ``system``'s default scenario without failures: ``(setup, ctrl, result)``.

    ``offset`` (m | rad): released at rest that far off, alternating signs over the
    coordinates (else on the reference at its rate); ``push``: ``(joint, N m, s, s)`` of
    :class:`Pushed`.
    """
    from dataclasses import replace

    from simulate.system.loop import simulate_coop
    from simulate.system.scenario import default_coop_scenario_path, load_coop_scenario
    from simulate.system.setup import build_coop

    sc = load_coop_scenario(default_coop_scenario_path(system))
    n_c = len(sc.initial_error)
    err = None if offset is None else [float(offset) * (-1) ** c for c in range(n_c)]
    sc = replace(sc, duration=float(duration), initial_error=err,
                 controller={**sc.controller, **(options or {})}, plant=plant or sc.plant)
    setup = build_coop(sc, impl=impl, progress=False, events=[])
    if offset is not None:
        setup = replace(setup, xcd0=np.zeros_like(setup.xcd0))
    ctrl = setup.adaptive()
    loop = ctrl if push is None else Pushed(ctrl, sc.dt, *push)
    return setup, ctrl, simulate_coop(setup, loop, "adaptive", lyapunov=False)


def start_rows(system: str, offsets, duration: float = 3.0, impl: str = "generated",
               options=None, plant=None) -> list:
    """Starts at rest off the reference (see the module docstring), one dict per offset.

    Returns
    -------
    list of dict
        ``offset`` (m | rad), ``qd_peak`` (rad/s, the fastest joint), ``speed_ratio`` (the
        largest peak over its limit), ``error_ratio`` (``max |e|`` over the offset),
        ``e_final`` (``max |e|`` over the last 0.5 s, m | rad), ``finite``.
    """
    from runtime.cooperative_gains import joint_velocity_limits

    rows = []
    for off in offsets:
        setup, _, res = _run(system, duration, impl, options, plant, offset=off)
        vmax = joint_velocity_limits(setup.model)
        qd = np.nanmax(np.abs(res.qd), axis=0)
        e = np.max(np.abs(res.e), axis=1)
        last = res.t >= res.t[-1] - 0.5
        rows.append({"offset": float(off), "qd_peak": float(np.max(qd)),
                     "speed_ratio": float(np.max(qd / vmax)),
                     "error_ratio": float(np.nanmax(e) / off),
                     "e_final": float(np.nanmax(e[last])), "finite": bool(res.finite)})
    return rows


def push_rows(system: str, amplitude: float, joint: int = 1, time: float = 1.0,
              width: float = 0.05, duration: float = 3.0, impl: str = "generated",
              options=None, plant=None, threshold: float = 1e-5) -> dict:
    """A push during tracking (see the module docstring).

    Returns
    -------
    dict
        ``qd_before``, ``qd_after`` (rad/s, the fastest joint before and from the pulse),
        ``speed_ratio`` (the largest peak from the pulse over its limit), ``e_before``,
        ``e_after`` (``max |e|`` over the 0.5 s before the pulse and from it, m | rad),
        ``reconverge`` (s after the pulse until ``max |e|`` stays within ``threshold``),
        ``e_final`` (last 0.5 s), ``finite``.
    """
    from runtime.cooperative_gains import joint_velocity_limits

    setup, _, res = _run(system, duration, impl, options, plant,
                         push=(joint, amplitude, time, width))
    vmax = joint_velocity_limits(setup.model)
    qd, e = np.abs(res.qd), np.max(np.abs(res.e), axis=1)
    before, after = (res.t >= time - 0.5) & (res.t < time), res.t >= time
    out_t = res.t[after & (e > threshold)]
    return {"qd_before": float(np.nanmax(qd[before])), "qd_after": float(np.nanmax(qd[after])),
            "speed_ratio": float(np.nanmax(np.nanmax(qd[after], axis=0) / vmax)),
            "e_before": float(np.nanmax(e[before])), "e_after": float(np.nanmax(e[after])),
            "reconverge": float(out_t[-1] + res.dt - time) if out_t.size and
            out_t[-1] < res.t[-1] else (0.0 if not out_t.size else float("nan")),
            "e_final": float(np.nanmax(e[res.t >= res.t[-1] - 0.5])),
            "finite": bool(res.finite)}


def _fmt(x) -> str:
    return "-" if not np.isfinite(x) else f"{x:.3g}"


def _print_starts(system, args, options) -> None:
    print(f"{system}: starts at rest, {args.duration:g} s, {args.controller}, "
          f"options {options or '{}'}")
    print("| offset (m, rad) | peak \\|q̇\\| (rad/s) | speed/limit | error/offset | "
          "final error |")
    print("|---|---|---|---|---|")
    for d in start_rows(system, args.starts, args.duration, args.controller, options,
                        args.plant):
        print(f"| {d['offset']:g} | {d['qd_peak']:.3g} | {d['speed_ratio']:.3g} | "
              f"{d['error_ratio']:.3g} | {d['e_final']:.2g} |" + ("" if d["finite"]
                                                                  else " diverged"))


def _print_push(system, args, options) -> None:
    d = push_rows(system, args.push, args.push_joint, args.push_time, args.push_width,
                  args.duration, args.controller, options, args.plant, args.threshold)
    print(f"{system}: push {args.push:g} N m on actuator {args.push_joint} for "
          f"{args.push_width:g} s at {args.push_time:g} s; peak |q̇| {d['qd_before']:.3g} -> "
          f"{d['qd_after']:.3g} rad/s (speed/limit {d['speed_ratio']:.3g}), max |e| "
          f"{d['e_before']:.2g} -> {d['e_after']:.2g}, re-converged after "
          f"{d['reconverge']:.3g} s, final {d['e_final']:.2g}, finite {d['finite']}")


def _print_peaks(system, args, options) -> None:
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", nargs="+", default=["dual_planar3", "dual_puma560"])
    ap.add_argument("--duration", type=float, default=3.0)
    ap.add_argument("--controller", default="generated", choices=("generated", "oracle"))
    ap.add_argument("--options", nargs="*", default=[], metavar="KEY=VALUE")
    ap.add_argument("--plant", default=None, choices=("closed_chain", "task_space"))
    ap.add_argument("--starts", nargs="*", type=float, default=None, metavar="OFFSET")
    ap.add_argument("--push", type=float, default=None, metavar="N_M")
    ap.add_argument("--push-joint", type=int, default=1)
    ap.add_argument("--push-time", type=float, default=1.0)
    ap.add_argument("--push-width", type=float, default=0.05)
    ap.add_argument("--threshold", type=float, default=1e-5)
    args = ap.parse_args(argv)
    options = {k: _value(v) for k, v in (o.split("=", 1) for o in args.options)}
    for system in args.scenarios:
        if args.starts:
            _print_starts(system, args, options)
        if args.push is not None:
            _print_push(system, args, options)
        if not args.starts and args.push is None:
            _print_peaks(system, args, options)
    return 0


if __name__ == "__main__":
    sys.exit(main())
