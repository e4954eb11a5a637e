"""URDF input as ROS packages publish it (docs/urdf.md): zero-mass frames, <dynamics>, limits,
chain ends from the command line, locked off-chain joints, near-right angles, xacro.

Expected values are worked out by hand from the corpus files (tests/data/urdf_ros/).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.description import DescriptionError
from derive.arm import LoadOptions, load_description
from derive.arm.model import Model
from reference import spatial as ref

CORPUS = Path(__file__).resolve().parents[1] / "data" / "urdf_ros"
ROOT = Path(__file__).resolve().parents[2]


def test_zero_mass_tip_frame_with_a_stated_com_merges_silently():
    desc = load_description(CORPUS / "2dof_planar.urdf")
    assert [j.name for j in desc.joints] == ["joint-1", "joint__2"]
    # link__2 alone: rod 0.6 kg, COM 0.2 on x, Ic = diag(5e-5, 8.025e-3, 8.025e-3)
    # I_o = Ic + m (|c|^2 1 - c c^T): Iyy = Izz = 8.025e-3 + 0.6 * 0.04
    np.testing.assert_allclose(desc.joints[1].inertial,
                               [0.6, 0.12, 0, 0, 5e-5, 0, 0.032025, 0, 0, 0.032025],
                               rtol=1e-13, atol=1e-16)
    assert desc.tool == sp.Matrix([[1, 0, 0, sp.Float(0.4)], [0, 1, 0, 0], [0, 0, 1, 0],
                                   [0, 0, 0, 1]])


def test_zero_mass_frames_mid_chain_and_on_a_branch():
    desc = load_description(CORPUS / "3dof_finger.urdf")
    assert desc.n == 3 and desc.joints[1].inertial[0] == 0.03  # tactile_sensor adds nothing
    assert desc.joints[0].inertial[0] == 0.05  # proximal_mount adds nothing
    # the flexion joint sits at the mount frame, 0.06 along x of the proximal link
    assert desc.joints[1].pre[0, 3] == sp.Float(0.06)


def test_dynamics_become_viscous_and_coulomb_columns():
    desc = load_description(CORPUS / "2dof_planar.urdf")
    assert desc.joints[0].extras == {"fv": 0.05, "fc": 0.2}
    assert desc.joints[1].extras == {"fv": 0.02}  # only what is written
    assert desc.param_names()[20:] == ["fv_1", "fc_1", "fv_2"]
    off = load_description(CORPUS / "2dof_planar.urdf", LoadOptions(urdf_friction=False))
    assert [j.extras for j in off.joints] == [{}, {}]
    # at rest with unit qd: tau gains fv qd + fc sign(qd) on joint 1
    q, qd, z = np.zeros(2), np.array([1.0, -1.0]), np.zeros(2)
    diff = ref.rnea(desc, q, qd, z) - ref.rnea(off, q, qd, z)
    np.testing.assert_allclose(diff, [0.05 + 0.2, -0.02], atol=1e-15)


def test_wrapper_friction_overrides_dynamics_key_by_key(tmp_path):
    (tmp_path / "p.urdf").write_text((CORPUS / "2dof_planar.urdf").read_text())
    (tmp_path / "p.yaml").write_text("name: pend\nnotes: test\nurdf: p.urdf\n"
                                     "friction:\n  joint-1: {viscous: 1.5, rotor_inertia: 0.1}\n")
    desc = load_description(tmp_path / "p.yaml")
    assert desc.joints[0].extras == {"Ia": 0.1, "fv": 1.5, "fc": 0.2}


def test_limits_are_kept():
    desc = load_description(CORPUS / "2dof_planar.urdf")
    assert [j.limits for j in desc.joints] == [{"velocity": 6.0, "effort": 30.0},
                                               {"velocity": 8.0, "effort": 12.0}]


def test_tip_on_the_command_line_locks_the_fingers_and_says_so():
    with pytest.raises(DescriptionError, match="--tip"):
        load_description(CORPUS / "arm3_gripper.urdf")
    desc = load_description(CORPUS / "arm3_gripper.urdf", LoadOptions(tip="hand_tcp"))
    assert [j.name for j in desc.joints] == ["j1", "j2", "j3"]
    assert [n for n in desc.notices if "locked" in n] == [
        "joints off the chain base_link -> hand_tcp locked at 0 and merged into their bodies: "
        "finger_joint1, finger_joint2"]
    # link3 0.8 + flange 0 + hand 0.7 + two fingers 0.015
    assert desc.joints[2].inertial[0] == pytest.approx(1.53, abs=1e-15)
    # tool: 0.3 to the flange, pitch pi/2 (exact), 0.01 + 0.1034 along the flange's z
    T = np.array(desc.tool, dtype=float)
    np.testing.assert_allclose(T[:3, 3], [0.3 + 0.1134, 0, 0], atol=1e-15)


def test_base_on_the_command_line():
    desc = load_description(CORPUS / "ur5_style.urdf", LoadOptions(base="shoulder_link",
                                                                   tip="tool0"))
    assert [j.name for j in desc.joints][0] == "shoulder_lift_joint" and desc.n == 5
    with pytest.raises(DescriptionError, match="'nowhere' not found"):
        load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="nowhere"))


def test_near_right_angles_are_exact_unless_kept(tmp_path):
    snapped = load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="tool0"))
    kept = load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="tool0",
                                                                   keep_angles=True))
    R = snapped.joints[1].pre[:3, :3]  # rpy = (0, 1.57079632679, 0)
    assert R == sp.Matrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    assert isinstance(kept.joints[1].pre[0, 0], sp.Float)
    assert float(kept.joints[1].pre[0, 0]) == pytest.approx(math.cos(1.57079632679), rel=1e-12)
    assert any("5 angle(s)" in n and "4.9e-12" in n for n in snapped.notices)
    assert any("kept as written" in n for n in kept.notices)
    # 1.5707963 is 2.7e-8 from pi/2: beyond the tolerance, kept
    far = (CORPUS / "2dof_planar.urdf").read_text().replace("1.57079632679", "1.5707963")
    path = tmp_path / "far_angle.urdf"
    path.write_text(far)
    assert not any("angle" in n for n in load_description(path).notices)


def test_snapped_angles_make_leaner_programs():
    lean = Model(load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="tool0")))
    literal = Model(load_description(CORPUS / "ur5_style.urdf", LoadOptions(
        tip="tool0", keep_angles=True)))
    for fn in ("inverse_dynamics", "inertia", "regressor"):
        assert lean.program(fn).op_count() < literal.program(fn).op_count(), fn


def test_xacro_with_find_and_macros():
    desc = load_description(CORPUS / "demo_arm.urdf.xacro",
                            LoadOptions(package_paths=(str(CORPUS / "packages"),)))
    assert desc.name == "demo_arm" and desc.n == 3
    # rod_link: m = 1.2, COM at l1/2 = 0.2, Ixx = m r^2 / 2 = 5.4e-4
    assert desc.joints[0].inertial[:2] == pytest.approx((1.2, 0.24), abs=1e-15)
    assert desc.joints[0].inertial[4] == pytest.approx(1.2 * 0.03 ** 2 / 2, abs=1e-15)
    assert [j.limits["effort"] for j in desc.joints] == [60.0, 50.0, 20.0]
    # also found when the package directory itself is given
    again = load_description(CORPUS / "demo_arm.urdf.xacro", LoadOptions(
        package_paths=(str(CORPUS / "packages" / "demo_description"),)))
    np.testing.assert_array_equal(again.standard_params(), desc.standard_params())


def test_ur5_dh_table_of_the_benchmark_is_the_same_arm():
    urdf = load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="tool0",
                                                                   urdf_friction=False))
    dh = load_description(ROOT / "benchmarks" / "data" / "ur5_dh.yaml")
    rng = np.random.default_rng(3)
    for _ in range(3):
        q, qd, qdd = (rng.uniform(-2, 2, 6) for _ in range(3))
        np.testing.assert_allclose(ref.rnea(dh, q, qd, qdd), ref.rnea(urdf, q, qd, qdd),
                                   atol=1e-12)


def test_xacro_include_by_package_url(tmp_path):
    text = (CORPUS / "demo_arm.urdf.xacro").read_text().replace(
        "$(find demo_description)/urdf/links.xacro", "package://demo_description/urdf/links.xacro")
    path = tmp_path / "by_url.urdf.xacro"
    path.write_text(text)
    desc = load_description(path, LoadOptions(package_paths=(str(tmp_path),
                                                             str(CORPUS / "packages"))))
    ref_desc = load_description(CORPUS / "demo_arm.urdf.xacro",
                                LoadOptions(package_paths=(str(CORPUS / "packages"),)))
    np.testing.assert_array_equal(desc.standard_params(), ref_desc.standard_params())
    with pytest.raises(DescriptionError, match="'demo_description' not found"):
        load_description(path, LoadOptions(package_paths=(str(tmp_path),)))


def test_eleven_digit_right_angles_give_the_program_of_exact_ones(tmp_path):
    exact = tmp_path / "ur5_exact.urdf"
    exact.write_text((CORPUS / "ur5_style.urdf").read_text().replace(
        "1.57079632679", "1.5707963267948966"))
    few = load_description(CORPUS / "ur5_style.urdf", LoadOptions(tip="tool0"))
    full = load_description(exact, LoadOptions(tip="tool0"))
    assert [j.pre for j in few.joints] == [j.pre for j in full.joints]
    assert few.tool == full.tool
    assert not any("angle" in n for n in full.notices)  # nothing changed: nothing to report
    assert Model(few).program("inertia").op_count() == Model(full).program("inertia").op_count()
