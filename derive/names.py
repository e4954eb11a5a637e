"""The identifier rule: one definition of a usable name, for derive/ and codegen/ alike.

A robot name is the prefix of every generated C symbol (``<robot>_inertia``), the name of the
generated Python package and part of every CasADi function name (``<robot>_inertia_casadi``);
function and argument names are joined to it with one underscore. A name is usable in all of
these places at once when (docs/urdf.md, "Names"):

- it starts with an ASCII letter and holds only ASCII letters, digits and underscores;
- no two underscores are adjacent and it does not end with one (joined names such as
  ``<robot>_<fn>`` then never hold ``__``, which C reserves and CasADi refuses);
- it is neither a C keyword (C99 to C23), nor a Python keyword, nor a reserved name
  (:data:`RESERVED`: ``casadi`` would clash with the CasADi helpers of the generated C).

:func:`check_identifier` enforces the rule, :func:`sanitize` turns any text into a name that
obeys it (``"2dof_planar"`` gives ``"robot_2dof_planar"``, ``"my-arm 2"`` gives ``"my_arm_2"``).
"""

from __future__ import annotations

import keyword
import re

__all__ = ["IDENTIFIER", "C_KEYWORDS", "RESERVED", "identifier_problem", "is_identifier",
           "check_identifier", "sanitize"]

#: Regular expression of a usable name (JSON-schema compatible: no look-arounds).
IDENTIFIER = re.compile(r"^[A-Za-z](?:_?[A-Za-z0-9])*$")

#: Keywords of C99, C11 and C23 (including the spellings C23 made keywords).
C_KEYWORDS = frozenset("""auto break case char const continue default do double else enum
extern float for goto if inline int long register restrict return short signed sizeof static
struct switch typedef union unsigned void volatile while _Alignas _Alignof _Atomic _Bool
_Complex _Generic _Imaginary _Noreturn _Static_assert _Thread_local alignas alignof bool
constexpr false nullptr static_assert thread_local true typeof typeof_unqual""".split())

#: Names that obey the pattern but would clash with generated or library symbols.
RESERVED = frozenset({"casadi"})


def identifier_problem(name) -> str | None:
    """Why ``name`` is not a usable identifier (one clause), or ``None`` when it is."""
    if not isinstance(name, str):
        return f"it is a {type(name).__name__}, not a string"
    if not name:
        return "it is empty"
    if not name[0].isascii() or not name[0].isalpha():
        return "it must start with a letter"
    bad = sorted({c for c in name if not (c.isascii() and (c.isalnum() or c == "_"))})
    if bad:
        return f"it holds {', '.join(repr(c) for c in bad)} (only letters, digits and _)"
    if "__" in name:
        return "it holds a double underscore"
    if name.endswith("_"):
        return "it ends with an underscore"
    if name in C_KEYWORDS:
        return "it is a C keyword"
    if keyword.iskeyword(name):
        return "it is a Python keyword"
    if name in RESERVED:
        return "it is reserved (it clashes with generated symbols)"
    return None


def is_identifier(name) -> bool:
    """``True`` if ``name`` obeys the identifier rule of the module docstring."""
    return identifier_problem(name) is None


def check_identifier(name, what: str = "name") -> str:
    """``name`` itself if usable, else ``ValueError`` saying why and what would do instead.

    Parameters
    ----------
    name : str
        Candidate name.
    what : str
        What the name is, for the message (``"robot name"``, ``"function name"``).
    """
    problem = identifier_problem(name)
    if problem is not None:
        hint = f"; {sanitize(name)!r} would do" if isinstance(name, str) else ""
        raise ValueError(f"{what} {name!r} is not usable as an identifier: {problem}{hint}")
    return name


def sanitize(text, prefix: str = "robot") -> str:
    """The nearest usable identifier to ``text``.

    Every run of characters other than letters and digits becomes one underscore, leading and
    trailing underscores are dropped, a name starting with a digit (or empty) gets ``prefix``
    in front, and a keyword or reserved name gets ``_<prefix>`` appended.

    Parameters
    ----------
    text : str
        Any text (a URDF robot name, a file stem).
    prefix : str
        A usable identifier naming the kind of thing (``"robot"``, ``"joint"``).

    Returns
    -------
    str
        ``text`` unchanged when it already obeys the rule.
    """
    text = str(text)
    if is_identifier(text):
        return text
    name = re.sub(r"[^A-Za-z0-9]+", "_", text).strip("_")
    if not name or not name[0].isalpha():
        name = f"{prefix}_{name}" if name else prefix
    if not is_identifier(name):  # a keyword or reserved name
        name = f"{name}_{prefix}"
    return name
