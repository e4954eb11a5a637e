"""Shared fixtures of the simulate tests: the 2-link stand-in and a default reference."""

import numpy as np
import pytest

from simulate.arm.plant import Plant
from simulate.trajectories import SumOfSines

from . import standin


@pytest.fixture
def plant2():
    """The 2-link stand-in with its true parameters, two actuators per joint."""
    return Plant(standin.TwoLink(), standin.ACTUATORS)


@pytest.fixture
def traj2():
    """Persistently exciting reference for the stand-in (three sines per joint)."""
    return SumOfSines([0.3, 0.5], [[0.4, 0.2, 0.1], [0.3, 0.2, 0.1]],
                      [[0.21, 0.53, 1.1], [0.29, 0.67, 1.3]])


#: Gains that meet the 1e-3 rad target on the stand-in at 1 kHz.
GAINS2 = dict(lam=20.0, K=100.0, Gamma=300.0, gamma=3000.0)


def final_max(res, window=2.0):
    """Per-joint max |e| over the last ``window`` seconds."""
    last = res.t >= res.t[-1] + res.dt - window - 1e-12
    return np.abs(res.e[last]).max(axis=0)
