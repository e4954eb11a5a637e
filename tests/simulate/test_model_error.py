"""Structural model error (simulate/model_error.py): a payload, per-link factors and a changed
object, checked against the independent numpy dynamics (reference/) and hand computations."""

import subprocess
import sys

import numpy as np
import pytest
import yaml

from derive.arm import load_description
from reference import spatial
from simulate.errors import ScenarioError
from simulate.model_error import add_payload, payload_params, scale_link, shift_object
from simulate.arm.scenario import default_scenario_path, scenario_from_dict
from simulate.scenario_fields import resolve_parameters

from .test_cli import ROOT, write

G = 9.81
L = (1.0, 0.8, 0.6)   # planar3 link lengths (robots/planar3.yaml)


@pytest.fixture(scope="module")
def planar3():
    desc = load_description("planar3")
    return desc, desc.standard_params(), desc.param_names()


def _frames(q):
    """Origins of the planar3 DH frames 0..3 in the plane and frame 3's angle (by hand)."""
    pts, ang, p = [np.zeros(2)], 0.0, np.zeros(2)
    for qi, li in zip(q, L):
        ang += qi
        p = p + li * np.array([np.cos(ang), np.sin(ang)])
        pts.append(p)
    return pts, ang


def test_payload_gravity_is_its_weight_times_the_lever(planar3):
    """g(q) with the payload minus g(q) without: m g (x_payload - x_joint) for each joint, the
    lever worked out by hand from the DH geometry (gravity -y, joints about z)."""
    desc, theta, names = planar3
    mass, com = 1.5, np.array([0.12, -0.07, 0.03])
    with_payload = add_payload(theta, names, {"mass": mass, "com": com.tolist()}, 3)
    q = np.array([0.4, -0.9, 1.3])
    dg = spatial.gravity_torque(desc, q, with_payload) - spatial.gravity_torque(desc, q, theta)
    pts, ang = _frames(q)
    R = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    r = pts[3] + R @ com[:2]
    expected = [mass * G * (r[0] - pts[i][0]) for i in range(3)]
    assert np.allclose(dg, expected, rtol=1e-12, atol=1e-12)


def test_payload_inertia_about_the_last_axis_by_parallel_axes(planar3):
    """D_33 grows by the payload's Izz about its COM plus m times its squared distance from
    joint 3's axis (frame 2's origin, at -l3 on frame 3's x axis)."""
    desc, theta, names = planar3
    mass, com, Ic = 0.8, np.array([0.1, 0.05, 0.0]), [0.002, 0.003, 0.004]
    th = add_payload(theta, names, {"mass": mass, "com": com.tolist(), "inertia": Ic}, 3)
    q = np.array([0.3, 0.2, -0.5])
    dD = spatial.crba(desc, q, th) - spatial.crba(desc, q, theta)
    assert dD[2, 2] == pytest.approx(Ic[2] + mass * ((com[0] + L[2]) ** 2 + com[1] ** 2),
                                     rel=1e-12)
    # and only link 3's block changed, in the names' order
    changed = [names[k] for k in np.flatnonzero(th != theta)]
    assert set(changed) <= {f"{p}_3" for p in ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy",
                                                "Ixz", "Iyz", "Izz")}
    assert th[names.index("mx_3")] - theta[names.index("mx_3")] == pytest.approx(mass * com[0])


def test_point_and_full_inertia_forms():
    a = payload_params(2.0, [0.0, 0.0, 0.5])
    assert a.tolist() == [2.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0]
    assert np.allclose(payload_params(1.0, [0, 0, 0], [1, 2, 3]),
                       payload_params(1.0, [0, 0, 0], np.diag([1.0, 2.0, 3.0])))


def test_link_factor_scales_the_link_with_its_com_and_inertia(planar3):
    desc, theta, names = planar3
    th = scale_link(theta, names, 2, 1.12)
    blk = slice(names.index("m_2"), names.index("m_2") + 10)
    assert np.allclose(th[blk], 1.12 * theta[blk]) and np.array_equal(th[:10], theta[:10])
    # gravity: only link 2's contribution grows, by 12 %
    only2 = np.zeros_like(theta)
    only2[blk] = theta[blk]
    q = np.array([0.4, 0.6, -0.4])
    dg = spatial.gravity_torque(desc, q, th) - spatial.gravity_torque(desc, q, theta)
    assert np.allclose(dg, 0.12 * spatial.gravity_torque(desc, q, only2), atol=1e-12)


