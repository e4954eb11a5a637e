"""Code generation: function specs -> CasADi -> C library + Python package.

Modules: :mod:`~codegen.model` (what a model kind provides), :mod:`~codegen.emit` (CasADi C),
:mod:`~codegen.controllers` (one spec per generated controller), :mod:`~codegen.render`
(Jinja), :mod:`~codegen.pipeline` (``generate(model, out_dir)``), :mod:`~codegen.cli`
(``python -m codegen gen ROBOT``). What a package carries beside its generated files (ctypes
loading, the compiler helpers :mod:`runtime.build`, the controllers' Python classes) is the
project's ``runtime/`` package, copied whole into each package as ``_runtime/``. How to add a model kind or a controller:
docs/algorithms.md, section "Adding a model kind or a controller".
"""

from __future__ import annotations

import hashlib
import importlib.util
import re
import sys
from pathlib import Path

__all__ = ["load"]


def load(path):
    """Import a generated package from any directory and return the module.

    Parameters
    ----------
    path : path-like
        The package directory (holding ``__init__.py``, e.g. ``generated/planar3``).

    Returns
    -------
    module
        A fresh module object on every call (an earlier load of the same directory is
        replaced), registered in ``sys.modules`` under a name unique to the directory.
    """
    path = Path(path).resolve()
    init = path / "__init__.py"
    if not init.is_file():
        raise FileNotFoundError(f"{path} is not a generated package (no __init__.py)")
    tag = hashlib.sha256(str(path).encode()).hexdigest()[:12]
    stem = re.sub(r"\W", "_", path.name)
    name = f"_codegen_loaded_{stem}_{tag}"
    for key in [k for k in sys.modules if k == name or k.startswith(name + ".")]:
        del sys.modules[key]
    spec = importlib.util.spec_from_file_location(name, init,
                                                  submodule_search_locations=[str(path)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(name, None)
        raise
    return module
