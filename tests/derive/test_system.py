"""Cooperating-system files: the shipped systems load, bad files name file, field and line."""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np
import pytest
from jsonschema import Draft202012Validator

import derive
from derive.description import DescriptionError, InputError, rpy_matrix
from derive.arm import load_description
from derive.schema import SYSTEM_SCHEMA
from derive.system import is_system_file, load_system
from tests.shipped import ROBOTS_DIR, SHIPPED_SYSTEMS

BAD = Path(__file__).resolve().parents[1] / "data" / "bad" / "system"

#: file, field of the error, a fragment of its message
BAD_CASES = [
    ("joint_count.yaml", "arms[0].robot", "has 6"),
    ("leaves_plane.yaml", "arms[1].robot", "leaves the plane"),
    ("unreachable.yaml", "arms[0].grasp", "cannot reach"),
    ("unknown_task.yaml", "task", "'circular'"),
    ("duplicate_base.yaml", "arms[1].base", "same base pose as arms[0]"),
    ("duplicate_grasp.yaml", "arms[1].grasp", "same grasp pose as arms[0]"),
    ("unknown_field.yaml", "arms[0].grip", "unknown field 'grip'"),
    ("arm_is_system.yaml", "arms[1].robot", "is a cooperating system"),
    ("q0_length.yaml", "arms[0].q0", "needs 3 entries"),
    ("object_both_forms.yaml", "object", "got both"),
    ("object_negative_mass.yaml", "object.inertial.mass", "-2.0"),
    ("pose_length.yaml", "object.pose", "at least 3"),
    ("max_failures.yaml", "max_failures", "at most 3 of the 6"),
    ("one_arm.yaml", "arms", "at least 2"),
    ("pitch_singular.yaml", "object.pose[4]", "singularity"),
    ("friction_arm.yaml", "arms[0].robot", "friction"),
    ("bad_arm_file.yaml", "joints[2].inertial.mass", "mass must be >= 0"),
]
#: lines (1-based) the errors must name
LINES = {"joint_count.yaml": 9, "leaves_plane.yaml": 12, "unknown_task.yaml": 3,
         "duplicate_base.yaml": 13, "unknown_field.yaml": 11, "max_failures.yaml": 15}


def test_bad_system_corpus_is_fully_covered():
    assert sorted(p.name for p in BAD.iterdir()) == sorted(c[0] for c in BAD_CASES)


