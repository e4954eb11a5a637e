"""Identification figures (issue 19): excitation conditioning, fit time and errors against
noise, validation against the noise floor, an unknown payload identified and tracked.

``python -m benchmarks.identify [--robots puma560 arm6] [--noise 0 0.02 0.05] [--no-payload]``
(``make identify-bench``). Per robot: the designed excitation at the defaults of
``python -m identify design`` (design wall time; condition number of the stacked base
regressor with columns scaled to unit norm, against the random Fourier trajectory it starts
from); then measurements of two periods of it (20 s) at 1 kHz from the independent numpy
reference plant (``reference.spatial.rnea``), torque noise a share of each joint's torque RMS,
positions on a 2^20-count encoder and nothing else (the fit filters and differentiates), and
per noise level:

- the fit's wall time (filtering, OLS, WLS, the consistent fit; the median of three, after
  one warm-up fit, so that loading scipy and IPOPT is not counted) and the consistent fit's
  share (its IPOPT iterations);
- the base parameters' errors: the largest in WLS standard deviations, and relative errors
  (largest among the estimates identified to better than 10 %, median over all);
- validation on a fresh trajectory (the random series the design started from, a new noise
  draw): per joint the RMS of measured minus predicted torque divided by the **noise floor**,
  the RMS of the injected noise after the same filter and decimation; the worst joint is
  printed, and the same ratio of the true parameters (what the encoder's rounding,
  differentiated twice, leaves even for a perfect model).

Payload (arm6, ``--no-payload`` skips it): the plant carries 3 kg 5 cm out on the flange
axis (:func:`simulate.sweep.payload_theta`; arm6 holds :func:`simulate.sweep.payload_capacity`)
that the description does not have; identified as above (2 % noise), then the generated
``ConcurrentController`` at its default gains tracks the sweep's first random reference on
the payload plant (C loop, :mod:`simulate.fastloop`) from ``theta0`` = the identification
(``identify.controller_start``) and from the description: the largest joint error over the
first 0.5, 1 and 2 s.

Figures only, never pass/fail; docs/identification.md quotes them.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from derive.arm import load_description
from identify import controller_start, design, fit, validate
from identify.data import Measurements
from identify.robot import load_package
from identify.signals import prepare
from reference import spatial

from .table import print_table

__all__ = ["main", "reference_measurements", "payload_rows", "PAYLOAD"]

#: The payload of the payload figures (kg).
PAYLOAD = 3.0


def reference_measurements(robot, traj, periods=2, rate=1000.0, noise=0.0, seed=0,
                           counts=2.0 ** 20, theta=None) -> Measurements:
    """Positions and noisy torques of the reference plant (standard parameters ``theta``,
    default the description's) along a Fourier trajectory, ``periods`` periods at ``rate``
    (Hz); noise a share of each joint's torque RMS (seed ``seed``)."""
    t = np.arange(int(round(periods * rate / traj.frequency)) + 1) / rate
    q, qd, qdd = traj.evaluate(t)
    chain = spatial.as_chain(load_description(robot))
    tau = np.array([spatial.rnea(chain, a, b, c, theta) for a, b, c in zip(q, qd, qdd)])
    rng = np.random.default_rng(seed)
    tau += rng.standard_normal(tau.shape) * noise * np.sqrt(np.mean(tau ** 2, axis=0))
    step = 2 * np.pi / counts
    return Measurements(f"<{robot} reference>", t, np.round(q / step) * step, tau)


def noise_floor(clean: Measurements, noisy: Measurements) -> np.ndarray:
    """(n,) RMS of the torque noise of ``noisy`` (the same samples as ``clean`` with noise
    added) after the fit's filter and decimation (N m | N)."""
    return np.sqrt(np.mean((prepare(noisy).tau - prepare(clean).tau) ** 2, axis=0))


def _timed_fit(pkg, meas, repeats=3):
    """The fit of ``meas`` and the median wall time of ``repeats`` fits (s; the machine is
    shared, single runs vary by a factor of two or more)."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        ident = fit(pkg, meas, progress=False)
        times.append(time.perf_counter() - start)
    return ident, float(np.median(times))


def _fits(robot, pkg, exc, levels):
    truth = np.asarray(pkg.BASE_MAP) @ np.asarray(pkg.THETA)
    clean_val = reference_measurements(robot, exc.random, seed=2)
    truth_record = {"robot": pkg.ROBOT, "theta_base": truth.tolist()}
    rows = []
    for level in levels:
        ident, seconds = _timed_fit(pkg, reference_measurements(robot, exc.trajectory,
                                                                noise=level, seed=1))
        z = np.abs(ident.theta_base - truth) / ident.theta_base_std
        good = ident.theta_base_rel_std < 10.0
        rel = np.abs(ident.theta_base - truth) / np.maximum(np.abs(truth), 1e-300)
        noisy_val = reference_measurements(robot, exc.random, noise=level, seed=2)
        val = validate(pkg, ident, noisy_val)
        ratio = best = "-"
        if level > 0:
            floor = noise_floor(clean_val, noisy_val)
            worst = val.rms_error / floor
            ratio = f"{worst.max():.2f} (joint {int(np.argmax(worst)) + 1})"
            best = f"{(validate(pkg, truth_record, noisy_val).rms_error / floor).max():.2f}"
        c = ident.consistent
        rows.append([robot, f"{level:g}", ident.samples, f"{seconds:.2f}",
                     f"{c.nlp['seconds']:.2f} ({c.nlp['iterations']})", f"{z.max():.2f}",
                     f"{int(good.sum())}/{good.size}",
                     f"{rel[good].max():.2e}" if good.any() else "-",
                     f"{np.median(rel):.2e}", f"{val.ratio.max():.3g}", ratio, best])
    return rows


def payload_rows(pkg, exc, mass=PAYLOAD, noise=0.02, windows=(0.5, 1.0, 2.0)) -> list:
    """Rows ``[theta0, kg, max |e| over each window...]`` of the payload figures (module
    docstring) on ``pkg`` (arm6's package) with the designed excitation ``exc``."""
    import tempfile
    from pathlib import Path

    from simulate import fastloop, robots
    from simulate.gains import robot_velocity_limits
    from simulate.sweep import payload_theta, random_reference

    robot = robots.load_robot(pkg.ROBOT, plant="generated", regressor="generated",
                              package=pkg)
    theta_true, kg = payload_theta(robot, mass, 1.0)
    ident = fit(pkg, reference_measurements(pkg.ROBOT, exc.trajectory, noise=noise, seed=1,
                                            theta=theta_true), progress=False)
    dt = 1e-3
    traj = random_reference(robot, np.random.default_rng(0),
                            v_max=robot_velocity_limits(pkg.ROBOT, robot.n))
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "identified.json"
        path.write_text(json.dumps(ident.as_dict()), encoding="utf-8")
        start = controller_start(path, package=pkg, dt=dt)
    starts = {"identified": start, "description": {"theta0": np.asarray(pkg.THETA)}}
    edges = [int(round(w / dt)) for w in windows]
    rows = []
    for name, kw in starts.items():
        ctrl = fastloop.make_controller(pkg, robot, robot.actuators, dt=dt, **kw)
        res = fastloop.run(pkg, ctrl, traj, [], windows[-1], dt, 2, theta_true=theta_true,
                           blocks=edges)
        peak = np.maximum.accumulate(res.e_max.max(axis=1))
        rows.append([name, f"{kg:g}", *(f"{e:.2e}" for e in peak)])
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.identify", description=__doc__)
    ap.add_argument("--robots", nargs="*", default=["puma560", "arm6"])
    ap.add_argument("--noise", nargs="*", type=float, default=[0.0, 0.02, 0.05])
    ap.add_argument("--no-payload", action="store_true")
    args = ap.parse_args(argv)
    designs, fits, payload = [], [], []
    for k, robot in enumerate(args.robots):
        pkg = load_package(robot)
        start = time.perf_counter()
        exc = design(pkg, progress=False)
        seconds = time.perf_counter() - start
        designs.append([robot, len(pkg.BASE_PARAM_NAMES), f"{seconds:.1f}",
                        f"{exc.condition_number:.3g}", f"{exc.random_condition_number:.3g}",
                        exc.nlp["iterations"], exc.nlp["status"]])
        if k == 0:   # warm-up: imports and IPOPT's plug-in load once per process
            fit(pkg, reference_measurements(robot, exc.trajectory, periods=1), progress=False)
        fits += _fits(robot, pkg, exc, args.noise)
        if robot == "arm6" and not args.no_payload:
            payload = payload_rows(pkg, exc)
    print("== Excitation design at the defaults (10 s, 5 harmonics, 0.1 Hz, 100 Hz samples); "
          "condition number of the stacked base regressor, columns scaled to unit norm\n")
    print_table(designs, ["robot", "base params", "design s", "designed", "random",
                          "IPOPT iterations", "status"])
    print("== Fit from 20 s at 1 kHz (two periods), positions on a 2^20-count encoder, "
          "torque noise a share of each joint's RMS; validation on the random series, a "
          "fresh noise draw\n")
    print_table(fits, ["robot", "noise", "samples", "fit s", "consistent s (iter)",
                       "max |err|/std", "rel std < 10 %", "max rel err of those",
                       "median rel err", "val. err / RMS", "val. err / noise floor",
                       "true params / floor"])
    if payload:
        print(f"== arm6 with an unknown {PAYLOAD:g} kg payload: identified (2 % noise), then "
              "the concurrent controller from theta0; largest joint error (rad) up to t\n")
        print_table(payload, ["theta0", "kg", "t <= 0.5 s", "t <= 1 s", "t <= 2 s"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
