"""Shipping a generated package with the job: zip bytes, a content digest, unpacking on a worker.

Workers need not share the client's file system. The client packs the package's source files
(everything but ``build/`` and ``__pycache__/``) into a zip held in memory; each worker unpacks it
once into a per-user cache directory named after the digest and checks the unpacked files
against the digest before loading them with :func:`codegen.load` (which compiles the C library
into the unpacked ``build/`` on first use). See ``docs/campaigns.md``, "Workers on other
machines".
"""

from __future__ import annotations

import hashlib
import io
import os
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Package", "tree_digest", "package_cache_root"]

_SKIP_DIRS = {"build", "__pycache__"}


def _files(root: Path) -> list:
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d not in _SKIP_DIRS)
        for name in sorted(filenames):
            if name.endswith((".pyc", ".so", ".o", ".a")):
                continue
            full = Path(dirpath) / name
            out.append((full.relative_to(root).as_posix(), full))
    return sorted(out)


def tree_digest(root) -> str:
    """sha256 (hex) over the package's source files: relative path and content of each.

    Parameters
    ----------
    root : path-like
        Package directory.
    """
    h = hashlib.sha256()
    for rel, full in _files(Path(root)):
        data = full.read_bytes()
        h.update(f"{rel}\0{len(data)}\0".encode())
        h.update(data)
    return h.hexdigest()


def package_cache_root() -> Path:
    """Where workers unpack shipped packages: ``$FAILSAFE_DYN_PACKAGE_CACHE`` or a temp dir."""
    env = os.environ.get("FAILSAFE_DYN_PACKAGE_CACHE")
    if env:
        return Path(env)
    return Path(tempfile.gettempdir()) / f"failsafe-dyn-{os.getuid()}" / "packages"


@dataclass(frozen=True)
class Package:
    """A generated package as bytes.

    Attributes
    ----------
    name : str
        Package (robot) name, e.g. ``"planar3"``; also the unpacked directory's name.
    digest : str
        :func:`tree_digest` of the source directory.
    blob : bytes
        Zip of the source files (fixed timestamps, sorted entries).
    """

    name: str
    digest: str
    blob: bytes

    @classmethod
    def from_dir(cls, path) -> "Package":
        """Pack the package directory ``path`` (its name is the package name)."""
        root = Path(path).resolve()
        if not (root / "__init__.py").is_file():
            raise FileNotFoundError(f"{root} is not a generated package (no __init__.py)")
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
            for rel, full in _files(root):
                info = zipfile.ZipInfo(rel, date_time=(1980, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_DEFLATED
                zf.writestr(info, full.read_bytes())
        return cls(root.name, tree_digest(root), buf.getvalue())

    def unpack(self, root=None) -> Path:
        """Unpack under ``root/<digest>/<name>`` (once) and return that directory.

        An existing directory is reused after its digest is checked. Unpacking goes to a
        temporary sibling first and is renamed into place, so concurrent workers on one machine
        never see a half-written package.

        Raises
        ------
        ValueError
            The unpacked files do not match :attr:`digest` (corrupt blob or tampered cache).
        """
        root = Path(root) if root is not None else package_cache_root()
        home = root / self.digest
        target = home / self.name
        if target.is_dir():
            if tree_digest(target) == self.digest:
                return target
            raise ValueError(f"{target}: cached package does not match digest {self.digest}")
        home.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{self.name}.", dir=home))
        try:
            with zipfile.ZipFile(io.BytesIO(self.blob)) as zf:
                for member in zf.namelist():
                    if member.startswith("/") or ".." in Path(member).parts:
                        raise ValueError(f"package {self.name}: unsafe path {member!r}")
                zf.extractall(tmp)
            got = tree_digest(tmp)
            if got != self.digest:
                raise ValueError(f"package {self.name}: unpacked files have digest {got}, "
                                 f"expected {self.digest}")
            try:
                os.rename(tmp, target)
            except OSError:
                if not target.is_dir():  # lost the race only if the winner is in place
                    raise
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
        return target
