"""A 2-link planar arm in a vertical plane with closed-form dynamics, for the simulate tests.

Parameters (base parameters of the arm, all linear in the dynamics)::

    a1 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2)   a2 = m2 l1 lc2   a3 = I2 + m2 lc2^2
    a4 = (m1 lc1 + m2 l1) g0                      a5 = m2 lc2 g0

``D = [[a1 + 2 a2 c2, a3 + a2 c2], [a3 + a2 c2, a3]]``, Christoffel
``C = h [[qd2, qd1 + qd2], [-qd1, 0]]`` with ``h = -a2 s2``,
``g = [a4 c1 + a5 c12, a5 c12]`` (angles from the horizontal).
"""

import numpy as np

L1, LC1, LC2, M1, M2, I1, I2, G0 = 1.0, 0.5, 0.5, 2.0, 1.5, 0.2, 0.12, 9.81
THETA = np.array([
    I1 + I2 + M1 * LC1 ** 2 + M2 * (L1 ** 2 + LC2 ** 2),
    M2 * L1 * LC2,
    I2 + M2 * LC2 ** 2,
    (M1 * LC1 + M2 * L1) * G0,
    M2 * LC2 * G0,
])
ACTUATORS = (2, 2)


def mass_matrix(q, theta=THETA):
    a1, a2, a3 = theta[:3]
    c2 = np.cos(q[1])
    return np.array([[a1 + 2 * a2 * c2, a3 + a2 * c2], [a3 + a2 * c2, a3]])


def coriolis(q, qd, theta=THETA):
    h = -theta[1] * np.sin(q[1])
    return h * np.array([[qd[1], qd[0] + qd[1]], [-qd[0], 0.0]])


def gravity(q, theta=THETA):
    c1, c12 = np.cos(q[0]), np.cos(q[0] + q[1])
    return np.array([theta[3] * c1 + theta[4] * c12, theta[4] * c12])


def regressor(q, qd, v, vd):
    """``Y`` with ``Y theta = D vd + C v + g`` (written out by hand)."""
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    c1, c12 = np.cos(q[0]), np.cos(q[0] + q[1])
    return np.array([
        [vd[0], c2 * (2 * vd[0] + vd[1]) - s2 * (qd[1] * v[0] + (qd[0] + qd[1]) * v[1]),
         vd[1], c1, c12],
        [0.0, c2 * vd[0] + s2 * qd[0] * v[0], vd[0] + vd[1], 0.0, c12],
    ])


def forward_dynamics(q, qd, tau, theta=THETA):
    """``qdd = D^-1 (tau - C qd - g)``, the 2x2 solve written out (fast)."""
    a1, a2, a3, a4, a5 = theta
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    c1, c12 = np.cos(q[0]), np.cos(q[0] + q[1])
    d11, d12 = a1 + 2 * a2 * c2, a3 + a2 * c2
    h = -a2 * s2
    b1 = tau[0] - h * (qd[1] * qd[0] + (qd[0] + qd[1]) * qd[1]) - a4 * c1 - a5 * c12
    b2 = tau[1] + h * qd[0] * qd[0] - a5 * c12
    det = d11 * a3 - d12 * d12
    return np.array([(a3 * b1 - d12 * b2) / det, (d11 * b2 - d12 * b1) / det])


class TwoLink:
    """:class:`simulate.arm.plant.Dynamics` with given true parameters."""

    n = 2

    def __init__(self, theta=THETA):
        self.theta = np.asarray(theta, dtype=float)

    def forward_dynamics(self, q, qd, tau):
        return forward_dynamics(q, qd, tau, self.theta)

    def mass_matrix(self, q):
        return mass_matrix(q, self.theta)
