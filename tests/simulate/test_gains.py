"""Gain suggestions scale with the effective inertia and the regressor size."""

import numpy as np
import pytest

from simulate.gains import loop_speed, suggest_gains

from . import standin


def test_suggested_gains_follow_the_rule(traj2):
    g = suggest_gains(standin.mass_matrix, standin.regressor, traj2, standin.ACTUATORS, 5.0,
                      kappa=200.0, beta=1e4, beta_p=1e3, samples=50)
    d_eff, y2 = np.array(g["D_eff"]), np.array(g["Y2"])
    assert np.allclose(g["K"], np.repeat(200.0 * d_eff / 2, 2))
    assert np.allclose(g["Gamma"], np.repeat(1e4 * d_eff / (2 * y2), 2))
    assert np.allclose(g["gamma"], np.repeat(1e3 * d_eff / 2, 2))
    # with the suggested K the fastest closed-loop mode is of the order of kappa
    speed = loop_speed(standin.mass_matrix, traj2, standin.ACTUATORS, g["K"], 5.0, samples=50)
    assert 200.0 <= speed < 2 * 200.0 * len(standin.ACTUATORS)


def test_effective_inertia_is_the_smallest_along_the_reference(traj2):
    g = suggest_gains(standin.mass_matrix, standin.regressor, traj2, standin.ACTUATORS, 5.0,
                      samples=50)
    for t in np.linspace(0, 5, 11):
        dinv = np.diag(np.linalg.inv(standin.mass_matrix(traj2(t)[0])))
        assert np.all(1 / dinv >= np.array(g["D_eff"]) - 1e-12)
    assert g["D_eff"][1] == pytest.approx(min(1 / np.diag(np.linalg.inv(
        standin.mass_matrix(traj2(t)[0])))[1] for t in np.linspace(0, 5, 50)))
