"""Run a scenario end to end: build plant and controllers, simulate, write metrics and figures.

Outputs in the run directory: ``metrics.json`` (adaptive run, fixed run when compared, setup and
run times) and the PNG figures of :func:`simulate.arm.plots.plot_all`.
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..controllers import (FixedController, NumpyConcurrentController,
                          concurrent_controller)
from ..errors import ScenarioError
from ..gains import scenario_options
from ..metrics import compute_metrics, metric_settings, write_run
from ..robots import RobotModel, load_robot
from ..trajectories import make_trajectory
from .loop import SimResult, simulate
from .plant import Plant
from .scenario import Scenario, resolve_parameters

__all__ = ["RunSetup", "build", "run_once", "run_scenario", "summary_table",
           "DEFAULT_THRESHOLD"]

#: Default re-convergence threshold and final-window target (rad).
DEFAULT_THRESHOLD = 1e-3


@dataclass
class RunSetup:
    """Everything a run needs, built from a scenario and a robot.

    Attributes
    ----------
    scenario : Scenario
    robot : RobotModel
    plant : Plant
    theta_true, theta0 : (p,) ndarray
    trajectory : callable
    events : list of FailureEvent
    x0 : (2n,) ndarray
    gains : dict
        Controller gains and options: the robot's defaults at the scenario's rate
        (:func:`simulate.gains.robot_defaults`, docs/controller_defaults.md; told the rate
        noise of the scenario's ``noise`` section) with the scenario's ``controller`` keys
        overriding them.
    plant_check : dict or None
        With ``plant: mujoco``, MuJoCo's agreement with the generated model
        (:func:`simulate.arm.mujoco_plant.agreement`).
    """

    scenario: Scenario
    robot: RobotModel
    plant: Plant
    theta_true: np.ndarray
    theta0: np.ndarray
    trajectory: object
    events: list
    x0: np.ndarray
    gains: Optional[dict] = None
    plant_check: Optional[dict] = None

    def adaptive(self, impl: str = "auto", package=None):
        """A fresh adaptive controller with the run's options (:attr:`options`).

        Parameters
        ----------
        impl : {"auto", "oracle", "generated"}
            :class:`NumpyConcurrentController` (the reference) or the generated package's
            ``ConcurrentController`` (compiled C; diagonal ``Gamma`` only); ``"auto"`` takes
            the generated one when the package exists and the options fit it.
        package : module, optional
            The generated package (default ``generated.<robot>``).

        Both are built by :func:`simulate.controllers.concurrent_controller` from the same
        options, so every implementation and every path runs the same gains and law.
        """
        sc = self.scenario
        if impl == "auto":
            try:
                return concurrent_controller("generated", self.robot, self.theta0, sc.dt,
                                             self.options, package)
            except (LookupError, ValueError):
                impl = "oracle"
        try:
            return concurrent_controller(impl, self.robot, self.theta0, sc.dt, self.options,
                                         package)
        except ValueError as exc:
            raise ScenarioError(sc.source, "controller", str(exc)) from exc

    @property
    def options(self) -> dict:
        """The controller options in use (:attr:`gains`, or the scenario's own)."""
        return self.gains if self.gains is not None else self.scenario.controller

    def fixed(self) -> FixedController:
        """The non-adaptive comparison controller (same ``theta0``, ``lam``, ``K``)."""
        c = self.options
        kw = {k: c[k] for k in ("lam", "K", "u_max") if c.get(k) is not None}
        return FixedController(self.robot.regressor, self.robot.actuators, self.theta0, **kw)


def build(sc: Scenario, robot: Optional[RobotModel] = None, events=None) -> RunSetup:
    """Assemble a :class:`RunSetup` (robot loaded with the scenario's backends if not given).

    Parameters
    ----------
    sc : Scenario
    robot : RobotModel, optional
    events : list of FailureEvent, optional
        Overrides the scenario's failures (used by the campaign).
    """
    if robot is None:
        try:
            robot = load_robot(sc.robot, **sc.backends)
        except LookupError as exc:
            raise ScenarioError(sc.source, "robot", str(exc)) from exc
    theta_true, theta0 = resolve_parameters(sc, robot.theta_nominal, robot.param_names,
                                           "arm", robot.n)
    plant, check = _plant(sc, robot, theta_true)
    traj = make_trajectory(sc.trajectory, robot.n, sc.source, "trajectory", sc.base_dir)
    if events is None:
        events = sc.failures(robot.actuators)
    q0, qd0, _ = traj(0.0)
    if sc.initial_error is not None:
        err = np.asarray(sc.initial_error, dtype=float)
        if err.shape != (robot.n,):
            raise ScenarioError(sc.source, "initial_error",
                                f"has {err.size} entries, the robot has {robot.n} joints")
        q0 = q0 + err
    gains = scenario_options(sc, robot)
    return RunSetup(sc, robot, plant, theta_true, theta0, traj, list(events),
                    np.concatenate([q0, qd0]), gains, check)


#: MuJoCo agreement checks made in this process, by robot and true parameters.
_CHECKED: dict = {}


def _plant(sc: Scenario, robot: RobotModel, theta_true) -> tuple:
    """The run's plant and, for ``plant: mujoco``, MuJoCo's agreement with the generated
    model (:func:`simulate.arm.mujoco_plant.agreement`, printed to stderr; ``None`` when
    there is no generated package)."""
    if sc.plant != "mujoco":
        return Plant(robot.make_dynamics(theta_true), robot.actuators), None
    from derive.arm import load_description

    from ..robots import load_generated
    from .mujoco_plant import MujocoPlant, agreement
    try:
        plant = MujocoPlant(load_description(sc.robot), sc.true_parameters)
    except (ImportError, ValueError, OSError) as exc:
        raise ScenarioError(sc.source, "plant", str(exc)) from None
    package = robot.package or load_generated(sc.robot)
    if package is None:
        return plant, None
    key = (sc.robot, repr(sc.true_parameters))
    if key in _CHECKED:  # a campaign's runs: printed once per process
        return plant, _CHECKED[key]
    check = _CHECKED[key] = agreement(plant, package, theta=theta_true)
    print(f"plant: mujoco; MuJoCo vs the generated model (the plant's parameters) at "
          f"{check['states']} random states: "
          f"max |M - D| = {check['mass_matrix']:.2e}, max |bias - (C qd + g)| = "
          f"{check['bias']:.2e}", file=sys.stderr)
    return plant, check


def run_once(setup: RunSetup, controller, progress: bool = False, label: str = "",
             lyapunov: bool = True) -> SimResult:
    """Simulate one controller on the setup (``V`` logged for adaptive controllers)."""
    sc = setup.scenario
    return simulate(setup.plant, controller, setup.trajectory, setup.events, sc.duration, sc.dt,
                    sc.substeps, x0=setup.x0,
                    theta_true=setup.theta_true if lyapunov else None, progress=progress,
                    label=label, noise=sc.noise)


def run_scenario(sc: Scenario, out_dir: Optional[str] = None, progress: bool = True,
                 plots: bool = True, robot: Optional[RobotModel] = None,
                 impl: str = "auto") -> dict:
    """Run a scenario (adaptive, and fixed when ``comparison``) and write the results.

    Parameters
    ----------
    sc : Scenario
    out_dir : str, optional
        Default ``sim_out/<robot>/<scenario name>/``.
    progress : bool
        tqdm progress bars.
    plots : bool
        Write the PNG figures.
    robot : RobotModel, optional
        Pre-loaded robot (else loaded from the scenario's backends).
    impl : {"auto", "oracle", "generated"}
        Adaptive controller implementation, see :meth:`RunSetup.adaptive`.

    Returns
    -------
    dict
        The content of ``metrics.json`` plus ``"results"`` (the :class:`SimResult` objects,
        not written) and ``"files"``.
    """
    out_dir = out_dir or os.path.join("sim_out", sc.robot, sc.name)
    t0 = time.perf_counter()
    setup = build(sc, robot)
    t_setup = time.perf_counter() - t0
    thr, window, target = metric_settings(sc.metrics, DEFAULT_THRESHOLD)
    t1 = time.perf_counter()
    try:
        ctrl = setup.adaptive(impl)
    except LookupError as exc:
        raise ScenarioError(sc.source, "controller", str(exc)) from exc
    adaptive = run_once(setup, ctrl, progress, label="adaptive")
    t_adapt = time.perf_counter() - t1
    results = {"adaptive": adaptive}
    doc = _document(sc, setup, ctrl)
    doc.update(adaptive=compute_metrics(adaptive, thr, window, target),
               runtime_s={"setup": t_setup, "adaptive": t_adapt})
    if sc.comparison:
        t2 = time.perf_counter()
        fixed = run_once(setup, setup.fixed(), progress, label="fixed", lyapunov=False)
        doc["runtime_s"]["fixed"] = time.perf_counter() - t2
        doc["fixed"] = compute_metrics(fixed, thr, window, target)
        results["fixed"] = fixed

    def figures(out):
        from .plots import plot_all
        return plot_all(adaptive, out, results.get("fixed"), thr)
    return write_run(doc, results, out_dir, figures if plots else None)


def _document(sc: Scenario, setup: RunSetup, ctrl) -> dict:
    """The run's description in ``metrics.json`` (before its metrics and run times)."""
    return {"scenario": sc.name, "scenario_file": sc.source, "robot": sc.robot,
            "actuators": list(setup.robot.actuators),
            "backends": {"plant": setup.robot.plant_backend,
                         "regressor": setup.robot.regressor_backend},
            "plant": {"kind": sc.plant, "agreement": setup.plant_check},
            "controller": setup.gains,
            "controller_impl": ("oracle" if isinstance(ctrl, NumpyConcurrentController)
                                else "generated"),
            "duration_s": sc.duration, "dt_s": sc.dt,
            "substeps": sc.substeps,
            "failures": [e.as_dict() for e in setup.events],
            "initial_estimate_rel_error": float(np.linalg.norm(setup.theta0 - setup.theta_true)
                                                / max(np.linalg.norm(setup.theta_true),
                                                      1e-300))}


def _fmt(x, spec=".2e") -> str:
    return "-" if x is None else format(x, spec)


def summary_table(doc: dict) -> str:
    """A short plain-text summary of :func:`run_scenario`'s result."""
    a = doc["adaptive"]
    f = doc.get("fixed")
    n = len(a["final_window"]["max"])
    w = a["final_window"]["seconds"]
    mujoco = doc.get("plant", {}).get("kind") == "mujoco"
    lines = [f"{doc['robot']} / {doc['scenario']}: {doc['duration_s']:g} s at "
             f"{1 / doc['dt_s']:g} Hz, plant="
             f"{'mujoco' if mujoco else doc['backends']['plant']}, "
             f"regressor={doc['backends']['regressor']}",
             f"{'joint':>5}  {'max|e| last %gs adaptive' % w:>26}  {'fixed':>10}  "
             f"{'RMS adaptive':>12}  {'RMS fixed':>10}"]
    for i in range(n):
        lines.append(f"{i + 1:>5}  {_fmt(a['final_window']['max'][i]):>26}  "
                     f"{_fmt(f['final_window']['max'][i]) if f else '-':>10}  "
                     f"{_fmt(a['overall']['rms'][i]):>12}  "
                     f"{_fmt(f['overall']['rms'][i]) if f else '-':>10}")
    for ev in a["failures"]:
        rc = ev["reconverge_s"]
        lines.append(f"failure J{ev['joint']}A{ev['actuator']} {ev['mode']} at {ev['time']:g} s"
                     f" -> re-converged (< {a['threshold']:g} rad) after "
                     f"{_fmt(rc, '.3f') + ' s' if rc is not None else 'NEVER'}")
    ok = a.get("final_window_ok")
    lines.append(f"target max|e| < {a['final_window'].get('target', '-')} rad in the last "
                 f"{w:g} s: {'met' if ok else 'NOT met'}; estimates "
                 f"{'finite' if a['estimates']['finite'] else 'NOT finite'}, "
                 f"max ||theta_hat_ij|| = {max(a['estimates']['theta_norm_max']):.3g}")
    rt = doc["runtime_s"]
    lines.append("runtime: " + ", ".join(f"{k} {v:.1f} s" for k, v in rt.items()))
    return "\n".join(lines)
