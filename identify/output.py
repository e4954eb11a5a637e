"""Writing a result directory without clobbering an earlier one on failure.

Files are written into a fresh temporary directory beside the output directory and moved
into it (one ``os.replace`` per file) only when every file has been written; a failure leaves
the output directory as it was.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

__all__ = ["staged"]


@contextmanager
def staged(out_dir):
    """Context manager yielding a temporary directory (``pathlib.Path``) whose files are
    moved into ``out_dir`` (created if needed) when the block ends without an exception."""
    out = Path(out_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        yield tmp
        out.mkdir(exist_ok=True)
        for f in sorted(tmp.iterdir()):
            os.replace(f, out / f.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
