"""Symbolic manipulator dynamics: from a DH table or a URDF to D, C, g, Y and base parameters.

Quick start::

    import derive
    model = derive.load("planar3")     # a robot shipped in robots/, or a path to .yaml/.urdf
    model.D, model.C, model.g, model.Y  # sympy matrices
    model.base.names                    # base parameters
    system = derive.load("dual_planar3")  # a cooperating system (robots/README.md)
"""

from .description import DescriptionError, Joint, RobotDescription
from .model import Model

__all__ = ["load", "load_description", "Model", "RobotDescription", "Joint", "DescriptionError"]


def load_description(name_or_path) -> RobotDescription:
    """Load a robot description (see :func:`derive.loaders.load_description`)."""
    from .loaders import load_description as _load

    return _load(name_or_path)


def load(name_or_path):
    """Load a robot or a cooperating system and return its (lazily derived) model.

    Returns
    -------
    Model or SystemModel
        :class:`Model` for a robot description, :class:`~derive.taskspace.SystemModel` for a
        file with an ``arms`` list (:func:`derive.system.is_system_file`).
    """
    from .loaders import resolve_path
    from .system import is_system_file, load_system

    path = resolve_path(name_or_path)
    if is_system_file(path):
        from .taskspace import SystemModel

        return SystemModel(load_system(path))
    return Model(load_description(path))
