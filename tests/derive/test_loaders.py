"""Robot-description loaders: shipped robots, hand-worked values, malformed inputs.

Expected numbers are worked out by hand or rebuilt independently with numpy (DH products,
Rodrigues' formula), never copied from a run of the loaders.
"""

import logging
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from jsonschema import Draft202012Validator

from derive.checks import parse_expression
from derive.description import DescriptionError, rpy_matrix, standard_params_from_com
from derive.arm.description import description_from_dict, load_description
from derive.sources import ROBOTS_DIR, LoadOptions, available_robots
from derive.schema import DH_SCHEMA, URDF_WRAPPER_SCHEMA
from tests.shipped import SHIPPED_ROBOTS

DATA = Path(__file__).resolve().parents[1] / "data"
URDF = DATA / "urdf"
BAD = DATA / "bad"


# --- independent numpy transforms ------------------------------------------------------------

def np_rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def np_rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def np_t(x=0.0, y=0.0, z=0.0):
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def rodrigues(k, q):
    k = np.asarray(k, dtype=float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return math.cos(q) * np.eye(3) + math.sin(q) * K + (1 - math.cos(q)) * np.outer(k, k)


def joint_transform(desc, i, q):
    """``pre @ M(axis, q) @ post`` of joint ``i`` in numpy, from the description's data."""
    pre, axis, post = desc.transforms_numeric()[i]
    M = np.eye(4)
    if desc.joints[i].is_revolute:
        M[:3, :3] = rodrigues(axis, q)
    else:
        M[:3, 3] = q * axis
    return pre @ M @ post


# --- shipped robots --------------------------------------------------------------------------

def test_every_shipped_robot_is_listed_and_loads():
    assert {"planar3", "puma560", "scara_mdh", "arm6", "panda"} <= set(SHIPPED_ROBOTS)
    assert available_robots() == SHIPPED_ROBOTS
    for name in SHIPPED_ROBOTS:
        desc = load_description(name)
        assert desc.n >= 3 and desc.notes, name
        assert desc.source.startswith("robots/"), desc.source
        theta = desc.standard_params()
        assert theta.shape == (len(desc.param_names()),) and np.all(np.isfinite(theta))
        for j in desc.joints:
            assert j.pre.shape == (4, 4) and j.post.shape == (4, 4)
            assert math.isclose(np.linalg.norm(np.array(j.axis, dtype=float)), 1.0)
            assert not (desc.numeric().joints[0].pre.free_symbols
                        | desc.numeric().tool.free_symbols)


def test_readme_lists_every_shipped_robot():
    readme = (ROBOTS_DIR / "README.md").read_text()
    assert all(f"| `{name}` |" in readme for name in SHIPPED_ROBOTS)


def test_schemas_are_valid_draft_2020_12():
    Draft202012Validator.check_schema(DH_SCHEMA)
    Draft202012Validator.check_schema(URDF_WRAPPER_SCHEMA)


def test_planar3_parameters_by_hand():
    desc = load_description("planar3")
    assert desc.gravity == (0.0, -9.81, 0.0) and desc.actuators == (2, 2, 2)
    # uniform rods: m, m*(-a/2), I about the origin = I_c + m (a/2)^2 on y and z = m a^2 / 3
    expected = []
    for m, a, ixx in ((3.0, 1.0, 6e-4), (2.0, 0.8, 4e-4), (1.0, 0.6, 2e-4)):
        expected += [m, -m * a / 2, 0, 0, ixx, 0, m * a * a / 3, 0, 0, m * a * a / 3]
    np.testing.assert_allclose(desc.standard_params(), expected, rtol=1e-12, atol=1e-15)
    assert [str(s) for s, _ in desc.kinematic_symbols] == ["l1", "l2", "l3"]


def test_puma560_link2_parameters_by_hand_and_symbols():
    desc = load_description("puma560")
    m, (cx, cy, cz) = 17.4, (-0.3638, 0.006, 0.2275)
    expected = [m, m * cx, m * cy, m * cz,
                0.13 + m * (cy**2 + cz**2), -m * cx * cy, 0.524 + m * (cx**2 + cz**2),
                -m * cx * cz, -m * cy * cz, 0.539 + m * (cx**2 + cy**2)]
    np.testing.assert_allclose(desc.joints[1].inertial, expected, rtol=1e-12)
    assert desc.joints[0].inertial[0] == 0.0 and desc.joints[0].inertial[6] == 0.35
    a2, d3, a3, d4 = (sp.Symbol(n, real=True) for n in ("a2", "d3", "a3", "d4"))
    assert [s for s, _ in desc.kinematic_symbols] == [a2, d3, a3, d4]
    assert desc.joints[1].post[0, 3] == a2 and desc.joints[2].post[2, 3] == d3
    num = desc.numeric()
    assert num.kinematic_symbols == () and num.joints[1].post[0, 3] == sp.Float(0.4318)
    # numeric transforms agree with an independent standard-DH product
    alphas, ds, As = (math.pi / 2, 0, -math.pi / 2, math.pi / 2, -math.pi / 2, 0), \
        (0, 0, 0.15005, 0.4318, 0, 0), (0, 0.4318, 0.0203, 0, 0, 0)
    for i, q in enumerate((0.3, -0.7, 1.1, 0.2, -1.3, 2.0)):
        ref = np_rz(q) @ np_t(z=ds[i]) @ np_t(x=As[i]) @ np_rx(alphas[i])
        np.testing.assert_allclose(joint_transform(desc, i, q), ref, atol=1e-15)


def test_pi_over_two_snaps_to_exact_zeros():
    post = load_description("puma560").joints[0].post  # alpha = pi/2
    assert post[1, 1] is sp.S.Zero and post[2, 2] is sp.S.Zero and post[2, 1] is sp.S.One
    doc = _dh_doc(alpha=1.5707963267948966, theta=-3.141592653589793)
    post = description_from_dict(doc).joints[0].post
    assert all(isinstance(v, sp.Integer) for v in post), post
    near = description_from_dict(_dh_doc(alpha=1.5707963)).joints[0].post
    assert near[1, 1] != 0 and isinstance(near[1, 1], sp.Float)


def test_dh_angles_with_few_digits_snap_with_a_notice_unless_kept():
    doc = _dh_doc(alpha=1.57079632679, theta=-3.14159265359)
    desc = description_from_dict(doc)
    assert all(isinstance(v, sp.Integer) for v in desc.joints[0].post), desc.joints[0].post
    assert desc.notices == ("2 angle(s) within 1e-09 rad of a multiple of pi/2 taken as exact "
                            "(largest difference 4.9e-12 rad); --keep-angles keeps them as "
                            "written",)
    kept = description_from_dict(doc, options=LoadOptions(keep_angles=True))
    assert isinstance(kept.joints[0].post[1, 1], sp.Float)
    assert abs(float(kept.joints[0].post[1, 1])) == pytest.approx(math.cos(1.57079632679),
                                                                 rel=1e-9)
    assert description_from_dict(_dh_doc(alpha="pi/2")).notices == ()  # exact: nothing to say


def test_modified_dh_pre_matches_numpy():
    desc = load_description("scara_mdh")
    assert desc.convention == "modified"
    table = [(0, 0, 0, 0.40), (0, 0.35, 0, 0), (math.pi, 0.30, 0, 0), (0, 0, 0, 0)]
    for i, (alpha, a, theta, d) in enumerate(table):
        pre, axis, post = desc.transforms_numeric()[i]
        np.testing.assert_allclose(pre, np_rx(alpha) @ np_t(x=a) @ np_rz(theta) @ np_t(z=d),
                                   atol=1e-15)
        np.testing.assert_array_equal(post, np.eye(4))
        assert tuple(axis) == (0, 0, 1)
    q3 = 0.12  # prismatic: the joint variable adds to d
    np.testing.assert_allclose(joint_transform(desc, 2, q3),
                               np_rx(math.pi) @ np_t(x=0.30) @ np_t(z=q3), atol=1e-15)
    assert desc.joints[2].pre[1, 1] == -1 and desc.joints[2].pre[1, 2] is sp.S.Zero
    assert desc.joints[0].extras == {"Ia": 0.048, "fv": 0.9, "fc": 1.5}
    assert list(desc.joints[2].extras) == ["fv", "fc", "off"]
    assert desc.param_names()[40:43] == ["Ia_1", "fv_1", "fc_1"]


def test_panda_is_a_seven_joint_modified_dh_robot():
    desc = load_description("panda")
    assert desc.n == 7 and desc.convention == "modified"
    assert desc.joints[3].limits == {"lower": -3.0718, "upper": -0.0698, "velocity": 2.175,
                                     "effort": 87.0}
    np.testing.assert_allclose(np.array(desc.numeric().tool, dtype=float), np_t(z=0.107))


# --- URDF ------------------------------------------------------------------------------------

def test_urdf_rotated_inertial_swaps_ixx_iyy():
    desc = load_description(URDF / "rotated_inertial.urdf")
    assert desc.convention == "urdf" and desc.n == 1
    assert desc.joints[0].inertial == (1.0, 0, 0, 0, 2.0, 0, 1.0, 0, 0, 3.0)


def test_urdf_merged_fixed_point_masses():
    desc = load_description(URDF / "merged_fixed.urdf")
    (joint,) = desc.joints
    np.testing.assert_allclose(joint.inertial,
                               [3.0, 0.7, 0.2, 0, 0.04, -0.1, 0.27, 0, 0, 0.31], atol=1e-15)
    # the only fixed leaf after the last moving joint is the tool frame: exact pi/2 yaw
    assert desc.tool == sp.Matrix([[0, -1, 0, sp.Float(0.5)], [1, 0, 0, 0], [0, 0, 1, 0],
                                   [0, 0, 0, 1]])
    assert joint.pre == sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, sp.Float(0.3)],
                                   [0, 0, 0, 1]])
    assert joint.limits == {"lower": -3.0, "upper": 3.0, "velocity": 1.0, "effort": 10.0}


