"""Plants of a cooperating system and the failures of its actuators.

Two plants with the same interface (state ``y``, ``rhs(y, tau)``, ``measure(y) -> (xc, xcd, q)``,
``initial_state(xc, xcd)``), both with the true parameters:

:class:`TaskSpacePlant`
    The task-space dynamics ``D ẍ_c + C ẋ_c + g = Eᵀ τ`` (docs/cooperative.md), state
    ``(x_c, ẋ_c)``; the joint positions come from inverse kinematics, warm-started at the last
    solution.
:class:`ClosedChainPlant`
    Independent of the task-space derivation: every arm's joint-space dynamics, the object's
    Newton–Euler equations and the grasp constraints with their constraint wrenches
    (``reference.cooperative.closed_chain_forward_dynamics``, evaluated by
    ``reference.cooperative_fast.FastSystem``), state ``(q, q̇)`` of all joints
    arm-major. The object pose and rates are measured through arm 1's kinematics and grasp
    (``reference.cooperative.object_state``).

Failures (:class:`CoopFailure`): actuator ``j`` (arm-major) applies its command until its
failure time, then a constant: ``stuck`` at a given value, ``lock`` at the torque applied just
before, ``float`` at zero; so ``τ = v + σ (τ̄ - v)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

__all__ = ["CoopFailure", "CoopInjector", "TaskSpacePlant", "ClosedChainPlant",
           "object_coordinates", "PLANTS"]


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

    Parameters
    ----------
    system : SystemDescription
    theta : (p,) array_like
        True parameters.
    """

    kind = "task_space"

    def __init__(self, system, theta):
        from reference import cooperative as coop
        self.system, self.c = system, coop
        self.theta = np.asarray(theta, dtype=float)
        self.n_c, self.nm = system.n_c, system.n_joints
        self._q = None

    def _ik(self, xc):
        self._q = np.asarray(self.c.ik(self.system, xc, self._q), dtype=float)
        return self._q

    def initial_state(self, xc, xcd) -> np.ndarray:
        self._q = None
        self._ik(xc)
        return np.concatenate([xc, xcd])

    def rhs(self, y, tau) -> np.ndarray:
        xc, xcd = y[:self.n_c], y[self.n_c:]
        xcdd = self.c.task_forward_dynamics(self.system, xc, xcd, self._ik(xc), tau, self.theta)
        return np.concatenate([xcd, xcdd])

    def measure(self, y):
        xc, xcd = y[:self.n_c], y[self.n_c:]
        return xc.copy(), xcd.copy(), self._ik(xc).copy()

    def inertia(self, xc, q):
        return self.c.task_inertia(self.system, xc, q, self.theta)

    def internal_force(self, y, tau):
        return None


class ClosedChainPlant:
    """Closed-chain plant (module docstring); same parameters as :class:`TaskSpacePlant`."""

    kind = "closed_chain"

    def __init__(self, system, theta):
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

    def inertia(self, xc, q):
        return self.c.task_inertia(self.system, xc, q, self.theta)

    def internal_force(self, y, tau):
        """Squeezing force of the grasp wrenches (N; ``reference.cooperative.internal_force``)."""
        q, qd = y[:self.nm], y[self.nm:]
        W = self._fast.closed_chain_forward_dynamics(q, qd, tau, self.theta)[2]
        return float(self.c.internal_force(self.system, q, W))


#: Plant classes by scenario name.
PLANTS = {"closed_chain": ClosedChainPlant, "task_space": TaskSpacePlant}
