"""The simulated robot: interfaces the simulator needs and the plant built on them.

Interfaces (structural, :class:`typing.Protocol`)
-------------------------------------------------
:class:`Dynamics`
    ``n`` and ``forward_dynamics(q, qd, tau) -> qdd``, with the TRUE parameters baked in.
    Optionally ``mass_matrix(q) -> (n, n)`` (used for ``V(t)``; otherwise it is recovered from
    ``n + 1`` forward-dynamics calls).
:class:`Regressor`
    ``regressor(q, qd, v, vd) -> (n, p)`` with ``Y theta = D(q) vd + C(q, qd) v + g(q)``
    (Slotine-Li form, Christoffel ``C``), docs/algorithms.md (3.1).

Adapters turn what the rest of the project provides into these: :class:`ParametricDynamics`
(a ``forward_dynamics(q, qd, tau, theta)`` callable such as the generated package's),
:class:`RegressorDynamics` (forward dynamics from any regressor) and :func:`numeric_regressor`
(a regressor assembled column by column from an inverse-dynamics function that is linear in
``theta``).

The :class:`Plant` maps the per-actuator torques to joint torques,
``tau_i = sum_j tau_ij`` (4.1), and gives the state derivative for the integrator.
"""

from __future__ import annotations

from typing import Callable, Optional, Protocol, Sequence, runtime_checkable

import numpy as np

from derive.description import actuator_table

__all__ = ["Dynamics", "Regressor", "Plant", "ParametricDynamics", "RegressorDynamics",
           "numeric_regressor", "mass_matrix_from_forward", "joint_of_actuator"]


