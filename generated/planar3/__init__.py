# generated from codegen/templates/python/__init__.py.j2, do not edit
"""planar3: dynamics and kinematics of a 3-joint manipulator (standard convention).

Generated from planar3.yaml. Needs numpy only (and a C compiler on first
use, to build ``build/libplanar3.so``; without one the CasADi functions in
``planar3_functions.casadi`` are evaluated instead, which needs casadi and is much slower).

Every function takes one state (1-D arrays) or a batch of N states (arrays of shape (N, k);
1-D arguments are then shared by all states) and returns new numpy arrays: vectors of shape
(r,) or (N, r), matrices of shape (r, c) or (N, r, c). ``theta`` defaults to the nominal
parameters ``THETA``, in the order of ``PARAM_NAMES``.
"""

import sys as _sys

import numpy as _np

from ._runtime import library as _library

__all__ = [
    "ROBOT", "N_JOINTS", "JOINT_NAMES", "ACTUATORS", "EFFORT_LIMITS", "VELOCITY_LIMITS",
    "POSITION_LIMITS", "PARAM_NAMES", "THETA",
    "BASE_PARAM_NAMES", "BASE_MAP", "base_params", "backend",
    "ConcurrentController",
    "fk",
    "jacobian",
    "inertia",
    "coriolis",
    "gravity",
    "inverse_dynamics",
    "forward_dynamics",
    "regressor",
    "base_regressor",
]

