"""Compile a generated package's C sources into a shared library.

Standard library only: the code generator uses it, and every generated package carries it in
its ``_runtime`` so that a package builds itself on first use without the repository.

The library of robot ``r`` is ``build/lib<r>.so`` inside the package, made in one compiler call
from the C sources the package lists (``<r>.c`` with the CasADi functions, ``<r>_api.c`` with
the flat wrappers, and the glue of each generated controller). Next to it,
``lib<r>.so.digest`` holds the SHA-256 of the sources and the compiler flags it was built
from; a library whose digest does not match is stale. The compiler runs through
:func:`subprocess.run` with an argument list (never a shell string); it is ``$CC`` when set,
else ``cc``.
"""

from __future__ import annotations

import hashlib
import os
import shlex
import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["CFLAGS", "LDFLAGS", "CompilerNotFound", "CompileError", "find_compiler",
           "sources", "source_digest", "library_name", "is_current", "build_shared"]

#: Compiler flags of the shared library (also rendered into the generated Makefile).
CFLAGS = ("-O3", "-std=c99", "-fPIC")
#: Link flags of the shared library.
LDFLAGS = ("-shared",)
#: Libraries to link.
LIBS = ("-lm",)


class CompilerNotFound(RuntimeError):
    """No C compiler is available (``$CC`` or ``cc`` not on ``PATH``)."""


class CompileError(RuntimeError):
    """The C compiler failed; ``command`` and ``stderr`` say how."""

    def __init__(self, command, stderr: str):
        self.command = list(command)
        self.stderr = stderr
        tail = "\n".join(stderr.strip().splitlines()[-20:])
        super().__init__(f"C compilation failed: {shlex.join(self.command)}\n{tail}")


def find_compiler(cc=None) -> list:
    """The compiler command as an argument list.

    Parameters
    ----------
    cc : str or sequence of str, optional
        Compiler to use; default ``$CC`` (split like a shell word list) or ``cc``.

    Raises
    ------
    CompilerNotFound
        If the program is not found.
    """
    if cc is None:
        cc = os.environ.get("CC") or "cc"
    words = shlex.split(cc) if isinstance(cc, str) else list(cc)
    if not words:
        raise CompilerNotFound("empty compiler command")
    exe = shutil.which(words[0])
    if exe is None:
        raise CompilerNotFound(f"C compiler {words[0]!r} not found (set CC or install cc)")
    return [exe] + words[1:]


def sources(package_dir, names) -> list:
    """Paths of the package's C sources ``names`` (file names, in compile order)."""
    d = Path(package_dir)
    return [d / name for name in names]


def library_name(robot: str) -> str:
    """File name of the shared library, ``lib<robot>.so``."""
    return f"lib{robot}.so"


def source_digest(package_dir, robot: str, names, flags=CFLAGS) -> str:
    """SHA-256 over the header, the sources ``names`` and the flags (independent of the
    directory)."""
    h = hashlib.sha256()
    d = Path(package_dir)
    for f in [d / f"{robot}.h"] + sources(d, names):
        h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    h.update("\0".join(list(flags) + list(LDFLAGS) + list(LIBS)).encode())
    return h.hexdigest()


def is_current(library: Path, digest: str) -> bool:
    """Whether ``library`` exists and was built from sources with ``digest``."""
    stamp = Path(str(library) + ".digest")
    try:
        return library.is_file() and stamp.read_text().strip() == digest
    except OSError:
        return False


def build_shared(package_dir, robot: str, names, out_dir=None, cc=None, flags=CFLAGS,
                 digest=None) -> Path:
    """Compile ``lib<robot>.so`` (atomically replacing an older one) and stamp its digest.

    Parameters
    ----------
    package_dir : path-like
        Directory holding ``<robot>.h`` and the sources.
    robot : str
        Robot name.
    names : sequence of str
        File names of the C sources, in compile order.
    out_dir : path-like, optional
        Where the library goes; default ``<package_dir>/build``.
    cc : str or sequence of str, optional
        Compiler, see :func:`find_compiler`.
    flags : sequence of str
        Compiler flags.
    digest : str, optional
        Precomputed :func:`source_digest`.

    Returns
    -------
    pathlib.Path
        The library.

    Raises
    ------
    CompilerNotFound, CompileError
    """
    package_dir = Path(package_dir)
    out_dir = Path(out_dir) if out_dir is not None else package_dir / "build"
    compiler = find_compiler(cc)
    digest = digest or source_digest(package_dir, robot, names, flags)
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / library_name(robot)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=out_dir)
    os.close(fd)
    cmd = (compiler + list(flags) + list(LDFLAGS) + ["-I", str(package_dir)]
           + [str(s) for s in sources(package_dir, names)] + ["-o", tmp] + list(LIBS))
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise CompileError(cmd, proc.stderr)
        os.chmod(tmp, 0o755)
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    stamp_tmp = out_dir / f".{target.name}.digest.{os.getpid()}"
    stamp_tmp.write_text(digest + "\n")
    os.replace(stamp_tmp, Path(str(target) + ".digest"))
    return target
