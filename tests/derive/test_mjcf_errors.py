"""What an MJCF file may not do, and how it is said (docs/mjcf.md, "Refused"): one error
naming the file and the element, one paragraph and status 2 on the command line."""

import sys

import pytest

pytest.importorskip("mujoco")

from codegen import cli  # noqa: E402
from derive.arm.description import load_description  # noqa: E402
from derive.description import DescriptionError  # noqa: E402
from derive.sources import LoadOptions  # noqa: E402

_ARM = """<mujoco model="bad">
  <option {option}/>
  <worldbody>
    <body name="l1" pos="0 0 0.2" {body1}>
      <joint name="j1" axis="0 0 1" {joint1}/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" contype="0" conaffinity="0"/>
      <body name="l2" pos="0.3 0 0">
        <joint name="j2" {joint2}/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" contype="0" conaffinity="0"/>
        <site name="s2" pos="0.3 0 0"/>
        {inner}
      </body>
    </body>
    {outer}
  </worldbody>
  {extra}
</mujoco>
"""


def _write(tmp_path, **parts):
    fields = dict(option="", body1="", joint1="", joint2="", inner="", outer="", extra="")
    fields.update(parts)
    path = tmp_path / "bad.xml"
    path.write_text(_ARM.format(**fields))
    return path


def _error(tmp_path, options=None, **parts) -> DescriptionError:
    with pytest.raises(DescriptionError) as info:
        load_description(_write(tmp_path, **parts), options)
    return info.value


_FINGERS = """<body name="f1" pos="0.3 0.02 0"><joint name="g1" type="slide" axis="0 1 0"/>
           <geom size="0.01" mass="0.01"/></body>
         <body name="f2" pos="0.3 -0.02 0"><joint name="g2" type="slide" axis="0 -1 0"/>
           <geom size="0.01" mass="0.01"/></body>"""


@pytest.mark.parametrize("parts, field, words", [
    ({"joint2": 'type="ball"'}, "joint[j2]", "of type 'ball' is on the chain"),
    ({"joint1": 'stiffness="3"'}, "joint[j1]", "stiffness 3"),
    ({"joint1": 'damping="0.1 0.5"'}, "joint[j1]", "nonlinear damping"),
    ({"joint2": 'stiffness="0 2"'}, "joint[j2]", "nonlinear stiffness"),
    ({"body1": 'gravcomp="1"'}, "body[l1]", "gravcomp 1"),
    ({"option": 'density="1.2"'}, "option[density]", "fluid forces"),
    ({"extra": '<tendon><fixed name="t"><joint joint="j1" coef="1"/><joint joint="j2" '
               'coef="1"/></fixed></tendon>'}, "tendon[t]", "couples chain joint(s) j1, j2"),
    ({"extra": '<equality><joint name="e" joint1="j1" joint2="j2"/></equality>'},
     "equality[e]", "couples chain joint j1, j2"),
    ({"outer": '<body name="post" pos="0.6 0 0.2"><geom size="0.01"/></body>',
      "extra": '<equality><connect name="loop" body1="l2" body2="post" anchor="0.3 0 0"/>'
               '</equality>'}, "equality[loop]", "closed loop"),
    ({"extra": '<actuator><general name="push" site="s2" gear="1 0 0 0 0 0"/></actuator>'},
     "actuator[push]", "acts through a site"),
])
def test_refusals_name_the_element(tmp_path, parts, field, words):
    err = _error(tmp_path, **parts)
    assert err.field == field and words in err.message, str(err)
    assert err.source.endswith("bad.xml") and "(line " in err.message or field.startswith(
        "option"), str(err)


def test_a_free_joint_on_the_chain_is_refused(tmp_path):
    err = _error(tmp_path, joint1='type="free"')
    assert err.field == "joint[j1]" and "'free'" in err.message


def test_a_missing_mesh_says_so(tmp_path):
    err = _error(tmp_path, extra='<asset><mesh name="m" file="nowhere/link.stl"/></asset>',
                 inner='<geom type="mesh" mesh="m"/>')
    assert "'nowhere/link.stl'" in err.message and "was not found" in err.message


def test_mujocos_own_rejection_is_one_error(tmp_path):
    err = _error(tmp_path, joint1='typo="1"')
    assert "MuJoCo cannot compile the model" in err.message and "typo" in err.message


