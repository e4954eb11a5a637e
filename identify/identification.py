"""``identify.fit``: base parameters by OLS and WLS, then physically consistent standard
parameters, from one measurement file; ``identify.validate``: torque prediction errors of an
identification on another file.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .consistent import ConsistentFit, consistent_fit
from .data import MIN_SAMPLES, Measurements, check_positions, read_csv
from .errors import IdentifyError
from .leastsq import LeastSquares, ols, wls
from .robot import load_package
from .signals import Prepared, prepare
from .stack import (condition_number, friction_columns, friction_names,
                    stacked_base_regressor)

__all__ = ["Identification", "Validation", "fit", "validate", "load_identified",
           "predict", "regressor_matrix", "prepared_regressor"]


@dataclass
class Identification:
    """What :func:`fit` found.

    Attributes
    ----------
    robot : str
    param_names : list of str
        Standard parameter names (the package's ``PARAM_NAMES``).
    theta : (p,) ndarray
        Physically consistent standard parameters (:mod:`identify.consistent`).
    base_param_names : list of str
        The package's ``BASE_PARAM_NAMES``, then the ``friction`` columns.
    theta_base, theta_base_std, theta_base_rel_std : (r,) ndarray
        WLS estimates, standard deviations and relative standard deviations (%).
    ols, wls : LeastSquares
    consistent : ConsistentFit
    residual_rms : (n,) ndarray
        Per joint torque residual RMS of the WLS fit (N m | N).
    condition_number : float
        Of the stacked base regressor, columns scaled to unit norm.
    samples : int
        Samples used (after decimation and edge removal).
    prepared : Prepared
    source : str
    friction : list of str
        Friction columns added to the base regressor (``fv_i``, ``fc_i``; empty without
        ``--friction``).
    """

    robot: str
    param_names: list
    theta: np.ndarray
    base_param_names: list
    theta_base: np.ndarray
    theta_base_std: np.ndarray
    theta_base_rel_std: np.ndarray
    ols: LeastSquares
    wls: LeastSquares
    consistent: ConsistentFit
    residual_rms: np.ndarray
    condition_number: float
    samples: int
    prepared: Prepared = field(repr=False)
    source: str = ""
    friction: list = field(default_factory=list)

    def as_dict(self) -> dict:
        """The record written to ``identified.json``."""
        pr = self.prepared
        return {"robot": self.robot, "param_names": list(self.param_names),
                "theta": self.theta.tolist(), "base_param_names": list(self.base_param_names),
                "theta_base": self.theta_base.tolist(),
                "theta_base_std": self.theta_base_std.tolist(),
                "theta_base_rel_std": [float(x) if np.isfinite(x) else None
                                       for x in self.theta_base_rel_std],
                "theta_base_ols": self.ols.theta.tolist(),
                "theta_base_ols_std": self.ols.std.tolist(),
                "theta_base_consistent": self.consistent.theta_base.tolist(),
                "pseudo_inertia_min_eigenvalues": self.consistent.min_eigenvalues.tolist(),
                "consistent_misfit": self.consistent.misfit,
                "residual_rms": self.residual_rms.tolist(),
                "condition_number": self.condition_number, "samples": int(self.samples),
                "friction_columns": list(self.friction), "source": self.source,
                "filter": {"rate": pr.rate, "cutoff": pr.cutoff, "decimation": pr.decimation,
                           "derived": list(pr.derived)}}


def regressor_matrix(pkg, q, qd, qdd, friction=()) -> np.ndarray:
    """Stacked base regressor (N n, r), with the friction columns ``friction`` (names,
    :func:`identify.stack.friction_columns`) appended."""
    W = stacked_base_regressor(pkg, q, qd, qdd)
    return np.hstack([W, friction_columns(qd, list(friction))]) if friction else W


def prepared_regressor(pkg, pr: Prepared, friction=()) -> np.ndarray:
    """Stacked regressor (N n, r) of prepared data: at the samples when nothing was filtered,
    else evaluated at every sample of the file and filtered and decimated as the torques
    (parallel filtering, :mod:`identify.signals`)."""
    if pr.full is None:
        return regressor_matrix(pkg, pr.q, pr.qd, pr.qdd, friction)
    W = regressor_matrix(pkg, *pr.full, friction)
    n = pr.q.shape[1]
    return pr.reduce(W.reshape(-1, n, W.shape[1])).reshape(-1, W.shape[1])


def _load(pkg, data, filtering, cutoff, decimation):
    n = int(pkg.N_JOINTS)
    meas = data if isinstance(data, Measurements) else read_csv(data, n, pkg.ROBOT)
    lims = np.asarray(getattr(pkg, "POSITION_LIMITS", np.tile([-np.inf, np.inf], (n, 1))))
    check_positions(meas, lims[:, 0], lims[:, 1], list(pkg.JOINT_NAMES))
    return meas, prepare(meas, cutoff, decimation, filtering)


def fit(robot, data, friction: bool = False, cutoff=None, decimation=None,
        filtering: str = "auto", progress: bool = True) -> Identification:
    """Identify a robot's parameters from one measurement file.

    Parameters
    ----------
    robot : str, path-like or module
        Robot name, package directory or package.
    data : path-like or Measurements
        ``t, q1..qn, tau1..taun`` (optional ``qd``, ``qdd``; :mod:`identify.data`).
    friction : bool
        Add viscous and Coulomb friction columns ``fv_i``, ``fc_i`` for every joint whose
        description has none.
    cutoff, decimation, filtering
        As :func:`identify.signals.prepare` takes them.
    progress : bool
        Progress bar of the consistent fit's NLP.

    Returns
    -------
    Identification

    Raises
    ------
    IdentifyError
        Bad data (file, column and row named) or data that do not excite every parameter.
    """
    pkg = robot if hasattr(robot, "base_regressor") else load_package(robot)
    n = int(pkg.N_JOINTS)
    meas, pr = _load(pkg, data, filtering, cutoff, decimation)
    extra = friction_names(pkg) if friction else []
    W = prepared_regressor(pkg, pr, extra)
    if W.shape[0] < MIN_SAMPLES * W.shape[1]:
        raise IdentifyError(meas.source, "", f"{pr.t.size} samples of {n} joints are too few "
                            f"for {W.shape[1]} parameters (at least {MIN_SAMPLES} rows per "
                            "parameter after filtering and decimation)")
    tau = pr.tau.reshape(-1)
    first = ols(W, tau, n, meas.source)
    second = wls(W, tau, n, meas.source, first)
    Ww = W * np.tile(second.joint_weights, pr.t.size)[:, None]
    tw = tau * np.tile(second.joint_weights, pr.t.size)
    res = tw - Ww @ second.theta
    s2 = max(float(res @ res) / max(tw.size - Ww.shape[1], 1), 1e-12 * float(tw @ tw) / tw.size)
    G = (Ww.T @ Ww) / s2
    cons = consistent_fit(pkg, second.theta, G, len(extra), progress)
    names = list(pkg.BASE_PARAM_NAMES) + extra
    return Identification(pkg.ROBOT, list(pkg.PARAM_NAMES), cons.theta, names, second.theta,
                          second.std, second.rel_std, first, second, cons, second.residual_rms,
                          condition_number(W), int(pr.t.size), pr, meas.source, extra)



def load_identified(path) -> dict:
    """The record of an ``identified.json`` (:meth:`Identification.as_dict`), checked for the
    keys prediction needs."""
    path = Path(path)
    try:
        rec = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise IdentifyError(path, "", f"is not a readable JSON identification ({exc})") from exc
    for key in ("robot", "theta", "base_param_names", "theta_base"):
        if not isinstance(rec, dict) or key not in rec:
            raise IdentifyError(path, key, "missing (not written by `python -m identify fit`?)")
    rec["_source"] = str(path)
    return rec


def predict(pkg, rec: dict, q, qd, qdd, prepared: Prepared = None) -> np.ndarray:
    """(N, n) torques of an identification record's base parameters at samples (N, n), or of
    ``prepared`` data (its regressor filtered as its torques, :func:`prepared_regressor`;
    ``q, qd, qdd`` are then ignored)."""
    n = int(pkg.N_JOINTS)
    extra = rec.get("friction_columns", [])
    W = prepared_regressor(pkg, prepared, extra) if prepared is not None else \
        regressor_matrix(pkg, q, qd, qdd, extra)
    theta = np.asarray(rec["theta_base"], dtype=float)
    if theta.size != W.shape[1]:
        raise IdentifyError(rec.get("_source", "<record>"), "theta_base",
                            f"has {theta.size} entries, {pkg.ROBOT}'s base regressor "
                            f"{W.shape[1]}: identified for another robot?")
    return (W @ theta).reshape(-1, n)


@dataclass
class Validation:
    """Torque prediction on a validation file.

    Attributes
    ----------
    rms_error : (n,) ndarray
        Per joint RMS of measured minus predicted torque (N m | N).
    rms_measured : (n,) ndarray
        Per joint RMS of the measured torque.
    ratio : (n,) ndarray
        ``rms_error / rms_measured``.
    samples : int
    tau, tau_predicted : (N, n) ndarray
    t : (N,) ndarray
    """

    rms_error: np.ndarray
    rms_measured: np.ndarray
    ratio: np.ndarray
    samples: int
    tau: np.ndarray
    tau_predicted: np.ndarray
    t: np.ndarray


def validate(robot, identified, data, cutoff=None, filtering: str = "auto") -> Validation:
    """Predict a file's torques from an identification and compare.

    Parameters
    ----------
    robot : str, path-like or module
    identified : dict, Identification or path-like
        A record of :func:`fit` (or its ``identified.json``).
    data : path-like or Measurements
        Prepared as :func:`fit` prepares its data (same cut-off rule).

    Returns
    -------
    Validation
    """
    pkg = robot if hasattr(robot, "base_regressor") else load_package(robot)
    rec = identified.as_dict() if isinstance(identified, Identification) else \
        identified if isinstance(identified, dict) else load_identified(identified)
    if rec["robot"] != pkg.ROBOT:
        raise IdentifyError(rec.get("_source", "<record>"), "robot",
                            f"identifies {rec['robot']!r}, not {pkg.ROBOT!r}")
    _, pr = _load(pkg, data, filtering, cutoff, None)
    pred = predict(pkg, rec, pr.q, pr.qd, pr.qdd, prepared=pr)
    err = np.sqrt(np.mean((pr.tau - pred) ** 2, axis=0))
    meas = np.sqrt(np.mean(pr.tau ** 2, axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(meas > 0, err / meas, np.inf)
    return Validation(err, meas, ratio, int(pr.t.size), pr.tau, pred, pr.t)
