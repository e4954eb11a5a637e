"""The scenario field reader shared by both model kinds (single arms and cooperating systems).

Each reader takes the scenario mapping ``doc`` and the file name ``source`` and raises
:class:`~simulate.errors.ScenarioError` naming the file and the offending field. The kinds'
schemas (:mod:`simulate.arm.scenario`, :mod:`simulate.system.scenario`) add only their own
fields on top of :func:`common_fields`.
"""

from __future__ import annotations

import os
from typing import Optional

import numpy as np
import yaml

from .errors import ScenarioError
from .noise import MeasurementNoise

__all__ = ["SCENARIO_DIR", "COMMON_KEYS", "read_yaml", "positive_number", "mapping_field", "header_fields",
           "failures_field", "noise_field", "controller_field", "metrics_field",
           "common_fields", "resolve_parameters", "default_scenario_path"]

#: The shipped scenarios, ``simulate/scenarios/<robot>_<purpose>.yaml``.
SCENARIO_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios")

#: Top-level keys every scenario may have, whatever its kind.
COMMON_KEYS = {"name", "robot", "description", "duration", "control_rate", "substeps",
               "controller", "true_parameters", "initial_estimate", "trajectory",
               "initial_error", "failures", "metrics", "comparison", "noise"}


def default_scenario_path(robot: str, purpose: str = "default") -> str:
    """``simulate/scenarios/<robot>_<purpose>.yaml``; another purpose falls back to
    ``_default`` when its file is absent."""
    path = os.path.join(SCENARIO_DIR, f"{robot}_{purpose}.yaml")
    if purpose != "default" and not os.path.isfile(path):
        path = os.path.join(SCENARIO_DIR, f"{robot}_default.yaml")
    return path


def read_yaml(path: str):
    """The parsed YAML document of ``path`` (ScenarioError when unreadable or invalid)."""
    try:
        with open(path) as fh:
            return yaml.safe_load(fh)
    except OSError as exc:
        raise ScenarioError(path, "", f"cannot read the file ({exc.strerror})")
    except yaml.YAMLError as exc:
        raise ScenarioError(path, "", f"invalid YAML: {exc}")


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
    ``top`` (the one check of a scenario's top-level keys, for both kinds)."""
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


def controller_field(doc, source, allowed, positive, skip_null: bool = False,
                     matrix_ok=()) -> dict:
    """The ``controller`` mapping: keys in ``allowed``; the ``positive`` ones numeric, finite
    and positive.

    Parameters
    ----------
    allowed, positive : collection of str
    skip_null : bool
        An explicit ``null`` of a ``positive`` key is accepted (not checked).
    matrix_ok : collection of str
        Keys whose 2-D (matrix) values may have zero or negative (off-diagonal) entries.
    """
    ctrl = mapping_field(doc, "controller", source)
    bad = set(ctrl) - set(allowed)
    if bad:
        raise ScenarioError(source, f"controller.{sorted(bad)[0]}",
                            f"unknown controller option(s) {sorted(bad)}")
    for key in positive:
        if key not in ctrl or (skip_null and ctrl[key] is None):
            continue
        try:
            arr = np.asarray(ctrl[key], dtype=float)
        except (TypeError, ValueError):
            raise ScenarioError(source, f"controller.{key}", f"{ctrl[key]!r} is not numeric")
        if not np.all(np.isfinite(arr)) or (key not in matrix_ok or arr.ndim < 2) and np.any(
                arr <= 0):
            raise ScenarioError(source, f"controller.{key}", "must be finite and positive")
    return ctrl


def metrics_field(doc, source) -> dict:
    """The ``metrics: {threshold, final_window, target}`` mapping, each a positive number."""
    metrics = mapping_field(doc, "metrics", source)
    for key in metrics:
        if key not in ("threshold", "final_window", "target"):
            raise ScenarioError(source, f"metrics.{key}", "unknown metrics option")
        positive_number(metrics, key, None, source, "metrics.")
    return metrics


def common_fields(doc, source: str) -> dict:
    """The fields every scenario has, checked, as keyword arguments of either kind's record:
    ``duration`` (s), ``true_parameters``, ``initial_estimate``, ``trajectory``,
    ``initial_error`` (list or ``None``), ``failures_spec`` (unparsed), ``metrics``,
    ``comparison`` and ``noise``."""
    ie = doc.get("initial_error")
    return dict(duration=positive_number(doc, "duration", 10.0, source),
                true_parameters=mapping_field(doc, "true_parameters", source),
                initial_estimate=mapping_field(doc, "initial_estimate", source),
                trajectory=mapping_field(doc, "trajectory", source),
                initial_error=None if ie is None else list(np.atleast_1d(ie)),
                failures_spec=failures_field(doc, source), metrics=metrics_field(doc, source),
                comparison=bool(doc.get("comparison", True)), noise=noise_field(doc, source))


def resolve_parameters(sc, nominal: np.ndarray, names=None, kind: str = "arm", n: int = 0):
    """``(theta_true, theta0)`` from a scenario's ``true_parameters`` and ``initial_estimate``.

    The plant's parameters are the description's ``scale * nominal`` (or ``values``), the
    *base*, changed by the structural-error keys of :mod:`simulate.model_error` (``payload``
    and ``links`` of an arm, ``object`` of a system). ``initial_estimate`` is relative to the
    base: ``{scale: 1.0}`` starts the controller from the description's values, which a
    payload, a heavier link or object does not reach.

    Parameters
    ----------
    sc : Scenario or SystemScenario
    nominal : (p,) ndarray
        The robot's (or system's) nominal parameters.
    names : sequence of str, optional
        Their names (needed by the structural-error keys).
    kind : {"arm", "system"}
    n : int
        Joints of an arm (the payload's default link).

    Returns
    -------
    theta_true, theta0 : (p,) ndarray
    """
    from .model_error import ARM_KEYS, SYSTEM_KEYS, apply_model_error
    nominal = np.asarray(nominal, dtype=float)
    tp = sc.true_parameters
    bad = set(tp) - {"scale", "values", *ARM_KEYS, *SYSTEM_KEYS}
    if bad:
        raise ScenarioError(sc.source, f"true_parameters.{sorted(bad)[0]}",
                            "unknown key (expected scale, values, payload, links, object)")
    if "values" in tp:
        base = np.asarray(tp["values"], dtype=float).reshape(-1)
        if base.shape != nominal.shape:
            raise ScenarioError(sc.source, "true_parameters.values",
                                f"has {base.size} entries, the robot has {nominal.size}")
    else:
        base = float(tp.get("scale", 1.0)) * nominal
    keys = ARM_KEYS if kind == "arm" else SYSTEM_KEYS
    theta = base
    if set(tp) & {*ARM_KEYS, *SYSTEM_KEYS}:
        if names is None:
            raise ScenarioError(sc.source, "true_parameters", "structural error needs the "
                                                              "model's parameter names")
        theta = apply_model_error(base, names, tp, keys, n, sc.source)
    ie = sc.initial_estimate
    if "values" in ie:
        theta0 = np.asarray(ie["values"], dtype=float).reshape(-1)
        if theta0.shape != nominal.shape:
            raise ScenarioError(sc.source, "initial_estimate.values",
                                f"has {theta0.size} entries, the robot has {nominal.size}")
    elif "random" in ie:
        rng = np.random.default_rng(ie.get("seed", 0))
        spread = float(ie["random"])
        theta0 = base * (1.0 + rng.uniform(-spread, spread, base.size))
    else:
        theta0 = float(ie.get("scale", 0.7)) * base
    return theta, theta0
