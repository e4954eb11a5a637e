"""The generation pipeline: files, determinism, atomic output, input checks and the CLI."""

from __future__ import annotations

import difflib
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from codegen import emit, pipeline, render
from tests.codegen.toy_model import toy_model

ROOT = Path(__file__).resolve().parents[2]
def _committed_packages() -> list:
    """Generated packages under version control (the golden copies); packages generated on
    demand (ignored by git, e.g. by `make sim ROBOT=puma560`) are not golden."""
    try:
        out = subprocess.run(["git", "ls-files", "generated/*/params.json"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        out = [str(p.relative_to(ROOT)) for p in (ROOT / "generated").glob("*/params.json")]
    return sorted(Path(p).parent.name for p in out)


GOLDEN = _committed_packages()
EXPECTED = ["CMakeLists.txt", "Makefile", "README.md", "__init__.py", "example.c", "model.md",
            "model.tex", "params.json", "{r}.c", "{r}.h", "{r}_api.c", "{r}_functions.casadi",
            "{r}_concurrent.c", "{r}_concurrent.h"] + [
    f"_runtime/{f.name}" for f in pipeline.runtime_files()]


@pytest.fixture(scope="module")
def toy():
    return toy_model()


def _tree(d: Path) -> dict:
    """``{relative path: sha256}`` of every file under ``d`` except the build directory."""
    return {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(d.rglob("*")) if p.is_file() and "build" not in p.relative_to(d).parts}


def test_generate_writes_the_package(toy, tmp_path):
    stages = []
    files = pipeline.generate(toy, tmp_path / "toy2", compile_check=False,
                              progress=lambda s, t: stages.append(s))
    names = sorted(f.relative_to(tmp_path / "toy2").as_posix() for f in files)
    assert names == sorted(e.format(r="toy2") for e in EXPECTED)
    for f in pipeline.runtime_files():  # the runtime folder copied whole, behind its header
        copied = (tmp_path / "toy2" / "_runtime" / f.name).read_text().split("\n", 1)[1]
        assert copied == f.read_text(), f.name
    assert stages == ["specs", "casadi", "C", "latex", "render"]
    assert not (tmp_path / "toy2" / "build").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["toy2"]  # no temporary directories left
    for f in files:
        if f.suffix in (".casadi", ".json"):
            continue
        first = f.read_text().splitlines()[0]
        assert "generated from" in first and "do not edit" in first, f.name
    meta = json.loads((tmp_path / "toy2" / "params.json").read_text())
    assert meta == json.loads(json.dumps(toy.metadata().as_dict()))


def test_generated_files_have_no_absolute_paths(toy, tmp_path):
    pipeline.generate(toy, tmp_path / "toy2", compile_check=False)
    for name, _ in _tree(tmp_path / "toy2").items():
        data = (tmp_path / "toy2" / name).read_bytes()
        assert str(tmp_path).encode() not in data, name
        assert str(ROOT).encode() not in data, name


_GEN_SCRIPT = """
import sys
from codegen import pipeline
from tests.codegen.toy_model import toy_model
import derive
out = sys.argv[1]
pipeline.generate(toy_model(), out + "/toy2", compile_check=False)
pipeline.generate(derive.load("planar3"), out + "/planar3", compile_check=False)
"""


def test_output_is_byte_identical_under_any_hash_seed(tmp_path):
    trees = []
    for seed in ("0", "12345"):
        out = tmp_path / f"seed{seed}"
        env = dict(os.environ, PYTHONHASHSEED=seed)
        subprocess.run([sys.executable, "-c", _GEN_SCRIPT, str(out)], cwd=ROOT, env=env,
                       check=True, capture_output=True)
        trees.append({r: _tree(out / r) for r in ("toy2", "planar3")})
    assert trees[0] == trees[1]
    assert len(trees[0]["planar3"]) == len(EXPECTED)


def test_a_failing_generation_leaves_the_previous_output_intact(toy, tmp_path, monkeypatch):
    out = tmp_path / "toy2"
    pipeline.generate(toy, out, compile_check=False)
    before = _tree(out)

    def broken(*args, **kwargs):
        raise RuntimeError("template exploded")

    monkeypatch.setattr(render, "render", broken)
    with pytest.raises(RuntimeError, match="template exploded"):
        pipeline.generate(toy, out, compile_check=False)
    assert _tree(out) == before
    assert [p.name for p in tmp_path.iterdir()] == ["toy2"]


def test_a_failing_compile_check_leaves_the_previous_output_intact(toy, tmp_path, monkeypatch):
    out = tmp_path / "toy2"
    pipeline.generate(toy, out, compile_check=False)
    before = _tree(out)

    def broken(*args, **kwargs):
        raise RuntimeError("compiler exploded")

    monkeypatch.setattr(pipeline.build, "build_shared", broken)
    with pytest.raises(RuntimeError, match="compiler exploded"):
        pipeline.generate(toy, out, compile_check=True)
    assert _tree(out) == before


def test_refuses_to_replace_a_foreign_directory(toy, tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("precious")
    with pytest.raises(ValueError, match="refusing"):
        pipeline.generate(toy, tmp_path / "mine", compile_check=False)
    assert (tmp_path / "mine" / "notes.txt").read_text() == "precious"


def test_regenerating_replaces_the_package(toy, tmp_path):
    out = tmp_path / "toy2"
    pipeline.generate(toy, out, compile_check=False)
    (out / "stale.txt").write_text("old")
    pipeline.generate(toy, out, compile_check=False)
    assert not (out / "stale.txt").exists()


def first_difference(fresh_dir: Path, golden_dir: Path, names) -> str:
    """A unified diff (at most 60 lines) of the first file in ``names`` that differs."""
    name = names[0]
    a, b = golden_dir / name, fresh_dir / name
    old = a.read_text(errors="replace").splitlines(keepends=True) if a.exists() else []
    new = b.read_text(errors="replace").splitlines(keepends=True) if b.exists() else []
    diff = list(difflib.unified_diff(old, new, f"{golden_dir.name}/{name} (committed)",
                                     f"{name} (fresh)", n=2))
    if len(diff) > 60:
        diff = diff[:60] + [f"... {len(diff) - 60} more diff lines\n"]
    return "".join(diff) or f"{name}: contents differ (no line difference)\n"


def test_first_difference_shows_a_unified_diff(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "a" / "x.c").write_text("int a;\nint b;\n")
    (tmp_path / "b" / "x.c").write_text("int a;\nint c;\n")
    text = first_difference(tmp_path / "b", tmp_path / "a", ["x.c"])
    assert "-int b;" in text and "+int c;" in text and "@@" in text


@pytest.mark.parametrize("robot", GOLDEN)
def test_committed_package_is_up_to_date(robot, tmp_path, request):
    """generated/<robot> is the golden copy; `pytest --update-golden` (or `make gen
    ROBOT=<robot>`) regenerates it."""
    import codegen
    import derive

    golden_dir = ROOT / "generated" / robot
    if request.config.getoption("--update-golden"):
        pipeline.generate(derive.load(robot), golden_dir, compile_check=False)
    pipeline.generate(derive.load(robot), tmp_path / robot, compile_check=False)
    fresh, golden = _tree(tmp_path / robot), _tree(golden_dir)
    stale = sorted(k for k in fresh.keys() | golden.keys() if fresh.get(k) != golden.get(k))
    assert not stale, (f"generated/{robot} differs from a fresh generation in {stale}; first "
                       f"difference:\n{first_difference(tmp_path / robot, golden_dir, stale)}"
                       f"run `pytest --update-golden` (or `make gen ROBOT={robot}`) and "
                       f"commit the result")
    pkg = codegen.load(golden_dir)
    assert pkg.ROBOT == robot and pkg.inverse_dynamics(*[[0.0] * pkg.N_JOINTS] * 3).shape == (
        pkg.N_JOINTS,)


def test_runtime_imports_numpy_and_the_standard_library_only():
    """runtime/ (copied whole into every package) imports numpy, the standard library and
    itself (relatively); casadi only lazily, for the fallback."""
    import ast

    allowed = set(sys.stdlib_module_names) | {"numpy", "casadi"}
    for f in pipeline.runtime_files():
        if f.suffix != ".py":
            continue
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module]
            else:
                continue
            assert all(n.split(".")[0] in allowed for n in names), (f.name, names)


#: Cooperating systems whose package's C sources and headers are held byte for byte in
#: tests/data/golden/<system>/ (their packages are generated on demand, not committed).
GOLDEN_C = ["dual_planar3"]


def _c_files(d: Path) -> dict:
    """``{name: bytes}`` of the C sources and headers of a package directory (not its
    ``_runtime/``, a copy of the project's ``runtime/``)."""
    return {p.name: p.read_bytes() for p in sorted(d.iterdir())
            if p.is_file() and p.suffix in (".c", ".h")}


@pytest.mark.parametrize("system", GOLDEN_C)
def test_system_c_sources_match_the_golden(system, tmp_path, request):
    """tests/data/golden/<system> holds the system package's C and headers; `pytest
    --update-golden` rewrites them."""
    import derive

    golden_dir = ROOT / "tests" / "data" / "golden" / system
    pipeline.generate(derive.load(system), tmp_path / system, compile_check=False)
    fresh = _c_files(tmp_path / system)
    if request.config.getoption("--update-golden"):
        golden_dir.mkdir(parents=True, exist_ok=True)
        for old in _c_files(golden_dir):
            (golden_dir / old).unlink()
        for name, data in fresh.items():
            (golden_dir / name).write_bytes(data)
    golden = _c_files(golden_dir)
    stale = sorted(k for k in fresh.keys() | golden.keys() if fresh.get(k) != golden.get(k))
    assert not stale, (f"tests/data/golden/{system} differs from a fresh generation in {stale}; "
                       f"first difference:\n"
                       f"{first_difference(tmp_path / system, golden_dir, stale)}"
                       f"run `pytest --update-golden` and commit the result")


# -- early checks -----------------------------------------------------------------------------
@pytest.mark.parametrize("key", ["theta", "base_map", "robot", "actuators"])
def test_bad_metadata_is_rejected_early(toy, key):
    meta = toy.metadata()
    if key == "theta":
        meta.theta = meta.theta[:-1]
    elif key == "base_map":
        meta.base_map[0] = meta.base_map[0][:3]
    elif key == "actuators":
        meta.actuators = [2, 0]
    else:
        meta.robot = "other"
    with pytest.raises(ValueError, match=key):
        pipeline.check_metadata(meta, "toy2")


def test_metadata_must_be_a_record(toy):
    with pytest.raises(ValueError, match="PackageMetadata"):
        pipeline.check_metadata(toy.metadata().as_dict(), "toy2")


def test_metadata_must_be_json(toy):
    meta = toy.metadata()
    meta.gravity = [float("nan"), 0.0, 0.0]
    with pytest.raises(ValueError, match="JSON"):
        pipeline.check_metadata(meta, "toy2")


@pytest.mark.parametrize("name", ["2dof", "int", "my-robot", ""])
def test_bad_robot_names_are_rejected(name):
    with pytest.raises(ValueError, match="robot name"):
        emit.check_identifier(name, "robot name")


def test_spec_shape_mismatch_is_rejected(toy):
    specs = toy.function_specs()
    bad = specs[0]
    bad.outputs = [type(bad.outputs[0])("T", (3, 4), "", "")]
    with pytest.raises(ValueError, match="do not match"):
        emit.casadi_functions("toy2", [bad])


def test_duplicate_functions_are_rejected(toy):
    specs = toy.function_specs()
    with pytest.raises(ValueError, match="twice"):
        emit.casadi_functions("toy2", [specs[0], specs[0]])


def test_header_comment_styles():
    assert render.header_comment("a.c", "t.j2") == "/* generated from t.j2, do not edit */\n"
    assert render.header_comment("x/__init__.py", "t") == "# generated from t, do not edit\n"
    assert render.header_comment("Makefile", "t").startswith("# ")
    assert render.header_comment("README.md", "t").startswith("<!-- ")
    with pytest.raises(ValueError):
        render.header_comment("data.bin", "t")


def test_c_double_round_trips():
    for x in (0.1, -1e-300, 1.0, 2.0 / 3.0, 123456789.0, 5e-324):
        assert float(render.c_double(x)) == x
    assert render.c_double(1) == "1.0"
    with pytest.raises(ValueError):
        render.c_double(float("inf"))


# -- command line -----------------------------------------------------------------------------
def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "codegen", *args], cwd=ROOT,
                          capture_output=True, text=True, **kw)


def test_cli_bad_robot_name_exits_2_without_traceback():
    proc = _cli("gen", "no_such_robot_xyz")
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert "no_such_robot_xyz" in proc.stderr
    assert len(proc.stderr.strip().split("\n\n")) == 1  # one paragraph


def test_cli_bad_description_file_exits_2(tmp_path):
    bad = tmp_path / "broken.yaml"
    bad.write_text("joints: [\n")
    proc = _cli("gen", str(bad), "--out", str(tmp_path / "out"))
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "out").exists()


def test_cli_generates_planar3_with_stage_timings(tmp_path):
    out = tmp_path / "planar3"
    proc = _cli("gen", "planar3", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    for stage in ("derive", "specs", "casadi", "C", "render", "compile check"):
        assert f"codegen: {stage} " in proc.stderr
    assert (out / "planar3.h").is_file() and (out / "build" / "libplanar3.so").is_file()
    assert proc.stdout == ""