def test_urdf_off_axis_joint_rotates_about_its_axis(caplog, capsys):
    with caplog.at_level(logging.INFO, logger="derive.arm.urdf"):
        desc = load_description(URDF / "off_axis.urdf")
    assert "unknown_extension_tag" in caplog.text and capsys.readouterr().err == ""
    assert desc.name == "off_axis_test"
    assert desc.joints[0].axis == (0, 0.6, 0.8) and desc.joints[1].type == "prismatic"
    origin = np_t(0.1, -0.2, 0.3)
    origin[:3, :3] = rpy_matrix((0.2, -0.3, 0.4))
    for q in (0.0, 0.7, -2.1):
        ref = origin.copy()
        ref[:3, :3] = origin[:3, :3] @ rodrigues((0, 0.6, 0.8), q)
        np.testing.assert_allclose(joint_transform(desc, 0, q), ref, atol=1e-14)
    s = 1 / math.sqrt(2)
    np.testing.assert_allclose(desc.joints[1].axis, (s, s, 0), rtol=1e-15)
    np.testing.assert_allclose(joint_transform(desc, 1, 0.3)[:3, 3], (0.3 * s, 0.3 * s, 0.2))
    # link 1: the inertia is rotated by its <inertial> rpy, then shifted to the origin
    R, c = rpy_matrix((0.1, 0.2, 0.3)), np.array([0, 0.05, 0.1])
    Ic = np.array([[0.01, 0.001, 0], [0.001, 0.012, 0], [0, 0, 0.008]])
    np.testing.assert_allclose(desc.joints[0].inertial,
                               standard_params_from_com(1.2, c, R @ Ic @ R.T), atol=1e-15)


