"""The one exception type of the simulation package: a scenario that cannot be run.

The command line catches :class:`ScenarioError`, prints its message (which names the scenario file
and the offending field) and exits with status 2, without a traceback.
"""

from __future__ import annotations

from derive.description import InputError

__all__ = ["ScenarioError"]


class ScenarioError(InputError):
    """A scenario (YAML file or in-memory mapping) is malformed or not admissible.

    ``source``, ``field`` (e.g. ``"failures[2].actuator"``) and ``message`` as in
    :class:`derive.description.InputError`.
    """
