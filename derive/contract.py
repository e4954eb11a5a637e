"""What a model hands to code generation, besides its function specs (derive/program.py).

A model kind (a serial manipulator :class:`derive.arm.model.Model`, a cooperating system, ...)
gives code generation (see ``codegen/model.py`` for the protocol):

- its function specs (:class:`derive.program.FunctionSpec`),
- its controllers, each a :class:`ControllerLaw` (law function specs and parameter table),
- a :class:`PackageMetadata` record, written to the package's ``params.json``,
- its equations as LaTeX and Markdown.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Optional

__all__ = ["ControllerLaw", "PackageMetadata"]


@dataclass(frozen=True)
class ControllerLaw:
    """The law of one generated controller, as data for code generation.

    Attributes
    ----------
    name : str
        Controller name (``"concurrent"``), the key of its code-generation spec
        (``codegen.controllers.CONTROLLERS``).
    parameters : tuple
        Gains and options in struct order (e.g. :data:`derive.arm.law.PARAMETERS`).
    kernels : tuple
        The formulas, in evaluation order (e.g. :data:`derive.arm.law.KERNELS`).
    signals, state, outputs, intermediate : tuple
        Names (and sizes) of the kernels' symbols, see :mod:`derive.arm.law`.
    regressors : tuple of (str, int)
        Model functions the law evaluates between its kernels, with their column counts:
        ``(("regressor", p), ("base_regressor", pb))``.
    step : dict
        ``{output: state or result it is stored to}`` of one discrete step.
    rhs : tuple of str
        Outputs of the continuous-time right-hand side.
    sizes : dict
        ``n``, ``n_act``, ``p``, ``pb``, ``n_max`` (the cooperative law: ``nm``, ``n_c``,
        ``p`` the estimated base parameters, ``p_std``, ``base_columns``).
    actuators : tuple of int
        Actuators per joint.
    joint_of, m_of : tuple of int
        The actuator table (:func:`derive.description.actuator_table`): joint of each
        actuator and the actuator count of that joint, joint-major.
    """

    name: str
    parameters: tuple
    kernels: tuple
    signals: tuple
    state: tuple
    outputs: tuple
    intermediate: tuple
    regressors: tuple
    step: dict
    rhs: tuple
    sizes: dict
    actuators: tuple
    joint_of: tuple
    m_of: tuple


@dataclass
class PackageMetadata:
    """Facts about a model that the generated files state (``params.json``, headers, docs).

    Attributes
    ----------
    robot : str
        Model name, the C prefix.
    n : int
        Joints (generalised coordinates).
    convention : str
        Kinematic convention of the description (``"standard DH"``, ``"URDF"``, ...).
    source : str
        File name of the description.
    joint_names, joint_types : list of str
        ``n`` each, base to tool; types ``"revolute"`` or ``"prismatic"``.
    actuators : list of int
        Actuators per joint, ``n`` entries >= 1.
    gravity : list of float
        Gravity vector in the base frame (m/s^2).
    param_names, param_latex : list of str
        Standard parameters in the order of ``theta`` (p each).
    theta : list of float
        Nominal standard parameters (p).
    base_param_names, base_param_expressions : list of str
        Base parameters (pb each) and their combinations of standard ones.
    base_map : list of list of float
        ``(pb, p)``: ``theta_b = base_map theta``.
    limits : list or dict
        Joint limits as given by the description.
    theta_base : list of float, optional
        Nominal base parameters (pb).
    notes : str, optional
        Free text of the description.
    payload : dict, optional
        The payload bound the description states (``mass_max`` kg, ``reach`` m).
    uncertainty : float, optional
        The relative uncertainty of the nominal link parameters the description states.
    system : dict, optional
        Only for a cooperating system (docs/cooperative.md): ``task``, ``n_task``, ``n_arms``,
        ``arm_joints``, ``arm_robots``, ``rows`` (task rows of a twist), ``object_pose``,
        ``q0`` (IK seed, ``n`` entries), ``max_failures``.
    """

    robot: str
    n: int
    convention: str
    source: str
    joint_names: list
    joint_types: list
    actuators: list
    gravity: list
    param_names: list
    param_latex: list
    theta: list
    base_param_names: list
    base_map: list
    base_param_expressions: list
    limits: object
    theta_base: Optional[list] = None
    notes: Optional[str] = field(default=None)
    system: Optional[dict] = field(default=None)
    payload: Optional[dict] = field(default=None)
    uncertainty: Optional[float] = field(default=None)

    def as_dict(self) -> dict:
        """The record as a JSON-able dict (optional fields left out when unset)."""
        d = dataclasses.asdict(self)
        return {k: v for k, v in d.items()
                if v is not None or k not in ("theta_base", "notes", "system", "payload",
                                                   "uncertainty")}
