"""Closed-loop runs of a cooperating system: setup, sampled loop, metrics, figures, command line.

Timing model as for single arms (:mod:`simulate.integrate`): the controller runs every ``dt``
on the measured ``(x_c, ẋ_c, q)`` (with the scenario's ``noise``, :func:`coop_measurement`),
its commands are held, the plant is integrated with RK4 on ``substeps`` sub-steps, split at
failure instants. Logged at the control ticks: object pose and reference, errors
``e = x_c - xc_ref`` and ``r``, commanded and applied torques, the failure state, per actuator the norms of ``θ̂_j``, ``ρ̂_j``, ``K̂_j`` (over all pattern blocks), ``V`` (for
the adaptive controller, the active pattern's ideal estimates), and, on the closed chain, the
internal (squeezing) force.

``python -m simulate run dual_planar3`` dispatches here (:func:`is_system`) and writes
``metrics.json`` and the PNG figures of :mod:`simulate.coop_plots` into
``sim_out/<system>/<scenario>/``.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from .coop_plant import PLANTS, CoopInjector
from .coop_scenario import CoopScenario, load_coop_scenario
from .errors import ScenarioError
from .integrate import rk4_step
from .metrics import reconvergence_delay, segment_bounds, to_jsonable
from .runner import write_metrics
from .scenario import SCENARIO_DIR, resolve_parameters
from .trajectories import make_trajectory

__all__ = ["is_system", "controller_model", "CoopSetup", "CoopResult", "FixedCooperativeController", "build_coop",
           "simulate_coop", "coop_metrics", "run_coop_scenario", "coop_summary", "run_cli",
           "pattern_events", "run_pattern", "campaign_cli",
           "coop_measurement"]


def is_system(name: str) -> bool:
    """Whether ``name`` (under robots/ or a path) is a cooperating-system file."""
    from derive.system import is_system_file
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return any(is_system_file(c) for c in (name, os.path.join(here, "robots", f"{name}.yaml")))


class FixedCooperativeController:
    """Non-adaptive comparison: ``u = E (EᵀE)⁻¹ (Y_x θ_0 - K_D r)``, the adaptive controller's
    command at its initial values; a stuck actuator leaves a persistent error.

    Parameters
    ----------
    model : object
        ``E`` and ``task_regressor`` (see :mod:`reference.cooperative_controller`).
    theta : (p,) array_like
    lam, K : float or (n_c,) array_like
    u_max : float, optional
    """

    def __init__(self, model, theta, lam, K, u_max=None):
        self.model = model
        self.theta = np.asarray(theta, dtype=float)
        self.lam = np.asarray(lam, dtype=float)
        self.K = np.asarray(K, dtype=float)
        self.u_max = u_max

    def step(self, xc, xcd, q, xc_ref, xcd_ref, xcdd_ref):
        e, ed = xc - xc_ref, xcd - xcd_ref
        r = ed + self.lam * e
        E = np.asarray(self.model.E(xc, q), dtype=float)
        Y = np.asarray(self.model.task_regressor(xc, xcd, q, xcd_ref - self.lam * e,
                                                 xcdd_ref - self.lam * ed), dtype=float)
        u = E @ np.linalg.solve(E.T @ E, Y @ self.theta - self.K * r)
        return u if self.u_max is None else np.clip(u, -self.u_max, self.u_max)


@dataclass
class CoopSetup:
    """Everything a run needs (built by :func:`build_coop`)."""

    scenario: CoopScenario
    system: object
    model: object
    plant_cls: type
    theta_true: np.ndarray
    theta0: np.ndarray
    trajectory: object
    events: list
    xc0: np.ndarray
    xcd0: np.ndarray
    model_backend: str = "reference"

    def adaptive(self):
        """A fresh :class:`~reference.cooperative_controller.NumpyCooperativeController`."""
        from reference.cooperative_controller import NumpyCooperativeController
        sc = self.scenario
        kw = dict(sc.controller)
        try:
            return NumpyCooperativeController(self.model, self.theta0, sc.dt,
                                              reference=self.trajectory,
                                              reference_duration=sc.duration, **kw)
        except ValueError as exc:
            raise ScenarioError(sc.source, "controller", str(exc)) from exc

    def fixed(self, adaptive) -> FixedCooperativeController:
        """Comparison controller with the adaptive one's ``λ`` and ``K_D``."""
        return FixedCooperativeController(self.model, self.theta0, adaptive.lam, adaptive.K,
                                          self.scenario.controller.get("u_max"))