def test_arm6_wrapper_and_bare_urdf():
    wrapped, bare = load_description("arm6"), load_description(ROBOTS_DIR / "arm6.urdf")
    assert (wrapped.source, bare.source) == ("robots/arm6.yaml", "robots/arm6.urdf")
    assert wrapped.name == bare.name == "arm6" and wrapped.n == bare.n == 6
    assert wrapped.actuators == (2,) * 6 and bare.actuators == (1,) * 6
    # tool0 hangs 0.02 + 0.06 below link 6; the bare file has two fixed leaves there
    assert wrapped.tool == sp.Matrix(sp.eye(4)[:, :3]).row_join(
        sp.Matrix([0, 0, sp.Float(0.08), 1]))
    assert bare.tool == sp.eye(4)
    masses = [j.inertial[0] for j in wrapped.joints]
    np.testing.assert_allclose(masses, [4.0, 6.5, 3.15, 1.5, 0.9, 0.5])  # camera, tool0 merged
    assert [j.inertial[0] for j in bare.joints] == masses
    assert wrapped.joints[0].pre[2, 3] == sp.Float(0.25)  # world -> base folded into joint 1
    assert wrapped.joints[4].axis == (1, 0, 0)  # URDF default
    assert wrapped.joints[4].pre[:3, :3] == sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert wrapped.joints[5].limits == {"velocity": 4.0, "effort": 10.0}  # continuous
    assert wrapped.joints[0].extras == {"Ia": 0.3, "fv": 2.0, "fc": 3.0}
    assert bare.joints[0].extras == {}


