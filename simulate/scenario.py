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
    noise:                       # measurement noise, see simulate.noise [none]
      q: 1.0e-5                  # rad, standard deviation on q
      qd: 1.0e-3                 # rad/s, on q_dot
      quantum: 0.0               # rad, encoder resolution (0: none)
      seed: 0
    true_parameters:             # the plant's theta [nominal]
      scale: 1.0                 # theta_true = scale * nominal, or
      values: [...]              # explicit vector (p)
    initial_estimate:            # the controller's theta0
      scale: 0.7                 # theta0 = scale * theta_true, or
      random: 0.3                # theta0 = theta_true * (1 + U(-0.3, 0.3)) ...
      seed: 1                    # ... with this seed
    trajectory: {type: sines, offsets, amplitudes, frequencies, phases} | {type: csv, file}
    initial_error: [0.0, ...]    # rad, added to q_ref(0) [zero]
    failures:                    # see simulate.failures.parse_failures
      - {joint: 1, actuator: 1, time: 2.0, mode: stuck, value: 8.0}
    metrics: {threshold: 1e-3, final_window: 2.0, target: 1e-3}
    comparison: true             # also run the FixedController [true]
    backends: {plant: auto, regressor: auto}   # see simulate.robots
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Optional

import numpy as np
import yaml

from .errors import ScenarioError
from .failures import parse_failures
from .noise import MeasurementNoise

__all__ = ["Scenario", "load_scenario", "scenario_from_dict", "default_scenario_path",
           "resolve_parameters"]

_TOP = {"name", "robot", "duration", "control_rate", "substeps", "controller",
        "true_parameters", "initial_estimate", "trajectory", "initial_error", "failures",
        "metrics", "comparison", "backends", "description", "noise"}
_CONTROLLER = {"lam", "K", "Gamma", "gamma", "theta_bounds", "p_bounds", "sigma", "deadzone",
               "u_max", "step_limit", "vd_delay"}

SCENARIO_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios")


def default_scenario_path(robot: str) -> str:
    """``simulate/scenarios/<robot>_default.yaml``."""
    return os.path.join(SCENARIO_DIR, f"{robot}_default.yaml")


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

    def failures(self, actuators) -> list:
        """Failure events checked against the robot's ``(m_1, ..., m_n)``."""
        return parse_failures(self.failures_spec, actuators, self.source, "failures")


def positive_number(doc, key, default, source, prefix=""):
    """``doc[key]`` (or ``default``) as a finite positive float; ScenarioError naming the field."""
    val = doc.get(key, default)
    try:
        val = float(val)
    except (TypeError, ValueError):
        raise ScenarioError(source, prefix + key, f"{val!r} is not a number")
    if not np.isfinite(val) or val <= 0:
        raise ScenarioError(source, prefix + key, f"{val!r} must be a finite positive number")
    return val


def mapping_field(doc, key, source) -> dict:
    """``doc[key]`` as a dict (empty when absent); ScenarioError naming the field otherwise."""
    val = doc.get(key) or {}
    if not isinstance(val, dict):
        raise ScenarioError(source, key, f"expected a mapping, got {val!r}")
    return dict(val)


def header_fields(doc, source, top) -> tuple:
    """``(robot, name, control_rate, substeps)`` of a scenario mapping whose keys must be in
    ``top`` (single arms and cooperating systems alike)."""
    if not isinstance(doc, dict):
        raise ScenarioError(source, "", "a scenario must be a YAML mapping")
    unknown = set(doc) - set(top)
    if unknown:
        raise ScenarioError(source, sorted(unknown)[0], f"unknown key(s) {sorted(unknown)}")
    robot = doc.get("robot")
    if not isinstance(robot, str) or not robot:
        raise ScenarioError(source, "robot", "missing or not a string")
    name = doc.get("name") or (os.path.splitext(os.path.basename(source))[0]
                               if source != "<memory>" else f"{robot}_scenario")
    rate = positive_number(doc, "control_rate", 1000.0, source)
    sub = doc.get("substeps", 4)
    if not isinstance(sub, int) or sub < 1:
        raise ScenarioError(source, "substeps", f"{sub!r} must be an integer >= 1")
    return robot, name, rate, sub


def failures_field(doc, source) -> list:
    """The scenario's ``failures`` list (empty when absent), unparsed."""
    failures = doc.get("failures") or []
    if not isinstance(failures, list):
        raise ScenarioError(source, "failures", "expected a list of failure events")
    return failures


