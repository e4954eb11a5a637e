/* generated from codegen/templates/c/robot.h.j2, do not edit */
/*
 * planar3: dynamics and kinematics of a 3-joint manipulator (standard convention),
 * generated from planar3.yaml.
 *
 * Conventions
 *   - Every argument is an array of double. Matrices are stored column-major (the CasADi
 *     convention): element (i, j) of an r x c matrix M is M[i + r*j].
 *   - SI units (rad | m, s, kg, N m | N), as listed for each argument.
 *   - theta is the vector of the 30 standard dynamic parameters, in the order of
 *     planar3_param_names (table at the end of this file); planar3_nominal_theta holds the
 *     nominal values.
 *   - Every function returns 0 on success and the nonzero CasADi status otherwise.
 *   - Reentrant and thread-safe: no global state and no dynamic allocation. Each call keeps
 *     its CasADi work arrays on the stack (sizes given per function).
 *   - The _batch variants evaluate n_states states stored contiguously: an argument of k
 *     doubles per state holds n_states*k doubles, state s starting at offset s*k.
 */
#ifndef PLANAR3_H
#define PLANAR3_H

#ifdef __cplusplus
extern "C" {
#endif

/* Number of joints, of standard parameters (theta) and of base parameters. */
#define PLANAR3_N_JOINTS 3
#define PLANAR3_N_PARAMS 30
#define PLANAR3_N_BASE_PARAMS 9

/* Nominal standard parameters, in parameter order. */
extern const double planar3_nominal_theta[PLANAR3_N_PARAMS];
/* Names of the standard parameters ("m_1", "mx_1", ...), in parameter order. */
extern const char *const planar3_param_names[PLANAR3_N_PARAMS];
/* Names of the base parameters, in the column order of base_regressor. */
extern const char *const planar3_base_param_names[PLANAR3_N_BASE_PARAMS];
/* Base parameters from standard ones: theta_b[i] = sum_j planar3_base_map[i][j] * theta[j]. */
extern const double planar3_base_map[PLANAR3_N_BASE_PARAMS][PLANAR3_N_PARAMS];
/* Effort (N m | N) and velocity (rad/s | m/s) limit of each joint, 0 where none is given. */
extern const double planar3_effort_limits[PLANAR3_N_JOINTS];
extern const double planar3_velocity_limits[PLANAR3_N_JOINTS];

/* ---------------------------------------------------------------------------------------------
 * planar3_fk
 *   Tool pose in the world frame, homogeneous 4x4.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 * Outputs
 *   T        [4x4]   world <- tool homogeneous transform (m)
 *                     column-major: T(i, j) = T[i + 4*j]
 *
 * Stack use: 128 bytes of work arrays plus the locals of planar3_fk_casadi.
 */
int planar3_fk(const double *q, double *T);

/* planar3_fk for n_states states stored contiguously (see the conventions above). */
int planar3_fk_batch(long n_states, const double *q, double *T);

/* ---------------------------------------------------------------------------------------------
 * planar3_jacobian
 *   Geometric Jacobian of the tool-frame origin in world coordinates, rows [linear velocity;
 *   angular velocity].
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 * Outputs
 *   J        [6x3]   tool Jacobian (m/rad | 1)
 *                     column-major: J(i, j) = J[i + 6*j]
 *
 * Stack use: 120 bytes of work arrays plus the locals of planar3_jacobian_casadi.
 */
int planar3_jacobian(const double *q, double *J);

/* planar3_jacobian for n_states states stored contiguously (see the conventions above). */
int planar3_jacobian_batch(long n_states, const double *q, double *J);

/* ---------------------------------------------------------------------------------------------
 * planar3_inertia
 *   Joint-space inertia matrix D(q), symmetric positive definite.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   theta    [30]    standard dynamic parameters, order of PARAM_NAMES (kg, kg m, kg m^2, ...)
 * Outputs
 *   D        [3x3]   inertia matrix (kg m^2 | kg)
 *                     column-major: D(i, j) = D[i + 3*j]
 *
 * Stack use: 176 bytes of work arrays plus the locals of planar3_inertia_casadi.
 */
int planar3_inertia(const double *q, const double *theta, double *D);

/* planar3_inertia for n_states states stored contiguously (see the conventions above). */
int planar3_inertia_batch(long n_states, const double *q, const double *theta, double *D);

/* ---------------------------------------------------------------------------------------------
 * planar3_coriolis
 *   Coriolis/centrifugal matrix C(q, qd), Christoffel form: dD/dt - 2C is skew-symmetric.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   qd       [3]     joint velocities (rad/s | m/s)
 *   theta    [30]    standard dynamic parameters, order of PARAM_NAMES (kg, kg m, kg m^2, ...)
 * Outputs
 *   C        [3x3]   Coriolis matrix (N m s)
 *                     column-major: C(i, j) = C[i + 3*j]
 *
 * Stack use: 344 bytes of work arrays plus the locals of planar3_coriolis_casadi.
 */
int planar3_coriolis(const double *q, const double *qd, const double *theta, double *C);

/* planar3_coriolis for n_states states stored contiguously (see the conventions above). */
int planar3_coriolis_batch(long n_states, const double *q, const double *qd, const double *theta, double *C);

/* ---------------------------------------------------------------------------------------------
 * planar3_gravity
 *   Gravity torques g(q) = dP/dq.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   theta    [30]    standard dynamic parameters, order of PARAM_NAMES (kg, kg m, kg m^2, ...)
 * Outputs
 *   g        [3]     gravity torques (N m | N)
 *
 * Stack use: 160 bytes of work arrays plus the locals of planar3_gravity_casadi.
 */
int planar3_gravity(const double *q, const double *theta, double *g);

/* planar3_gravity for n_states states stored contiguously (see the conventions above). */
int planar3_gravity_batch(long n_states, const double *q, const double *theta, double *g);

/* ---------------------------------------------------------------------------------------------
 * planar3_inverse_dynamics
 *   Inverse dynamics tau = D qdd + C qd + g + joint friction terms.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   qd       [3]     joint velocities (rad/s | m/s)
 *   qdd      [3]     joint accelerations (rad/s^2 | m/s^2)
 *   theta    [30]    standard dynamic parameters, order of PARAM_NAMES (kg, kg m, kg m^2, ...)
 * Outputs
 *   tau      [3]     joint torques / forces (N m | N)
 *
 * Stack use: 280 bytes of work arrays plus the locals of planar3_inverse_dynamics_casadi.
 */
int planar3_inverse_dynamics(const double *q, const double *qd, const double *qdd, const double *theta, double *tau);

/* planar3_inverse_dynamics for n_states states stored contiguously (see the conventions above). */
int planar3_inverse_dynamics_batch(long n_states, const double *q, const double *qd, const double *qdd, const double *theta, double *tau);

/* ---------------------------------------------------------------------------------------------
 * planar3_forward_dynamics
 *   Forward dynamics qdd = D^-1 (tau - C qd - g - friction), by an unrolled LDL^T
 *   factorisation.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   qd       [3]     joint velocities (rad/s | m/s)
 *   tau      [3]     joint torques / forces (N m | N)
 *   theta    [30]    standard dynamic parameters, order of PARAM_NAMES (kg, kg m, kg m^2, ...)
 * Outputs
 *   qdd      [3]     joint accelerations (rad/s^2 | m/s^2)
 *
 * Stack use: 280 bytes of work arrays plus the locals of planar3_forward_dynamics_casadi.
 */
int planar3_forward_dynamics(const double *q, const double *qd, const double *tau, const double *theta, double *qdd);

/* planar3_forward_dynamics for n_states states stored contiguously (see the conventions above). */
int planar3_forward_dynamics_batch(long n_states, const double *q, const double *qd, const double *tau, const double *theta, double *qdd);

/* ---------------------------------------------------------------------------------------------
 * planar3_regressor
 *   Slotine-Li regressor: Y(q, qd, v, vd) theta = D vd + C v + g + friction.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   qd       [3]     joint velocities (rad/s | m/s)
 *   v        [3]     reference velocity of the Slotine-Li regressor (rad/s | m/s)
 *   vd       [3]     derivative of v (rad/s^2 | m/s^2)
 * Outputs
 *   Y        [3x30]  regressor (mixed)
 *                     column-major: Y(i, j) = Y[i + 3*j]
 *
 * Stack use: 216 bytes of work arrays plus the locals of planar3_regressor_casadi.
 */
int planar3_regressor(const double *q, const double *qd, const double *v, const double *vd, double *Y);

/* planar3_regressor for n_states states stored contiguously (see the conventions above). */
int planar3_regressor_batch(long n_states, const double *q, const double *qd, const double *v, const double *vd, double *Y);

/* ---------------------------------------------------------------------------------------------
 * planar3_base_regressor
 *   Base regressor: Yb theta_b = Y theta with theta_b = BASE_MAP theta.
 *
 * Inputs
 *   q        [3]     joint positions (rad | m)
 *   qd       [3]     joint velocities (rad/s | m/s)
 *   v        [3]     reference velocity of the Slotine-Li regressor (rad/s | m/s)
 *   vd       [3]     derivative of v (rad/s^2 | m/s^2)
 * Outputs
 *   Yb       [3x9]   base regressor (mixed)
 *                     column-major: Yb(i, j) = Yb[i + 3*j]
 *
 * Stack use: 224 bytes of work arrays plus the locals of planar3_base_regressor_casadi.
 */
int planar3_base_regressor(const double *q, const double *qd, const double *v, const double *vd, double *Yb);

/* planar3_base_regressor for n_states states stored contiguously (see the conventions above). */
int planar3_base_regressor_batch(long n_states, const double *q, const double *qd, const double *v, const double *vd, double *Yb);

/* ---------------------------------------------------------------------------------------------
 * CasADi-level interface, for tools that drive CasADi-generated functions directly:
 * f(arg, res, iw, w, mem) with arg/res arrays of SZ_ARG/SZ_RES pointers and iw/w work arrays
 * of SZ_IW/SZ_W elements (each size at least 1, so that arrays can be declared). casadi_real
 * must be double.
 */
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

#define PLANAR3_FK_SZ_ARG 1
#define PLANAR3_FK_SZ_RES 1
#define PLANAR3_FK_SZ_IW 1
#define PLANAR3_FK_SZ_W 13
int planar3_fk_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_fk_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_JACOBIAN_SZ_ARG 1
#define PLANAR3_JACOBIAN_SZ_RES 1
#define PLANAR3_JACOBIAN_SZ_IW 1
#define PLANAR3_JACOBIAN_SZ_W 12
int planar3_jacobian_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_jacobian_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_INERTIA_SZ_ARG 2
#define PLANAR3_INERTIA_SZ_RES 1
#define PLANAR3_INERTIA_SZ_IW 1
#define PLANAR3_INERTIA_SZ_W 18
int planar3_inertia_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_inertia_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_CORIOLIS_SZ_ARG 3
#define PLANAR3_CORIOLIS_SZ_RES 1
#define PLANAR3_CORIOLIS_SZ_IW 1
#define PLANAR3_CORIOLIS_SZ_W 38
int planar3_coriolis_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_coriolis_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_GRAVITY_SZ_ARG 2
#define PLANAR3_GRAVITY_SZ_RES 1
#define PLANAR3_GRAVITY_SZ_IW 1
#define PLANAR3_GRAVITY_SZ_W 16
int planar3_gravity_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_gravity_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_INVERSE_DYNAMICS_SZ_ARG 4
#define PLANAR3_INVERSE_DYNAMICS_SZ_RES 1
#define PLANAR3_INVERSE_DYNAMICS_SZ_IW 1
#define PLANAR3_INVERSE_DYNAMICS_SZ_W 29
int planar3_inverse_dynamics_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_inverse_dynamics_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_FORWARD_DYNAMICS_SZ_ARG 4
#define PLANAR3_FORWARD_DYNAMICS_SZ_RES 1
#define PLANAR3_FORWARD_DYNAMICS_SZ_IW 1
#define PLANAR3_FORWARD_DYNAMICS_SZ_W 29
int planar3_forward_dynamics_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_forward_dynamics_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_REGRESSOR_SZ_ARG 4
#define PLANAR3_REGRESSOR_SZ_RES 1
#define PLANAR3_REGRESSOR_SZ_IW 1
#define PLANAR3_REGRESSOR_SZ_W 21
int planar3_regressor_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_regressor_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define PLANAR3_BASE_REGRESSOR_SZ_ARG 4
#define PLANAR3_BASE_REGRESSOR_SZ_RES 1
#define PLANAR3_BASE_REGRESSOR_SZ_IW 1
#define PLANAR3_BASE_REGRESSOR_SZ_W 22
int planar3_base_regressor_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int planar3_base_regressor_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* ---------------------------------------------------------------------------------------------
 * Standard parameters (index, name, nominal value)
 *      0  m_1          3.0
 *      1  mx_1         -1.5
 *      2  my_1         0.0
 *      3  mz_1         0.0
 *      4  Ixx_1        0.0006
 *      5  Ixy_1        0.0
 *      6  Iyy_1        1.0
 *      7  Ixz_1        0.0
 *      8  Iyz_1        0.0
 *      9  Izz_1        1.0
 *     10  m_2          2.0
 *     11  mx_2         -0.8
 *     12  my_2         0.0
 *     13  mz_2         0.0
 *     14  Ixx_2        0.0004
 *     15  Ixy_2        0.0
 *     16  Iyy_2        0.42666666666666675
 *     17  Ixz_2        0.0
 *     18  Iyz_2        0.0
 *     19  Izz_2        0.42666666666666675
 *     20  m_3          1.0
 *     21  mx_3         -0.3
 *     22  my_3         0.0
 *     23  mz_3         0.0
 *     24  Ixx_3        0.0002
 *     25  Ixy_3        0.0
 *     26  Iyy_3        0.12
 *     27  Ixz_3        0.0
 *     28  Iyz_3        0.0
 *     29  Izz_3        0.12
 *
 * Base parameters (index, name = combination of standard parameters)
 *      0  mx_1R = m_1 + mx_1 + m_2 + m_3
 *      1  my_1 = my_1
 *      2  Izz_1R = -m_1 + Izz_1 - m_2 - m_3
 *      3  mx_2R = 0.8*m_2 + mx_2 + 0.8*m_3
 *      4  my_2 = my_2
 *      5  Izz_2R = -0.64*m_2 + Izz_2 - 0.64*m_3
 *      6  mx_3R = 0.6*m_3 + mx_3
 *      7  my_3 = my_3
 *      8  Izz_3R = -0.36*m_3 + Izz_3
 */

#ifdef __cplusplus
}
#endif

#endif /* PLANAR3_H */
