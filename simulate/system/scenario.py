"""Scenario files of cooperating systems, read from YAML and checked field by field.

Schema (every key but ``robot`` optional; defaults in brackets)::

    name: dual_planar3_default   # [file stem] output folder name
    robot: dual_planar3          # a system under robots/ (a file with `arms`)
    duration: 20.0               # s [10]
    control_rate: 1000           # Hz [1000]
    substeps: 4                  # RK4 steps per control period [4]
    plant: closed_chain          # closed_chain | task_space | mujoco [closed_chain]; mujoco:
                                 #   simulate.system.mujoco_plant (true_parameters: object)
    implementation: generated    # generated | oracle [generated], see below
    controller:                  # CooperativeController keywords; gains left out are
      lam: 60                    #   computed from the system (docs/cooperative.md)
      K: [..]  Gamma: ..  Gamma_rho: ..  gamma: ..
      max_failures: 3  cond_max: 1000  K_max: 4
      theta_bounds: null  p_bounds: null  sigma: 0  theta_leak: 0  K_leak: 0  deadzone: 0
      u_max: null  e_limit: null #   saturation, velocity-limited error [from the arms' limits]
      vd_delay: 1                #   last tick's velocity error in the regressor (0: off)
    true_parameters: {scale: 1.0}              # or values: [...]; structural error:
      object: {mass_factor: 1.3, com_offset: [0.05, 0.02, 0]}   # heavier object, COM off its
                                               #   frame (m, object frame), simulate.model_error
    initial_estimate: {scale: 0.7}             # x the base (scale or values, before the
                                               #   object change); or random: 0.3, seed: 1
    trajectory: {type: sines, offsets, amplitudes, frequencies, phases}   # of x_c (n_c rows)
    initial_error: [0.02, -0.01, 0.03]         # m, rad, added to xc_ref(0) [zero]
    failures:
      - {arm: 1, joint: 2, time: 2.0, mode: stuck, value: 8.0}   # 1-based arm and joint
    metrics: {threshold: 1e-3, final_window: 2.0, target: 1e-3}
    comparison: true             # also run the non-adaptive controller [true]
    noise: {q: 1e-5, qd: 1e-3, quantum: 0, seed: 1}   # measurement noise [none], see below

``implementation``: ``generated`` runs the system's generated ``CooperativeController`` (compiled
C; the package is ``generated/<system>`` or generated once into a cache, see
:mod:`simulate.system.package`); ``oracle`` runs the numpy reference controller
``reference.cooperative_controller.NumpyCooperativeController`` on the numpy model functions,
for comparison. Both take the same ``controller`` keywords.

``noise`` (:class:`simulate.noise.MeasurementNoise`): the controller reads, every tick, the
object pose ``x_c + n_q`` and rate ``ẋ_c + n_qd`` (``q``, ``qd`` in m and rad, m/s and rad/s)
and the joint positions ``q`` with the same ``n_q`` level rounded to the encoder resolution
``quantum`` (rad); the plant and the logged errors use the true state.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from typing import Optional

from ..errors import ScenarioError
from ..failures import check_event_keys, event_timing
from ..noise import MeasurementNoise
from ..scenario_fields import (COMMON_KEYS, common_fields, controller_field,
                               default_scenario_path, header_fields, read_yaml)
from .plant import PLANT_NAMES, CoopFailure

__all__ = ["CoopScenario", "load_coop_scenario", "with_coop_plant", "coop_scenario_from_dict",
           "parse_coop_failures", "default_coop_scenario_path", "IMPLEMENTATIONS"]

#: Adaptive controller implementations of a cooperative run (scenario ``implementation``).
IMPLEMENTATIONS = ("generated", "oracle")

_TOP = COMMON_KEYS | {"plant", "implementation"}
_CONTROLLER = {"lam", "K", "Gamma", "Gamma_rho", "gamma", "max_failures", "cond_max", "K_max",
               "theta_bounds", "p_bounds", "sigma", "deadzone", "u_max", "pattern_weights",
               "vd_delay", "theta_leak", "K_leak", "e_limit"}


def default_coop_scenario_path(system: str, purpose: str = "default") -> str:
    """``simulate/scenarios/<system>_<purpose>.yaml``; a campaign falls back to ``_default``."""
    return default_scenario_path(system, purpose)


@dataclass
class CoopScenario:
    """A checked cooperative scenario (field meanings in the module docstring)."""

    name: str
    robot: str
    source: str
    duration: float
    dt: float
    substeps: int
    plant: str
    controller: dict
    true_parameters: dict
    initial_estimate: dict
    trajectory: dict
    initial_error: Optional[list]
    failures_spec: list
    metrics: dict
    comparison: bool
    base_dir: str = "."
    raw: dict = field(default_factory=dict)
    noise: Optional[MeasurementNoise] = None
    implementation: str = "generated"

    def failures(self, arm_joints) -> list:
        """Failure events checked against the system's joint counts per arm."""
        return parse_coop_failures(self.failures_spec, arm_joints, self.source)


