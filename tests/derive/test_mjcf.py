"""MJCF descriptions (docs/mjcf.md): generated packages against MuJoCo itself, the URDF twin,
the mapping of joint properties and limits, and the refusals.

The packages come from the session fixture ``generated_package``; MuJoCo's terms from
tests/mjcf_oracle.py. Files: robots/mjarm.xml (shipped) and tests/data/mjcf/.
"""

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("mujoco")

from codegen import load  # noqa: E402
from derive.arm.description import load_description  # noqa: E402
from derive.sources import LoadOptions  # noqa: E402
from tests.mjcf_oracle import MujocoOracle  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "mjcf"
MJARM = ROOT / "robots" / "mjarm.xml"
TOL = 1e-10

#: (description given to the loader, MJCF file MuJoCo reads, (kind, name) of the tip)
CASES = {"mjarm": ("mjarm", MJARM, ("site", "tcp")),
         "forms": (str(DATA / "forms_tip.yaml"), DATA / "forms.xml", ("site", "tip")),
         "twin2": (str(DATA / "twin2.xml"), DATA / "twin2.xml", ("body", "tool"))}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, generated_package):
    desc, xml, site = CASES[request.param]
    pkg = load(generated_package(desc))
    return pkg, MujocoOracle(xml, pkg.JOINT_NAMES), site


def _states(n: int, count: int = 8, seed: int = 0):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield rng.uniform(-1.2, 1.2, (3, n))


def _fc(pkg) -> np.ndarray:
    """Coulomb parameters per joint (0 where the model has none)."""
    names = list(pkg.PARAM_NAMES)
    return np.array([pkg.THETA[names.index(f"fc_{i + 1}")] if f"fc_{i + 1}" in names else 0.0
                     for i in range(pkg.N_JOINTS)])


def _fv(pkg) -> np.ndarray:
    names = list(pkg.PARAM_NAMES)
    return np.array([pkg.THETA[names.index(f"fv_{i + 1}")] if f"fv_{i + 1}" in names else 0.0
                     for i in range(pkg.N_JOINTS)])


def test_mass_matrix_is_mujocos_with_armature(case):
    pkg, oracle, _ = case
    for q, qd, qdd in _states(pkg.N_JOINTS):
        np.testing.assert_allclose(pkg.inertia(q), oracle.at(q, qd, qdd)["M"], rtol=0,
                                   atol=TOL)


def test_bias_forces_are_mujocos(case):
    pkg, oracle, _ = case
    for q, qd, qdd in _states(pkg.N_JOINTS, seed=1):
        ours = pkg.coriolis(q, qd) @ qd + pkg.gravity(q)
        np.testing.assert_allclose(ours, oracle.at(q, qd, qdd)["bias"], rtol=0, atol=TOL)


def test_damping_is_the_viscous_column(case):
    pkg, oracle, _ = case
    for q, qd, qdd in _states(pkg.N_JOINTS, seed=2):
        np.testing.assert_allclose(-_fv(pkg) * qd, oracle.at(q, qd, qdd)["passive"], rtol=0,
                                   atol=TOL)


def test_inverse_dynamics_is_mj_inverse_plus_coulomb(case):
    pkg, oracle, _ = case
    for q, qd, qdd in _states(pkg.N_JOINTS, seed=3):
        tau = pkg.inverse_dynamics(q, qd, qdd)
        np.testing.assert_allclose(tau - _fc(pkg) * np.sign(qd), oracle.at(q, qd, qdd)["inverse"],
                                   rtol=0, atol=TOL)


def test_tool_pose_is_the_tip_site_or_body(case):
    pkg, oracle, tip = case
    for q, qd, qdd in _states(pkg.N_JOINTS, count=4, seed=4):
        oracle.at(q, qd, qdd)
        np.testing.assert_allclose(pkg.fk(q), oracle.pose(*tip), rtol=0, atol=TOL)


# --- the mapping ----------------------------------------------------------------------------

def test_mjarm_joint_properties_limits_and_actuators():
    desc = load_description("mjarm")
    assert [j.name for j in desc.joints] == ["shoulder_yaw", "shoulder_pitch", "elbow",
                                             "wrist_slide"]
    assert [j.type for j in desc.joints] == ["revolute"] * 3 + ["prismatic"]
    assert desc.actuators == (2, 2, 1, 1)
    shoulder, _, elbow, wrist = desc.joints
    assert shoulder.extras == {"Ia": 0.02, "fv": 0.5, "fc": 0.1}
    assert elbow.extras["fv"] == 0.3 and wrist.extras == {"Ia": 0.005, "fv": 0.2, "fc": 0.1}
    assert shoulder.limits == pytest.approx({"lower": -np.radians(170),
                                             "upper": np.radians(170), "effort": 40.0})
    assert shoulder.actuator_effort == (20.0, 20.0)  # gear 20 x forcerange 1, each motor
    assert elbow.actuator_effort == (30.0,) and wrist.actuator_effort == (60.0,)
    assert wrist.limits == {"lower": -0.05, "upper": 0.05, "effort": 60.0}
    assert any("finger_left_joint, finger_right_joint" in n for n in desc.notices)


def test_mjcf_and_urdf_twins_give_the_same_package(generated_package):
    from_mjcf = Path(generated_package(str(DATA / "twin2.xml")))
    urdf = load_description(DATA / "twin2.urdf")
    mjcf = load_description(DATA / "twin2.xml")
    assert [(j.pre, j.axis, j.inertial, j.extras, j.limits) for j in mjcf.joints] == \
        [(j.pre, j.axis, j.inertial, j.extras, j.limits) for j in urdf.joints]
    assert (mjcf.tool, mjcf.base, mjcf.gravity) == (urdf.tool, urdf.base, urdf.gravity)
    from codegen.pipeline import generate
    import derive
    out = from_mjcf.parent.parent / "urdf_twin" / "twin2"
    if not out.exists():
        generate(derive.load(DATA / "twin2.urdf"), out, compile_check=False)
    for name in ("twin2.c", "twin2.h", "twin2_concurrent.c", "twin2_api.c", "params.json",
                 "__init__.py"):  # the same but for the file they name as their source
        urdf_text = (out / name).read_text().replace("twin2.urdf", "SOURCE")
        assert urdf_text == (from_mjcf / name).read_text().replace("twin2.xml", "SOURCE"), name


def test_keep_angles_keeps_mujocos_rotations():
    kept = load_description(DATA / "twin2.xml", LoadOptions(keep_angles=True))
    assert kept.joints[0].pre[0, 0] != 0 and abs(float(kept.joints[0].pre[0, 0])) < 1e-15
    assert any("kept as written" in n for n in kept.notices)


def test_no_friction_option_leaves_damping_and_frictionloss_out():
    desc = load_description("mjarm", LoadOptions(urdf_friction=False))
    assert all(set(j.extras) == {"Ia"} for j in desc.joints)


def test_the_mjcf_wrapper_schema_is_valid_draft_2020_12():
    from jsonschema import Draft202012Validator

    from derive.schema import MJCF_WRAPPER_SCHEMA
    Draft202012Validator.check_schema(MJCF_WRAPPER_SCHEMA)
    assert "mjcf" in MJCF_WRAPPER_SCHEMA["required"] and "urdf" not in \
        MJCF_WRAPPER_SCHEMA["properties"]
