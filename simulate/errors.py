"""The one exception type of the simulation package: a scenario that cannot be run.

The command line catches :class:`ScenarioError`, prints its message (which names the scenario file
and the offending field) and exits with status 2, without a traceback.
"""

from __future__ import annotations

from derive.description import InputError

__all__ = ["ScenarioError"]


class ScenarioError(InputError):
    """A scenario (YAML file or in-memory mapping) is malformed or not admissible.

    Parameters
    ----------
    source : str
        File the scenario came from (or ``"<memory>"``).
    field : str
        Dotted path of the offending field, e.g. ``"failures[2].actuator"``.
    message : str
        What is wrong, in one sentence, with the offending value.
    """