def test_fingers_coupled_off_the_chain_are_locked(tmp_path):
    extra = ('<tendon><fixed name="grip"><joint joint="g1" coef="1"/><joint joint="g2" '
             'coef="1"/></fixed></tendon><equality><joint joint1="g1" joint2="g2"/>'
             '</equality>')
    path = _write(tmp_path, inner=_FINGERS, extra=extra)
    with pytest.raises(DescriptionError, match=r"branches at body 'l2'.*--tip"):
        load_description(path)
    desc = load_description(path, LoadOptions(tip="s2"))
    assert [j.name for j in desc.joints] == ["j1", "j2"]
    assert any("locked at their reference positions (qpos0)" in n and "g1, g2" in n
               for n in desc.notices)


def test_stiffness_off_the_chain_is_fine(tmp_path):
    inner = ('<body name="flap" pos="0.1 0 0"><joint name="k" stiffness="5"/>'
             '<geom size="0.01"/></body>')
    assert load_description(_write(tmp_path, inner=inner), LoadOptions(tip="s2")).n == 2


def test_chain_ends_that_do_not_exist_or_move(tmp_path):
    path = _write(tmp_path)
    with pytest.raises(DescriptionError, match="neither a body nor a site"):
        load_description(path, LoadOptions(tip="nope"))
    with pytest.raises(DescriptionError, match="moved by joint 'j1'"):
        load_description(path, LoadOptions(base="l2"))


def test_a_wrapper_names_one_file(tmp_path):
    _write(tmp_path)
    doc = tmp_path / "w.yaml"
    doc.write_text("name: w\nnotes: test\nurdf: a.urdf\nmjcf: bad.xml\n")
    with pytest.raises(DescriptionError, match="urdf or mjcf, not both"):
        load_description(doc)
    doc.write_text("name: w\nnotes: test\nmjcf: missing.xml\n")
    with pytest.raises(DescriptionError, match="MJCF file 'missing.xml' not found"):
        load_description(doc)
    doc.write_text("name: w\nnotes: test\nmjcf: bad.xml\nactuators: [2, 3]\ngravity: [0, 0, -1]\n")
    desc = load_description(doc)
    assert desc.actuators == (2, 3) and desc.gravity == (0.0, 0.0, -1.0)


def test_the_command_line_prints_one_paragraph(tmp_path, capsys):
    path = _write(tmp_path, joint2='type="ball"')
    assert cli.main(["gen", str(path), "--out", str(tmp_path / "out"), "--no-compile"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: robot ") and "\n\n" not in err.strip()
    text = " ".join(err.split())
    assert "description failed (DescriptionError)" in text and "joint[j2]" in text
    assert "Traceback" not in text
    assert not (tmp_path / "out").exists()


def test_without_mujoco_the_error_says_how_to_install_it(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco raises ImportError
    with pytest.raises(DescriptionError, match=r"needs the mujoco package.*pip install mujoco"):
        load_description(_write(tmp_path))


def test_a_file_without_a_model_name_is_named_after_the_file(tmp_path):
    path = _write(tmp_path)
    path.write_text(path.read_text().replace('<mujoco model="bad">', "<mujoco>"))
    assert load_description(path).name == "bad"


def test_a_joints_effort_from_its_motors_when_the_counts_differ(tmp_path):
    motors = ('<actuator><motor joint="j1" gear="5" forcerange="-2 2"/>'
              '<motor joint="j2" gear="3"/></actuator>')
    path = _write(tmp_path, extra=motors)
    one = load_description(path)
    assert one.actuators == (1, 1) and one.joints[0].actuator_effort == (10.0,)
    assert one.joints[0].limits["effort"] == 10.0
    assert "effort" not in one.joints[1].limits  # its motor has no force limit
    doc = tmp_path / "w.yaml"
    doc.write_text("name: w\nnotes: test\nmjcf: bad.xml\nactuators: 2\n")
    two = load_description(doc).joints[0]
    assert two.actuators == 2 and two.limits["effort"] == 10.0
    assert two.actuator_limits() == (5.0, 5.0)


def test_a_motors_ctrlrange_bounds_its_force(tmp_path):
    motors = ('<actuator><motor joint="j1" gear="50" ctrlrange="-1 1"/>'
              '<motor joint="j2" gear="4" ctrlrange="-2 2" forcerange="-1 1"/>'
              '<position joint="j2" kp="10" ctrlrange="-1 1"/></actuator>')
    desc = load_description(_write(tmp_path, extra=motors))
    assert desc.joints[0].actuator_effort == (50.0,)        # gear x ctrlrange (gain 1)
    assert desc.actuators == (1, 2) and desc.joints[1].actuator_effort == ()  # position: none
    doc = tmp_path / "w.yaml"
    doc.write_text("name: w\nnotes: test\nmjcf: bad.xml\nactuators: [1, 1]\n")
    assert load_description(doc).joints[1].limits == {}  # one of its two has no bound
