"""Plant adapters: joint torque sums, mass matrix recovery, regressor-based dynamics."""

import numpy as np
import pytest

from simulate.arm.plant import (Plant, RegressorDynamics, mass_matrix_from_forward,
                            numeric_regressor)

from . import standin

RNG = np.random.default_rng(3)


def test_joint_torque_sums_each_joints_actuators():
    plant = Plant(standin.TwoLink(), (2, 2))
    assert plant.joint_torque([1.0, 2.0, 3.0, -4.0]).tolist() == [3.0, -1.0]
    with pytest.raises(ValueError):
        Plant(standin.TwoLink(), (2,))


def test_mass_matrix_from_forward_dynamics():
    q = RNG.normal(size=2)
    D = mass_matrix_from_forward(standin.forward_dynamics, q, 2)
    assert np.allclose(D, standin.mass_matrix(q), atol=1e-12)


def test_regressor_dynamics_and_numeric_regressor():
    dyn = RegressorDynamics(standin.regressor, standin.THETA, 2)

    def inverse(q, qd, v, vd, theta):
        return (standin.mass_matrix(q, theta) @ vd + standin.coriolis(q, qd, theta) @ v
                + standin.gravity(q, theta))

    Y = numeric_regressor(inverse, 5)
    for _ in range(5):
        q, qd, v, vd, tau = RNG.normal(size=(5, 2))
        assert np.allclose(dyn.forward_dynamics(q, qd, tau),
                           standin.forward_dynamics(q, qd, tau), atol=1e-12)
        assert np.allclose(Y(q, qd, v, vd), standin.regressor(q, qd, v, vd), atol=1e-12)


def test_planar3_backends_agree():
    """Regressor, forward dynamics and mass matrix of the symbolic model against the numeric
    reference plant, on the shipped planar3 (its description must load: a loader failure is an
    error here, not a skip)."""

    from simulate.robots import load_robot

    ref = load_robot("planar3", plant="reference", regressor="reference")
    mod = load_robot("planar3", plant="model", regressor="model")
    assert (ref.plant_backend, ref.regressor_backend) == ("reference", "reference")
    assert (mod.plant_backend, mod.regressor_backend) == ("model", "model")
    assert ref.n == 3 and ref.theta_nominal.size > 0
    th = ref.theta_nominal * (1 + 0.2 * RNG.uniform(-1, 1, ref.theta_nominal.size))
    pr, pm = ref.make_dynamics(th), mod.make_dynamics(th)
    for _ in range(3):
        q, qd, v, vd, tau = RNG.normal(size=(5, 3))
        assert np.allclose(ref.regressor(q, qd, v, vd), mod.regressor(q, qd, v, vd), atol=1e-6)
        assert np.allclose(pr.forward_dynamics(q, qd, tau), pm.forward_dynamics(q, qd, tau),
                           atol=1e-9)
        assert np.allclose(pr.mass_matrix(q), pm.mass_matrix(q), atol=1e-12)