_MODEL_API = ("E", "task_regressor", "task_inertia", "ik", "THETA", "N_TASK", "N_JOINTS")


def controller_model(system, backend: str = "auto"):
    """The model functions the controller evaluates: ``(model, backend name)``.

    ``"generated"``: the system's generated package (``generated.<name>``, compiled C);
    ``"reference"``: :class:`reference.cooperative_controller.ReferenceSystemModel` (numpy);
    ``"auto"``: the generated package when it imports and has the functions, else the
    reference. The plants always use the reference.
    """
    import importlib
    from reference.cooperative_controller import ReferenceSystemModel
    if backend in ("auto", "generated"):
        try:
            mod = importlib.import_module(f"generated.{system.name}")
            if all(hasattr(mod, a) for a in _MODEL_API) and mod.N_JOINTS == system.n_joints \
                    and np.array_equal(np.asarray(mod.THETA), system.theta):
                return mod, "generated"
        except ImportError:
            pass
        if backend == "generated":
            raise LookupError(f"no generated package generated.{system.name} with the model "
                              f"functions {_MODEL_API} for this description")
    return ReferenceSystemModel(system), "reference"


def build_coop(sc: CoopScenario, events=None, backend: str = "auto") -> CoopSetup:
    """Load the system and assemble a :class:`CoopSetup` (``events`` overrides the scenario's;
    ``backend`` chooses the controller's model functions, see :func:`controller_model`)."""
    from derive.description import InputError
    from derive.system import load_system
    try:
        system = load_system(sc.robot)
    except InputError as exc:
        raise ScenarioError(sc.source, "robot", str(exc)) from exc
    try:
        model, model_backend = controller_model(system, backend)
    except LookupError as exc:
        raise ScenarioError(sc.source, "robot", str(exc)) from exc
    theta_true, theta0 = resolve_parameters(sc, system.theta)
    traj = make_trajectory(sc.trajectory, system.n_c, sc.source, "trajectory", sc.base_dir)
    if events is None:
        events = sc.failures(system.arm_joints)
    xc0, xcd0, _ = traj(0.0)
    if sc.initial_error is not None:
        err = np.asarray(sc.initial_error, dtype=float)
        if err.shape != (system.n_c,):
            raise ScenarioError(sc.source, "initial_error",
                                f"has {err.size} entries, the task has {system.n_c}")
        xc0 = xc0 + err
    q = None
    for t in np.linspace(0.0, sc.duration, 51):
        try:
            q = model.ik(traj(t)[0], q)
        except ValueError as exc:
            raise ScenarioError(sc.source, "trajectory", f"at t = {t:g} s: {exc}") from exc
    if events:
        from reference.patterns import PatternError, check_pattern
        try:
            q = model.ik(traj(0.0)[0])
            check_pattern(model.E(traj(0.0)[0], q), [e.index for e in events],
                          f"{sc.source}: failures: the final pattern")
        except PatternError as exc:
            raise ScenarioError(sc.source, "failures", str(exc)) from exc
    return CoopSetup(sc, system, model, PLANTS[sc.plant], theta_true, theta0, traj,
                     list(events), np.asarray(xc0, dtype=float), np.asarray(xcd0, dtype=float),
                     model_backend)


