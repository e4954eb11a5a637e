"""Excitation design: better conditioned than the random start, within the limits at every
sample, at rest at both ends; the files it writes."""

import json

import numpy as np
import pytest

from identify import IdentifyError, design
from identify.fourier import FourierTrajectory, random_trajectory, rest_matrix
from identify.report import write_excitation
from identify.robot import DEFAULT_POSITION, DEFAULT_VELOCITY, joint_limits

from .plant import package


@pytest.fixture(scope="module")
def puma(generated_package):
    return package(generated_package, "puma560")


@pytest.fixture(scope="module")
def designed(puma):
    return design(puma, duration=10.0, harmonics=3, rate=50.0, max_iter=40, progress=False,
                  acceleration=4.0)


def test_lower_condition_number_than_random(designed):
    assert designed.condition_number < 0.7 * designed.random_condition_number
    assert designed.nlp["objective"] < designed.nlp["objective_start"]


def test_limits_hold_at_every_sample(designed, puma):
    lim = designed.limits
    np.testing.assert_array_equal(lim.lower, np.asarray(puma.POSITION_LIMITS)[:, 0])
    assert np.all(designed.q >= lim.lower - 1e-12) and np.all(designed.q <= lim.upper + 1e-12)
    assert np.all(np.abs(designed.qd) <= lim.velocity + 1e-12)
    assert np.all(np.abs(designed.qdd) <= 4.0 + 1e-12)
    # the limits are used, not avoided: some joint reaches 90 % of one
    use = max(np.abs(designed.qd).max(axis=0).max() / lim.velocity.max(),
              np.abs(designed.qdd).max() / 4.0)
    assert use > 0.9


def test_starts_and_ends_at_rest(designed):
    for x in (designed.qd, designed.qdd):
        assert np.abs(x[0]).max() < 1e-12 and np.abs(x[-1]).max() < 1e-12
    np.testing.assert_allclose(designed.q[0], designed.q[-1], atol=1e-12)
    assert designed.t[-1] == pytest.approx(10.0) and designed.t.size == 501


def test_series_derivatives_and_rest_conditions():
    rng = np.random.default_rng(4)
    n, L = 2, 4
    x = rng.standard_normal(n * (2 * L + 1))
    tr = FourierTrajectory.from_vector(x, n, L, 0.3)
    t, h = np.linspace(0, 3, 301), 1e-6
    q, qd, qdd = tr.evaluate(t)
    np.testing.assert_allclose((tr.evaluate(t + h)[0] - tr.evaluate(t - h)[0]) / (2 * h), qd,
                               atol=1e-6)
    np.testing.assert_allclose((tr.evaluate(t + h)[1] - tr.evaluate(t - h)[1]) / (2 * h), qdd,
                               atol=1e-6)
    R = rest_matrix(n, L)
    np.testing.assert_allclose(R @ x, np.r_[qd[0], qdd[0] / tr.omega], atol=1e-12)


def test_default_limits_where_the_description_has_none(generated_package):
    pkg = package(generated_package, "planar3")
    lim = joint_limits(pkg)
    np.testing.assert_array_equal(lim.upper, [DEFAULT_POSITION] * 3)
    np.testing.assert_array_equal(lim.velocity, [DEFAULT_VELOCITY] * 3)
    assert "q1 position" in lim.defaulted and "q3 velocity" in lim.defaulted
    tr = random_trajectory(3, 5, 0.1, lim, np.random.default_rng(0))
    q, qd, _ = tr.evaluate(np.linspace(0, 10, 1001))
    assert np.abs(qd).max() <= DEFAULT_VELOCITY


def test_writes_csv_json_and_plot(designed, tmp_path):
    write_excitation(tmp_path, designed)
    head = (tmp_path / "excitation.csv").read_text().splitlines()[0].split(",")
    assert head == ["t"] + [f"{p}{i}" for p in ("q", "qd", "qdd") for i in range(1, 7)]
    data = np.loadtxt(tmp_path / "excitation.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(data[:, 1:7], designed.q)
    rec = json.loads((tmp_path / "excitation.json").read_text())
    assert rec["condition_number"] == designed.condition_number
    assert np.array(rec["a"]).shape == (6, 3) and rec["limits"]["acceleration"] == [4.0] * 6
    assert (tmp_path / "excitation.png").stat().st_size > 1000


def test_a_duration_off_the_period_is_refused(puma):
    with pytest.raises(IdentifyError, match="whole number of periods"):
        design(puma, duration=7.0, progress=False)
