"""A hand-written cooperating-system stand-in for the controller algebra tests.

A planar rigid body (``x, y, φ``) of mass ``m`` and inertia ``I`` pushed through a constant
``(nm, 3)`` map ``E`` (``τ`` acts as ``Eᵀ τ`` on the object), with gravity along ``-y``:
``D = diag(m, m, I)``, ``C = 0``, ``g = (0, m g0, 0)``, ``θ = (m, I)``. Exactly linear in
``θ``, so ``Y_x θ = D v̇ + C v + g`` holds by construction; it shares no code with the system
models. ``ik`` returns a fixed vector (``E`` does not depend on ``q``).
"""

import numpy as np

G0 = 9.81


class ToySystem:
    def __init__(self, E, m=2.0, inertia=0.3, xc0=(0.0, 0.0, 0.0)):
        self._E = np.asarray(E, dtype=float)
        self.N_JOINTS, self.N_TASK = self._E.shape
        self.THETA = np.array([m, inertia])
        self.XC0 = np.asarray(xc0, dtype=float)

    def E(self, xc, q):
        return self._E.copy()

    def task_regressor(self, xc, xcd, q, vx, vxd):
        return np.array([[vxd[0], 0.0], [vxd[1] + G0, 0.0], [0.0, vxd[2]]])

    def task_inertia(self, xc, q, theta=None):
        m, inertia = self.THETA if theta is None else theta
        return np.diag([m, m, inertia])

    def task_gravity(self, xc, q, theta=None):
        m = (self.THETA if theta is None else theta)[0]
        return np.array([0.0, m * G0, 0.0])

    def task_forward_dynamics(self, xc, xcd, q, tau, theta=None):
        th = self.THETA if theta is None else theta
        return np.linalg.solve(self.task_inertia(xc, q, th),
                               self._E.T @ tau - self.task_gravity(xc, q, th))

    def ik(self, xc, q0=None):
        return np.zeros(self.N_JOINTS)
