"""Symbolic manipulator dynamics: from a DH table or a URDF to D, C, g, Y and base parameters.

Quick start::

    import derive
    model = derive.load("planar3")     # a robot shipped in robots/, or a path to .yaml/.urdf
    model.D, model.C, model.g, model.Y  # sympy matrices
    model.base.names                    # base parameters
    system = derive.load("dual_planar3")  # a cooperating system (robots/README.md)

Two model kinds (docs/naming.md): ``arm``, one serial manipulator (:mod:`derive.arm`), and
``system``, several arms rigidly holding one object (:mod:`derive.system`). Where both kinds
need a module of their own it sits in ``arm/`` and ``system/``; what they share is here:

Modules
-------
sources
    Files in: YAML with line numbers, robot names and paths, :class:`~derive.sources.LoadOptions`,
    :func:`~derive.sources.is_system_file` (which kind a file is). Imports no reader.
description
    :class:`RobotDescription`, :class:`Joint`, the input errors, rotation helpers, the actuator
    table.
schema
    JSON schemas of the description files.
checks
    Exact numbers, safe expressions, identifier and physical checks of the readers.
names
    The identifier rule shared with codegen/.
angles
    Snapping near-right angles to exact multiples of pi/2.
symbols
    The sympy symbols of a model.
spatial, kinematics, dynamics
    Spatial algebra, the kinematic chain and the Newton-Euler recursions as straight-line
    programs.
program
    Straight-line programs and the :class:`~derive.program.FunctionSpec` handed to codegen/.
base_params
    Base parameters (numeric rank search, leaders, regrouping).
contract
    What a model hands code generation: :class:`~derive.contract.ControllerLaw`,
    :class:`~derive.contract.PackageMetadata`.
law
    Building blocks of the two controller laws (parameter records, symbols, box bounds).
latex
    LaTeX pieces shared by both renderings.
arm
    The single arm: readers (``dh``, ``urdf``, ``xacro``, ``description``), ``model``,
    ``specs``, ``latex``, ``law`` (the concurrent controller).
system
    The cooperating system: ``description`` (reader), ``ik``, ``model``, ``programs``,
    ``display``, ``specs``, ``latex``, ``law`` (the cooperative controller).

:func:`load` is the one dispatch that knows both kinds; it sits above both readers.
"""

from .description import DescriptionError, Joint, RobotDescription
from .arm.model import Model

__all__ = ["load", "load_description", "Model", "RobotDescription", "Joint", "DescriptionError"]


def load_description(name_or_path, options=None) -> RobotDescription:
    """Load a robot description (see :func:`derive.arm.description.load_description`).

    ``options`` is a :class:`derive.sources.LoadOptions` (default none).
    """
    from .arm.description import load_description as _load

    return _load(name_or_path, options)


def load(name_or_path, options=None):
    """Load a robot or a cooperating system and return its (lazily derived) model.

    ``options`` (a :class:`derive.sources.LoadOptions`) applies to a single robot only.

    Returns
    -------
    Model or SystemModel
        :class:`Model` for a robot description, :class:`~derive.system.model.SystemModel` for a
        file with an ``arms`` list (:func:`derive.sources.is_system_file`).
    """
    from .sources import is_system_file, resolve_path
    from .system.description import load_system

    path = resolve_path(name_or_path)
    if is_system_file(path):
        from .system.model import SystemModel

        return SystemModel(load_system(path))
    return Model(load_description(path, options))
