"""Scenario files: what to simulate, read from YAML and checked field by field.

Schema (every key but ``robot`` optional; defaults in brackets)::

    name: planar3_default        # [file stem] output folder name
    robot: planar3
    duration: 15.0               # s [10]
    control_rate: 1000           # Hz [1000]
    substeps: 4                  # RK4 steps per control period [4]
    controller:                  # gains and options (docs/algorithms.md); a key left out
                                 # takes the robot's default (docs/controller_defaults.md),
                                 # an explicit null switches an option off
      lam: 20                    # 1/s, scalar or one per joint
      K: 100                     # scalar or one per actuator (joint-major)
      Gamma: 300                 # scalar, per parameter (p), or one per actuator
      gamma: 3000                # scalar or one per actuator
      theta_bounds: null         # [lo, hi] projection box (scalars or per parameter)
      p_bounds: null             # [lo, hi], independent of theta_bounds
      sigma: 0.0
      deadzone: 0.0              # rad/s on r
      u_max: null                # N m, torque saturation, scalar or one per actuator
      step_limit: 0.4            # cap of the sampled update's step ratio (null: off)
      vd_delay: 1.0              # last step's velocity error in vd (0 or null: off)
      failure_basis: {constant: true, frequencies: [6.0]}   # rad/s: f(t) = 1, sin 6t, cos 6t
                                 #   (the general failure model) [the constant alone]
    noise:                       # measurement noise, see simulate.noise [none]
      q: 1.0e-5                  # rad, standard deviation on q
      qd: 1.0e-3                 # rad/s, on q_dot
      quantum: 0.0               # rad, encoder resolution (0: none)
      seed: 0
    true_parameters:             # the plant's theta [nominal]
      scale: 1.0                 # base = scale * nominal, or
      values: [...]              # explicit vector (p); then structural error, if any
      payload: {mass: 1.5, com: [0.1, 0.05, 0.0], inertia: [..]}   # kg, m (last link's
                                 #   frame), kg m^2 about its COM (simulate.model_error)
      links: {2: {mass: 1.12}}   # link 2's mass (with m c and I) times 1.12
    initial_estimate:            # the controller's theta0, relative to the base
      scale: 0.7                 # theta0 = scale * base (1.0: the description's values), or
      random: 0.3                # theta0 = base * (1 + U(-0.3, 0.3)) ...
      seed: 1                    # ... with this seed
    trajectory: {type: sines, offsets, amplitudes, frequencies, phases} | {type: csv, file}
    initial_error: [0.0, ...]    # rad, added to q_ref(0) [zero]
    failures:                    # see simulate.failures.parse_failures
      - {joint: 1, actuator: 1, time: 2.0, mode: stuck, value: 8.0}
      - {joint: 2, actuator: 1, time: 1.0, mode: stuck, value: 5.0,
         profile: {frequencies: [6.0], sin: [2.0], cos: [0.0]}}   # + 2 sin(6 t) N m
    metrics: {threshold: 1e-3, final_window: 2.0, target: 1e-3}
    comparison: true             # also run the FixedController [true]
    backends: {plant: auto, regressor: auto}   # see simulate.robots
    plant: model                 # model [model]: the robot's dynamics from the backends
                                 #   above; mujoco: MuJoCo reading the robot's MJCF or URDF
                                 #   file or DH table (simulate.arm.mujoco_plant;
                                 #   true_parameters: payload and links only)
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from typing import Optional

from runtime.failure_basis import parse_failure_basis

from ..errors import ScenarioError
from ..failures import parse_failures
from ..noise import MeasurementNoise
from ..scenario_fields import (COMMON_KEYS, common_fields, controller_field,
                               default_scenario_path, header_fields, mapping_field, read_yaml,
                               resolve_parameters)

__all__ = ["Scenario", "load_scenario", "scenario_from_dict", "default_scenario_path",
           "resolve_parameters", "with_plant", "PLANTS"]

_TOP = COMMON_KEYS | {"backends", "plant"}
#: Values of the scenario key ``plant``.
PLANTS = ("model", "mujoco")
_CONTROLLER = {"lam", "K", "Gamma", "gamma", "theta_bounds", "p_bounds", "sigma", "leak",
               "deadzone", "u_max", "step_limit", "vd_delay", "e_limit",
               "adapt_limit", "failure_basis"}


@dataclass
class Scenario:
    """A checked scenario.

    Attributes
    ----------
    name, robot, source : str
    duration, dt : float
        s.
    substeps : int
    controller : dict
        Keyword arguments for the controller (gains as given).
    true_parameters, initial_estimate, trajectory, metrics, backends : dict
    plant : {"model", "mujoco"}
        What integrates the arm: its dynamics from ``backends``, or MuJoCo.
    initial_error : list or None
    failures_spec : list
        Raw failure entries; :meth:`failures` checks them against the robot.
    comparison : bool
    noise : MeasurementNoise or None
        What the controller reads (``None``: the true state).
    base_dir : str
        Directory of the scenario file (relative CSV paths).
    """

    name: str
    robot: str
    source: str
    duration: float
    dt: float
    substeps: int
    controller: dict
    true_parameters: dict
    initial_estimate: dict
    trajectory: dict
    initial_error: Optional[list]
    failures_spec: list
    metrics: dict
    comparison: bool
    backends: dict
    noise: Optional[MeasurementNoise] = None
    base_dir: str = "."
    plant: str = "model"

    def failures(self, actuators) -> list:
        """Failure events checked against the robot's ``(m_1, ..., m_n)``."""
        return parse_failures(self.failures_spec, actuators, self.source, "failures")


