"""Metrics on a synthetic run whose figures are computed by hand."""

import json

import numpy as np
import pytest

from simulate.failures import FailureEvent
from simulate.arm.loop import SimResult
from simulate.metrics import compute_metrics, reconvergence_delay, segment_bounds


def synthetic():
    """10 s at 100 Hz, two joints, one failure at 4 s.

    joint 1: 0.5e-3 on [0, 4), 2e-3 on [4, 5.5), 1e-4 after;  joint 2: -1e-4 throughout.
    """
    dt = 0.01
    t = np.arange(1000) * dt
    e = np.zeros((1000, 2))
    e[:, 0] = np.where(t < 4 - 1e-9, 0.5e-3, np.where(t < 5.5 - 1e-9, 2e-3, 1e-4))
    e[:, 1] = -1e-4
    z = np.zeros_like(e)
    u_cmd = np.zeros((1000, 2))
    u_cmd[:, 0] = np.sin(t) * 3.0          # max 3 (at t = pi/2)
    u_cmd[:, 1] = -7.0
    u_act = u_cmd.copy()
    u_act[t >= 4 - 1e-9, 0] = 1.25
    th = np.ones((1000, 2))
    th[500, 1] = 9.0
    return SimResult(t=t, q=z, qd=z, q_ref=z, qd_ref=z, e=e, r=z, u_cmd=u_cmd, u_act=u_act,
                     failed=np.zeros((1000, 2), bool), theta_norm=th,
                     p_hat=np.full((1000, 2), 0.5), V=None,
                     theta_hat_final=np.array([[3.0, 4.0], [0.0, 1.0]]),
                     p_hat_final=np.array([0.5, -2.0]), actuators=(1, 1),
                     events=[FailureEvent(1, 1, 4.0, "stuck", 1.25)], dt=dt, label="syn")


def test_segments_and_reconvergence_by_hand():
    m = compute_metrics(synthetic(), threshold=1e-3, final_window=2.0, target=1e-3)
    json.dumps(m)  # JSON-ready
    before, after = m["segments"]
    assert (before["start"], before["end"]) == (0.0, 4.0)
    assert after["end"] == pytest.approx(10.0)
    assert before["rms"] == pytest.approx([0.5e-3, 1e-4])
    assert before["max"] == pytest.approx([0.5e-3, 1e-4])
    # after: 150 samples at 2e-3 and 450 at 1e-4
    rms = np.sqrt((150 * 4e-6 + 450 * 1e-8) / 600)
    assert after["rms"] == pytest.approx([rms, 1e-4])
    assert after["max"] == pytest.approx([2e-3, 1e-4])
    f = m["failures"][0]
    assert f["reconverge_s"] == pytest.approx(1.5) and f["reconverged"]
    assert f["before"]["max"] == pytest.approx([0.5e-3, 1e-4])
    assert f["applied_torque"] == 1.25
    assert m["initial_convergence_s"] == 0.0
    assert m["final_window"]["max"] == pytest.approx([1e-4, 1e-4])
    assert m["final_window_ok"] is True
    assert m["torque"]["labels"] == ["J1A1", "J2A1"]
    assert m["torque"]["max_abs_cmd"] == pytest.approx([3.0, 7.0], rel=1e-4)
    assert m["torque"]["max_abs_applied"][1] == 7.0
    assert m["estimates"]["theta_norm_max"] == [1.0, 9.0]
    assert m["estimates"]["theta_norm_final"] == pytest.approx([5.0, 1.0])
    assert m["estimates"]["p_hat_final"] == [0.5, -2.0]


def test_not_reconverged_when_still_above_at_the_end():
    t = np.arange(10) * 0.1
    err = np.array([0, 0, 2, 2, 0, 0, 0, 0, 0, 3.0])
    assert reconvergence_delay(t, err, 0.0, 1.0, 1.0) is None
    assert reconvergence_delay(t, err, 0.0, 0.85, 1.0) == pytest.approx(0.4)
    assert reconvergence_delay(t, np.zeros(10), 0.0, 1.0, 1.0) == 0.0


def test_segment_bounds_merge_simultaneous_failures():
    t = np.arange(100) * 0.1
    assert segment_bounds(t, 0.1, [2.0, 2.0, 5.0, 20.0]) == [(0.0, 2.0), (2.0, 5.0),
                                                                (5.0, pytest.approx(10.0))]
