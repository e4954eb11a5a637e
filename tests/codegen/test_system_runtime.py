"""The packaged inverse kinematics of a system, on the model's own tool programs."""

from __future__ import annotations

import logging

import numpy as np
import pytest

import derive
import reference.cooperative as rc
from runtime.kinematics import rotation_vector, solve_ik
from reference.kinematics import tool_pose

logging.getLogger("derive.system").setLevel(logging.ERROR)


@pytest.fixture(scope="module")
def planar():
    model = derive.load("dual_planar3")
    f = {k: model.program(k).lambdify() for k in ("tool_frames", "tool_jacobians", "grasp_frames")}
    return model, f


def _seeds(model):
    s = model.desc
    first = np.concatenate([a.q0 for a in s.arms])
    rng = np.random.default_rng(0)
    return [first] + [rng.uniform(-np.pi, np.pi, s.n_joints) for _ in range(10)]


def test_ik_closes_every_grasp(planar):
    model, f = planar
    s = model.desc
    d = rc._data(s)
    for dx in ([0, 0, 0], [0.05, -0.03, 0.1], [-0.08, 0.05, -0.15]):
        xc = s.object_pose + np.array(dx)
        targets = [np.asarray(T) for T in f["grasp_frames"](xc)]
        q = solve_ik(targets, f["tool_frames"], f["tool_jacobians"], s.arm_joints, [0, 1, 5],
                     _seeds(model))
        for ch, sl, T in zip(d.chains, d.q_slices, rc.grasp_poses(s, xc)):
            np.testing.assert_allclose(tool_pose(ch, q[sl]), T, atol=1e-10)
        # the file's seed picks the same branch as the reference
        np.testing.assert_allclose(q, rc.ik(s, xc), atol=1e-8)


def test_ik_out_of_reach_names_the_arm(planar):
    model, f = planar
    s = model.desc
    xc = s.object_pose + np.array([3.0, 0, 0])
    targets = [np.asarray(T) for T in f["grasp_frames"](xc)]
    with pytest.raises(ValueError, match="arm 1 cannot reach"):
        solve_ik(targets, f["tool_frames"], f["tool_jacobians"], s.arm_joints, [0, 1, 5],
                 _seeds(model)[:3])


@pytest.mark.parametrize("angle", [0.0, 1e-12, 0.3, np.pi - 1e-10, np.pi])
def test_rotation_vector_inverts_rodrigues(angle):
    axis = np.array([0.2, -0.5, 0.7])
    axis /= np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
    w = rotation_vector(R)
    assert abs(np.linalg.norm(w) - angle) < 1e-9
    if angle > 1e-6:
        assert abs(abs(w @ axis) - angle) < 1e-9
