"""A cooperating system's sampled closed loop: :class:`CoopResult` and :func:`simulate_coop`.

Timing model as for single arms (:mod:`simulate.loop`, :func:`simulate.loop.sampled_loop` with
the task-space :class:`SystemRecorder`): the controller runs every ``dt`` on the measured
``(x_c, ẋ_c, q)`` (with the scenario's ``noise``, :func:`coop_measurement`), its commands are
held, the plant is integrated with RK4 on ``substeps`` sub-steps, split at failure instants.
Logged at the control ticks: object pose and reference, errors ``e = x_c - xc_ref`` and ``r``,
commanded and applied torques, the true joint speeds ``q̇`` (``qd``), the failure state, per actuator the norms of ``θ̂_j``, ``ρ̂_j``,
``K̂_j`` (over all pattern blocks, whatever their shapes), ``V`` (for the numpy oracle, with the
active pattern's ideal estimates), and, on the closed chain, the internal (squeezing) force.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..loop import sampled_loop
from .plant import CoopInjector

__all__ = ["CoopResult", "SystemRecorder", "coop_measurement", "simulate_coop"]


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
    qd: Optional[np.ndarray] = None
    events: list = field(default_factory=list)
    dt: float = 0.0
    label: str = ""
    task: str = "planar"
    finite: bool = True
    windows: Optional[dict] = None
    closure: Optional[dict] = None


def coop_measurement(noise):
    """What the controller reads: ``measure(xc, xcd, q) -> (xc, xcd, q)`` (identity without noise).

    ``x_c`` gets ``noise.q`` and ``ẋ_c`` ``noise.qd`` (Gaussian, no quantisation: the pose is
    computed, not read from an encoder); ``q`` gets ``noise.q`` rounded to ``noise.quantum``.
    Two generators, seeded ``seed`` and ``seed + 1``, restarted by each call.
    """
    if noise is None or not noise.active:
        return lambda xc, xcd, q: (xc, xcd, q)
    from ..noise import MeasurementNoise
    task = MeasurementNoise(noise.q, noise.qd, 0.0, int(noise.seed))
    joints = MeasurementNoise(noise.q, 0.0, noise.quantum, int(noise.seed) + 1)

    def measure(xc, xcd, q):
        xm, xdm = task.measure(xc, xcd)
        return xm, xdm, joints.measure(q, np.zeros_like(q))[0]
    return measure


def _estimates(ctrl):
    """``(θ̂, ρ̂, K̂)`` of an adaptive controller (any shapes whose first axis is the
    actuator), or ``None`` for one without estimates."""
    if not hasattr(ctrl, "theta_hat"):
        return None
    return ctrl.theta_hat, ctrl.rho_hat, ctrl.K_hat


class SystemRecorder:
    """Task-space recorder of :func:`simulate.loop.sampled_loop` for a cooperating system.

    Parameters
    ----------
    plant : TaskSpacePlant or ClosedChainPlant
        ``nm`` actuators, ``n_c`` task coordinates.
    controller : object
        ``step``, ``lam``; the estimates ``theta_hat``, ``rho_hat``, ``K_hat`` (any shapes
        whose first axis is the actuator) and ``lyapunov`` when it has them.
    setup : CoopSetup
        Trajectory, true parameters.
    injector : CoopInjector
        The run's failures (its pattern and stuck values enter ``V``).
    n_ticks : int
    lyapunov : bool
        Log ``V`` when the controller has a ``lyapunov`` method.
    window : float, optional
        Window length (s) of the per-window maxima (:func:`simulate_coop`).
    estimate_every : int
        Read the estimates every that many ticks.
    """

    def __init__(self, plant, controller, setup, injector, n_ticks: int, lyapunov: bool = True,
                 window: Optional[float] = None, estimate_every: int = 1):
        sc = setup.scenario
        N, nm, n_c = n_ticks, plant.nm, plant.n_c
        self.plant, self.setup, self.controller = plant, setup, controller
        self.injector = injector
        self.dt, self.window = sc.dt, window
        self.measure = coop_measurement(getattr(sc, "noise", None))
        self.project = getattr(plant, "project", None)
        self.rhs, self.torque = plant.rhs, None
        self.every = max(int(estimate_every), 1)
        self.L = {k: np.full((N, n_c), np.nan) for k in ("xc", "xc_ref", "e", "r")}
        self.U = {k: np.full((N, nm), np.nan) for k in ("u_cmd", "u_act", "th", "rho", "K", "qd")}
        self.failed = np.zeros((N, nm), dtype=bool)
        self.want_V = lyapunov and hasattr(controller, "lyapunov")
        self.V = np.full(N, np.nan) if self.want_V else None
        self.Fint = np.full(N, np.nan) if plant.kind == "closed_chain" else None
        self.guarded = np.zeros(N, dtype=int)
        self.lam = np.asarray(getattr(controller, "lam", np.nan), dtype=float)
        self.est0 = _estimates(controller)
        self.W = None
        if window:
            nw = int(np.ceil(N * sc.dt / window - 1e-9))
            self.W = {"window_s": float(window), **{k: np.zeros(nw) for k in (
                "theta", "rho", "K", "e", "theta_drift", "K_drift")}}
        self.finite = True
        self._tick = None

    def settle(self, y):
        """``y`` put back on the grasp closure (task-space plant), else as it is."""
        return y if self.project is None else self.project(y)

    def observe(self, k, t, y, controller):
        """``(measured (x_c, ẋ_c, q), reference)``; reads the estimates and logs ``V``
        before the step."""
        plant, inj = self.plant, self.injector
        xc, xcd, q = plant.measure(y)
        ref = self.setup.trajectory(t)
        est = _estimates(controller) if self.est0 is not None and k % self.every == 0 \
            else None
        e = xc - ref[0]
        if self.want_V:
            try:
                self.V[k] = controller.lyapunov((xcd - ref[1]) + self.lam * e,
                                                plant.inertia(xc, q), self.setup.theta_true,
                                                inj.pattern, inj.stuck)
            except LookupError:      # active pattern not among the controller's
                pass
        self._tick = (xc, xcd, est, e)
        return self.measure(xc, xcd, q), ref

    def record(self, k, t, y, ref, u, inj) -> bool:
        """Log tick ``k``; false (the run ends, ``finite`` false) on non-finite values."""
        xc, xcd, est, e = self._tick
        L, U, W = self.L, self.U, self.W
        if not (np.all(np.isfinite(u)) and np.all(np.isfinite(y))):
            self.finite = False
            return False
        L["xc"][k], L["xc_ref"][k], L["e"][k] = xc, ref[0], e
        L["r"][k] = (xcd - ref[1]) + self.lam * e
        ua = inj.apply(u)
        U["u_cmd"][k], U["u_act"][k] = u, ua
        U["qd"][k] = self.plant.joint_rates(y)
        self.failed[k] = inj.failed
        if est is not None:
            for key, a in zip(("th", "rho", "K"), est):
                U[key][k] = np.linalg.norm(a.reshape(a.shape[0], -1), axis=1)
        self.guarded[k] = int(np.sum(getattr(self.controller, "guarded", 0)))
        if W is not None:
            self._window(t, e, est)
        if self.Fint is not None and k % 10 == 0:
            f = self.plant.internal_force(y, ua)
            self.Fint[k] = np.nan if f is None else f
        return True

    def _window(self, t, e, est):
        W, window, est0 = self.W, self.window, self.est0
        w = min(int(t / window + 1e-9), W["e"].size - 1)
        W["e"][w] = max(W["e"][w], float(np.max(np.abs(e))))
        if est is not None:
            for key, a in zip(("theta", "rho", "K"), est):
                W[key][w] = max(W[key][w], float(np.max(np.abs(a))))
            for key, i in (("theta_drift", 0), ("K_drift", 2)):
                W[key][w] = max(W[key][w], float(np.max(np.abs(est[i] - est0[i]))))


def simulate_coop(setup, controller, label: str = "", lyapunov: bool = True,
                  progress: bool = False, window: Optional[float] = None,
                  estimate_every: int = 1) -> CoopResult:
    """Run the sampled closed loop on the scenario's plant (module docstring).

    ``setup``: a :class:`~simulate.system.setup.CoopSetup`. ``window`` (s): also record, per
    window of that length, the largest ``|θ̂|``, ``|ρ̂|``, ``|K̂|`` entries, ``|e|``, and the
    drifts ``|θ̂ - θ̂(0)|``, ``|K̂ - K̂(0)|`` (largest entries, ``CoopResult.windows``).
    ``estimate_every``: read the estimates (their norms and window maxima) every that many
    ticks only (the norms are ``nan`` in between); reading them costs about as much as a step
    of the compiled controller, so long runs read them every 10 ms. ``V`` is logged for a
    controller with a ``lyapunov`` method (the numpy oracle).
    """
    sc = setup.scenario
    plant = setup.plant()
    dt, N = sc.dt, int(round(sc.duration / sc.dt))
    inj = CoopInjector(setup.events, plant.nm)
    y = plant.initial_state(setup.xc0, setup.xcd0)
    rec = SystemRecorder(plant, controller, setup, inj, N, lyapunov, window, estimate_every)
    sampled_loop(rec, controller, inj, y, N, dt, sc.substeps, progress, label)
    L, U, W = rec.L, rec.U, rec.W
    return CoopResult(t=np.arange(N) * dt, xc=L["xc"], xc_ref=L["xc_ref"], e=L["e"], r=L["r"],
                      u_cmd=U["u_cmd"], u_act=U["u_act"], failed=rec.failed,
                      theta_norm=U["th"], rho_norm=U["rho"], K_norm=U["K"], V=rec.V,
                      internal_force=rec.Fint, guarded=rec.guarded, qd=U["qd"], events=list(setup.events),
                      dt=dt, label=label, task=setup.system.task, finite=rec.finite,
                      closure=getattr(plant, "closure", None),
                      windows=None if W is None else {k: (v.tolist() if isinstance(v, np.ndarray)
                                                          else v) for k, v in W.items()})
