"""Symbolic task-space model of a cooperating system (docs/cooperative.md).

>>> import derive
>>> model = derive.load("dual_planar3")   # a system file: SystemModel
"""

from __future__ import annotations

from .system import SystemDescription

__all__ = ["SystemModel"]


class SystemModel:
    """Task-space model of arms holding one object.

    Parameters
    ----------
    desc : SystemDescription
        As loaded by :func:`derive.system.load_system`.
    """

    kind = "system"

    def __init__(self, desc: SystemDescription):
        self.desc = desc
        self.timings: dict = {}

    @property
    def name(self) -> str:
        return self.desc.name

    @property
    def n_c(self) -> int:
        """Task-space dimension."""
        return self.desc.n_c
