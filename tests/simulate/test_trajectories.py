"""Reference trajectories: analytic derivatives and the numpy cubic spline."""

import numpy as np
import pytest

from simulate.errors import ScenarioError
from simulate.trajectories import SplineTrajectory, SumOfSines, make_trajectory


def fd(traj, t, h=1e-5):
    a, b = traj(t - h), traj(t + h)
    return (b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h)


def test_sum_of_sines_derivatives():
    tr = SumOfSines([0.1, -0.2], [[0.3, 0.1], [0.2, 0.05]], [[0.2, 0.7], [0.3, 1.1]],
                    [[0.0, 1.0], [0.5, 0.0]])
    for t in (0.0, 0.37, 2.5):
        q, qd, qdd = tr(t)
        dq, dqd = fd(tr, t)
        assert np.allclose(qd, dq, atol=1e-8) and np.allclose(qdd, dqd, atol=1e-7)
    assert tr(0.0)[0] == pytest.approx([0.1 + 0.1 * np.sin(1.0), -0.2 + 0.2 * np.sin(0.5)])


def test_spline_interpolates_and_is_c2():
    t = np.linspace(0, 4, 41)
    q = np.stack([np.sin(t), np.cos(2 * t)], axis=1)
    sp = SplineTrajectory(t, q)
    for k in (0, 7, 40):
        assert np.allclose(sp(t[k])[0] if 0 < k < 40 else q[k], q[k])
    for tk in t[1:-1]:
        lo, hi = sp(tk - 1e-9), sp(tk + 1e-9)
        for a, b in zip(lo, hi):
            assert np.allclose(a, b, atol=1e-6)
    for tt in (0.55, 1.93, 3.1):
        dq, dqd = fd(sp, tt, 1e-6)
        assert np.allclose(sp(tt)[1], dq, atol=1e-6) and np.allclose(sp(tt)[2], dqd, atol=1e-4)
        assert np.allclose(sp(tt)[0], [np.sin(tt), np.cos(2 * tt)], atol=1e-4)
    assert np.allclose(sp(2.0)[2], [-np.sin(2.0), -4 * np.cos(4.0)], atol=5e-2)
    assert np.all(sp(5.0)[1] == 0) and np.allclose(sp(5.0)[0], q[-1])


def test_spline_end_samples_lie_on_the_curve():
    """At the first and last sample the velocity is the spline's, not a held zero."""
    t = np.linspace(0.0, 2.0, 21)
    q = np.stack([t, -0.5 * t], axis=1)  # a straight line: the natural spline is exact
    sp = SplineTrajectory(t, q)
    for tk in (t[0], t[-1]):
        qk, qdk, qddk = sp(tk)
        assert np.allclose(qk, [tk, -0.5 * tk]) and np.allclose(qdk, [1.0, -0.5])
        assert np.allclose(qddk, 0.0)
    assert np.all(sp(-1e-9)[1] == 0) and np.all(sp(2.0 + 1e-9)[1] == 0)


def test_csv_with_and_without_derivative_columns(tmp_path):
    t = np.linspace(0, 1, 11)
    q = np.stack([t ** 2, t], axis=1)
    p1 = tmp_path / "q.csv"
    np.savetxt(p1, np.column_stack([t, q]), delimiter=",", header="t,q1,q2", comments="")
    tr = make_trajectory({"type": "csv", "file": "q.csv"}, 2, base_dir=str(tmp_path))
    assert np.allclose(tr(0.5)[0], [0.25, 0.5], atol=1e-3)
    p2 = tmp_path / "full.csv"
    np.savetxt(p2, np.column_stack([t, q, 2 * t, np.ones_like(t), 2 + 0 * t, 0 * t]),
               delimiter=",")
    tr2 = make_trajectory({"type": "csv", "file": str(p2)}, 2)
    q5, qd5, qdd5 = tr2(0.55)
    assert np.allclose(qd5, [1.1, 1.0]) and np.allclose(qdd5, [2.0, 0.0])
    with pytest.raises(ScenarioError, match="columns"):
        make_trajectory({"type": "csv", "file": str(p1)}, 3, source="s.yaml")


def test_sines_spec_shapes():
    tr = make_trajectory({"amplitudes": [0.2, 0.1], "frequencies": [0.3, 0.7],
                          "offsets": [0.0, 1.0, 2.0]}, 3)
    assert tr.amplitudes.shape == (3, 2) and tr(0.0)[0].tolist() == [0.0, 1.0, 2.0]
    with pytest.raises(ScenarioError):
        make_trajectory({"offsets": [0.0, 1.0]}, 3, source="s.yaml")
