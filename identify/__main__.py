"""``python -m identify``: see :mod:`identify.cli`."""

import sys

from .cli import main

sys.exit(main())
