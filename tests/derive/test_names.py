"""The identifier rule (derive/names.py): one rule for derive/ and codegen/, sanitising, reports.

Expected names are written out by hand from the rule in docs/urdf.md.
"""

from __future__ import annotations

import keyword
from pathlib import Path

import casadi
import pytest
from hypothesis import given
from hypothesis import strategies as st

from codegen import emit
from derive.checks import check_identifier as derive_check
from derive.description import DescriptionError
from derive.arm import LoadOptions, load_description
from derive.names import check_identifier, is_identifier, sanitize

CORPUS = Path(__file__).resolve().parents[1] / "data" / "urdf_ros"

GOOD = ["planar3", "ur5", "a", "A1", "robot_2dof_planar", "my_arm_2", "Lambda", "pend2"]
BAD = ["", "2dof_planar", "_2dof_planar", "my-arm", "a__b", "arm_", "lambda", "double", "int",
       "bool", "casadi", "é", "a b", "None", "class", "_Bool"]


@pytest.mark.parametrize("name", GOOD)
def test_usable_names_pass_both_stages(name):
    assert is_identifier(name)
    assert derive_check(name, "f", "name") == name
    assert emit.check_identifier(name, "robot name") == name


@pytest.mark.parametrize("name", BAD)
def test_unusable_names_fail_both_stages(name):
    assert not is_identifier(name)
    with pytest.raises(DescriptionError, match="not usable as a name"):
        derive_check(name, "f", "name")
    with pytest.raises(ValueError, match="robot name"):
        emit.check_identifier(name, "robot name")


@pytest.mark.parametrize("text, expected", [
    ("2dof_planar", "robot_2dof_planar"), ("my-arm 2", "my_arm_2"), ("ur5e-arm", "ur5e_arm"),
    ("a__b", "a_b"), ("_x_", "x"), ("lambda", "lambda_robot"), ("double", "double_robot"),
    ("", "robot"), ("---", "robot"), ("3dof-finger", "robot_3dof_finger"),
    ("casadi", "casadi_robot"), ("planar3", "planar3")])
def test_sanitize_by_hand(text, expected):
    assert sanitize(text) == expected


@given(st.text(max_size=30))
def test_sanitized_names_are_usable_by_c_python_and_casadi(text):
    name = sanitize(text)
    assert is_identifier(name) and name.isidentifier() and not keyword.iskeyword(name)
    for suffix in ("", "_inertia_casadi", "_base_regressor"):
        x = casadi.SX.sym("x")
        casadi.Function(name + suffix, [x], [x])  # raises for names CasADi refuses


def test_check_identifier_suggests_a_name():
    with pytest.raises(ValueError, match="'robot_2dof' would do"):
        check_identifier("2dof", "robot name")


def test_urdf_name_is_sanitised_and_reported_and_overridable():
    desc = load_description(CORPUS / "2dof_planar.urdf")
    assert desc.name == "robot_2dof_planar"
    assert any("'2dof_planar'" in n and "'robot_2dof_planar'" in n for n in desc.notices)
    named = load_description(CORPUS / "2dof_planar.urdf", LoadOptions(name="pendulum"))
    assert named.name == "pendulum" and not any("robot name" in n for n in named.notices)
    with pytest.raises(DescriptionError, match="--name"):
        load_description(CORPUS / "2dof_planar.urdf", LoadOptions(name="two__dof"))


def test_yaml_name_can_be_replaced_on_the_command_line():
    assert load_description("planar3", LoadOptions(name="p3")).name == "p3"
    with pytest.raises(DescriptionError, match="URDF and MJCF descriptions only"):
        load_description("planar3", LoadOptions(tip="link3"))