@dataclass
class CoopResult:
    """Logged signals at the control ticks (shapes ``(N, n_c)`` or ``(N, nm)``)."""

    t: np.ndarray
    xc: np.ndarray
    xc_ref: np.ndarray
    e: np.ndarray
    r: np.ndarray
    u_cmd: np.ndarray
    u_act: np.ndarray
    failed: np.ndarray
    theta_norm: np.ndarray
    rho_norm: np.ndarray
    K_norm: np.ndarray
    V: Optional[np.ndarray]
    internal_force: Optional[np.ndarray]
    guarded: np.ndarray
    events: list = field(default_factory=list)
    dt: float = 0.0
    label: str = ""
    task: str = "planar"
    finite: bool = True
    windows: Optional[dict] = None


def _norms(ctrl, name):
    a = getattr(ctrl, name, None)
    if a is None:
        return None
    return np.linalg.norm(np.asarray(a).reshape(a.shape[0], -1), axis=1)


def coop_measurement(noise):
    """What the controller reads: ``measure(xc, xcd, q) -> (xc, xcd, q)`` (identity without noise).

    ``x_c`` gets ``noise.q`` and ``ẋ_c`` ``noise.qd`` (Gaussian, no quantisation: the pose is
    computed, not read from an encoder); ``q`` gets ``noise.q`` rounded to ``noise.quantum``.
    Two generators, seeded ``seed`` and ``seed + 1``, restarted by each call.
    """
    if noise is None or not noise.active:
        return lambda xc, xcd, q: (xc, xcd, q)
    from .noise import MeasurementNoise
    task = MeasurementNoise(noise.q, noise.qd, 0.0, int(noise.seed))
    joints = MeasurementNoise(noise.q, 0.0, noise.quantum, int(noise.seed) + 1)

    def measure(xc, xcd, q):
        xm, xdm = task.measure(xc, xcd)
        return xm, xdm, joints.measure(q, np.zeros_like(q))[0]
    return measure