def scenario_from_dict(doc, source: str = "<memory>", base_dir: str = ".") -> Scenario:
    """Check a scenario mapping and return a :class:`Scenario`.

    Raises
    ------
    ScenarioError
        Naming ``source`` and the offending field.
    """
    robot, name, rate, sub = header_fields(doc, source, _TOP)
    # a Gamma matrix may have zero or negative off-diagonal entries
    ctrl = controller_field(doc, source, _CONTROLLER, ("lam", "K", "Gamma", "gamma"),
                            matrix_ok=("Gamma",))
    if ctrl.get("failure_basis") is not None:
        try:
            ctrl["failure_basis"] = parse_failure_basis(ctrl["failure_basis"]).as_dict()
        except (TypeError, ValueError) as exc:
            raise ScenarioError(source, "controller.failure_basis", str(exc)) from None
    common = common_fields(doc, source)
    backends = mapping_field(doc, "backends", source)
    from ..robots import BACKENDS
    for key, val in backends.items():
        if key not in ("plant", "regressor") or val not in BACKENDS:
            raise ScenarioError(source, f"backends.{key}",
                                f"{val!r}: expected plant/regressor in {BACKENDS}")
    sc = Scenario(name=str(name), robot=robot, source=source, dt=1.0 / rate, substeps=sub,
                  controller=ctrl, backends=backends, base_dir=base_dir, **common)
    return with_plant(sc, doc.get("plant", "model"))


def with_plant(sc: Scenario, plant: str) -> Scenario:
    """``sc`` with ``plant`` (``"model"`` or ``"mujoco"``), checked.

    Raises
    ------
    ScenarioError
        For another value, and for ``mujoco`` with ``true_parameters`` ``scale`` other than 1
        or ``values`` (MuJoCo's plant is the robot as MuJoCo reads it; a ``payload`` and
        ``links`` factors are added to it as bodies, simulate/arm/mujoco_plant.py).
    """
    if plant not in PLANTS:
        raise ScenarioError(sc.source, "plant", f"{plant!r}: expected one of {PLANTS}")
    tp = sc.true_parameters
    if plant == "mujoco" and (set(tp) - {"scale", "payload", "links"}
                              or tp.get("scale", 1.0) != 1.0):
        raise ScenarioError(sc.source, "true_parameters", "with plant: mujoco the plant is "
                            "the robot as MuJoCo reads it, changed only by a payload or link "
                            "mass factors (added bodies); remove scale and values")
    return replace(sc, plant=plant)


def load_scenario(path: str) -> Scenario:
    """Read and check a single-arm scenario YAML file."""
    return scenario_from_dict(read_yaml(path), source=path,
                              base_dir=os.path.dirname(os.path.abspath(path)))
