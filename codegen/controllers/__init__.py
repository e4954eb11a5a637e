"""Generated controllers: one :class:`ControllerSpec` per controller, looked up by law name.

A model lists its controllers as :class:`derive.contract.ControllerLaw` records (the law's
function specs and parameter table, defined in derive/); the pipeline generates the law
functions like any other function and renders, for each law, the files of the spec registered
here under the law's name. Adding a controller: define its law in derive/, write its templates
and Python runtime here, add a :class:`ControllerSpec` to :data:`CONTROLLERS`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .concurrent import concurrent_context
from .cooperative import cooperative_context

__all__ = ["ControllerSpec", "CONTROLLERS", "controller_spec"]


@dataclass(frozen=True)
class ControllerSpec:
    """Code-generation side of one controller.

    Attributes
    ----------
    name : str
        The law's name (``ControllerLaw.name``).
    templates : tuple of (str, str)
        ``(template, output file pattern)``; patterns take ``{robot}``. Rendered with the
        package context plus ``ctl`` (this controller's context).
    context : callable
        ``context(law, robot) -> dict``, the ``ctl`` of the templates; must contain
        ``py_config`` (plain data the Python class is built from).
    c_sources : tuple of str
        Output patterns of the C files to compile into the library.
    runtime : str or None
        Module of the project's ``runtime/`` that defines the Python class (``"concurrent"``;
        ``None``: a C-only controller, no Python class).
    module : str
        The same module as the package imports it (``"_runtime.concurrent"``); it defines
        ``make_controller_class(library, config, theta_nominal, base_map, package)``
        (``package``: the generated package's module, whose functions the class may call).
    class_name : str
        Name of the class in the package namespace.
    readme : str or None
        Template of the controller's README section (included by the package README).
    doc : str
        One line for the package's ``__init__.py``.
    summary : str
        What the rendered C files hold, for the package README's file table.
    """

    name: str
    templates: tuple
    context: Callable
    c_sources: tuple
    runtime: str
    module: str
    class_name: str
    readme: str
    doc: str
    summary: str


CONCURRENT = ControllerSpec(
    name="concurrent",
    templates=(("c/concurrent.h.j2", "{robot}_concurrent.h"),
               ("c/concurrent.c.j2", "{robot}_concurrent.c")),
    context=concurrent_context,
    c_sources=("{robot}_concurrent.c",),
    runtime="concurrent",
    module="_runtime.concurrent",
    class_name="ConcurrentController",
    readme="docs/concurrent.md.j2",
    doc="Adaptive failure-compensation controller of the concurrently actuated joints "
        "(see {robot}_concurrent.h); u = ctrl.step(q, qd, q_ref, qd_ref, qdd_ref).",
    summary="adaptive failure-compensation controller of the concurrently actuated joints "
            "(state struct and glue; the law is in the generated functions)",
)

COOPERATIVE = ControllerSpec(
    name="cooperative",
    templates=(("c/cooperative.h.j2", "{robot}_cooperative.h"),
               ("c/cooperative.c.j2", "{robot}_cooperative.c")),
    context=cooperative_context,
    c_sources=("{robot}_cooperative.c",),
    runtime="cooperative",
    module="_runtime.cooperative",
    class_name="CooperativeController",
    readme="docs/cooperative.md.j2",
    doc="Adaptive failure-pattern controller of the arms holding the object (see "
        "{robot}_cooperative.h); u = ctrl.step(xc, xcd, q, xc_ref, xcd_ref, xcdd_ref).",
    summary="adaptive failure-pattern controller of the cooperating arms (state struct and "
            "loops; the law's formulas printed from derive/system/law.py)",
)

#: Controller specs by law name.
CONTROLLERS = {c.name: c for c in (CONCURRENT, COOPERATIVE)}


def controller_spec(name: str) -> ControllerSpec:
    """The spec of a law's controller; ``ValueError`` if no controller of that name exists."""
    try:
        return CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"no generated controller {name!r} (known: {sorted(CONTROLLERS)})") \
            from None
