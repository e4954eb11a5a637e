"""Simulated measurements of a designed excitation, for `python -m identify fit`.

Reads the coefficients of ``python -m identify design ROBOT`` (``excitation.json``), samples
the trajectory at ``--rate`` over ``--periods`` periods, computes the joint torques with the
project's independent numpy reference plant (``reference.spatial.rnea``, not the generated
code), adds Gaussian torque noise (``--noise``, a share of each joint's torque RMS) and rounds
the positions to an encoder of ``--counts`` counts per revolution, and writes ``t, q1..qn,
tau1..taun`` (positions only: the fit filters and differentiates).

    python examples/identify_measure.py planar3 identify_out/planar3/excitation.json
"""

import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from derive.arm import load_description  # noqa: E402
from identify.data import write_csv  # noqa: E402
from identify.fourier import FourierTrajectory  # noqa: E402
from reference import spatial  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robot")
    ap.add_argument("excitation", help="excitation.json of `python -m identify design`")
    ap.add_argument("--out", help="CSV to write [measured.csv beside the excitation]")
    ap.add_argument("--rate", type=float, default=1000.0, help="Hz [1000]")
    ap.add_argument("--periods", type=int, default=2, help="periods [2]")
    ap.add_argument("--noise", type=float, default=0.02,
                    help="torque noise, share of each joint's RMS [0.02]")
    ap.add_argument("--counts", type=float, default=2.0 ** 20,
                    help="encoder counts per revolution [2^20]; 0: no rounding")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    rec = json.load(open(args.excitation, encoding="utf-8"))
    traj = FourierTrajectory(np.array(rec["q0"]), np.array(rec["a"]), np.array(rec["b"]),
                             rec["base_frequency"])
    t = np.arange(int(round(args.periods * args.rate / traj.frequency)) + 1) / args.rate
    q, qd, qdd = traj.evaluate(t)
    chain = spatial.as_chain(load_description(args.robot))
    tau = np.array([spatial.rnea(chain, a, b, c) for a, b, c in zip(q, qd, qdd)])
    rng = np.random.default_rng(args.seed)
    tau += rng.standard_normal(tau.shape) * args.noise * np.sqrt(np.mean(tau ** 2, axis=0))
    if args.counts > 0:
        step = 2 * np.pi / args.counts
        q = np.round(q / step) * step
    out = args.out or os.path.join(os.path.dirname(args.excitation), "measured.csv")
    write_csv(out, t, {"q": q, "tau": tau})
    print(f"wrote {out}: {t.size} samples of {q.shape[1]} joints at {args.rate:g} Hz")
    return 0


if __name__ == "__main__":
    sys.exit(main())
