"""xacro files (``*.urdf.xacro``, ``*.xacro``) expanded to URDF without a ROS installation.

The expansion is done by the ``xacro`` library (macros, properties, ``$(arg ...)``, includes,
math). Two ROS look-ups are replaced for the duration of one expansion (docs/urdf.md,
"xacro files"):

- ``$(find pkg)`` becomes the directory of package ``pkg`` found under the ``--package-path``
  directories, in the order given: ``DIR/pkg`` if it exists (a workspace ``src`` or ``share``
  directory), or ``DIR`` itself when its last component is ``pkg``;
- ``package://pkg/rest`` in an include file name becomes ``<that directory>/rest``.

Anything else ROS-specific is left to the library. Mesh file names stay as written (meshes
are ignored by the loaders). The library prints warnings on stderr; they are logged by the
``derive.arm.xacro`` logger at INFO level instead.
"""

from __future__ import annotations

import contextlib
import io
import logging
import re
import threading
from pathlib import Path
from typing import Sequence

from derive.description import DescriptionError

__all__ = ["expand", "find_package"]

log = logging.getLogger(__name__)
_LOCK = threading.Lock()  # the library keeps its state in module globals
_PACKAGE_URL = re.compile(r"^package://([^/]+)/?(.*)$")


def find_package(name: str, package_paths: Sequence, source: str) -> Path:
    """Directory of ROS package ``name`` under ``package_paths`` (see the module docstring).

    Raises
    ------
    DescriptionError
        Naming the package and the directories searched.
    """
    for root in package_paths:
        root = Path(root)
        if (root / name).is_dir():
            return (root / name).resolve()
        if root.name == name and root.is_dir():
            return root.resolve()
    searched = ", ".join(str(p) for p in package_paths) or "none given"
    raise DescriptionError(source, "", f"package {name!r} not found (searched --package-path: "
                                       f"{searched}); add the directory holding it with "
                                       "--package-path DIR")


@contextlib.contextmanager
def _resolver(package_paths, source: str, failures: list):
    import xacro
    from xacro import substitution_args as subst

    def locate(pkg):
        try:
            return find_package(pkg, package_paths, source)
        except DescriptionError as err:  # the library wraps it; re-raised by expand()
            failures.append(err)
            raise

    def eval_find(pkg):
        return str(locate(pkg))

    def abs_filename(spec):
        m = _PACKAGE_URL.match(spec)
        if m:
            return str(locate(m.group(1)) / m.group(2))
        return saved_abs(spec)

    saved_find, saved_dict = subst._eval_find, subst._eval_dict.get("find")
    saved_abs = xacro.abs_filename_spec
    subst._eval_find = eval_find
    subst._eval_dict["find"] = eval_find
    xacro.abs_filename_spec = abs_filename
    try:
        yield xacro
    finally:
        subst._eval_find, xacro.abs_filename_spec = saved_find, saved_abs
        subst._eval_dict["find"] = saved_dict


def _message(exc: BaseException) -> str:
    """One line from whatever the library raised (it wraps its causes)."""
    text = " ".join(str(exc).split())
    return text or type(exc).__name__


def expand(path: Path, source: str, package_paths: Sequence = (),
           mappings: dict | None = None) -> bytes:
    """The URDF document a xacro file expands to (UTF-8 bytes).

    Parameters
    ----------
    path : Path
        The ``.xacro`` file.
    source : str
        Name of the file in errors.
    package_paths : sequence of path-like
        Directories searched for ``$(find pkg)`` and ``package://pkg``.
    mappings : dict, optional
        ``$(arg name)`` values (``name:=value`` on the xacro command line).

    Raises
    ------
    DescriptionError
        For unreadable files, XML errors, unknown packages, undefined properties or macros,
        and any other failure of the expansion, in one line.
    """
    if not Path(path).is_file():
        raise DescriptionError(source, "", f"file {str(path)!r} not found")
    err, failures = io.StringIO(), []
    with _LOCK, contextlib.redirect_stderr(err), \
            _resolver(package_paths, source, failures) as xacro:
        try:
            doc = xacro.process_file(str(path), mappings=dict(mappings or {}))
            text = doc.toprettyxml(indent="  ")
        except Exception as exc:
            if failures:
                raise failures[0] from None  # the library raises XacroException, ExpatError, NameError...
            raise DescriptionError(source, "", f"xacro expansion failed: {_message(exc)}") \
                from None
    for line in err.getvalue().splitlines():
        if line.strip():
            log.info("%s: xacro: %s", source, line.strip())
    return text.encode("utf-8")