def simulate_coop(setup: CoopSetup, controller, label: str = "", lyapunov: bool = True,
                  progress: bool = False, window: Optional[float] = None) -> CoopResult:
    """Run the sampled closed loop on the scenario's plant (module docstring).

    ``window`` (s): also record, per window of that length, the largest ``|θ̂|``, ``|ρ̂|``,
    ``|K̂|`` entries, ``|e|``, and the drifts ``|θ̂ - θ̂(0)|``, ``|K̂ - K̂(0)|`` (largest entries,
    ``CoopResult.windows``).
    """
    sc = setup.scenario
    measure = coop_measurement(getattr(sc, "noise", None))
    plant = setup.plant_cls(setup.system, setup.theta_true)
    nm, n_c = plant.nm, plant.n_c
    dt, N = sc.dt, int(round(sc.duration / sc.dt))
    h = dt / sc.substeps
    inj = CoopInjector(setup.events, nm)
    y = plant.initial_state(setup.xc0, setup.xcd0)
    L = {k: np.full((N, n_c), np.nan) for k in ("xc", "xc_ref", "e", "r")}
    U = {k: np.full((N, nm), np.nan) for k in ("u_cmd", "u_act", "th", "rho", "K")}
    failed = np.zeros((N, nm), dtype=bool)
    want_V = lyapunov and hasattr(controller, "lyapunov")
    V = np.full(N, np.nan) if want_V else None
    Fint = np.full(N, np.nan) if plant.kind == "closed_chain" else None
    guarded = np.zeros(N, dtype=int)
    lam = np.asarray(controller.lam, dtype=float)
    W = None
    if window:
        nw = int(np.ceil(N * dt / window - 1e-9))
        W = {"window_s": float(window), **{k: np.zeros(nw) for k in (
            "theta", "rho", "K", "e", "theta_drift", "K_drift")}}
        start = {n: getattr(controller, n) for n in ("theta_hat", "K_hat")}
    prev, finite = None, True
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=N, desc=label or "simulate", unit="step", mininterval=0.5, leave=False)
    for k in range(N):
        t = k * dt
        xc, xcd, q = plant.measure(y)
        ref = setup.trajectory(t)
        th, rho, Kn = (_norms(controller, n) for n in ("theta_hat", "rho_hat", "K_hat"))
        e = xc - ref[0]
        r = (xcd - ref[1]) + lam * e
        if want_V:
            pat = inj.pattern
            try:
                V[k] = controller.lyapunov(r, plant.inertia(xc, q), setup.theta_true, pat,
                                           inj.stuck)
            except LookupError:      # active pattern not among the controller's
                pass
        u = np.asarray(controller.step(*measure(xc, xcd, q), *ref), dtype=float)
        inj.activate(t, prev, u)
        if not (np.all(np.isfinite(u)) and np.all(np.isfinite(y))):
            finite = False
            break
        L["xc"][k], L["xc_ref"][k], L["e"][k], L["r"][k] = xc, ref[0], e, r
        U["u_cmd"][k], U["u_act"][k] = u, inj.apply(u)
        failed[k] = inj.failed
        if th is not None:
            U["th"][k], U["rho"][k], U["K"][k] = th, rho, Kn
        guarded[k] = int(np.sum(getattr(controller, "guarded", 0)))
        if W is not None:
            w = min(int(t / window + 1e-9), W["e"].size - 1)
            for key, name in (("theta", "theta_hat"), ("rho", "rho_hat"), ("K", "K_hat")):
                W[key][w] = max(W[key][w], float(np.max(np.abs(getattr(controller, name)))))
            W["e"][w] = max(W["e"][w], float(np.max(np.abs(e))))
            for key, name in (("theta_drift", "theta_hat"), ("K_drift", "K_hat")):
                W[key][w] = max(W[key][w], float(np.max(np.abs(getattr(controller, name)
                                                                - start[name]))))
        if Fint is not None and k % 10 == 0:
            f = plant.internal_force(y, inj.apply(u))
            Fint[k] = np.nan if f is None else f
        for s in range(sc.substeps):
            a, b = t + s * h, t + (s + 1) * h
            while True:
                inj.activate(a, prev, u)
                tau = inj.apply(u)
                stop = min(b, inj.next_time(a))
                y = rk4_step(lambda _t, z: plant.rhs(z, tau), a, y, stop - a)
                prev = tau
                if stop >= b - 1e-15:
                    break
                a = stop
        if bar is not None and (k + 1) % 200 == 0:
            bar.update(200)
    if bar is not None:
        bar.close()
    return CoopResult(t=np.arange(N) * dt, xc=L["xc"], xc_ref=L["xc_ref"], e=L["e"], r=L["r"],
                      u_cmd=U["u_cmd"], u_act=U["u_act"], failed=failed, theta_norm=U["th"],
                      rho_norm=U["rho"], K_norm=U["K"], V=V, internal_force=Fint,
                      guarded=guarded, events=list(setup.events), dt=dt, label=label,
                      task=setup.system.task, finite=finite,
                      windows=None if W is None else {k: (v.tolist() if isinstance(v, np.ndarray)
                                                          else v) for k, v in W.items()})


def coop_labels(res) -> list:
    """Task coordinate names: ``x, y, phi`` or ``x, y, z, roll, pitch, yaw``."""
    return ["x", "y", "phi"] if res.task == "planar" else ["x", "y", "z", "roll", "pitch",
                                                          "yaw"]