@pytest.mark.parametrize("name, field, fragment", BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_malformed_system_names_file_field_and_problem(name, field, fragment):
    with pytest.raises(InputError) as info:
        load_system(BAD / name)
    err = info.value
    file = "bad/negative_mass.yaml" if name == "bad_arm_file.yaml" else f"bad/system/{name}"
    assert err.source.endswith(file) and err.field == field, str(err)
    assert fragment in err.message, err.message
    if name in LINES:
        assert err.message.endswith(f"(line {LINES[name]})"), err.message


def test_command_line_exits_2_without_traceback(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "pkg"
    out.mkdir()
    (out / "keep.txt").write_text("previous output")
    r = subprocess.run([sys.executable, "-m", "codegen", "gen", str(BAD / "unreachable.yaml"),
                        "--out", str(out)], capture_output=True, text=True, timeout=120,
                       env={**__import__("os").environ,
                            "PYTHONPATH": str(Path(__file__).resolve().parents[2])})
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and "arms[0].grasp" in r.stderr
    assert (out / "keep.txt").read_text() == "previous output"


def test_schema_is_valid_draft_2020_12():
    Draft202012Validator.check_schema(SYSTEM_SCHEMA)


def test_system_files_are_told_apart_from_robots():
    assert SHIPPED_SYSTEMS and {"dual_planar3"} <= set(SHIPPED_SYSTEMS)
    for name in SHIPPED_SYSTEMS:
        assert is_system_file(ROBOTS_DIR / f"{name}.yaml")
        with pytest.raises(DescriptionError, match="cooperating system"):
            load_description(name)
    assert not is_system_file(ROBOTS_DIR / "planar3.yaml")
    assert not is_system_file(ROBOTS_DIR / "arm6.urdf")
    with pytest.raises(InputError, match="arms"):
        load_system("planar3")


def test_readme_documents_every_shipped_system():
    readme = (ROBOTS_DIR / "README.md").read_text()
    assert all(f"| `{name}` |" in readme for name in SHIPPED_SYSTEMS)


def _tool_world(mount, q):
    """World tool pose of a mounted arm by plain products of the joint transforms."""
    T = mount.base @ np.array(mount.description.numeric().base, dtype=float)
    for (pre, axis, post), qi in zip(mount.description.transforms_numeric(), q):
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        M = np.eye(4)
        M[:3, :3] = np.eye(3) + math.sin(qi) * K + (1 - math.cos(qi)) * K @ K
        T = T @ pre @ M @ post
    return T @ np.array(mount.description.numeric().tool, dtype=float)


def test_dual_planar3_by_hand(caplog, monkeypatch):
    import derive.system.description
    monkeypatch.setattr(derive.system.description, "_WARNED", set())    # as in a fresh process
    with caplog.at_level(logging.WARNING, logger="derive.system"):
        s = load_system("dual_planar3")
        again = load_system("dual_planar3")
    assert s.task == "planar" and s.n_c == 3 and s.n_arms == 2 and s.n_joints == 6
    assert s.max_failures == 3 and s.arm_joints == (3, 3)
    np.testing.assert_array_equal(s.gravity, [0, -9.81, 0])
    np.testing.assert_allclose(s.object_params, [2, 0, 0, 0, 1e-4, 0, 0.06, 0, 0, 0.06])
    planar3 = load_description("planar3").standard_params()
    np.testing.assert_allclose(s.theta, np.concatenate([planar3, planar3, s.object_params]))
    assert len(s.param_names) == s.n_params == 70
    assert s.param_names[0] == "arm1_m_1" and s.param_names[-1] == "obj_Izz"
    parts = s.split_theta(np.arange(70.0))
    assert [len(p) for p in parts] == [30, 30, 10] and parts[2][0] == 60
    np.testing.assert_allclose(s.arms[1].base[:3, 3], [1.8, 0, 0])
    np.testing.assert_allclose(s.arms[1].grasp[:3, :3], rpy_matrix([0, 0, math.pi + 0.5]))
    # one notice per arm: planar3 has two actuators per joint
    notices = [r.getMessage() for r in caplog.records]
    assert len(notices) == 2 and all("not used" in m and "\n" not in m for m in notices)
    assert s.notices == tuple(notices) == again.notices    # logged once, kept on every load


def test_arm_gravity_is_the_system_gravity_in_the_arm_frame(tmp_path):
    text = (ROBOTS_DIR / "dual_planar3.yaml").read_text()
    text = text.replace("base: {xyz: [1.8, 0, 0], rpy: [0, 0, 0]}",
                        "base: {xyz: [1.8, 0, 0], rpy: [0, 0, 0.25]}")
    text = text.replace("q0: [1.02, 1.39, 1.23]", "q0: [0.77, 1.39, 1.23]")
    (tmp_path / "sys.yaml").write_text(text)
    s = load_system(tmp_path / "sys.yaml")
    c, sn = math.cos(0.25), math.sin(0.25)
    np.testing.assert_allclose(s.arms[1].description.gravity, [-9.81 * sn, -9.81 * c, 0],
                               atol=1e-15)


def test_derive_load_dispatches_on_system_files():
    model = derive.load("dual_planar3")
    assert model.name == "dual_planar3" and model.n_c == 3
    assert type(derive.load("planar3")).__name__ == "Model"
@pytest.mark.parametrize("name", SHIPPED_SYSTEMS)
def test_shipped_grasps_are_reached_from_the_seeds(name):
    """The loader's reachability check is real: a seed-started solve closes every grasp."""
    from reference.cooperative import grasp_poses, ik

    s = load_system(name)
    q = ik(s, s.object_pose)
    targets = grasp_poses(s, s.object_pose)
    k = 0
    for mount, target in zip(s.arms, targets):
        np.testing.assert_allclose(_tool_world(mount, q[k:k + mount.n]), target, atol=1e-10)
        k += mount.n


def test_urdf_arms_and_arm_paths_relative_to_the_file(tmp_path):
    """Bare URDF arms (arm6.urdf, no friction) given by a path relative to the system file."""
    import shutil

    shutil.copy(ROBOTS_DIR / "arm6.urdf", tmp_path / "arm6.urdf")
    (tmp_path / "sys.yaml").write_text(
        "name: urdf_pair\nnotes: test\ntask: spatial\n"
        "object:\n  params: [1.0, 0, 0, 0, 0.01, 0, 0.01, 0, 0, 0.01]\n"
        "  pose: [0.5, 0.0, 0.6, 0, 0, 0]\n"
        "arms:\n"
        "  - {robot: arm6.urdf, grasp: {xyz: [-0.1, 0, 0], rpy: [0, 1.2, 0]}}\n"
        "  - {robot: arm6.urdf, base: {xyz: [1.0, 0, 0], rpy: [0, 0, pi]},\n"
        "     grasp: {xyz: [0.1, 0, 0], rpy: [0, -1.2, 0]}}\n")
    s = load_system(tmp_path / "sys.yaml")
    assert s.task == "spatial" and s.n_joints == 12 and s.max_failures == 6
    assert [a.description.convention for a in s.arms] == ["urdf", "urdf"]
    assert s.notices == ()  # bare URDF: one actuator per joint
    np.testing.assert_allclose(s.object_params, [1.0, 0, 0, 0, 0.01, 0, 0.01, 0, 0, 0.01])