def noise_field(doc, source) -> Optional[MeasurementNoise]:
    """The scenario's ``noise: {q, qd, quantum, seed}`` as a :class:`MeasurementNoise`, or
    ``None`` when absent."""
    noise = mapping_field(doc, "noise", source)
    bad = set(noise) - {"q", "qd", "quantum", "seed"}
    if bad:
        raise ScenarioError(source, f"noise.{sorted(bad)[0]}",
                            "unknown noise option (expected q, qd, quantum, seed)")
    try:
        return MeasurementNoise(**noise) if noise else None
    except (TypeError, ValueError) as exc:
        raise ScenarioError(source, "noise", str(exc)) from exc


def scenario_from_dict(doc, source: str = "<memory>", base_dir: str = ".") -> Scenario:
    """Check a scenario mapping and return a :class:`Scenario`.

    Raises
    ------
    ScenarioError
        Naming ``source`` and the offending field.
    """
    robot, name, rate, sub = header_fields(doc, source, _TOP)
    ctrl = mapping_field(doc, "controller", source)
    bad = set(ctrl) - _CONTROLLER
    if bad:
        raise ScenarioError(source, f"controller.{sorted(bad)[0]}",
                            f"unknown controller option(s) {sorted(bad)}")
    for key in ("lam", "K", "Gamma", "gamma"):
        if key in ctrl:
            try:
                arr = np.asarray(ctrl[key], dtype=float)
            except (TypeError, ValueError):
                raise ScenarioError(source, f"controller.{key}", f"{ctrl[key]!r} is not numeric")
            # a Gamma matrix may have zero or negative off-diagonal entries
            if not np.all(np.isfinite(arr)) or (key != "Gamma" or arr.ndim < 2) and np.any(
                    arr <= 0):
                raise ScenarioError(source, f"controller.{key}", "must be finite and positive")
    metrics = mapping_field(doc, "metrics", source)
    for key in metrics:
        if key not in ("threshold", "final_window", "target"):
            raise ScenarioError(source, f"metrics.{key}", "unknown metrics option")
        positive_number(metrics, key, None, source, "metrics.")
    backends = mapping_field(doc, "backends", source)
    from .robots import BACKENDS
    for key, val in backends.items():
        if key not in ("plant", "regressor") or val not in BACKENDS:
            raise ScenarioError(source, f"backends.{key}",
                                f"{val!r}: expected plant/regressor in {BACKENDS}")
    failures = failures_field(doc, source)
    ie = doc.get("initial_error")
    noise = noise_field(doc, source)
    return Scenario(name=str(name), robot=robot, source=source,
                    duration=positive_number(doc, "duration", 10.0, source), dt=1.0 / rate,
                    substeps=sub, controller=ctrl,
                    true_parameters=mapping_field(doc, "true_parameters", source),
                    initial_estimate=mapping_field(doc, "initial_estimate", source),
                    trajectory=mapping_field(doc, "trajectory", source),
                    initial_error=None if ie is None else list(np.atleast_1d(ie)),
                    failures_spec=failures, metrics=metrics,
                    comparison=bool(doc.get("comparison", True)), backends=backends,
                    noise=noise, base_dir=base_dir)


def load_scenario(path: str) -> Scenario:
    """Read and check a scenario YAML file."""
    try:
        with open(path) as fh:
            doc = yaml.safe_load(fh)
    except OSError as exc:
        raise ScenarioError(path, "", f"cannot read the file ({exc.strerror})")
    except yaml.YAMLError as exc:
        raise ScenarioError(path, "", f"invalid YAML: {exc}")
    return scenario_from_dict(doc, source=path, base_dir=os.path.dirname(os.path.abspath(path)))


def resolve_parameters(sc: Scenario, nominal: np.ndarray):
    """``(theta_true, theta0)`` from the scenario's ``true_parameters`` and ``initial_estimate``.

    Parameters
    ----------
    sc : Scenario
    nominal : (p,) ndarray
        The robot's nominal parameters.
    """
    nominal = np.asarray(nominal, dtype=float)
    tp = sc.true_parameters
    if "values" in tp:
        theta = np.asarray(tp["values"], dtype=float).reshape(-1)
        if theta.shape != nominal.shape:
            raise ScenarioError(sc.source, "true_parameters.values",
                                f"has {theta.size} entries, the robot has {nominal.size}")
    else:
        theta = float(tp.get("scale", 1.0)) * nominal
    ie = sc.initial_estimate
    if "values" in ie:
        theta0 = np.asarray(ie["values"], dtype=float).reshape(-1)
        if theta0.shape != nominal.shape:
            raise ScenarioError(sc.source, "initial_estimate.values",
                                f"has {theta0.size} entries, the robot has {nominal.size}")
    elif "random" in ie:
        rng = np.random.default_rng(ie.get("seed", 0))
        spread = float(ie["random"])
        theta0 = theta * (1.0 + rng.uniform(-spread, spread, theta.size))
    else:
        theta0 = float(ie.get("scale", 0.7)) * theta
    return theta, theta0
