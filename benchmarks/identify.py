"""Identification figures (issue 19): excitation conditioning, fit errors against noise, NLP
times.

``python -m benchmarks.identify [--robots planar3 puma560] [--noise 0 0.005 0.02 0.05]``
(``make identify-bench``). Per robot: the designed excitation at the defaults of
``python -m identify design`` (condition number of the stacked base regressor with columns
scaled to unit norm, against the random Fourier trajectory it starts from; IPOPT time and
iterations); then measurements of two periods of it at 1 kHz from the independent numpy
reference plant (``reference.spatial.rnea``), torque noise a share of each joint's torque RMS,
positions on a 2^20-count encoder and nothing else (the fit filters and differentiates), and
per noise level the largest base-parameter error in standard deviations (WLS), the largest
relative error of the parameters identified to better than 10 %, the validation ratio on a
fresh noise draw, and the consistent fit's misfit and time.

Figures only, never pass/fail; docs/identification.md quotes them.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from derive.arm import load_description
from identify import design, fit, validate
from identify.data import Measurements
from identify.robot import load_package
from reference import spatial

from .table import print_table

__all__ = ["main", "reference_measurements"]


def reference_measurements(robot, traj, periods=2, rate=1000.0, noise=0.0, seed=0,
                           counts=2.0 ** 20) -> Measurements:
    """Positions and noisy torques of the reference plant along a Fourier trajectory."""
    t = np.arange(int(round(periods * rate / traj.frequency)) + 1) / rate
    q, qd, qdd = traj.evaluate(t)
    chain = spatial.as_chain(load_description(robot))
    tau = np.array([spatial.rnea(chain, a, b, c) for a, b, c in zip(q, qd, qdd)])
    rng = np.random.default_rng(seed)
    tau += rng.standard_normal(tau.shape) * noise * np.sqrt(np.mean(tau ** 2, axis=0))
    step = 2 * np.pi / counts
    return Measurements(f"<{robot} reference>", t, np.round(q / step) * step, tau)


def _fits(robot, pkg, traj, levels):
    truth = np.asarray(pkg.BASE_MAP) @ np.asarray(pkg.THETA)
    rows = []
    for level in levels:
        start = time.perf_counter()
        ident = fit(pkg, reference_measurements(robot, traj, noise=level, seed=1),
                    progress=False)
        seconds = time.perf_counter() - start
        z = np.abs(ident.theta_base - truth) / ident.theta_base_std
        good = ident.theta_base_rel_std < 10.0
        rel = np.abs(ident.theta_base - truth)[good] / np.abs(truth)[good]
        val = validate(pkg, ident, reference_measurements(robot, traj, noise=level, seed=2))
        c = ident.consistent
        rows.append([robot, f"{level:g}", ident.samples, f"{z.max():.2f}",
                     f"{int(good.sum())}/{good.size}", f"{rel.max():.2e}" if rel.size else "-",
                     f"{val.ratio.max():.3g}", f"{c.misfit:.3g}", f"{c.nlp['seconds']:.2f}",
                     f"{seconds:.2f}"])
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.identify", description=__doc__)
    ap.add_argument("--robots", nargs="*", default=["planar3", "puma560"])
    ap.add_argument("--noise", nargs="*", type=float, default=[0.0, 0.005, 0.02, 0.05])
    args = ap.parse_args(argv)
    designs, fits = [], []
    for robot in args.robots:
        pkg = load_package(robot)
        exc = design(pkg, progress=False)
        designs.append([robot, len(pkg.BASE_PARAM_NAMES), f"{exc.condition_number:.3g}",
                        f"{exc.random_condition_number:.3g}", exc.nlp["iterations"],
                        f"{exc.nlp['seconds']:.2f}", exc.nlp["status"]])
        fits += _fits(robot, pkg, exc.trajectory, args.noise)
    print("== Excitation design at the defaults (10 s, 5 harmonics, 0.1 Hz, 100 Hz samples); "
          "condition number of the stacked base regressor, columns scaled to unit norm\n")
    print_table(designs, ["robot", "base params", "designed", "random", "IPOPT iterations",
                          "IPOPT s", "status"])
    print("\n== Fit from two periods at 1 kHz, positions on a 2^20-count encoder, torque "
          "noise a share of each joint's RMS; |error| / std of the WLS estimates\n")
    print_table(fits, ["robot", "noise", "samples", "max |err|/std", "rel std < 10 %",
                       "max rel err of those", "validation ratio", "consistent misfit",
                       "consistent s", "fit s"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