def test_wrapper_tip_on_a_branched_tree_locks_the_other_branch(caplog):
    with caplog.at_level(logging.INFO, logger="derive.arm.urdf"):
        desc = load_description(URDF / "branched_tip.yaml")
    assert "'jb' is off the chain" in caplog.text
    assert desc.source.endswith("branched_tip.yaml")
    assert [j.name for j in desc.joints] == ["j1", "ja"] and desc.actuators == (1, 3)
    assert desc.joints[1].extras == {"fv": 0.1, "off": -0.2}
    # arm_b (0.5 kg point at 0.3 + 0.1 along x) is locked at zero and merged into link1
    np.testing.assert_allclose(desc.joints[0].inertial,
                               [1.5, 0.2, 0, 0, 0.01, 0, 0.09, 0, 0, 0.09], atol=1e-15)


# --- malformed corpus ------------------------------------------------------------------------

BAD_CASES = [
    # file, field contains, message contains
    ("missing_inertial.urdf", "link[link1].inertial", "no <inertial>"),
    ("negative_mass.yaml", "joints[2].inertial.mass", "-1.0"),
    ("negative_mass.urdf", "link[link1].inertial.mass", "-2.0"),
    ("non_pd_inertia.yaml", "joints[0].inertial.inertia", "positive semidefinite"),
    ("non_pd_inertia.urdf", "link[link1].inertial.inertia", "positive semidefinite"),
    ("params_non_pd.yaml", "joints[0].params", "positive semidefinite"),
    ("triangle.yaml", "joints[0].inertial.inertia", "triangle inequality"),
    ("unknown_joint_type.yaml", "joints[0].type", "'spherical'"),
    ("unknown_joint_type.urdf", "joint[j1].type", "'ball'"),
    ("floating_joint.urdf", "joint[j1].type", "'floating'"),
    ("planar_joint.urdf", "joint[j1].type", "'planar'"),
    ("branched_no_tip.urdf", "link[link1]", "--tip"),
    ("bad_syntax.yaml", "", "line 5"),
    ("bad_xml.urdf", "", "line 5"),
    ("unknown_field.yaml", "joints[0].inertial.masss", "'masss'"),
    ("wrong_type.yaml", "joints[0].inertial.mass", "'heavy'"),
    ("undeclared_symbol.yaml", "joints[0].a", "'l9'"),
    ("unsafe_expression.yaml", "joints[0].alpha", "__import__"),
    ("mimic_joint.urdf", "joint[j2].mimic", "'j1'"),
    ("duplicate_key.yaml", "joints[0].inertial.mass", "duplicate key 'mass'"),
    ("both_inertial_forms.yaml", "joints[0]", "both"),
    ("massless_com.yaml", "joints[0].inertial.com", "0.1"),
    ("limits_order.yaml", "joints[0].limits", "lower limit"),
    ("limit_order.urdf", "joint[j1].limit", "0.5"),
    ("actuators_zero.yaml", "joints[0].actuators", "got 0"),
    ("bad_name.yaml", "name", "'3link-arm'"),
    ("keyword_name.yaml", "name", "'double'"),
    ("empty_joints.yaml", "joints", "at least 1"),
    ("gravity_short.yaml", "gravity", "[0, -9.81]"),
    ("missing_notes.yaml", "notes", "'notes'"),
    ("reserved_symbol.yaml", "symbols.pi", "'pi'"),
    ("duplicate_joint_name.yaml", "joints[1].name", "'j1'"),
    ("infinite_length.yaml", "joints[0].a", "inf"),
    ("not_a_mapping.yaml", "", "mapping"),
    ("empty.yaml", "", "empty"),
    ("recursive_alias.yaml", "name", "aliases"),
    ("bad_mass_value.urdf", "link[link1].inertial.mass", "'abc'"),
    ("duplicate_inertial.urdf", "link[link1].inertial", "inertial"),
    ("zero_axis.urdf", "joint[j1].axis", "[0.0, 0.0, 0.0]"),
    ("not_robot.urdf", "", "<sdf>"),
    ("two_roots.urdf", "", "'stray'"),
    ("no_moving.urdf", "", "no moving joints"),
    ("wrapper_missing_tip.yaml", "tip_link", "'flange'"),
    ("wrapper_missing_base.yaml", "base_link", "'world'"),
    ("wrapper_missing_urdf.yaml", "urdf", "'nothere.urdf'"),
    ("wrapper_friction_unknown.yaml", "friction.mount", "'mount'"),
    ("wrapper_actuators_length.yaml", "actuators", "2 values for 1"),
    ("actuator_effort_count.yaml", "joints[0].actuator_effort", "needs 2 value(s)"),
    ("actuator_effort_sum.yaml", "joints[0].actuator_effort", "sum to 55, above the joint's"),
    ("actuator_effort_negative.yaml", "joints[0].actuator_effort[1]", "> 0, got -5"),
    ("wrapper_actuator_effort_unknown.yaml", "actuator_effort.shoulder", "'shoulder'"),
    ("wrapper_actuator_effort_count.yaml", "actuator_effort.j1", "needs 2 value(s)"),
    ("wrapper_unknown_field.yaml", "convention", "'convention'"),
    ("wrapper_tip_not_below_base.yaml", "tip_link", "not below"),
    ("negative_damping.urdf", "joint[j1].dynamics.damping", "-0.3"),
    ("undefined_property.urdf.xacro", "", "lenght"),
    ("missing_package.xacro", "", "'no_such_description' not found"),
]