@runtime_checkable
class Dynamics(Protocol):
    """Forward dynamics of the robot with its true parameters."""

    n: int

    def forward_dynamics(self, q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Joint accelerations ``(n,)`` for joint torques ``tau`` ``(n,)``."""


@runtime_checkable
class Regressor(Protocol):
    """Slotine-Li regressor ``Y(q, qd, v, vd)``, shape ``(n, p)``."""

    def __call__(self, q: np.ndarray, qd: np.ndarray, v: np.ndarray,
                 vd: np.ndarray) -> np.ndarray:
        """The ``(n, p)`` regressor matrix."""


def joint_of_actuator(actuators: Sequence[int]) -> np.ndarray:
    """Joint index (0-based) of every actuator, joint-major: ``(sum m_i,)`` int array.

    The array form of the one actuator table, :func:`derive.description.actuator_table`.
    """
    return np.asarray(actuator_table(tuple(int(m) for m in actuators))[0], dtype=int)


def mass_matrix_from_forward(forward: Callable, q: np.ndarray, n: int) -> np.ndarray:
    """``D(q)`` from forward dynamics: columns of ``D^-1`` are ``fd(q, 0, e_k) - fd(q, 0, 0)``."""
    z = np.zeros(n)
    a0 = np.asarray(forward(q, z, z), dtype=float).reshape(n)
    Dinv = np.empty((n, n))
    for k in range(n):
        e = np.zeros(n)
        e[k] = 1.0
        Dinv[:, k] = np.asarray(forward(q, z, e), dtype=float).reshape(n) - a0
    D = np.linalg.inv(Dinv)
    return 0.5 * (D + D.T)


class ParametricDynamics:
    """:class:`Dynamics` from ``forward_dynamics(q, qd, tau, theta)`` and a fixed ``theta``.

    Parameters
    ----------
    forward : callable
        ``forward(q, qd, tau, theta) -> qdd``.
    theta : (p,) array_like
        True parameters.
    n : int
        Number of joints.
    mass_matrix : callable, optional
        ``mass_matrix(q, theta) -> (n, n)``.
    """

    def __init__(self, forward: Callable, theta, n: int, mass_matrix: Optional[Callable] = None):
        self._forward = forward
        self.theta = np.asarray(theta, dtype=float).copy()
        self.n = int(n)
        self._mass = mass_matrix

    def forward_dynamics(self, q, qd, tau):
        """Joint accelerations ``(n,)``."""
        return np.asarray(self._forward(q, qd, tau, self.theta), dtype=float).reshape(self.n)

    def mass_matrix(self, q):
        """``D(q)`` ``(n, n)``."""
        if self._mass is not None:
            return np.asarray(self._mass(q, self.theta), dtype=float).reshape(self.n, self.n)
        return mass_matrix_from_forward(self.forward_dynamics, q, self.n)


class RegressorDynamics:
    """:class:`Dynamics` from a regressor and true parameters.

    ``D(q)`` has columns ``Y(q, 0, 0, e_k) theta - g``, the bias is
    ``Y(q, qd, qd, 0) theta = C qd + g``; then ``qdd = D^-1 (tau - bias)``. Costs ``n + 2``
    regressor evaluations per call: fine for tests and small robots.

    Parameters
    ----------
    regressor : Regressor
    theta : (p,) array_like
        True parameters.
    n : int
        Number of joints.
    """

    def __init__(self, regressor: Callable, theta, n: int):
        self.regressor = regressor
        self.theta = np.asarray(theta, dtype=float).copy()
        self.n = int(n)

    def mass_matrix(self, q):
        """``D(q)`` ``(n, n)``."""
        z = np.zeros(self.n)
        g = self.regressor(q, z, z, z) @ self.theta
        D = np.empty((self.n, self.n))
        for k in range(self.n):
            e = np.zeros(self.n)
            e[k] = 1.0
            D[:, k] = self.regressor(q, z, z, e) @ self.theta - g
        return 0.5 * (D + D.T)

    def forward_dynamics(self, q, qd, tau):
        """Joint accelerations ``(n,)``."""
        bias = self.regressor(q, qd, qd, np.zeros(self.n)) @ self.theta
        return np.linalg.solve(self.mass_matrix(q), np.asarray(tau, dtype=float) - bias)


def numeric_regressor(inverse: Callable, p: int) -> Callable:
    """Regressor assembled column by column from an inverse dynamics linear in ``theta``.

    Parameters
    ----------
    inverse : callable
        ``inverse(q, qd, v, vd, theta) -> (n,)`` computing ``D vd + C(q, qd) v + g`` for any
        parameter vector (for instance the Slotine-Li recursion of the numeric reference).
    p : int
        Number of parameters.

    Returns
    -------
    callable
        ``Y(q, qd, v, vd) -> (n, p)`` with ``Y[:, k] = inverse(q, qd, v, vd, e_k)``.
    """
    eye = np.eye(p)

    def regressor(q, qd, v, vd):
        cols = [np.asarray(inverse(q, qd, v, vd, eye[k]), dtype=float).reshape(-1)
                for k in range(p)]
        return np.stack(cols, axis=1)

    return regressor


class Plant:
    """The robot as the integrator sees it.

    Parameters
    ----------
    dynamics : Dynamics
        Forward dynamics with the true parameters.
    actuators : sequence of int
        ``(m_1, ..., m_n)``, actuators per joint.

    Attributes
    ----------
    n : int
        Joints.
    n_act : int
        Total actuators ``sum m_i``.
    joint_of : (n_act,) ndarray of int
        0-based joint of each actuator (joint-major order).
    """

    def __init__(self, dynamics: Dynamics, actuators: Sequence[int]):
        self.dynamics = dynamics
        self.actuators = tuple(int(m) for m in actuators)
        self.n = int(dynamics.n)
        if len(self.actuators) != self.n or min(self.actuators) < 1:
            raise ValueError(f"actuators {self.actuators} do not fit {self.n} joints")
        self.n_act = sum(self.actuators)
        self.joint_of = joint_of_actuator(self.actuators)

    def joint_torque(self, u: np.ndarray) -> np.ndarray:
        """Joint torques ``(n,)``: per joint, the sum of its actuators' torques (4.1)."""
        return np.bincount(self.joint_of, weights=np.asarray(u, dtype=float),
                           minlength=self.n)

    def rhs(self, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """State derivative ``[qd, qdd]`` for state ``x = [q, qd]`` and joint torques ``tau``."""
        q, qd = x[: self.n], x[self.n:]
        return np.concatenate([qd, self.dynamics.forward_dynamics(q, qd, tau)])

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """``D(q)``, from the dynamics if it offers it, else from forward dynamics."""
        mm = getattr(self.dynamics, "mass_matrix", None)
        if mm is not None:
            return np.asarray(mm(q), dtype=float)
        return mass_matrix_from_forward(self.dynamics.forward_dynamics, q, self.n)
