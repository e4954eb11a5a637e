"""Jinja rendering of the generated files.

One environment for every template: ``StrictUndefined`` (a missing variable is an error, not an
empty string), ``trim_blocks``, ``lstrip_blocks``, ``keep_trailing_newline``. Every rendered
file starts with a one-line "generated from <template>, do not edit" comment in the comment
syntax of its output type; the templates do not repeat it.

Templates get plain data (strings, numbers, lists, dicts) prepared by :mod:`codegen.pipeline`,
plus the filters below for C literals; all defaults and all branching on the model live in
Python.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path, PurePosixPath

import jinja2

__all__ = ["TEMPLATE_DIR", "environment", "render", "header_comment", "c_double",
           "c_string"]

#: Directory of the Jinja templates (``c/``, ``python/``, ``docs/``).
TEMPLATE_DIR = Path(__file__).resolve().parent / "templates"

# output suffix (or exact name) -> (comment opener, comment closer)
_COMMENTS = {
    ".h": ("/* ", " */"),
    ".c": ("/* ", " */"),
    ".py": ("# ", ""),
    ".txt": ("# ", ""),
    ".cmake": ("# ", ""),
    "Makefile": ("# ", ""),
    ".md": ("<!-- ", " -->"),
    ".tex": ("% ", ""),
}


def header_comment(output_name: str, source: str) -> str:
    """The first line of a generated file: ``generated from <source>, do not edit``.

    Parameters
    ----------
    output_name : str
        File name of the output, used to pick the comment syntax (``.c``, ``.py``, ...).
    source : str
        Template path relative to the template directory, or another stable description.

    Raises
    ------
    ValueError
        If the output type has no known comment syntax.
    """
    name = PurePosixPath(output_name).name
    key = name if name in _COMMENTS else PurePosixPath(name).suffix
    if key not in _COMMENTS:
        raise ValueError(f"no comment syntax known for generated file {output_name!r}")
    opener, closer = _COMMENTS[key]
    return f"{opener}generated from {source}, do not edit{closer}\n"


def c_double(x) -> str:
    """A C double literal that round-trips exactly (``repr`` of the Python float)."""
    r = repr(float(x))
    if r in ("inf", "-inf", "nan"):
        raise ValueError(f"cannot write {r} as a C literal")
    return r if ("." in r or "e" in r) else r + ".0"


def c_string(s: str) -> str:
    """A C string literal (ASCII, quotes and backslashes escaped)."""
    s = str(s)
    if not s.isascii():
        raise ValueError(f"C string {s!r} is not ASCII")
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _docstring_safe(s: str) -> str:
    """Text for inside a Python triple-quoted docstring (backslashes and quotes escaped)."""
    return str(s).replace("\\", "\\\\").replace('"""', '\\"\\"\\"')


def _py_string(s: str) -> str:
    """A double-quoted Python string literal (JSON escaping is valid Python)."""
    return json.dumps(str(s))


def _comment_safe(s: str) -> str:
    """Text for inside a C block comment: no ``*/``, single spaces."""
    return " ".join(str(s).replace("*/", "* /").split())


@functools.lru_cache(maxsize=None)
def environment() -> jinja2.Environment:
    """The shared Jinja environment (cached)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["c_double"] = c_double
    env.filters["c_string"] = c_string
    env.filters["comment_safe"] = _comment_safe
    env.filters["docstring_safe"] = _docstring_safe
    env.filters["pyrepr"] = repr
    env.filters["pystr"] = _py_string
    return env


def render(template: str, output_name: str, **context) -> str:
    """Render one template to text, header comment first.

    Parameters
    ----------
    template : str
        Path relative to :data:`TEMPLATE_DIR`, e.g. ``"c/robot.h.j2"``.
    output_name : str
        Name of the file the text is for (picks the comment syntax).
    **context
        Template variables.

    Returns
    -------
    str
        Rendered text, ending in exactly one newline.
    """
    text = environment().get_template(template).render(**context)
    return header_comment(output_name, f"codegen/templates/{template}") + text.rstrip("\n") + "\n"
