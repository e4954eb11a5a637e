"""The one exception type of the identification stage: input that cannot be used.

The command line catches :class:`IdentifyError`, prints its message (which names the file and
the offending column or field) as one paragraph and exits with status 2, without a traceback,
as ``python -m simulate`` does with :class:`simulate.errors.ScenarioError`.
"""

from __future__ import annotations

from derive.description import InputError

__all__ = ["IdentifyError"]


class IdentifyError(InputError):
    """A data file, identification result or option is malformed or not admissible.

    ``source`` (the file), ``field`` (e.g. the column ``"tau2"``) and ``message`` as in
    :class:`derive.description.InputError`.
    """
