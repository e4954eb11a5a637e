/* generated from codegen/templates/c/robot.h.j2, do not edit */
/*
 * dual_planar3: task-space dynamics of 2 arms (6 joints) holding one object (planar task),
 * generated from dual_planar3.yaml.
 *
 * Conventions
 *   - Every argument is an array of double. Matrices are stored column-major (the CasADi
 *     convention): element (i, j) of an r x c matrix M is M[i + r*j].
 *   - SI units (rad | m, s, kg, N m | N), as listed for each argument.
 *   - theta is the vector of the 70 standard dynamic parameters, in the order of
 *     dual_planar3_param_names (table at the end of this file); dual_planar3_nominal_theta holds the
 *     nominal values.
 *   - Every function returns 0 on success and the nonzero CasADi status otherwise.
 *   - Reentrant and thread-safe: no global state and no dynamic allocation. Each call keeps
 *     its CasADi work arrays on the stack (sizes given per function).
 *   - The _batch variants evaluate n_states states stored contiguously: an argument of k
 *     doubles per state holds n_states*k doubles, state s starting at offset s*k.
 */
#ifndef DUAL_PLANAR3_H
#define DUAL_PLANAR3_H

#ifdef __cplusplus
extern "C" {
#endif

/* Number of joints, of standard parameters (theta) and of base parameters. */
#define DUAL_PLANAR3_N_JOINTS 6
#define DUAL_PLANAR3_N_PARAMS 70
#define DUAL_PLANAR3_N_BASE_PARAMS 14

/* Nominal standard parameters, in parameter order. */
extern const double dual_planar3_nominal_theta[DUAL_PLANAR3_N_PARAMS];
/* Names of the standard parameters ("m_1", "mx_1", ...), in parameter order. */
extern const char *const dual_planar3_param_names[DUAL_PLANAR3_N_PARAMS];
/* Names of the base parameters, in the column order of base_regressor. */
extern const char *const dual_planar3_base_param_names[DUAL_PLANAR3_N_BASE_PARAMS];
/* Base parameters from standard ones: theta_b[i] = sum_j dual_planar3_base_map[i][j] * theta[j]. */
extern const double dual_planar3_base_map[DUAL_PLANAR3_N_BASE_PARAMS][DUAL_PLANAR3_N_PARAMS];
/* Effort (N m | N) and velocity (rad/s | m/s) limit of each joint, 0 where none is given. */
extern const double dual_planar3_effort_limits[DUAL_PLANAR3_N_JOINTS];
extern const double dual_planar3_velocity_limits[DUAL_PLANAR3_N_JOINTS];

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_E
 *   Closure map E = [E_1; ...; E_m], E_i = J_i^-1 A_i: joint rates per object rate.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 * Outputs
 *   E        [6x3]   qd = E xcd (mixed)
 *                     column-major: E(i, j) = E[i + 6*j]
 *
 * Stack use: 264 bytes of work arrays plus the locals of dual_planar3_E_casadi.
 */
int dual_planar3_E(const double *xc, const double *q, double *E);

/* dual_planar3_E for n_states states stored contiguously (see the conventions above). */
int dual_planar3_E_batch(long n_states, const double *xc, const double *q, double *E);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_E_dot
 *   Time derivative of E along xcd.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   xcd      [3]     rates of xc (m/s | rad/s)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 * Outputs
 *   E_dot    [6x3]   dE/dt (mixed)
 *                     column-major: E_dot(i, j) = E_dot[i + 6*j]
 *
 * Stack use: 640 bytes of work arrays plus the locals of dual_planar3_E_dot_casadi.
 */
int dual_planar3_E_dot(const double *xc, const double *xcd, const double *q, double *E_dot);

/* dual_planar3_E_dot for n_states states stored contiguously (see the conventions above). */
int dual_planar3_E_dot_batch(long n_states, const double *xc, const double *xcd, const double *q, double *E_dot);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_inertia
 *   Task-space inertia D(xc) = sum E_i^T D_i E_i + D_o.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   theta    [70]    system parameters: the arms' standard vectors, then the object's 10 (order of PARAM_NAMES) (kg, kg m, kg m^2, ...)
 * Outputs
 *   D        [3x3]   symmetric positive definite (kg | kg m^2)
 *                     column-major: D(i, j) = D[i + 3*j]
 *
 * Stack use: 568 bytes of work arrays plus the locals of dual_planar3_task_inertia_casadi.
 */
int dual_planar3_task_inertia(const double *xc, const double *q, const double *theta, double *D);

/* dual_planar3_task_inertia for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_inertia_batch(long n_states, const double *xc, const double *q, const double *theta, double *D);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_coriolis
 *   Task-space Coriolis matrix C = sum (E_i^T C_i E_i + E_i^T D_i Edot_i) + C_o; dD/dt - 2C
 *   is skew-symmetric.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   xcd      [3]     rates of xc (m/s | rad/s)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   theta    [70]    system parameters: the arms' standard vectors, then the object's 10 (order of PARAM_NAMES) (kg, kg m, kg m^2, ...)
 * Outputs
 *   C        [3x3]   Christoffel form (mixed)
 *                     column-major: C(i, j) = C[i + 3*j]
 *
 * Stack use: 1232 bytes of work arrays plus the locals of dual_planar3_task_coriolis_casadi.
 */
int dual_planar3_task_coriolis(const double *xc, const double *xcd, const double *q, const double *theta, double *C);

/* dual_planar3_task_coriolis for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_coriolis_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *theta, double *C);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_gravity
 *   Task-space gravity g = sum E_i^T g_i + g_o.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   theta    [70]    system parameters: the arms' standard vectors, then the object's 10 (order of PARAM_NAMES) (kg, kg m, kg m^2, ...)
 * Outputs
 *   g        [3]     generalised gravity force (N | N m)
 *
 * Stack use: 472 bytes of work arrays plus the locals of dual_planar3_task_gravity_casadi.
 */
int dual_planar3_task_gravity(const double *xc, const double *q, const double *theta, double *g);

/* dual_planar3_task_gravity for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_gravity_batch(long n_states, const double *xc, const double *q, const double *theta, double *g);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_regressor
 *   Task-space regressor: Y theta = D vxd + C vx + g.
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   xcd      [3]     rates of xc (m/s | rad/s)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   vx       [3]     reference velocity of the task-space regressor (m/s | rad/s)
 *   vxd      [3]     derivative of vx (m/s^2 | rad/s^2)
 * Outputs
 *   Y        [3x70]  regressor (mixed)
 *                     column-major: Y(i, j) = Y[i + 3*j]
 *
 * Stack use: 616 bytes of work arrays plus the locals of dual_planar3_task_regressor_casadi.
 */
int dual_planar3_task_regressor(const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Y);

/* dual_planar3_task_regressor for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_regressor_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Y);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_base_regressor
 *   Task-space base regressor: Yb theta_b = Y theta with theta_b = BASE_MAP theta (the
 *   independent columns of Y).
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   xcd      [3]     rates of xc (m/s | rad/s)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   vx       [3]     reference velocity of the task-space regressor (m/s | rad/s)
 *   vxd      [3]     derivative of vx (m/s^2 | rad/s^2)
 * Outputs
 *   Yb       [3x14]  base regressor (mixed)
 *                     column-major: Yb(i, j) = Yb[i + 3*j]
 *
 * Stack use: 600 bytes of work arrays plus the locals of dual_planar3_task_base_regressor_casadi.
 */
int dual_planar3_task_base_regressor(const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Yb);

/* dual_planar3_task_base_regressor for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_base_regressor_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Yb);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_task_forward_dynamics
 *   Object acceleration xcdd = D^-1 (E^T tau - C xcd - g).
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 *   xcd      [3]     rates of xc (m/s | rad/s)
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 *   tau      [6]     joint torques, arm-major (N m | N)
 *   theta    [70]    system parameters: the arms' standard vectors, then the object's 10 (order of PARAM_NAMES) (kg, kg m, kg m^2, ...)
 * Outputs
 *   xcdd     [3]     acceleration of xc (m/s^2 | rad/s^2)
 *
 * Stack use: 1408 bytes of work arrays plus the locals of dual_planar3_task_forward_dynamics_casadi.
 */
int dual_planar3_task_forward_dynamics(const double *xc, const double *xcd, const double *q, const double *tau, const double *theta, double *xcdd);

/* dual_planar3_task_forward_dynamics for n_states states stored contiguously (see the conventions above). */
int dual_planar3_task_forward_dynamics_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *tau, const double *theta, double *xcdd);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_grasp_frames
 *   World poses the arms' tool frames take at xc (homogeneous 4x4 each).
 *
 * Inputs
 *   xc       [3]     object pose (x, y, phi), world frame (m | rad)
 * Outputs
 *   T1       [4x4]   world <- tool frame of arm 1 (m)
 *                     column-major: T1(i, j) = T1[i + 4*j]
 *   T2       [4x4]   world <- tool frame of arm 2 (m)
 *                     column-major: T2(i, j) = T2[i + 4*j]
 *
 * Stack use: 120 bytes of work arrays plus the locals of dual_planar3_grasp_frames_casadi.
 */
