"""The seams of code generation: a model kind is a protocol, a controller a spec.

A second model kind (the toy, which is not a ``derive.Model``) and a second controller (a
C-only probe, registered from here with its own template) go through the unchanged pipeline:
their files are rendered, listed as C sources, compiled into the library and callable.
"""

from __future__ import annotations

import ctypes
import dataclasses
import shutil

import jinja2
import pytest

import derive
from codegen import controllers, pipeline, render
from codegen.model import GeneratableModel
from tests.codegen.toy_model import toy_model

CC = shutil.which("cc")

_PROBE_C = """#include "{{ robot }}.h"
/* joints times actuators of the first joint, from the probe's own context */
int {{ robot }}_probe_answer(void) { return {{ ctl.answer }}; }
"""


@pytest.mark.parametrize("name, law", [("planar3", "concurrent"), ("dual_planar3", "cooperative")])
def test_both_model_kinds_satisfy_the_protocol(name, law):
    """The arm (``derive.arm.model.Model``) and the system (``derive.system.model.SystemModel``)
    each give what the pipeline takes: valid metadata of their own name, named function specs,
    and a controller law the pipeline has a spec for."""
    from codegen.model import check_metadata
    from derive.arm.model import Model
    from derive.system.model import SystemModel

    model = derive.load(name)
    assert isinstance(model, SystemModel if law == "cooperative" else Model)
    assert isinstance(model, GeneratableModel)
    meta = check_metadata(model.metadata(), model.name)
    assert meta["robot"] == name == model.name
    names = [f.name for f in model.function_specs()]
    assert len(names) == len(set(names))
    assert ("task_inertia" if law == "cooperative" else "inertia") in names
    assert [c.name for c in model.controller_laws()] == [law]
    assert controllers.controller_spec(law).class_name in ("ConcurrentController",
                                                            "CooperativeController")


def test_the_toy_kind_and_a_non_model():
    assert isinstance(toy_model(), GeneratableModel)
    assert not isinstance(object(), GeneratableModel)


@dataclasses.dataclass(frozen=True)
class _ProbeLaw:
    name: str = "probe"
    actuators: tuple = (2, 1)


class _ToyWithProbe:
    """The toy model with one more controller: delegation, no subclassing of derive."""

    def __init__(self):
        self._toy = toy_model()
        self.name = self._toy.name

    def function_specs(self):
        return self._toy.function_specs()

    def controller_laws(self):
        return list(self._toy.controller_laws()) + [_ProbeLaw()]

    def metadata(self):
        return self._toy.metadata()

    def latex_tex(self):
        return self._toy.latex_tex()

    def latex_markdown(self):
        return self._toy.latex_markdown()


@pytest.fixture
def probe_registered(monkeypatch, tmp_path):
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "probe.c.j2").write_text(_PROBE_C)
    env = render.environment()
    probe_env = env.overlay(loader=jinja2.ChoiceLoader([env.loader,
                                                        jinja2.FileSystemLoader(tmp_path)]))
    monkeypatch.setattr(render, "environment", lambda: probe_env)
    spec = controllers.ControllerSpec(
        name="probe", templates=(("c/probe.c.j2", "{robot}_probe.c"),),
        context=lambda law, robot: {"answer": len(law.actuators) * law.actuators[0]},
        c_sources=("{robot}_probe.c",), runtime=None, module="", class_name="", readme=None,
        doc="", summary="a probe controller")
    monkeypatch.setitem(controllers.CONTROLLERS, "probe", spec)
    return spec


def test_a_second_controller_plugs_in_without_changing_the_pipeline(probe_registered,
                                                                    tmp_path):
    out = tmp_path / "pkg" / "toy2"
    files = {f.relative_to(out).as_posix()
             for f in pipeline.generate(_ToyWithProbe(), out, compile_check=False)}
    assert {"toy2_probe.c", "toy2_concurrent.c", "_runtime/concurrent.py"} <= files
    assert "toy2_probe.c" in (out / "Makefile").read_text()
    assert "toy2_probe.c" in (out / "CMakeLists.txt").read_text()
    assert "'toy2_probe.c'" in (out / "__init__.py").read_text()
    assert "a probe controller" in (out / "README.md").read_text()
    if CC is None:
        pytest.skip("no C compiler")
    from runtime import build

    lib = build.build_shared(out, "toy2", pipeline.c_sources(
        "toy2", [controllers.controller_spec(n) for n in ("concurrent", "probe")]))
    assert ctypes.CDLL(str(lib)).toy2_probe_answer() == 4


def test_unknown_controller_is_an_error(tmp_path):
    class NoSuch(_ToyWithProbe):
        def controller_laws(self):
            return [_ProbeLaw(name="no_such_controller")]

    with pytest.raises(ValueError, match="no_such_controller"):
        pipeline.generate(NoSuch(), tmp_path / "toy2", compile_check=False)
    assert not (tmp_path / "toy2").exists()
