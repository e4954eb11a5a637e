"""Symbolic manipulator dynamics: from a DH table or a URDF to D, C, g, Y and base parameters.

Quick start::

    import derive
    model = derive.load("planar3")     # a robot shipped in robots/, or a path to .yaml/.urdf
    model.D, model.C, model.g, model.Y  # sympy matrices
    model.base.names                    # base parameters
"""

from .description import DescriptionError, Joint, RobotDescription
from .model import Model

__all__ = ["load", "load_description", "Model", "RobotDescription", "Joint", "DescriptionError"]


def load_description(name_or_path, options=None) -> RobotDescription:
    """Load a robot description (see :func:`derive.loaders.load_description`).

    ``options`` is a :class:`derive.loaders.LoadOptions` (default none).
    """
    from .loaders import load_description as _load

    return _load(name_or_path, options)


def load(name_or_path, options=None) -> Model:
    """Load a robot and return its (lazily derived) :class:`Model` (``options`` as above)."""
    return Model(load_description(name_or_path, options))