def coop_metrics(res: CoopResult, threshold: float = 1e-3, final_window: float = 2.0,
                 target: Optional[float] = None) -> dict:
    """Figures of merit, JSON-ready (definitions as :mod:`simulate.metrics`, per task coordinate).

    A run that produced non-finite values has ``finite = false`` and never meets the target.
    """
    t, e = res.t, res.e
    err = np.max(np.abs(e), axis=1)
    err = np.where(np.isfinite(err), err, np.inf)
    bounds = segment_bounds(t, res.dt, [ev.time for ev in res.events])
    segments = []
    for a, b in bounds:
        m = (t >= a - 1e-12) & (t < b - 1e-12)
        seg = {"start": a, "end": b, "max": np.max(np.abs(e[m]), axis=0).tolist(),
               "rms": np.sqrt(np.mean(e[m] ** 2, axis=0)).tolist(),
               "reconverge_s": reconvergence_delay(t, err, a, b, threshold)}
        segments.append(seg)
    failures = []
    for ev in res.events:
        d = ev.as_dict()
        k = next((s for s, (a, _) in enumerate(bounds) if abs(a - ev.time) < 1e-9), None)
        d["reconverge_s"] = None if k is None else segments[k]["reconverge_s"]
        d["reconverged"] = d["reconverge_s"] is not None
        failures.append(d)
    T = float(t[-1] + res.dt)
    fw = t >= T - final_window - 1e-12
    final = np.max(np.abs(e[fw]), axis=0)
    out = {"label": res.label, "duration_s": T, "dt_s": res.dt, "threshold": threshold,
           "coordinates": coop_labels(res), "segments": segments, "failures": failures,
           "initial_convergence_s": segments[0]["reconverge_s"],
           "final_window": {"seconds": final_window, "max": final.tolist(),
                            "max_all": float(np.max(final))},
           "torque": {"max_abs_cmd": np.nanmax(np.abs(res.u_cmd), axis=0).tolist(),
                      "max_abs_applied": np.nanmax(np.abs(res.u_act), axis=0).tolist()},
           "finite": bool(res.finite)}
    if np.any(np.isfinite(res.theta_norm)):
        out["estimates"] = {"theta_norm_max": np.nanmax(res.theta_norm, axis=0).tolist(),
                            "rho_norm_max": np.nanmax(res.rho_norm, axis=0).tolist(),
                            "K_norm_max": np.nanmax(res.K_norm, axis=0).tolist(),
                            "finite": bool(res.finite)}
        out["guard_active_ticks"] = int(np.count_nonzero(res.guarded))
    if res.V is not None and np.any(np.isfinite(res.V)):
        rises = []
        for a, b in bounds:
            m = (t > a + 1e-12) & (t < b - 1e-12) & np.isfinite(res.V)
            dv = np.diff(res.V[m])
            rises.append(float(dv.max()) if dv.size else 0.0)
        out["lyapunov"] = {"start": float(res.V[0]), "end": float(np.nanmax(res.V[-1:])),
                           "max_rise_within_segments": rises}
    if res.internal_force is not None and np.any(np.isfinite(res.internal_force)):
        out["internal_force"] = {"max": float(np.nanmax(res.internal_force)),
                                 "final": float(res.internal_force[np.isfinite(
                                     res.internal_force)][-1])}
    if target is not None:
        out["final_window"]["target"] = target
        out["final_window_ok"] = bool(res.finite and np.all(final < target))
    return to_jsonable(out)


def pattern_events(pattern, times, values, arm_joints, mode: str = "stuck") -> list:
    """Failure events of one pattern (0-based arm-major indices), one time and value each."""
    from .coop_plant import CoopFailure
    cuts = np.cumsum((0,) + tuple(arm_joints))
    out = []
    for j, t, v in zip(pattern, times, values):
        arm = int(np.searchsorted(cuts, j, side="right"))
        out.append(CoopFailure(arm, int(j - cuts[arm - 1] + 1), int(j), float(t), mode,
                               None if mode != "stuck" else float(v)))
    return sorted(out, key=lambda e: e.time)


