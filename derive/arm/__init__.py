"""The single arm: one serial manipulator, its description readers, model and controller law.

Modules
-------
dh
    Denavit-Hartenberg YAML documents to a :class:`~derive.description.RobotDescription`.
urdf
    URDF files (a serial chain chosen, fixed links merged) to a description.
xacro
    xacro files expanded to URDF without a ROS installation.
description
    The reader of one arm: a name or a path dispatched to ``dh``, ``urdf`` or ``xacro``
    (:func:`load_description`).
model
    :class:`Model`, the lazily derived symbolic dynamics ``D, C, g, Y`` and base parameters.
specs
    The generated functions of an arm (:class:`~derive.program.FunctionSpec` list) and its
    package metadata.
latex
    LaTeX and Markdown renderings of a model.
law
    The concurrent-actuation failure-compensation law (the ``concurrent`` controller).

What the arm shares with the cooperating system (description dataclasses, checks, schema,
names, kinematics and dynamics recursions, programs, the file handling of
:mod:`derive.sources`) sits in :mod:`derive` above.
"""

from derive.sources import LoadOptions
from derive.arm.description import description_from_dict, load_description
from derive.arm.model import Model

__all__ = ["LoadOptions", "load_description", "description_from_dict", "Model"]
