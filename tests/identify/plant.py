"""Measurements for the identification tests from the independent numpy reference plant
(reference.spatial.rnea on the description), never from the generated dynamics."""

from __future__ import annotations

import numpy as np

import codegen
from derive.arm import load_description
from identify.data import Measurements, write_csv
from identify.fourier import random_trajectory
from identify.robot import joint_limits
from reference import spatial

__all__ = ["package", "torques", "trajectory", "measurements", "sampled", "true_base", "write"]

_CHAINS: dict = {}


def package(generated_package, name: str):
    """The session's generated package of ``name``, loaded."""
    return codegen.load(generated_package(name))


def torques(robot: str, q, qd, qdd, theta=None) -> np.ndarray:
    """(N, n) inverse dynamics of the reference plant (N m)."""
    if robot not in _CHAINS:
        _CHAINS[robot] = spatial.as_chain(load_description(robot))
    ch = _CHAINS[robot]
    return np.array([spatial.rnea(ch, a, b, c, theta) for a, b, c in zip(q, qd, qdd)])


def trajectory(pkg, seconds: float, rate: float, seed: int = 0, harmonics: int = 5,
               frequency: float = 0.2, share: float = 0.9):
    """``(t, q, qd, qdd)`` of a random Fourier trajectory within the package's limits."""
    traj = random_trajectory(int(pkg.N_JOINTS), harmonics, frequency, joint_limits(pkg),
                             np.random.default_rng(seed), share)
    t = np.arange(int(round(seconds * rate)) + 1) / rate
    return (t, *traj.evaluate(t))


def measurements(pkg, seconds=10.0, rate=1000.0, seed=0, noise=0.0, counts=0.0,
                 positions_only=False, noise_seed=1, **kw) -> Measurements:
    """Reference-plant measurements of a random trajectory (:func:`sampled`)."""
    t, q, qd, qdd = trajectory(pkg, seconds, rate, seed, **kw)
    return sampled(pkg.ROBOT, t, q, qd, qdd, noise=noise, counts=counts,
                   positions_only=positions_only, noise_seed=noise_seed)


def sampled(robot: str, t, q, qd, qdd, theta=None, noise=0.0, counts=0.0,
            positions_only=False, noise_seed=1) -> Measurements:
    """Reference-plant measurements along samples ``t`` (N,), ``q, qd, qdd`` (N, n).

    Parameters
    ----------
    robot : str
        A robot of ``robots/``.
    theta : (p,) array_like, optional
        The plant's standard parameters; default the description's.
    noise : float or (n,) array_like
        Torque noise, times each joint's torque RMS (Gaussian, seed ``noise_seed``).
    counts : float
        Positions rounded to this many counts per revolution (0: not rounded).
    positions_only : bool
        Leave the velocities and accelerations out (the fit filters and differentiates).
    """
    tau = torques(robot, q, qd, qdd, theta)
    rng = np.random.default_rng(noise_seed)
    sigma = np.asarray(noise, dtype=float) * np.sqrt(np.mean(tau ** 2, axis=0))
    tau = tau + rng.standard_normal(tau.shape) * sigma
    if counts:
        step = 2 * np.pi / counts
        q = np.round(q / step) * step
    if positions_only:
        return Measurements("<memory>", t, q, tau)
    return Measurements("<memory>", t, q, tau, qd, qdd)


def true_base(pkg) -> np.ndarray:
    """The description's base parameters ``BASE_MAP @ THETA``."""
    return np.asarray(pkg.BASE_MAP) @ np.asarray(pkg.THETA)


def write(path, meas: Measurements) -> None:
    """``meas`` as a measurement CSV."""
    blocks = {"q": meas.q}
    if meas.qd is not None:
        blocks.update(qd=meas.qd, qdd=meas.qdd)
    blocks["tau"] = meas.tau
    write_csv(path, meas.t, blocks)