def test_bad_corpus_is_fully_covered():
    assert sorted(p.name for p in BAD.iterdir() if p.is_file()) == sorted(c[0] for c in BAD_CASES)


@pytest.mark.parametrize("name, field, fragment", BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_malformed_input_names_the_problem(name, field, fragment):
    with pytest.raises(DescriptionError) as info:
        load_description(BAD / name)
    err = info.value
    assert name in str(err) and name in err.source
    assert field in err.field, err.field
    assert fragment in err.message, err.message
    assert "\n" not in err.message


def test_yaml_errors_give_the_line():
    err = _error(BAD / "negative_mass.yaml")
    assert err.message.endswith("(line 10)"), err.message
    assert _error(BAD / "unknown_field.yaml").message.endswith("(line 6)")


def test_unknown_robot_lists_the_available_ones():
    err = _error("no_such_robot")
    assert "'no_such_robot'" in err.message
    assert "planar3" in err.message and "panda" in err.message
    assert "not found" in _error("missing/file.yaml").message


def test_unsupported_suffix(tmp_path):
    p = tmp_path / "robot.json"
    p.write_text("{}")
    assert "unsupported file type '.json'" in _error(p).message


_BAD_EXPRESSIONS = ["9**9**9**9", "(10**60)**64", "1" * 999, "(" * 300 + "1" + ")" * 300,
                    "sqrt(-1)", "1/0", "l**l", "2pi", "x", "sin(1)", "[1][0]", "l.real",
                    "1 if l else 2", "x" * 1001]


@pytest.mark.parametrize("text", _BAD_EXPRESSIONS)
def test_expression_parser_rejects_code_and_unbounded_values(text):
    with pytest.raises(DescriptionError) as info:
        parse_expression(text, {"l": sp.Symbol("l", real=True)}, "src.yaml", "joints[0].a")
    assert info.value.field == "joints[0].a" and "expression" in info.value.message


def test_expression_parser_is_exact():
    l1 = sp.Symbol("l1", real=True)
    assert parse_expression("-pi/2 + l1/2", {"l1": l1}, "s", "f") == -sp.pi / 2 + l1 / 2
    assert parse_expression("1/3", {}, "s", "f") == sp.Rational(1, 3)
    assert parse_expression("sqrt(2)/2", {}, "s", "f") == sp.sqrt(2) / 2


def _error(arg) -> DescriptionError:
    with pytest.raises(DescriptionError) as info:
        load_description(arg)
    return info.value


# --- property tests --------------------------------------------------------------------------

def _dh_doc(**joint):
    base = {"type": "revolute", "inertial": {"mass": 1.0, "com": [0, 0, 0],
                                             "inertia": {"ixx": 0.1, "iyy": 0.1, "izz": 0.1}}}
    return {"name": "t", "convention": "standard", "notes": "test", "joints": [base | joint]}


_angle = st.one_of(st.sampled_from([0, "pi/2", "-pi/2", "pi", 1.5707963267948966, 1.57079632679,
                                    -3.14159265359, 1e-10, 2e-9, 1.5707963]),
                   st.floats(-3.0, 3.0, allow_nan=False))
_length = st.one_of(st.just(0), st.floats(-1.0, 1.0, allow_nan=False))


@st.composite
def dh_joints(draw):
    m = draw(st.floats(0.1, 10.0))
    dims = draw(st.lists(st.floats(0.01, 1.0), min_size=3, max_size=3))
    a, b, c = dims
    moments = np.array([b * b + c * c, a * a + c * c, a * a + b * b]) * m / 12
    R = rpy_matrix(draw(st.lists(st.floats(-3.0, 3.0), min_size=3, max_size=3)))
    I = (R @ np.diag(moments) @ R.T).tolist()
    com = draw(st.lists(st.floats(-0.5, 0.5), min_size=3, max_size=3))
    joint = {"type": draw(st.sampled_from(["revolute", "prismatic"])),
             "a": draw(_length), "d": draw(_length), "alpha": draw(_angle),
             "theta": draw(_angle), "actuators": draw(st.integers(1, 3)),
             "inertial": {"mass": m, "com": com,
                          "inertia": {"ixx": I[0][0], "iyy": I[1][1], "izz": I[2][2],
                                      "ixy": I[0][1], "ixz": I[0][2], "iyz": I[1][2]}}}
    if draw(st.booleans()):
        joint["viscous"] = draw(st.floats(0.0, 5.0))
    return joint


_NAMED_ANGLES = {"pi/2": math.pi / 2, "-pi/2": -math.pi / 2, "pi": math.pi}


def _value(v):
    return _NAMED_ANGLES[v] if isinstance(v, str) else v


def _angle_value(v):
    """The angle the loader must use: within 1e-9 rad of k pi/2 it is k pi/2 (docs/urdf.md)."""
    x = _value(v)
    k = round(x / (math.pi / 2))
    return k * math.pi / 2 if abs(x - k * math.pi / 2) <= 1e-9 else x


@settings(max_examples=20)
@given(st.sampled_from(["standard", "modified"]), st.lists(dh_joints(), min_size=1, max_size=4),
       st.floats(-2.0, 2.0))
def test_random_dh_documents_round_trip(tmp_path_factory, convention, joints, q):
    doc = {"name": "rand", "convention": convention, "notes": "random", "joints": joints}
    path = tmp_path_factory.mktemp("dh") / "rand.yaml"
    path.write_text(yaml.safe_dump(doc))
    desc = load_description(path)
    assert desc.n == len(joints) and desc.convention == convention
    for i, j in enumerate(joints):
        inertial = j["inertial"]
        Ic = np.array([[inertial["inertia"][k] for k in row] for row in
                       (("ixx", "ixy", "ixz"), ("ixy", "iyy", "iyz"), ("ixz", "iyz", "izz"))])
        np.testing.assert_allclose(desc.joints[i].inertial,
                                   standard_params_from_com(inertial["mass"], inertial["com"], Ic),
                                   rtol=1e-12, atol=1e-15)
        assert desc.joints[i].actuators == j["actuators"]
        assert ("fv" in desc.joints[i].extras) == ("viscous" in j)
        a, d = _value(j["a"]), _value(j["d"])
        alpha, theta = _angle_value(j["alpha"]), _angle_value(j["theta"])
        rev = j["type"] == "revolute"
        th, dd = theta + (q if rev else 0), d + (0 if rev else q)
        ref = (np_rz(th) @ np_t(z=dd) @ np_t(x=a) @ np_rx(alpha) if convention == "standard"
               else np_rx(alpha) @ np_t(x=a) @ np_rz(th) @ np_t(z=dd))
        np.testing.assert_allclose(joint_transform(desc, i, q), ref, atol=1e-12)


_json = st.recursive(st.none() | st.booleans() | st.floats() | st.integers() | st.text(max_size=8),
                       lambda kids: st.lists(kids, max_size=3)
                     | st.dictionaries(st.text(max_size=6), kids, max_size=3), max_leaves=6)


@settings(max_examples=60)
@given(st.sampled_from(["name", "convention", "notes", "gravity", "symbols", "base", "joints",
                        "a", "alpha", "type", "inertial", "params", "limits", "actuators",
                        "viscous", "mass", "com", "inertia", "ixx"]), _json)
def test_corrupted_documents_raise_only_description_errors(key, value):
    doc = _dh_doc(limits={"lower": -1, "upper": 1})
    doc["symbols"] = {"l": 1.0}
    for target in (doc, doc["joints"][0], doc["joints"][0]["inertial"],
                   doc["joints"][0]["inertial"]["inertia"]):
        if key in target or target is doc["joints"][0] and key in ("a", "alpha", "params",
                                                                    "actuators", "viscous"):
            target[key] = value
            break
    try:
        description_from_dict(doc)
    except DescriptionError as err:
        assert err.message and "\n" not in err.message


def test_actuator_table_is_joint_major():
    from derive.description import actuator_table

    assert actuator_table((2, 1, 3)) == ((0, 0, 1, 2, 2, 2), (2, 2, 1, 3, 3, 3))
    for bad in ((), (2, 0), (1.5,)):
        with pytest.raises(ValueError):
            actuator_table(bad)
