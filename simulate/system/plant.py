"""Plants of a cooperating system and the failures of its actuators.

Two plants with the same interface (state ``y``, ``rhs(y, tau)``, ``measure(y) -> (xc, xcd, q)``,
``initial_state(xc, xcd)``), both with the true parameters:

:class:`TaskSpacePlant`
    The task-space dynamics ``D ẍ_c + C ẋ_c + g = Eᵀ τ`` (docs/cooperative.md), state
    ``(x_c, ẋ_c, q)`` with ``q̇ = E ẋ_c``, evaluated by the system's generated package
    (compiled C) or the numpy reference; ``q`` is put back on the grasp closure by inverse
    kinematics every few ticks.
:class:`ClosedChainPlant`
    Independent of the task-space derivation: every arm's joint-space dynamics, the object's
    Newton–Euler equations and the grasp constraints with their constraint wrenches
    (``reference.cooperative.closed_chain_forward_dynamics``, evaluated by
    ``reference.cooperative_fast.FastSystem``), state ``(q, q̇)`` of all joints
    arm-major. The object pose and rates are measured through arm 1's kinematics and grasp
    (``reference.cooperative.object_state``).

:class:`~simulate.system.mujoco_plant.MujocoSystemPlant` (``plant: mujoco``)
    MuJoCo: the arms, the object a free body, the grasps weld equalities
    (simulate/system/mujoco_plant.py).

Failures (:class:`CoopFailure`): actuator ``j`` (arm-major) applies its command until its
failure time, then a constant: ``stuck`` at a given value, ``lock`` at the torque applied just
before, ``float`` at zero; so ``τ = v + σ (τ̄ - v)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

__all__ = ["CoopFailure", "CoopInjector", "TaskSpacePlant", "ClosedChainPlant",
           "object_coordinates", "PLANTS", "PLANT_NAMES"]


@dataclass(frozen=True)
class CoopFailure:
    """One actuator failure of a cooperating system.

    Attributes
    ----------
    arm, joint : int
        1-based arm and joint numbers.
    index : int
        0-based arm-major actuator index.
    time : float
        Failure instant (s).
    mode : {"stuck", "lock", "float"}
    value : float or None
        Stuck torque (N m) for ``stuck``.
    """

    arm: int
    joint: int
    index: int
    time: float
    mode: str = "stuck"
    value: Optional[float] = None

    @property
    def label(self) -> str:
        return f"A{self.arm}J{self.joint}"

    def as_dict(self) -> dict:
        return {"arm": self.arm, "joint": self.joint, "index": self.index, "time": self.time,
                "mode": self.mode, "value": self.value}


class CoopInjector:
    """Applied torques from commands and failure events (one actuator per joint)."""

    def __init__(self, events: Sequence[CoopFailure], n_act: int):
        self.events = sorted(events, key=lambda e: e.time)
        self.n_act = int(n_act)
        self.failed = np.zeros(self.n_act, dtype=bool)
        self.stuck = np.zeros(self.n_act)
        self._next = 0

    def activate(self, t: float, previous, command, tol: float = 1e-12) -> bool:
        """Fail every actuator whose time is ``<= t + tol``; whether any failed now."""
        changed = False
        while self._next < len(self.events) and self.events[self._next].time <= t + tol:
            ev = self.events[self._next]
            if ev.mode == "stuck":
                val = ev.value
            elif ev.mode == "float":
                val = 0.0
            else:
                val = (previous if previous is not None else command)[ev.index]
            self.failed[ev.index] = True
            self.stuck[ev.index] = float(val)
            self._next += 1
            changed = True
        return changed

    def next_time(self, after: float, tol: float = 1e-12) -> float:
        for ev in self.events[self._next:]:
            if ev.time > after + tol:
                return ev.time
        return np.inf

    def apply(self, command) -> np.ndarray:
        return np.where(self.failed, self.stuck, command)

    @property
    def pattern(self) -> tuple:
        return tuple(int(i) for i in np.flatnonzero(self.failed))


def object_coordinates(system, T, near=None) -> np.ndarray:
    """Task coordinates of an object pose ``T`` (world <- object frame).

    Planar ``(x, y, φ)``; spatial ``(x, y, z, roll, pitch, yaw)`` with ``R = Rz Ry Rx``. Angles are
    taken on the branch nearest to ``near`` (a previous value) when given.
    """
    R, p = T[:3, :3], T[:3, 3]
    if system.task == "planar":
        x = np.array([p[0], p[1], np.arctan2(R[1, 0], R[0, 0])])
        ang = slice(2, 3)
    else:
        pitch = np.arcsin(-np.clip(R[2, 0], -1.0, 1.0))
        x = np.array([p[0], p[1], p[2], np.arctan2(R[2, 1], R[2, 2]), pitch,
                      np.arctan2(R[1, 0], R[0, 0])])
        ang = slice(3, 6)
    if near is not None:
        d = x[ang] - np.asarray(near, dtype=float)[ang]
        x[ang] -= 2 * np.pi * np.round(d / (2 * np.pi))
    return x


class TaskSpacePlant:
    """Task-space plant (module docstring).

    State ``y = (x_c, ẋ_c, q)``: the joints are integrated along, ``q̇ = E(x_c, q) ẋ_c``, so
    that every right-hand side costs one ``task_forward_dynamics`` and one ``E`` (no inverse
    kinematics); :meth:`project` puts ``q`` back on the grasp closure by inverse kinematics
    (warm-started) every ``reproject`` control ticks, which keeps the closure residual at the
    solver's tolerance (RK4 drifts by about 1e-15 per step in between).

    Parameters
    ----------
    system : SystemDescription
    theta : (p,) array_like
        True parameters.
    model : object, optional
        ``E``, ``ik``, ``task_forward_dynamics``, ``task_inertia`` with the signatures of a
        generated system package (which it usually is, compiled C); default the numpy
        reference (``reference.cooperative_controller.ReferenceSystemModel``).
    reproject : int
        Control ticks between two projections.
    """

    kind = "task_space"

    def __init__(self, system, theta, model=None, reproject: int = 50):
        if model is None:
            from reference.cooperative_controller import ReferenceSystemModel
            model = ReferenceSystemModel(system)
        self.system, self.model = system, model
        self.theta = np.asarray(theta, dtype=float)
        self.n_c, self.nm = system.n_c, system.n_joints
        self.reproject = max(int(reproject), 1)
        self._ticks = 0

    def initial_state(self, xc, xcd) -> np.ndarray:
        self._ticks = 0
        q = np.asarray(self.model.ik(xc), dtype=float)
        return np.concatenate([xc, xcd, q])

    def _split(self, y):
        n = self.n_c
        return y[:n], y[n:2 * n], y[2 * n:]

    def rhs(self, y, tau) -> np.ndarray:
        xc, xcd, q = self._split(y)
        m = self.model
        xcdd = np.asarray(m.task_forward_dynamics(xc, xcd, q, tau, self.theta), dtype=float)
        qd = np.asarray(m.E(xc, q), dtype=float) @ xcd
        return np.concatenate([xcd, xcdd, qd])

    def project(self, y) -> np.ndarray:
        """``y`` with ``q`` re-solved from ``x_c`` every :attr:`reproject` calls (one call per
        control tick), else ``y`` itself."""
        self._ticks += 1
        if self._ticks % self.reproject:
            return y
        xc, xcd, q = self._split(y)
        return np.concatenate([xc, xcd, np.asarray(self.model.ik(xc, q), dtype=float)])

    def measure(self, y):
        xc, xcd, q = self._split(y)
        return xc.copy(), xcd.copy(), q.copy()

    def joint_rates(self, y) -> np.ndarray:
        """True joint speeds ``q̇ = E(x_c, q) ẋ_c`` ``(nm,)`` (rad/s | m/s)."""
        xc, xcd, q = self._split(y)
        return np.asarray(self.model.E(xc, q), dtype=float) @ xcd

    def inertia(self, xc, q):
        return np.asarray(self.model.task_inertia(xc, q, self.theta), dtype=float)

    def internal_force(self, y, tau):
        return None


class ClosedChainPlant:
    """Closed-chain plant (module docstring); same parameters as :class:`TaskSpacePlant`
    (``model`` is not used: this plant evaluates only the reference)."""

    kind = "closed_chain"

    def __init__(self, system, theta, model=None):
        from reference import cooperative as coop
        from reference.cooperative_fast import FastSystem
        self.system, self.c = system, coop
        self._fast = FastSystem(system)
        self.theta = np.asarray(theta, dtype=float)
        self.n_c, self.nm = system.n_c, system.n_joints
        self._last_xc = None

    def initial_state(self, xc, xcd) -> np.ndarray:
        q = np.asarray(self.c.ik(self.system, xc), dtype=float)
        qd = np.asarray(self.c.E(self.system, xc, q), dtype=float) @ xcd
        self._last_xc = np.asarray(xc, dtype=float)
        return np.concatenate([q, qd])

    def rhs(self, y, tau) -> np.ndarray:
        q, qd = y[:self.nm], y[self.nm:]
        qdd = self._fast.closed_chain_forward_dynamics(q, qd, tau, self.theta)[0]
        return np.concatenate([qd, qdd])

    def measure(self, y):
        q, qd = y[:self.nm].copy(), y[self.nm:].copy()
        xc, xcd, T, _ = self.c.object_state(self.system, q, qd)
        xc = object_coordinates(self.system, T, self._last_xc)
        self._last_xc = xc
        return xc, np.asarray(xcd, dtype=float), q

    def joint_rates(self, y) -> np.ndarray:
        """True joint speeds ``q̇`` ``(nm,)`` (rad/s | m/s), part of the state."""
        return np.asarray(y[self.nm:], dtype=float).copy()

    def inertia(self, xc, q):
        return self.c.task_inertia(self.system, xc, q, self.theta)

    def internal_force(self, y, tau):
        """Squeezing force of the grasp wrenches (N; ``reference.cooperative.internal_force``)."""
        q, qd = y[:self.nm], y[self.nm:]
        W = self._fast.closed_chain_forward_dynamics(q, qd, tau, self.theta)[2]
        return float(self.c.internal_force(self.system, q, W))


#: Plant classes by scenario name (``mujoco``'s, which imports this module, is added by
#: :mod:`simulate.system.setup`).
PLANTS = {"closed_chain": ClosedChainPlant, "task_space": TaskSpacePlant}
#: Every value of a scenario's ``plant``.
PLANT_NAMES = (*PLANTS, "mujoco")
