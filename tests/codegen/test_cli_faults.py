"""Every failure of ``python -m codegen gen`` is one paragraph, exit status 2, no traceback, and
leaves the previously generated package byte for byte as it was.

A package is generated once; then a fault is injected into each stage (description,
derivation, CasADi conversion, emission, compilation, writing the output) and the same
command is run again over it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from codegen import cli, emit, pipeline, render, sympy_to_casadi
from runtime import build
from derive.arm.model import Model

ROOT = Path(__file__).resolve().parents[2]
PENDULUM = ROOT / "tests" / "data" / "urdf_ros" / "2dof_planar.urdf"
BAD = ROOT / "tests" / "data" / "bad"


def _snapshot(directory: Path) -> dict:
    return {p.relative_to(directory).as_posix(): p.read_bytes()
            for p in sorted(directory.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def previous(tmp_path_factory):
    out = tmp_path_factory.mktemp("faults") / "pend"
    assert cli.main(["gen", str(PENDULUM), "--name", "pend", "--out", str(out)]) == 0
    return out, _snapshot(out)


def _boom(*args, **kwargs):
    raise RuntimeError("injected fault")


def _check(capsys, previous, stage, argv=None):
    out, before = previous
    status = cli.main(argv or ["gen", str(PENDULUM), "--name", "pend", "--out", str(out)])
    err = capsys.readouterr().err
    assert status == 2
    assert "Traceback" not in err
    assert len(err.strip().split("\n\n")) == 1  # one paragraph
    lines = err.strip().splitlines()
    first = next(i for i, ln in enumerate(lines) if ln.startswith("error: "))
    assert all(not ln.startswith("codegen: ") for ln in lines[first:])  # the paragraph is last
    assert f"{stage} failed" in " ".join(lines[first:])
    assert _snapshot(out) == before
    assert [p.name for p in out.parent.iterdir() if p.name.startswith(".")] == []  # no debris
    return " ".join(lines[first:])


def test_description_fault_bad_file(capsys, previous):
    out = previous[0]
    text = _check(capsys, previous, "description",
                  ["gen", str(BAD / "negative_mass.urdf"), "--out", str(out)])
    assert "link[link1].inertial.mass" in text


def test_description_fault_inside_the_loader(capsys, previous, monkeypatch):
    monkeypatch.setattr("derive.arm.urdf.description_from_urdf", _boom)
    assert "injected fault" in _check(capsys, previous, "description")


def test_description_fault_bad_name_option(capsys, previous):
    out = previous[0]
    text = _check(capsys, previous, "description",
                  ["gen", str(PENDULUM), "--name", "2pend", "--out", str(out)])
    assert "--name" in text and "'robot_2pend'" in text


def test_derivation_fault(capsys, previous, monkeypatch):
    monkeypatch.setattr(Model, "function_specs", _boom)
    _check(capsys, previous, "derivation")


def test_derivation_fault_in_the_equations(capsys, previous, monkeypatch):
    monkeypatch.setattr(Model, "latex_tex", _boom)
    _check(capsys, previous, "derivation")


def test_casadi_conversion_fault(capsys, previous, monkeypatch):
    monkeypatch.setattr(sympy_to_casadi, "program_to_function", _boom)
    _check(capsys, previous, "CasADi conversion")


def test_emission_fault_in_the_c_source(capsys, previous, monkeypatch):
    monkeypatch.setattr(emit, "emit_c", _boom)
    _check(capsys, previous, "emission")


def test_emission_fault_in_the_templates(capsys, previous, monkeypatch):
    monkeypatch.setattr(render, "render", _boom)
    _check(capsys, previous, "emission")


def test_compilation_fault_no_compiler(capsys, previous, monkeypatch):
    monkeypatch.setenv("CC", "no-such-c-compiler-xyz")
    assert "no-such-c-compiler-xyz" in _check(capsys, previous, "compilation")


def test_compilation_fault_compiler_fails(capsys, previous, monkeypatch):
    def failing(*args, **kwargs):
        raise build.CompileError(["cc", "-c", "x.c"], "x.c:1: error: injected\nline two")
    monkeypatch.setattr(build, "build_shared", failing)
    assert "injected" in _check(capsys, previous, "compilation")


def test_writing_fault_swap(capsys, previous, monkeypatch):
    real = os.rename

    def rename(src, dst):  # the new package cannot be moved in (the roll-back still works)
        if Path(src).name.startswith(".pend.tmp-"):
            raise OSError(28, "No space left on device (injected)")
        return real(src, dst)
    monkeypatch.setattr(os, "rename", rename)
    _check(capsys, previous, "writing the output")


def test_writing_fault_temporary_directory(capsys, previous, monkeypatch):
    def mkdtemp(*args, **kwargs):
        raise PermissionError(13, "Permission denied (injected)")
    monkeypatch.setattr(pipeline.tempfile, "mkdtemp", mkdtemp)
    _check(capsys, previous, "writing the output")


def test_writing_fault_output_under_a_file(capsys, previous, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a directory\n")
    out = previous[0]
    status = cli.main(["gen", str(PENDULUM), "--name", "pend", "--no-compile",
                       "--out", str(blocker / "pend")])
    err = capsys.readouterr().err
    assert status == 2 and "Traceback" not in err and "writing the output failed" in err
    assert blocker.read_text() == "not a directory\n"
    assert _snapshot(out) == previous[1]


def test_writing_fault_foreign_directory(capsys, tmp_path):
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep me\n")
    status = cli.main(["gen", str(PENDULUM), "--no-compile", "--out", str(foreign)])
    err = capsys.readouterr().err
    assert status == 2 and "Traceback" not in err and "writing the output failed" in err
    assert sorted(p.name for p in foreign.iterdir()) == ["notes.txt"]


def test_no_compiler_on_the_path_end_to_end(previous):
    out, before = previous
    env = {"PATH": "", "PYTHONPATH": str(ROOT), "HOME": os.environ.get("HOME", "/tmp")}
    proc = subprocess.run([sys.executable, "-m", "codegen", "gen", str(PENDULUM), "--name",
                           "pend", "--out", str(out)], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and "compilation failed" in proc.stderr
    assert _snapshot(out) == before


def test_keyword_robot_name_in_yaml_is_a_description_error(capsys, tmp_path):
    doc = (ROOT / "robots" / "planar3.yaml").read_text().replace("name: planar3", "name: lambda")
    path = tmp_path / "lambda.yaml"
    path.write_text(doc)
    status = cli.main(["gen", str(path), "--no-compile", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2 and "Traceback" not in err
    assert "Python keyword" in err and not (tmp_path / "out").exists()
    # --name replaces it
    assert cli.main(["gen", str(path), "--name", "lam", "--no-compile",
                     "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "lam.h").is_file()


def test_paths_in_the_paragraph_are_never_broken(capsys, tmp_path):
    """A long file path (with hyphens) stays on one line, so it can be copied."""
    deep = tmp_path / ("a-very-long-directory-name-with-hyphens-" * 3) / "robot-description"
    deep.mkdir(parents=True)
    bad = deep / "negative-mass.urdf"
    bad.write_bytes((BAD / "negative_mass.urdf").read_bytes())
    status = cli.main(["gen", str(bad), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2
    assert any(str(bad) in line for line in err.splitlines()), err
