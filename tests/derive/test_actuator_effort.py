"""Per-actuator effort limits (``actuator_effort``), the equal split of a joint's effort,
and the payload and uncertainty fields (robots/README.md, docs/urdf.md)."""

from pathlib import Path

import json

import pytest

from codegen import cli
from derive.arm.description import description_from_dict, load_description
from derive.arm.specs import build_metadata

DATA = Path(__file__).resolve().parents[1] / "data"
BAD = DATA / "bad"
_INERTIAL = {"mass": 1.0, "com": [0.1, 0, 0], "inertia": {"ixx": 0.1, "iyy": 0.1, "izz": 0.1}}


def _dh(**joint):
    return {"name": "two", "convention": "standard", "notes": "test arm",
            "joints": [{"type": "revolute", "a": 0.5, "actuators": 2, "inertial": _INERTIAL,
                        **joint},
                       {"type": "revolute", "a": 0.3, "inertial": _INERTIAL,
                        "limits": {"effort": 12}}]}


def test_the_joint_effort_is_split_equally_over_its_actuators():
    desc = description_from_dict(_dh(limits={"effort": 40}))
    assert desc.joints[0].actuator_limits() == (20.0, 20.0)
    assert desc.joints[1].actuator_limits() == (12.0,)


def test_per_actuator_limits_replace_the_split():
    desc = description_from_dict(_dh(limits={"effort": 40}, actuator_effort=[30, 10]))
    assert desc.joints[0].actuator_limits() == (30.0, 10.0)
    assert desc.joints[0].limits["effort"] == 40.0


def test_per_actuator_limits_without_a_joint_effort_make_it_their_sum():
    desc = description_from_dict(_dh(actuator_effort=[25, 15]))
    assert desc.joints[0].limits["effort"] == 40.0
    assert desc.joints[0].actuator_limits() == (25.0, 15.0)


def test_no_effort_no_actuator_limits():
    assert description_from_dict(_dh()).joints[0].actuator_limits() is None


def test_a_wrapper_states_per_actuator_limits_by_joint_name(tmp_path):
    urdf = (DATA / "urdf" / "merged_fixed.urdf").read_text()
    (tmp_path / "arm.urdf").write_text(urdf)
    doc = {"name": "wrapped", "notes": "test", "urdf": "arm.urdf", "actuators": 2,
           "actuator_effort": {"j1": [3.0, 2.0]}, "payload": {"mass_max": 1.5, "reach": 0.4},
           "uncertainty": 0.2}
    desc = description_from_dict(doc, "arm.yaml", tmp_path)
    assert desc.joints[0].actuator_limits() == (3.0, 2.0)
    assert desc.payload == {"mass_max": 1.5, "reach": 0.4} and desc.uncertainty == 0.2


def test_params_json_limits_carry_the_per_actuator_values():
    from derive.arm.model import Model

    doc = _dh(limits={"effort": 40})
    doc["payload"], doc["uncertainty"] = {"mass_max": 2.0}, 0.25
    meta = build_metadata(Model(description_from_dict(doc))).as_dict()
    assert meta["limits"][0]["actuator_effort"] == [20.0, 20.0]
    assert meta["limits"][1]["actuator_effort"] == [12.0]
    assert meta["payload"] == {"mass_max": 2.0} and meta["uncertainty"] == 0.25
    assert json.loads(json.dumps(meta)) == meta


def test_shipped_panda_limits_are_per_joint_split():
    desc = load_description("panda")
    assert [j.actuator_limits() for j in desc.joints][:2] == [(87.0,), (87.0,)]


@pytest.mark.parametrize("name, field", [("actuator_effort_sum.yaml", "joints[0].actuator_effort"),
                                         ("wrapper_actuator_effort_count.yaml",
                                          "actuator_effort.j1")])
def test_the_command_line_reports_a_bad_limit_in_one_paragraph(capsys, tmp_path, name, field):
    status = cli.main(["gen", str(BAD / name), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2
    assert "Traceback" not in err and len(err.strip().split("\n\n")) == 1
    assert name in err and field in err
    assert not (tmp_path / "out").exists()