def parse_coop_failures(spec, arm_joints, source: str = "<memory>",
                        field: str = "failures") -> list:
    """Failure entries ``{arm, joint, time, mode, value}`` as :class:`CoopFailure` (by time).

    The rank condition of the resulting pattern is checked later, against ``E`` at the
    reference's start (it needs the system's kinematics).
    """
    if not spec:
        return []
    if not isinstance(spec, list):
        raise ScenarioError(source, field, f"expected a list of failure events, got {spec!r}")
    events, seen = [], set()
    for k, item in enumerate(spec):
        f = f"{field}[{k}]"
        check_event_keys(item, f, source, ("arm", "joint"))
        arm, joint = item["arm"], item["joint"]
        if not isinstance(arm, int) or not 1 <= arm <= len(arm_joints):
            raise ScenarioError(source, f"{f}.arm", f"{arm!r} is not an arm 1..{len(arm_joints)}")
        n = arm_joints[arm - 1]
        if not isinstance(joint, int) or not 1 <= joint <= n:
            raise ScenarioError(source, f"{f}.joint", f"{joint!r} is not a joint 1..{n} of arm "
                                                      f"{arm}")
        time, mode, value = event_timing(item, f, source)
        index = sum(arm_joints[:arm - 1]) + joint - 1
        if index in seen:
            raise ScenarioError(source, f, f"arm {arm} joint {joint} fails twice")
        seen.add(index)
        events.append(CoopFailure(arm, joint, index, time, mode, value))
    return sorted(events, key=lambda e: e.time)


def coop_scenario_from_dict(doc, source: str = "<memory>", base_dir: str = ".") -> CoopScenario:
    """Check a cooperative scenario mapping (:class:`ScenarioError` naming file and field)."""
    robot, name, rate, sub = header_fields(doc, source, _TOP)
    plant = doc.get("plant", "closed_chain")
    if plant not in PLANT_NAMES:
        raise ScenarioError(source, "plant", f"{plant!r} is not one of {sorted(PLANT_NAMES)}")
    if plant == "mujoco":
        _check_mujoco_parameters(doc.get("true_parameters") or {}, source)
    ctrl = controller_field(doc, source, _CONTROLLER, ("lam", "K", "Gamma", "Gamma_rho",
                                                      "gamma", "cond_max", "K_max"),
                            skip_null=True)
    mf = ctrl.get("max_failures")
    if mf is not None and (not isinstance(mf, int) or mf < 0):
        raise ScenarioError(source, "controller.max_failures", f"{mf!r} must be an integer >= 0")
    common = common_fields(doc, source)
    impl = doc.get("implementation", "generated")
    if impl not in IMPLEMENTATIONS:
        raise ScenarioError(source, "implementation",
                            f"{impl!r} is not one of {IMPLEMENTATIONS}")
    return CoopScenario(name=str(name), robot=robot, source=source, dt=1.0 / rate,
                        substeps=sub, plant=plant, controller=ctrl, base_dir=base_dir,
                        raw=dict(doc), implementation=impl, **common)


def _check_mujoco_parameters(tp, source: str) -> None:
    """On MuJoCo only the object may differ from the description (simulate/system/
    mujoco_plant.py builds the arms from their descriptions)."""
    if isinstance(tp, dict) and (set(tp) - {"scale", "object"} or tp.get("scale", 1.0) != 1.0):
        raise ScenarioError(source, "true_parameters", "with plant: mujoco the arms are their "
                            "descriptions' and only the object may differ (object: ...); "
                            "remove scale and values")


def with_coop_plant(sc: CoopScenario, plant: str) -> CoopScenario:
    """``sc`` on another plant (``--plant mujoco``), checked as the scenario key is."""
    if plant not in PLANT_NAMES:
        raise ScenarioError(sc.source, "plant", f"{plant!r} is not one of "
                                                f"{sorted(PLANT_NAMES)}")
    if plant == "mujoco":
        _check_mujoco_parameters(sc.true_parameters, sc.source)
    return replace(sc, plant=plant)


def load_coop_scenario(path: str) -> CoopScenario:
    """Read and check a cooperative scenario YAML file."""
    return coop_scenario_from_dict(read_yaml(path), source=path,
                                   base_dir=os.path.dirname(os.path.abspath(path)))
