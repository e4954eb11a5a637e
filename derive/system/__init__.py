"""The cooperating system: several arms rigidly holding one object, in task space.

Modules
-------
description
    The reader of a system file (:func:`load_system`) and :class:`SystemDescription`.
ik
    Numeric kinematics of mounted arms: object frame, tool pose, inverse kinematics.
model
    :class:`SystemModel`, the symbolic task-space terms ``E_i, D, C, g, Y_x`` and their base
    parameters.
programs
    The straight-line programs of the task-space terms (unrolled ``LDL^T`` solves).
display
    Closed-form ``E_i`` and totals of planar systems, for display only.
specs
    The generated functions of a system and its package metadata.
latex
    LaTeX and Markdown renderings of a system's model.
law
    The cooperative failure-compensation law (the ``cooperative`` controller).

Each arm of a system is read and modelled by :mod:`derive.arm`; what both kinds share sits in
:mod:`derive` above.
"""

from derive.sources import is_system_file
from derive.system.description import (ArmMount, SystemDescription, SystemDescriptionError,
                                       load_system, system_from_dict)
from derive.system.model import SystemModel

__all__ = ["ArmMount", "SystemDescription", "SystemDescriptionError", "SystemModel",
           "is_system_file", "load_system", "system_from_dict"]
