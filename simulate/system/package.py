"""The generated package of a cooperating system, found or generated once into a cache.

A cooperative run evaluates the controller (``CooperativeController``, compiled C) and, on the
task-space plant, the model functions of the system's generated package. Only ``planar3`` is
committed under ``generated/``, so :func:`system_package` looks in this order:

1. ``generated/<system>`` when it exists, has ``CooperativeController`` and matches the
   description (same ``N_JOINTS`` and ``THETA``): what ``make gen ROBOT=<system>`` wrote;
2. the cache ``<package_cache_root()>/systems/<key>/<system>``, where ``key`` is a digest of the
   system file, its arms' description files, the sources of ``derive/`` and ``codegen/`` and
   the ``runtime/`` folder every package carries (so a code change regenerates);
3. otherwise it generates the package into that cache (a few seconds, with a note on standard
   error) and loads it from there. Nothing is written under ``generated/``.

``$FAILSAFE_DYN_PACKAGE_CACHE`` moves the cache (docs/cooperative.md, "Simulation").
"""

from __future__ import annotations

import hashlib
import sys
import time
from pathlib import Path

import numpy as np

from ..campaign.shipping import package_cache_root
from ..robots import GENERATED_DIR

__all__ = ["system_package", "load_package", "package_key", "cached_package_dir"]

_ROOT = Path(__file__).resolve().parents[2]
#: Source trees whose content enters the cache key: the generator, and ``runtime/``, which a
#: package carries whole.
_SOURCES = ("derive", "codegen", "runtime")
_LOADED: dict = {}


def _hash_file(h, path: Path) -> None:
    data = path.read_bytes()
    h.update(f"{path.name}\0{len(data)}\0".encode())
    h.update(data)


def _source_path(source: str) -> Path:
    """A description's file as shown in messages (relative to the working directory or the
    project)."""
    p = Path(source)
    if p.is_absolute() or p.is_file():
        return p.resolve()
    return _ROOT / p


def package_key(system) -> str:
    """Digest (16 hex digits) of what the system's generated package is made from."""
    h = hashlib.sha256(system.name.encode())
    files = [system.source] + [a.description.source for a in system.arms]
    for f in map(_source_path, files):
        h.update(str(f.name).encode())
        if f.is_file():
            _hash_file(h, f)
    for rel in _SOURCES:
        p = _ROOT / rel
        found = sorted(p.rglob("*")) if p.is_dir() else [p]
        for f in found:
            if f.is_file() and "__pycache__" not in f.parts and f.suffix != ".pyc":
                h.update(f.relative_to(_ROOT).as_posix().encode())
                _hash_file(h, f)
    return h.hexdigest()[:16]


def cached_package_dir(system) -> Path:
    """``<package_cache_root()>/systems/<package_key>/<system>``."""
    return package_cache_root() / "systems" / package_key(system) / system.name


def _fits(mod, system) -> bool:
    return (hasattr(mod, "CooperativeController") and int(mod.N_JOINTS) == system.n_joints
            and np.array_equal(np.asarray(mod.THETA, dtype=float), system.theta))


def load_package(path, system):
    """``(module, directory)`` of the package in ``path`` (loaded once per process).

    Raises
    ------
    LookupError
        No package there, or one that does not match the description.
    """
    import codegen

    path = Path(path)
    key = str(path.resolve())
    if key not in _LOADED:
        if not (path / "__init__.py").is_file():
            raise LookupError(f"{path} is not a generated package (no __init__.py)")
        _LOADED[key] = codegen.load(path)
    if not _fits(_LOADED[key], system):
        raise LookupError(f"{path}: the package does not match {system.source}")
    return _LOADED[key], path


def system_package(system, progress=True):
    """``(module, directory)`` of the system's generated package (module docstring).

    Parameters
    ----------
    system : derive.system.SystemDescription
    progress : bool
        Print a note on standard error when generating.

    Raises
    ------
    LookupError
        The package could not be generated (the message says why).
    """
    committed = GENERATED_DIR / system.name
    if (committed / "__init__.py").is_file():
        try:
            return load_package(committed, system)
        except LookupError:
            pass        # an older generation: use the cache
    out = cached_package_dir(system)
    if not (out / "__init__.py").is_file():
        import derive
        from codegen import pipeline
        if progress:
            print(f"generating the {system.name} package into {out} (once) ...",
                  file=sys.stderr, flush=True)
        t0 = time.perf_counter()
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            pipeline.generate(derive.load(str(_source_path(system.source))), out)
        except Exception as exc:  # noqa: BLE001 - reported as "no package"
            raise LookupError(f"generating the {system.name} package into {out} failed: "
                              f"{exc}") from exc
        if progress:
            print(f"generated {system.name} in {time.perf_counter() - t0:.1f} s",
                  file=sys.stderr, flush=True)
    return load_package(out, system)