def test_object_heavier_with_its_com_off_the_frame():
    names = [f"obj_{p}" for p in ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz",
                                  "Izz")]
    bar = np.array([2.0, 0, 0, 0, 1e-4, 0, 0.06, 0, 0, 0.06])   # dual_planar3's bar
    th = shift_object(np.r_[7.0, bar], ["x"] + names,
                      {"mass_factor": 1.3, "com_offset": [0.05, 0.02, 0.0]})
    m, cx, cy = 2.6, 0.05, 0.02
    assert th[0] == 7.0
    assert np.allclose(th[1:5], [m, m * cx, m * cy, 0.0])
    assert th[1 + 9] == pytest.approx(1.3 * 0.06 + m * (cx ** 2 + cy ** 2))   # Izz at origin
    assert th[1 + 5] == pytest.approx(-m * cx * cy)                            # Ixy


def _planar3_doc(**tp):
    doc = yaml.safe_load(open(default_scenario_path("planar3")))
    doc["true_parameters"] = tp
    doc["initial_estimate"] = {"scale": 1.0}
    return doc


def test_initial_estimate_is_the_description_not_the_plant(planar3):
    desc, theta, names = planar3
    sc = scenario_from_dict(_planar3_doc(payload={"mass": 0.5, "com": [0.05, 0.03, 0]},
                                         links={2: {"mass": 1.1}}))
    true, theta0 = resolve_parameters(sc, theta, names, "arm", 3)
    assert np.array_equal(theta0, theta) and not np.allclose(true, theta)
    assert true[names.index("m_3")] == pytest.approx(1.5)
    assert true[names.index("m_2")] == pytest.approx(2.2)


@pytest.mark.parametrize("tp, field", [
    ({"payload": {"mass": -1, "com": [0, 0, 0]}}, "true_parameters.payload.mass"),
    ({"payload": {"mass": 1, "com": [0, 0]}}, "true_parameters.payload.com"),
    ({"payload": {"mass": 1}}, "true_parameters.payload.com"),
    ({"payload": {"mass": 1, "com": [0, 0, 0], "colour": 1}}, "true_parameters.payload.colour"),
    ({"payload": {"mass": 1, "com": [0, 0, 0], "link": 4}}, "true_parameters.payload.link"),
    ({"links": {5: {"mass": 1.1}}}, "true_parameters.links.5"),
    ({"links": {2: {"mass": 0}}}, "true_parameters.links.2.mass"),
    ({"links": {2: {"length": 1}}}, "true_parameters.links.2"),
    ({"object": {"mass_factor": 2}}, "true_parameters.object"),
    ({"wobble": 1}, "true_parameters.wobble"),
])
def test_bad_model_error_fields_name_the_field(planar3, tp, field):
    desc, theta, names = planar3
    sc = scenario_from_dict(_planar3_doc(**tp), source="err.yaml")
    with pytest.raises(ScenarioError) as err:
        resolve_parameters(sc, theta, names, "arm", 3)
    assert err.value.field == field and err.value.source == "err.yaml"


def test_bad_payload_exits_2_naming_file_and_field(tmp_path):
    path = write(tmp_path, _planar3_doc(payload={"mass": "heavy", "com": [0, 0, 0]}),
                 "bad_payload.yaml")
    proc = subprocess.run([sys.executable, "-m", "simulate", "run", "planar3", "--scenario",
                           path, "--no-progress", "--no-plots", "--out", str(tmp_path / "o")],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "bad_payload.yaml" in proc.stderr and "true_parameters.payload.mass" in proc.stderr


def test_shipped_system_scenario_changes_only_the_object():
    """dual_planar3_default: the bar 1.3 times heavier with its COM at (0.05, 0.02) m in the
    bar's frame, in the system's THETA order (obj_* names); the arms as described; theta0 the
    description's values."""
    from derive.system import load_system
    from simulate.system.scenario import default_coop_scenario_path, load_coop_scenario
    system = load_system("dual_planar3")
    sc = load_coop_scenario(default_coop_scenario_path("dual_planar3"))
    true, theta0 = resolve_parameters(sc, system.theta, system.param_names, "system")
    names = list(system.param_names)
    assert np.array_equal(theta0, system.theta)
    k = names.index("obj_m")
    assert np.array_equal(true[:k], system.theta[:k])
    m = 1.3 * 2.0
    assert true[k:k + 4] == pytest.approx([m, m * 0.05, m * 0.02, 0.0])
    # Izz about the frame origin: 1.3 * 0.06 about the COM plus m (cx^2 + cy^2)
    assert true[names.index("obj_Izz")] == pytest.approx(1.3 * 0.06 + m * (0.05 ** 2 + 0.02 ** 2))
    with pytest.raises(ScenarioError) as err:
        resolve_parameters(replace_tp(sc, {"payload": {"mass": 1, "com": [0, 0, 0]}}),
                           system.theta, system.param_names, "system")
    assert err.value.field == "true_parameters.payload"


def replace_tp(sc, tp):
    from dataclasses import replace
    return replace(sc, true_parameters=tp)
