"""Where a cooperative run's generated package comes from (simulate/system/package.py)."""

from pathlib import Path

import pytest

from derive.system import load_system
from simulate.system import package as coop_package
from simulate.robots import GENERATED_DIR

ROBOTS = Path(__file__).resolve().parents[2] / "robots"


def _system_copy(folder, notes):
    """robots/dual_planar3.yaml in ``folder`` with a comment line, its arms by absolute path."""
    folder.mkdir()
    text = (ROBOTS / "dual_planar3.yaml").read_text()
    text = text.replace("robot: planar3", f"robot: {ROBOTS / 'planar3.yaml'}")
    path = folder / "dual_planar3.yaml"
    path.write_text(f"# {notes}\n" + text)
    return load_system(str(path))


def test_key_follows_the_description_files(tmp_path):
    a, b, c = (_system_copy(tmp_path / d, n) for d, n in (("a", "one"), ("b", "two"),
                                                          ("c", "one")))
    assert coop_package.package_key(a) != coop_package.package_key(b)
    assert coop_package.package_key(a) == coop_package.package_key(c)


def test_generated_once_into_the_cache_never_into_generated(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FAILSAFE_DYN_PACKAGE_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(coop_package, "_LOADED", {})
    s = load_system("dual_planar3")
    before = sorted(p.name for p in GENERATED_DIR.iterdir())
    mod, path = coop_package.system_package(s)
    assert Path(path).is_relative_to(tmp_path / "cache") and (Path(path) / "__init__.py").is_file()
    assert "generating the dual_planar3 package" in capsys.readouterr().err
    assert sorted(p.name for p in GENERATED_DIR.iterdir()) == before
    assert mod.N_JOINTS == 6 and hasattr(mod, "CooperativeController")
    again, path2 = coop_package.system_package(s)
    assert again is mod and path2 == path
    assert "generating" not in capsys.readouterr().err
    monkeypatch.setattr(coop_package, "_LOADED", {})      # a new process: loaded, not generated
    third, path3 = coop_package.system_package(s)
    assert path3 == path and "generating" not in capsys.readouterr().err


def test_a_package_of_another_description_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(coop_package, "_LOADED", {})
    planar3 = GENERATED_DIR / "planar3"
    with pytest.raises(LookupError, match="does not match"):
        coop_package.load_package(planar3, load_system("dual_planar3"))
    with pytest.raises(LookupError, match="not a generated package"):
        coop_package.load_package(tmp_path, load_system("dual_planar3"))