#: Robot name (prefix of the C symbols).
ROBOT = "planar3"
#: Number of joints.
N_JOINTS = 3
#: Joint names, base to tool.
JOINT_NAMES = ("q1", "q2", "q3")
#: Number of actuators driving each joint.
ACTUATORS = (2, 2, 2)
#: Effort limit of each joint (N m | N), inf where the description gives none (read-only).
EFFORT_LIMITS = _library.frozen_array([float('inf'), float('inf'), float('inf')])
#: Velocity limit of each joint (rad/s | m/s), inf where none is given (read-only).
VELOCITY_LIMITS = _library.frozen_array([float('inf'), float('inf'), float('inf')])
#: Position limits ``(lower, upper)`` of each joint (rad | m), shape (n, 2), -inf / inf where
#: the description gives none (read-only).
POSITION_LIMITS = _library.frozen_array([[-float('inf'), float('inf')], [-float('inf'), float('inf')], [-float('inf'), float('inf')]])
#: Names of the standard dynamic parameters, in the order of ``theta``.
PARAM_NAMES = (
    "m_1",
    "mx_1",
    "my_1",
    "mz_1",
    "Ixx_1",
    "Ixy_1",
    "Iyy_1",
    "Ixz_1",
    "Iyz_1",
    "Izz_1",
    "m_2",
    "mx_2",
    "my_2",
    "mz_2",
    "Ixx_2",
    "Ixy_2",
    "Iyy_2",
    "Ixz_2",
    "Iyz_2",
    "Izz_2",
    "m_3",
    "mx_3",
    "my_3",
    "mz_3",
    "Ixx_3",
    "Ixy_3",
    "Iyy_3",
    "Ixz_3",
    "Iyz_3",
    "Izz_3",
)
#: Nominal standard parameters (read-only).
THETA = _library.frozen_array([
    3.0,  # m_1
    -1.5,  # mx_1
    0.0,  # my_1
    0.0,  # mz_1
    0.0006,  # Ixx_1
    0.0,  # Ixy_1
    1.0,  # Iyy_1
    0.0,  # Ixz_1
    0.0,  # Iyz_1
    1.0,  # Izz_1
    2.0,  # m_2
    -0.8,  # mx_2
    0.0,  # my_2
    0.0,  # mz_2
    0.0004,  # Ixx_2
    0.0,  # Ixy_2
    0.42666666666666675,  # Iyy_2
    0.0,  # Ixz_2
    0.0,  # Iyz_2
    0.42666666666666675,  # Izz_2
    1.0,  # m_3
    -0.3,  # mx_3
    0.0,  # my_3
    0.0,  # mz_3
    0.0002,  # Ixx_3
    0.0,  # Ixy_3
    0.12,  # Iyy_3
    0.0,  # Ixz_3
    0.0,  # Iyz_3
    0.12,  # Izz_3
])
#: Names of the base parameters, in the column order of ``base_regressor``.
BASE_PARAM_NAMES = (
    "mx_1R",
    "my_1",
    "Izz_1R",
    "mx_2R",
    "my_2",
    "Izz_2R",
    "mx_3R",
    "my_3",
    "Izz_3R",
)
#: ``theta_b = BASE_MAP @ theta``, shape (9, 30) (read-only).
BASE_MAP = _library.frozen_array([
    [1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6000000000000001, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.36000000000000004, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
])

# {function: ((input name, size), ...), ((output name, rows, cols), ...)}, in C argument order
_SIGNATURES = {
    "fk": (
        (("q", 3), ),
        (("T", 4, 4), ),
    ),
    "jacobian": (
        (("q", 3), ),
        (("J", 6, 3), ),
    ),
    "inertia": (
        (("q", 3), ("theta", 30), ),
        (("D", 3, 3), ),
    ),
    "coriolis": (
        (("q", 3), ("qd", 3), ("theta", 30), ),
        (("C", 3, 3), ),
    ),
    "gravity": (
        (("q", 3), ("theta", 30), ),
        (("g", 3, 1), ),
    ),
    "inverse_dynamics": (
        (("q", 3), ("qd", 3), ("qdd", 3), ("theta", 30), ),
        (("tau", 3, 1), ),
    ),
    "forward_dynamics": (
        (("q", 3), ("qd", 3), ("tau", 3), ("theta", 30), ),
        (("qdd", 3, 1), ),
    ),
    "regressor": (
        (("q", 3), ("qd", 3), ("v", 3), ("vd", 3), ),
        (("Y", 3, 30), ),
    ),
    "base_regressor": (
        (("q", 3), ("qd", 3), ("v", 3), ("vd", 3), ),
        (("Yb", 3, 9), ),
    ),
}
#: C sources of the library, in compile order.
_C_SOURCES = ['planar3.c', 'planar3_api.c', 'planar3_concurrent.c']
_LIB = _library.Library(__file__, ROBOT, _SIGNATURES, _C_SOURCES)


def base_params(theta=THETA):
    """Base parameters ``BASE_MAP @ theta``: shape (9,), or (N, 9) for theta (N, 30)."""
    return _np.asarray(theta, dtype=float) @ BASE_MAP.T


def backend():
    """``"c"`` (compiled library via ctypes) or ``"casadi"`` (fallback); loads on first use."""
    return _LIB.backend()


_fk = _LIB.function("fk")


def fk(q):
    """Tool pose in the world frame, homogeneous 4x4.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]

    Returns
    -------
    T : ndarray, shape (4, 4) or (N, 4, 4)
        world <- tool homogeneous transform [m]
    """
    return _fk(q)


_jacobian = _LIB.function("jacobian")


def jacobian(q):
    """Geometric Jacobian of the tool-frame origin in world coordinates, rows [linear velocity; angular velocity].

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]

    Returns
    -------
    J : ndarray, shape (6, 3) or (N, 6, 3)
        tool Jacobian [m/rad | 1]
    """
    return _jacobian(q)


_inertia = _LIB.function("inertia")


def inertia(q, theta=THETA):
    """Joint-space inertia matrix D(q), symmetric positive definite.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    theta : array_like, shape (30,) or (N, 30), default THETA
        standard dynamic parameters, order of PARAM_NAMES [kg, kg m, kg m^2, ...]

    Returns
    -------
    D : ndarray, shape (3, 3) or (N, 3, 3)
        inertia matrix [kg m^2 | kg]
    """
    return _inertia(q, theta)


_coriolis = _LIB.function("coriolis")


def coriolis(q, qd, theta=THETA):
    """Coriolis/centrifugal matrix C(q, qd), Christoffel form: dD/dt - 2C is skew-symmetric.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    qd : array_like, shape (3,) or (N, 3)
        joint velocities [rad/s | m/s]
    theta : array_like, shape (30,) or (N, 30), default THETA
        standard dynamic parameters, order of PARAM_NAMES [kg, kg m, kg m^2, ...]

    Returns
    -------
    C : ndarray, shape (3, 3) or (N, 3, 3)
        Coriolis matrix [N m s]
    """
    return _coriolis(q, qd, theta)


_gravity = _LIB.function("gravity")


def gravity(q, theta=THETA):
    """Gravity torques g(q) = dP/dq.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    theta : array_like, shape (30,) or (N, 30), default THETA
        standard dynamic parameters, order of PARAM_NAMES [kg, kg m, kg m^2, ...]

    Returns
    -------
    g : ndarray, shape (3,) or (N, 3)
        gravity torques [N m | N]
    """
    return _gravity(q, theta)


_inverse_dynamics = _LIB.function("inverse_dynamics")


def inverse_dynamics(q, qd, qdd, theta=THETA):
    """Inverse dynamics tau = D qdd + C qd + g + joint friction terms.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    qd : array_like, shape (3,) or (N, 3)
        joint velocities [rad/s | m/s]
    qdd : array_like, shape (3,) or (N, 3)
        joint accelerations [rad/s^2 | m/s^2]
    theta : array_like, shape (30,) or (N, 30), default THETA
        standard dynamic parameters, order of PARAM_NAMES [kg, kg m, kg m^2, ...]

    Returns
    -------
    tau : ndarray, shape (3,) or (N, 3)
        joint torques / forces [N m | N]
    """
    return _inverse_dynamics(q, qd, qdd, theta)


_forward_dynamics = _LIB.function("forward_dynamics")


def forward_dynamics(q, qd, tau, theta=THETA):
    """Forward dynamics qdd = D^-1 (tau - C qd - g - friction), by an unrolled LDL^T factorisation.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    qd : array_like, shape (3,) or (N, 3)
        joint velocities [rad/s | m/s]
    tau : array_like, shape (3,) or (N, 3)
        joint torques / forces [N m | N]
    theta : array_like, shape (30,) or (N, 30), default THETA
        standard dynamic parameters, order of PARAM_NAMES [kg, kg m, kg m^2, ...]

    Returns
    -------
    qdd : ndarray, shape (3,) or (N, 3)
        joint accelerations [rad/s^2 | m/s^2]
    """
    return _forward_dynamics(q, qd, tau, theta)


_regressor = _LIB.function("regressor")


def regressor(q, qd, v, vd):
    """Slotine-Li regressor: Y(q, qd, v, vd) theta = D vd + C v + g + friction.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    qd : array_like, shape (3,) or (N, 3)
        joint velocities [rad/s | m/s]
    v : array_like, shape (3,) or (N, 3)
        reference velocity of the Slotine-Li regressor [rad/s | m/s]
    vd : array_like, shape (3,) or (N, 3)
        derivative of v [rad/s^2 | m/s^2]

    Returns
    -------
    Y : ndarray, shape (3, 30) or (N, 3, 30)
        regressor [mixed]
    """
    return _regressor(q, qd, v, vd)


_base_regressor = _LIB.function("base_regressor")


def base_regressor(q, qd, v, vd):
    """Base regressor: Yb theta_b = Y theta with theta_b = BASE_MAP theta.

    Parameters
    ----------
    q : array_like, shape (3,) or (N, 3)
        joint positions [rad | m]
    qd : array_like, shape (3,) or (N, 3)
        joint velocities [rad/s | m/s]
    v : array_like, shape (3,) or (N, 3)
        reference velocity of the Slotine-Li regressor [rad/s | m/s]
    vd : array_like, shape (3,) or (N, 3)
        derivative of v [rad/s^2 | m/s^2]

    Returns
    -------
    Yb : ndarray, shape (3, 9) or (N, 3, 9)
        base regressor [mixed]
    """
    return _base_regressor(q, qd, v, vd)



from ._runtime.concurrent import make_controller_class as _make_concurrent  # noqa: E402

#: Adaptive failure-compensation controller of the concurrently actuated joints (see
#: planar3_concurrent.h); u = ctrl.step(q, qd, q_ref, qd_ref, qdd_ref).
_CONCURRENT_CONFIG = {'n': 3,
     'n_act': 6,
     'p': 30,
     'pb': 9,
     'n_max': 30,
     'n_basis': 9,
     'n_freq': 4,
     'actuators': [2, 2, 2],
     'joint_of': [0, 0, 1, 1, 2, 2],
     'm_of': [2, 2, 2, 2, 2, 2],
     'regressors': ['regressor', 'base_regressor'],
     'switches': ['limit_error',
                  'limit_adaptation',
                  'project_theta',
                  'project_p',
                  'saturate',
                  'limit_step'],
     'parameters': [{'name': 'lam',
                     'size': 'joint',
                     'default': '5.0',
                     'check': 'positive',
                     'switch': None,
                     'off': None},
                    {'name': 'e_limit',
                     'size': 'joint',
                     'default': 'inf',
                     'check': 'positive',
                     'switch': 'limit_error',
                     'off': 'inf'},
                    {'name': 'K',
                     'size': 'actuator',
                     'default': '10.0',
                     'check': 'positive',
                     'switch': None,
                     'off': None},
                    {'name': 'Gamma',
                     'size': 'estimate',
                     'default': '1.0',
                     'check': 'positive',
                     'switch': None,
                     'off': None},
                    {'name': 'gamma',
                     'size': 'actuator',
                     'default': '1.0',
                     'check': 'positive',
                     'switch': None,
                     'off': None},
                    {'name': 'sigma',
                     'size': 'scalar',
                     'default': '0.0',
                     'check': 'nonnegative',
                     'switch': None,
                     'off': '0.0'},
                    {'name': 'leak',
                     'size': 'scalar',
                     'default': '0.0',
                     'check': 'nonnegative',
                     'switch': None,
                     'off': '0.0'},
                    {'name': 'deadzone',
                     'size': 'scalar',
                     'default': '0.0',
                     'check': 'nonnegative',
                     'switch': None,
                     'off': '0.0'},
                    {'name': 'adapt_limit',
                     'size': 'joint',
                     'default': 'inf',
                     'check': 'positive',
                     'switch': 'limit_adaptation',
                     'off': 'inf'},
                    {'name': 'theta_min',
                     'size': 'param',
                     'default': '-inf',
                     'check': '',
                     'switch': 'project_theta',
                     'off': '-inf'},
                    {'name': 'theta_max',
                     'size': 'param',
                     'default': 'inf',
                     'check': '',
                     'switch': 'project_theta',
                     'off': 'inf'},
                    {'name': 'p_min',
                     'size': 'coef',
                     'default': '-inf',
                     'check': '',
                     'switch': 'project_p',
                     'off': '-inf'},
                    {'name': 'p_max',
                     'size': 'coef',
                     'default': 'inf',
                     'check': '',
                     'switch': 'project_p',
                     'off': 'inf'},
                    {'name': 'u_max',
                     'size': 'actuator',
                     'default': 'inf',
                     'check': 'positive',
                     'switch': 'saturate',
                     'off': 'inf'},
                    {'name': 'step_limit',
                     'size': 'scalar',
                     'default': 'inf',
                     'check': 'positive',
                     'switch': 'limit_step',
                     'off': 'inf'},
                    {'name': 'vd_delay',
                     'size': 'scalar',
                     'default': '0.0',
                     'check': 'nonnegative',
                     'switch': None,
                     'off': '0.0'},
                    {'name': 'dt',
                     'size': 'scalar',
                     'default': '0.001',
                     'check': 'positive',
                     'switch': None,
                     'off': None},
                    {'name': 'omega',
                     'size': 'frequency',
                     'default': '1.0',
                     'check': 'positive',
                     'switch': None,
                     'off': None}],
     'kernels': [{'domain': 'frequency',
                  'outputs': [('f_sin', 'numpy.sin(omega*t)'),
                              ('f_cos', 'numpy.cos(omega*t)')]},
                 {'domain': 'joint',
                  'outputs': [('ed', 'qd - qd_ref'),
                              ('e_sat',
                               'numpy.select([numpy.less_equal(abs(q - q_ref), '
                               '(1/2)*e_limit),True], [q - q_ref,-e_limit**2/(4*q - 4*q_ref) + '
                               'e_limit*numpy.sign(q - q_ref)], default=numpy.nan)'),
                              ('e_slope',
                               'numpy.select([numpy.less_equal(abs(q - q_ref), '
                               '(1/2)*e_limit),True], [1,e_limit**2/((q - q_ref)*(4*q - '
                               '4*q_ref))], default=numpy.nan)'),
                              ('r', 'e_sat*lam + ed'),
                              ('v', '-e_sat*lam + qd_ref'),
                              ('vd', '-e_slope*lam*(ed + vd_delay*(-ed + ed_last)) + qdd_ref'),
                              ('rho',
                               'numpy.select([numpy.less_equal(abs(r), deadzone),True], [0,r], '
                               'default=numpy.nan)'),
                              ('rho_sat_raw', 'rho'),
                              ('rho_sat_lo',
                               'numpy.select([numpy.less(rho_sat_raw, -adapt_limit),True], '
                               '[-adapt_limit,rho_sat_raw], default=numpy.nan)'),
                              ('rho_sat',
                               'numpy.select([numpy.greater(rho_sat_lo, adapt_limit),True], '
                               '[adapt_limit,rho_sat_lo], default=numpy.nan)'),
                              ('rho_p_raw', 'rho'),
                              ('rho_p_lo',
                               'numpy.select([numpy.less(rho_p_raw, -e_limit*lam),True], '
                               '[-e_limit*lam,rho_p_raw], default=numpy.nan)'),
                              ('rho_p',
                               'numpy.select([numpy.greater(rho_p_lo, e_limit*lam),True], '
                               '[e_limit*lam,rho_p_lo], default=numpy.nan)')]},
                 {'domain': 'actuator_sum',
                  'outputs': [('Y_theta', 'numpy.sum(theta_hat*Y[J], axis=1)'),
                              ('YGY', 'numpy.sum(Gamma*Y[J]*Y[J], axis=1)')]},
                 {'domain': 'basis_sum',
                  'outputs': [('p_f', 'numpy.sum(f*p_hat, axis=1)'),
                              ('gff', 'numpy.sum(f*f*gamma[:, None], axis=1)')]},
                 {'domain': 'actuator',
                  'outputs': [('u_raw', '-K*r[J] + Y_theta + p_f'),
                              ('u_lo',
                               'numpy.select([numpy.less(u_raw, -u_max),True], [-u_max,u_raw], '
                               'default=numpy.nan)'),
                              ('u',
                               'numpy.select([numpy.greater(u_lo, u_max),True], [u_max,u_lo], '
                               'default=numpy.nan)'),
                              ('ratio', 'dt*(YGY + gff)/K'),
                              ('h',
                               'numpy.select([numpy.logical_and.reduce((numpy.greater_equal(u_raw, '
                               'u_max),numpy.less(r[J], '
                               '0))),numpy.logical_and.reduce((numpy.greater(r[J], '
                               '0),numpy.less_equal(u_raw, -u_max))),numpy.greater(ratio, '
                               'step_limit),True], [0,0,dt*step_limit/ratio,dt], '
                               'default=numpy.nan)')]},
                 {'domain': 'basis',
                  'outputs': [('dp',
                               '-gamma[:, None]*(f*rho_p[J][:, None] + p_hat*sigma) - '
                               'leak*p_hat'),
                              ('p_next_raw', 'dp*h[:, None] + p_hat'),
                              ('p_next_lo',
                               'numpy.select([numpy.less(p_next_raw, p_min),True], '
                               '[p_min,p_next_raw], default=numpy.nan)'),
                              ('p_next',
                               'numpy.select([numpy.greater(p_next_lo, p_max),True], '
                               '[p_max,p_next_lo], default=numpy.nan)')]},
                 {'domain': 'estimate',
                  'outputs': [('dtheta',
                               '-Gamma*(rho_sat[J][:, None]*Y[J] + sigma*theta_hat) - '
                               'leak*(theta_hat - theta_init)'),
                              ('theta_next_raw', 'dtheta*h[:, None] + theta_hat'),
                              ('theta_next_lo',
                               'numpy.select([numpy.less(theta_next_raw, theta_min),True], '
                               '[theta_min,theta_next_raw], default=numpy.nan)'),
                              ('theta_next',
                               'numpy.select([numpy.greater(theta_next_lo, theta_max),True], '
                               '[theta_max,theta_next_lo], default=numpy.nan)')]},
                 {'domain': 'clock', 'outputs': [('t_next', 'dt + t')]}]}
ConcurrentController = _make_concurrent(_LIB, _CONCURRENT_CONFIG, THETA, BASE_MAP,
                                        _sys.modules[__name__])
