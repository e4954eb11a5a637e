"""Scenario checks and the command line (errors exit 2 with one line, no traceback)."""

import json
import os
import subprocess
import sys

import pytest
import yaml

from simulate.cli import main
from simulate.errors import ScenarioError
from simulate.arm.scenario import default_scenario_path, load_scenario, scenario_from_dict

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write(tmp_path, doc, name="scen.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc))
    return str(p)


def test_default_scenarios_parse():
    for robot in ("planar3", "puma560"):
        sc = load_scenario(default_scenario_path(robot))
        assert sc.robot == robot and sc.comparison and sc.dt == pytest.approx(1e-3)
        assert sc.failures(robot == "planar3" and (2, 2, 2) or (2,) * 6)


@pytest.mark.parametrize("doc,field", [
    ({"robot": "planar3", "bogus": 1}, "bogus"),
    ({"duration": 3}, "robot"),
    ({"robot": "planar3", "duration": -1}, "duration"),
    ({"robot": "planar3", "substeps": 0}, "substeps"),
    ({"robot": "planar3", "controller": {"K": -1}}, "controller.K"),
    ({"robot": "planar3", "controller": {"kp": 1}}, "controller.kp"),
    ({"robot": "planar3", "metrics": {"threshold": "x"}}, "metrics.threshold"),
])
def test_scenario_errors_name_the_field(doc, field):
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict(doc, source="x.yaml")
    assert err.value.field == field and "x.yaml" in str(err.value)


def test_inadmissible_failures_exit_2_without_traceback(tmp_path):
    doc = yaml.safe_load(open(default_scenario_path("planar3")))
    doc["failures"] = [{"joint": 2, "actuator": 1, "time": 1.0, "value": 1.0},
                       {"joint": 2, "actuator": 2, "time": 2.0, "mode": "float"}]
    path = write(tmp_path, doc, "too_many.yaml")
    proc = subprocess.run([sys.executable, "-m", "simulate", "run", "planar3", "--scenario", path,
                           "--no-progress", "--out", str(tmp_path / "out")],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert "too_many.yaml" in proc.stderr and "'failures'" in proc.stderr
    assert "joint 2" in proc.stderr


def test_robot_mismatch_is_an_error(tmp_path, capsys):
    path = write(tmp_path, {"robot": "puma560"})
    assert main(["run", "planar3", "--scenario", path]) == 2
    assert "not 'planar3'" in capsys.readouterr().err


def test_short_run_writes_metrics_and_figures(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["run", "planar3", "--duration", "3", "--no-progress", "--out", str(out)])
    text = capsys.readouterr().out
    assert "joint" in text and "re-converged" in text
    m = json.load(open(out / "metrics.json"))
    assert set(m) >= {"adaptive", "fixed", "runtime_s", "failures"}
    assert len(m["adaptive"]["final_window"]["max"]) == 3
    for png in ("tracking_error", "torques", "estimates", "lyapunov", "comparison"):
        assert (out / f"{png}.png").stat().st_size > 10_000
    # 3 s: the failure at 2 s is compensated within the final 2 s window, the fixed
    # controller is not; exit 0 means "target met" and must agree with metrics.json
    fin = m["adaptive"]["final_window"]
    assert m["adaptive"]["final_window_ok"] and max(fin["max"]) < fin["target"]
    assert max(m["fixed"]["final_window"]["max"]) > fin["target"]
    assert code == 0


def test_missed_target_exits_1(tmp_path, capsys):
    doc = yaml.safe_load(open(default_scenario_path("planar3")))
    doc.update(duration=1.0, comparison=False, metrics={"target": 1e-12, "final_window": 0.5})
    out = tmp_path / "run"
    code = main(["run", "planar3", "--scenario", write(tmp_path, doc), "--no-progress",
                 "--no-plots", "--out", str(out)])
    m = json.load(open(out / "metrics.json"))
    assert not m["adaptive"]["final_window_ok"]
    assert code == 1
    assert "NOT met" in capsys.readouterr().out


@pytest.mark.parametrize("given, arm, system", [
    ("auto", "auto", None), ("generated", "generated", "generated"),
    ("oracle", "oracle", "oracle"), ("numpy", "oracle", "oracle")])
def test_controller_option_names_the_implementation(given, arm, system):
    """``--controller``: generated or oracle for both kinds (``numpy`` an alias of oracle);
    auto leaves a system's choice to its scenario."""
    from simulate.cli import build_parser, controller_impl

    for command in ("run", "campaign"):
        args = build_parser().parse_args([command, "planar3", "--controller", given])
        assert controller_impl(args) == arm
        assert controller_impl(args, auto=None) == system


def test_a_plant_from_the_command_line_gets_its_own_output_folder():
    """``--plant mujoco`` on a scenario of the project's own plant runs under
    ``<name>_mujoco`` (its output does not replace the scenario's own run); the scenario's
    own plant keeps the name."""
    import argparse

    from simulate.cli import _arm_scenario, _system_scenario

    def args(robot, plant, **kw):
        return argparse.Namespace(robot=robot, scenario=None, plant=plant, regressor=None,
                                  duration=None, command="run", **kw)

    own = load_scenario(default_scenario_path("planar3"))
    sc = _arm_scenario(args("planar3", "mujoco"))
    assert (sc.plant, sc.name) == ("mujoco", own.name + "_mujoco")
    assert _arm_scenario(args("planar3", None)).name == own.name
    sys_sc = _system_scenario(args("dual_planar3", "mujoco"))
    assert sys_sc.plant == "mujoco" and sys_sc.name.endswith("_mujoco")
