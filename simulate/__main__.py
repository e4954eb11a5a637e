"""``python -m simulate``: see :mod:`simulate.cli`."""

import sys

from .cli import main

if __name__ == "__main__":  # worker processes spawned by Dask import this module
    sys.exit(main())