int dual_planar3_grasp_frames(const double *xc, double *T1, double *T2);

/* dual_planar3_grasp_frames for n_states states stored contiguously (see the conventions above). */
int dual_planar3_grasp_frames_batch(long n_states, const double *xc, double *T1, double *T2);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_tool_frames
 *   World poses of the arms' tool frames at joint positions q (forward kinematics of each
 *   mounted arm; inverse kinematics uses it).
 *
 * Inputs
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 * Outputs
 *   T1       [4x4]   world <- tool frame of arm 1 (m)
 *                     column-major: T1(i, j) = T1[i + 4*j]
 *   T2       [4x4]   world <- tool frame of arm 2 (m)
 *                     column-major: T2(i, j) = T2[i + 4*j]
 *
 * Stack use: 152 bytes of work arrays plus the locals of dual_planar3_tool_frames_casadi.
 */
int dual_planar3_tool_frames(const double *q, double *T1, double *T2);

/* dual_planar3_tool_frames for n_states states stored contiguously (see the conventions above). */
int dual_planar3_tool_frames_batch(long n_states, const double *q, double *T1, double *T2);

/* ---------------------------------------------------------------------------------------------
 * dual_planar3_tool_jacobians
 *   Each arm's tool Jacobian, world frame, the task's rows (planar: v_x, v_y, omega_z;
 *   spatial: [v; omega]).
 *
 * Inputs
 *   q        [6]     every arm's joint positions, arm-major, on the closure (rad | m)
 * Outputs
 *   J1       [3x3]   tool Jacobian of arm 1 (m/rad | 1)
 *                     column-major: J1(i, j) = J1[i + 3*j]
 *   J2       [3x3]   tool Jacobian of arm 2 (m/rad | 1)
 *                     column-major: J2(i, j) = J2[i + 3*j]
 *
 * Stack use: 136 bytes of work arrays plus the locals of dual_planar3_tool_jacobians_casadi.
 */