def run_pattern(sc: CoopScenario, pattern, times, values, mode: str = "stuck") -> dict:
    """One campaign run: the scenario with the failures of ``pattern`` instead of its own.

    Returns the adaptive run's :func:`coop_metrics` (no figures, no comparison run); the
    patterns a campaign should draw from are ``build_coop(sc).adaptive().patterns``.
    """
    setup = build_coop(sc, events=[])
    setup.events = pattern_events(pattern, times, values, setup.system.arm_joints, mode)
    res = simulate_coop(setup, setup.adaptive(), "adaptive", lyapunov=False)
    mc = sc.metrics
    return coop_metrics(res, float(mc.get("threshold", 1e-3)),
                        float(mc.get("final_window", 2.0)), float(mc.get("target", 1e-3)))


def default_coop_scenario_path(system: str, purpose: str = "default") -> str:
    """``simulate/scenarios/<system>_<purpose>.yaml``; a campaign falls back to ``_default``."""
    path = os.path.join(SCENARIO_DIR, f"{system}_{purpose}.yaml")
    if purpose != "default" and not os.path.isfile(path):
        path = os.path.join(SCENARIO_DIR, f"{system}_default.yaml")
    return path


def run_coop_scenario(sc: CoopScenario, out_dir: Optional[str] = None, progress: bool = True,
                      plots: bool = True, backend: str = "auto") -> dict:
    """Adaptive run (and the fixed comparison when asked), ``metrics.json`` and figures."""
    out_dir = out_dir or os.path.join("sim_out", sc.robot, sc.name)
    t0 = time.perf_counter()
    setup = build_coop(sc, backend=backend)
    ctrl = setup.adaptive()
    t_setup = time.perf_counter() - t0
    mc = sc.metrics
    thr = float(mc.get("threshold", 1e-3))
    window = float(mc.get("final_window", 2.0))
    target = float(mc.get("target", 1e-3))
    t1 = time.perf_counter()
    adaptive = simulate_coop(setup, ctrl, "adaptive", progress=progress)
    results = {"adaptive": adaptive}
    doc = {"scenario": sc.name, "scenario_file": sc.source, "robot": sc.robot,
           "kind": "cooperative", "plant": sc.plant, "controller_impl": "numpy",
           "controller_model": setup.model_backend,
           "controller": sc.controller, "duration_s": sc.duration, "dt_s": sc.dt,
           "substeps": sc.substeps, "n_patterns": ctrl.N, "patterns": ctrl.patterns,
           "excluded_patterns": [{"pattern": p, "cond": c} for p, c in ctrl.excluded_patterns],
           "state_size": ctrl.state_size,
           "gains": {"lam": ctrl.lam, "K": ctrl.K, "Gamma": float(ctrl.Gamma.max()),
                     "Gamma_rho": float(ctrl.Gamma_rho.max()), "gamma": float(ctrl.gamma.max())},
           "failures": [e.as_dict() for e in setup.events],
           "initial_estimate_rel_error": float(np.linalg.norm(setup.theta0 - setup.theta_true)
                                               / np.linalg.norm(setup.theta_true)),
           "adaptive": coop_metrics(adaptive, thr, window, target),
           "runtime_s": {"setup": t_setup, "adaptive": time.perf_counter() - t1}}
    if sc.comparison:
        t2 = time.perf_counter()
        fixed = simulate_coop(setup, setup.fixed(ctrl), "fixed", lyapunov=False,
                              progress=progress)
        doc["runtime_s"]["fixed"] = time.perf_counter() - t2
        doc["fixed"] = coop_metrics(fixed, thr, window, target)
        results["fixed"] = fixed
    os.makedirs(out_dir, exist_ok=True)
    files = []
    if plots:
        from .coop_plots import plot_coop_all
        files = plot_coop_all(adaptive, out_dir, results.get("fixed"), thr)
    doc = to_jsonable(doc)
    files.insert(0, write_metrics(doc, out_dir))
    return {**doc, "results": results, "files": files, "out_dir": out_dir}


