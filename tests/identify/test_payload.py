"""An unknown payload identified, then tracked: arm6 (the UR5-like 6R arm) carries 3 kg on its
last link that its description does not have; identified from a designed excitation
(positions on an encoder, noisy torques, the reference plant with the payload), the
concurrent controller started from the identification tracks better in its first seconds
than one started from the description. benchmarks/identify.py gives the full figures."""

import json

import numpy as np
import pytest

from identify import controller_start, design, fit
from simulate import fastloop, robots
from simulate.gains import robot_velocity_limits
from simulate.sweep import payload_capacity, payload_theta, random_reference

from .plant import package, sampled

PAYLOAD = 3.0  # kg, 5 cm out on the flange axis (simulate.sweep.PAYLOAD_COM)


@pytest.fixture(scope="module")
def arm6(generated_package):
    pkg = package(generated_package, "arm6")
    robot = robots.load_robot("arm6", plant="generated", regressor="generated", package=pkg)
    return pkg, robot


@pytest.fixture(scope="module")
def identified(arm6, tmp_path_factory):
    pkg, robot = arm6
    theta_true, _ = payload_theta(robot, PAYLOAD, 1.0)
    # a short design (one 5 s period, 3 harmonics, 30 IPOPT iterations), sampled at 1 kHz
    exc = design(pkg, harmonics=3, base_frequency=0.2, max_iter=30, progress=False)
    t = np.arange(5001) / 1000.0
    meas = sampled("arm6", t, *exc.trajectory.evaluate(t), theta=theta_true, noise=0.02,
                   counts=2.0 ** 20, positions_only=True)
    ident = fit(pkg, meas, progress=False)
    path = tmp_path_factory.mktemp("arm6_payload") / "identified.json"
    path.write_text(json.dumps(ident.as_dict()), encoding="utf-8")
    return theta_true, ident, path


def test_arm6_can_hold_the_payload(arm6):
    assert payload_capacity(arm6[1]) >= PAYLOAD


def test_the_payload_is_identified(arm6, identified):
    pkg, _ = arm6
    theta_true, ident, _ = identified
    K = np.asarray(pkg.BASE_MAP)
    err = np.abs(ident.consistent.theta_base - K @ theta_true)
    moved = np.abs(K @ (theta_true - np.asarray(pkg.THETA)))
    # the identification removes most of the description's error in base-parameter space
    assert np.linalg.norm(err) < 0.1 * np.linalg.norm(moved)
    assert ident.consistent.min_eigenvalues.min() >= 0.0


def test_identified_start_tracks_better_than_the_description(arm6, identified):
    pkg, robot = arm6
    theta_true, _, path = identified
    dt = 1e-3
    traj = random_reference(robot, np.random.default_rng(0),
                            v_max=robot_velocity_limits("arm6", robot.n))
    start = controller_start(path, package=pkg, dt=dt)
    runs = {"identified": fastloop.make_controller(pkg, robot, robot.actuators, **start, dt=dt),
            "description": fastloop.make_controller(pkg, robot, robot.actuators,
                                                    np.asarray(pkg.THETA), dt)}
    err = {}
    for name, ctrl in runs.items():
        res = fastloop.run(pkg, ctrl, traj, [], 2.0, dt, 2, theta_true=theta_true)
        assert res.finite
        err[name] = float(res.e_max.max())
    assert err["identified"] < 0.1 * err["description"], err