int dual_planar3_tool_jacobians(const double *q, double *J1, double *J2);

/* dual_planar3_tool_jacobians for n_states states stored contiguously (see the conventions above). */
int dual_planar3_tool_jacobians_batch(long n_states, const double *q, double *J1, double *J2);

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

#define DUAL_PLANAR3_E_SZ_ARG 2
#define DUAL_PLANAR3_E_SZ_RES 1
#define DUAL_PLANAR3_E_SZ_IW 1
#define DUAL_PLANAR3_E_SZ_W 29
int dual_planar3_E_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_E_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_E_DOT_SZ_ARG 3
#define DUAL_PLANAR3_E_DOT_SZ_RES 1
#define DUAL_PLANAR3_E_DOT_SZ_IW 1
#define DUAL_PLANAR3_E_DOT_SZ_W 75
int dual_planar3_E_dot_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_E_dot_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_INERTIA_SZ_ARG 3
#define DUAL_PLANAR3_TASK_INERTIA_SZ_RES 1
#define DUAL_PLANAR3_TASK_INERTIA_SZ_IW 1
#define DUAL_PLANAR3_TASK_INERTIA_SZ_W 66
int dual_planar3_task_inertia_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_inertia_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_CORIOLIS_SZ_ARG 4
#define DUAL_PLANAR3_TASK_CORIOLIS_SZ_RES 1
#define DUAL_PLANAR3_TASK_CORIOLIS_SZ_IW 1
#define DUAL_PLANAR3_TASK_CORIOLIS_SZ_W 148
int dual_planar3_task_coriolis_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_coriolis_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_GRAVITY_SZ_ARG 3
#define DUAL_PLANAR3_TASK_GRAVITY_SZ_RES 1
#define DUAL_PLANAR3_TASK_GRAVITY_SZ_IW 1
#define DUAL_PLANAR3_TASK_GRAVITY_SZ_W 54
int dual_planar3_task_gravity_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_gravity_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_REGRESSOR_SZ_ARG 5
#define DUAL_PLANAR3_TASK_REGRESSOR_SZ_RES 1
#define DUAL_PLANAR3_TASK_REGRESSOR_SZ_IW 1
#define DUAL_PLANAR3_TASK_REGRESSOR_SZ_W 70
int dual_planar3_task_regressor_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_regressor_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_ARG 5
#define DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_RES 1
#define DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_IW 1
#define DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_W 68
int dual_planar3_task_base_regressor_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_base_regressor_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_ARG 5
#define DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_RES 1
#define DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_IW 1
#define DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_W 169
int dual_planar3_task_forward_dynamics_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_task_forward_dynamics_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_GRASP_FRAMES_SZ_ARG 1
#define DUAL_PLANAR3_GRASP_FRAMES_SZ_RES 2
#define DUAL_PLANAR3_GRASP_FRAMES_SZ_IW 1
#define DUAL_PLANAR3_GRASP_FRAMES_SZ_W 11
int dual_planar3_grasp_frames_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_grasp_frames_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TOOL_FRAMES_SZ_ARG 1
#define DUAL_PLANAR3_TOOL_FRAMES_SZ_RES 2
#define DUAL_PLANAR3_TOOL_FRAMES_SZ_IW 1
#define DUAL_PLANAR3_TOOL_FRAMES_SZ_W 15
int dual_planar3_tool_frames_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_tool_frames_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#define DUAL_PLANAR3_TOOL_JACOBIANS_SZ_ARG 1
#define DUAL_PLANAR3_TOOL_JACOBIANS_SZ_RES 2
#define DUAL_PLANAR3_TOOL_JACOBIANS_SZ_IW 1
#define DUAL_PLANAR3_TOOL_JACOBIANS_SZ_W 13
int dual_planar3_tool_jacobians_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
int dual_planar3_tool_jacobians_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/* ---------------------------------------------------------------------------------------------
 * Standard parameters (index, name, nominal value)
 *      0  arm1_m_1     3.0
 *      1  arm1_mx_1    -1.5
 *      2  arm1_my_1    0.0
 *      3  arm1_mz_1    0.0
 *      4  arm1_Ixx_1   0.0006
 *      5  arm1_Ixy_1   0.0
 *      6  arm1_Iyy_1   1.0
 *      7  arm1_Ixz_1   0.0
 *      8  arm1_Iyz_1   0.0
 *      9  arm1_Izz_1   1.0
 *     10  arm1_m_2     2.0
 *     11  arm1_mx_2    -0.8
 *     12  arm1_my_2    0.0
 *     13  arm1_mz_2    0.0
 *     14  arm1_Ixx_2   0.0004
 *     15  arm1_Ixy_2   0.0
 *     16  arm1_Iyy_2   0.42666666666666675
 *     17  arm1_Ixz_2   0.0
 *     18  arm1_Iyz_2   0.0
 *     19  arm1_Izz_2   0.42666666666666675
 *     20  arm1_m_3     1.0
 *     21  arm1_mx_3    -0.3
 *     22  arm1_my_3    0.0
 *     23  arm1_mz_3    0.0
 *     24  arm1_Ixx_3   0.0002
 *     25  arm1_Ixy_3   0.0
 *     26  arm1_Iyy_3   0.12
 *     27  arm1_Ixz_3   0.0
 *     28  arm1_Iyz_3   0.0
 *     29  arm1_Izz_3   0.12
 *     30  arm2_m_1     3.0
 *     31  arm2_mx_1    -1.5
 *     32  arm2_my_1    0.0
 *     33  arm2_mz_1    0.0
 *     34  arm2_Ixx_1   0.0006
 *     35  arm2_Ixy_1   0.0
 *     36  arm2_Iyy_1   1.0
 *     37  arm2_Ixz_1   0.0
 *     38  arm2_Iyz_1   0.0
 *     39  arm2_Izz_1   1.0
 *     40  arm2_m_2     2.0
 *     41  arm2_mx_2    -0.8
 *     42  arm2_my_2    0.0
 *     43  arm2_mz_2    0.0
 *     44  arm2_Ixx_2   0.0004
 *     45  arm2_Ixy_2   0.0
 *     46  arm2_Iyy_2   0.42666666666666675
 *     47  arm2_Ixz_2   0.0
 *     48  arm2_Iyz_2   0.0
 *     49  arm2_Izz_2   0.42666666666666675
 *     50  arm2_m_3     1.0
 *     51  arm2_mx_3    -0.3
 *     52  arm2_my_3    0.0
 *     53  arm2_mz_3    0.0
 *     54  arm2_Ixx_3   0.0002
 *     55  arm2_Ixy_3   0.0
 *     56  arm2_Iyy_3   0.12
 *     57  arm2_Ixz_3   0.0
 *     58  arm2_Iyz_3   0.0
 *     59  arm2_Izz_3   0.12
 *     60  obj_m        2.0
 *     61  obj_mx       0.0
 *     62  obj_my       0.0
 *     63  obj_mz       0.0
 *     64  obj_Ixx      0.0001
 *     65  obj_Ixy      0.0
 *     66  obj_Iyy      0.06
 *     67  obj_Ixz      0.0
 *     68  obj_Iyz      0.0
 *     69  obj_Izz      0.06
 *
 * Base parameters (index, name = combination of standard parameters)
 *      0  arm1_mx_1R = arm1_m_1 + arm1_mx_1 + arm1_m_2 + arm1_m_3 + arm2_m_2 + 1.25*arm2_mx_2 + arm2_m_3 + obj_m
 *      1  arm1_my_1 = arm1_my_1
 *      2  arm1_Izz_1R = -arm1_m_1 + arm1_Izz_1 - arm1_m_2 - arm1_m_3 - 1*arm2_m_2 - 1.25*arm2_mx_2 - arm2_m_3 - obj_m
 *      3  arm1_mx_2R = 0.8*arm1_m_2 + arm1_mx_2 + 0.8*arm1_m_3 + 0.8*arm2_m_2 + arm2_mx_2 + 0.8*arm2_m_3 + 0.8*obj_m
 *      4  arm1_my_2 = arm1_my_2
 *      5  arm1_Izz_2R = -0.64*arm1_m_2 + arm1_Izz_2 - 0.64*arm1_m_3 - 0.64*arm2_m_2 - 0.8*arm2_mx_2 - 0.64*arm2_m_3 - 0.64*obj_m
 *      6  arm1_mx_3R = 0.6*arm1_m_3 + arm1_mx_3 + 1.45073092066*arm2_m_2 + 1.81341365082*arm2_mx_2 + 1.12654953713*arm2_m_3 - 0.540302305868*arm2_mx_3 + 0.841470984808*arm2_my_3 + 0.863274768567*obj_m + 0.87758256189*obj_mx - 0.479425538604*obj_my
 *      7  arm1_my_3R = arm1_my_3 + 0.792537914047*arm2_m_2 + 0.990672392559*arm2_mx_2 + 0.287655323163*arm2_m_3 - 0.841470984808*arm2_mx_3 - 0.540302305868*arm2_my_3 + 0.143827661581*obj_m + 0.479425538604*obj_mx + 0.87758256189*obj_my
 *      8  arm1_Izz_3R = -0.36*arm1_m_3 + arm1_Izz_3 + 0.991859444561*arm2_m_2 + 1.2398243057*arm2_mx_2 - 1.05309907427*arm2_mx_3 + 0.575310646325*arm2_my_3 + arm2_Izz_3 - 0.27*obj_m + 0.6*obj_mx + obj_Izz
 *      9  arm2_mx_1R = arm2_m_1 + arm2_mx_1 - 1.25*arm2_mx_2
 *     10  arm2_my_1 = arm2_my_1
 *     11  arm2_Izz_1R = -arm2_m_1 + arm2_Izz_1 + 1.25*arm2_mx_2
 *     12  arm2_my_2 = arm2_my_2
 *     13  arm2_Izz_2R = 0.8*arm2_mx_2 + arm2_Izz_2
 */

#ifdef __cplusplus
}
#endif

#endif /* DUAL_PLANAR3_H */