def coop_summary(doc: dict) -> str:
    """Plain-text summary of :func:`run_coop_scenario`'s result."""
    a, f = doc["adaptive"], doc.get("fixed")
    w = a["final_window"]["seconds"]
    fmt = (lambda x: "-" if x is None else f"{x:.2e}")
    lines = [f"{doc['robot']} / {doc['scenario']}: {doc['duration_s']:g} s at "
             f"{1 / doc['dt_s']:g} Hz, plant={doc['plant']}, {doc['n_patterns']} patterns "
             f"({len(doc['excluded_patterns'])} excluded), state {doc['state_size']} numbers, "
             f"model functions: {doc['controller_model']}",
             f"{'coord':>6}  {'max|e| last %gs adaptive' % w:>26}  {'fixed':>10}"]
    for i, name in enumerate(a["coordinates"]):
        lines.append(f"{name:>6}  {fmt(a['final_window']['max'][i]):>26}  "
                     f"{fmt(f['final_window']['max'][i]) if f else '-':>10}")
    for ev in a["failures"]:
        rc = ev["reconverge_s"]
        what = f"stuck {ev['value']:+.3g}" if ev["mode"] == "stuck" else ev["mode"]
        lines.append(f"failure arm {ev['arm']} joint {ev['joint']} {what} at {ev['time']:g} s"
                     f" -> re-converged after {'NEVER' if rc is None else f'{rc:.3f} s'}")
    if "internal_force" in a:
        lines.append(f"internal force: max {a['internal_force']['max']:.3g}")
    lines.append(f"target max|e| < {a['final_window']['target']} in the last {w:g} s: "
                 f"{'met' if a.get('final_window_ok') else 'NOT met'}; estimates "
                 f"{'finite' if a['finite'] else 'NOT finite'}")
    lines.append("runtime: " + ", ".join(f"{k} {v:.1f} s" for k, v in doc["runtime_s"].items()))
    return "\n".join(lines)


def run_cli(args) -> int:
    """``python -m simulate run SYSTEM``; the exit status (2 on a scenario error)."""
    from dataclasses import replace
    path = args.scenario or default_coop_scenario_path(
        args.robot, "campaign" if getattr(args, "command", "run") == "campaign" else "default")
    sc = load_coop_scenario(path)
    if sc.robot != args.robot:
        raise ScenarioError(path, "robot", f"the scenario is for {sc.robot!r}, not "
                                           f"{args.robot!r}")
    if getattr(args, "duration", None):
        sc = replace(sc, duration=args.duration)
    if getattr(args, "command", "run") == "campaign":
        return campaign_cli(args, sc)
    backend = {"auto": "auto", "generated": "generated",
               "numpy": "reference"}[getattr(args, "controller", "auto")]
    doc = run_coop_scenario(sc, args.out, progress=not args.no_progress,
                            plots=not args.no_plots, backend=backend)
    print(coop_summary(doc))
    print(f"wrote {', '.join(doc['files'])}")
    return 0 if doc["adaptive"].get("final_window_ok", True) else 1


def campaign_cli(args, sc: CoopScenario) -> int:
    """``python -m simulate campaign SYSTEM``: the cooperative campaign (docs/campaigns.md)."""
    from .campaign.cooperative import cooperative_campaign
    from .cli import campaign_modes, run_and_report

    modes = campaign_modes(args)
    for opt in ("package", "plant", "regressor"):
        if getattr(args, opt, None):
            raise ScenarioError("<command line>", f"--{opt}", "not used by the campaign of a "
                                "cooperating system (the plant is the scenario's `plant`)")
    if getattr(args, "controller", "auto") == "generated":
        raise ScenarioError("<command line>", "--controller", "the cooperative campaign runs "
                                                              "the numpy controller")
    camp = cooperative_campaign(sc, samples=args.samples, seed=args.seed,
                                max_patterns=args.max_patterns, modes=modes,
                                fraction=args.fraction)
    return run_and_report(camp, sc.robot, args)
