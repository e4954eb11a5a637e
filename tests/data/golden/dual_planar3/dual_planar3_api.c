/* generated from codegen/templates/c/robot_api.c.j2, do not edit */
/*
 * Flat, reentrant wrappers around the CasADi functions of dual_planar3.c, and the parameter
 * tables. Work arrays live on the stack of each call; nothing is allocated.
 */
#include "dual_planar3.h"

const double dual_planar3_nominal_theta[DUAL_PLANAR3_N_PARAMS] = {
  3.0, /* arm1_m_1 */
  -1.5, /* arm1_mx_1 */
  0.0, /* arm1_my_1 */
  0.0, /* arm1_mz_1 */
  0.0006, /* arm1_Ixx_1 */
  0.0, /* arm1_Ixy_1 */
  1.0, /* arm1_Iyy_1 */
  0.0, /* arm1_Ixz_1 */
  0.0, /* arm1_Iyz_1 */
  1.0, /* arm1_Izz_1 */
  2.0, /* arm1_m_2 */
  -0.8, /* arm1_mx_2 */
  0.0, /* arm1_my_2 */
  0.0, /* arm1_mz_2 */
  0.0004, /* arm1_Ixx_2 */
  0.0, /* arm1_Ixy_2 */
  0.42666666666666675, /* arm1_Iyy_2 */
  0.0, /* arm1_Ixz_2 */
  0.0, /* arm1_Iyz_2 */
  0.42666666666666675, /* arm1_Izz_2 */
  1.0, /* arm1_m_3 */
  -0.3, /* arm1_mx_3 */
  0.0, /* arm1_my_3 */
  0.0, /* arm1_mz_3 */
  0.0002, /* arm1_Ixx_3 */
  0.0, /* arm1_Ixy_3 */
  0.12, /* arm1_Iyy_3 */
  0.0, /* arm1_Ixz_3 */
  0.0, /* arm1_Iyz_3 */
  0.12, /* arm1_Izz_3 */
  3.0, /* arm2_m_1 */
  -1.5, /* arm2_mx_1 */
  0.0, /* arm2_my_1 */
  0.0, /* arm2_mz_1 */
  0.0006, /* arm2_Ixx_1 */
  0.0, /* arm2_Ixy_1 */
  1.0, /* arm2_Iyy_1 */
  0.0, /* arm2_Ixz_1 */
  0.0, /* arm2_Iyz_1 */
  1.0, /* arm2_Izz_1 */
  2.0, /* arm2_m_2 */
  -0.8, /* arm2_mx_2 */
  0.0, /* arm2_my_2 */
  0.0, /* arm2_mz_2 */
  0.0004, /* arm2_Ixx_2 */
  0.0, /* arm2_Ixy_2 */
  0.42666666666666675, /* arm2_Iyy_2 */
  0.0, /* arm2_Ixz_2 */
  0.0, /* arm2_Iyz_2 */
  0.42666666666666675, /* arm2_Izz_2 */
  1.0, /* arm2_m_3 */
  -0.3, /* arm2_mx_3 */
  0.0, /* arm2_my_3 */
  0.0, /* arm2_mz_3 */
  0.0002, /* arm2_Ixx_3 */
  0.0, /* arm2_Ixy_3 */
  0.12, /* arm2_Iyy_3 */
  0.0, /* arm2_Ixz_3 */
  0.0, /* arm2_Iyz_3 */
  0.12, /* arm2_Izz_3 */
  2.0, /* obj_m */
  0.0, /* obj_mx */
  0.0, /* obj_my */
  0.0, /* obj_mz */
  0.0001, /* obj_Ixx */
  0.0, /* obj_Ixy */
  0.06, /* obj_Iyy */
  0.0, /* obj_Ixz */
  0.0, /* obj_Iyz */
  0.06 /* obj_Izz */
};

const char *const dual_planar3_param_names[DUAL_PLANAR3_N_PARAMS] = {
  "arm1_m_1",
  "arm1_mx_1",
  "arm1_my_1",
  "arm1_mz_1",
  "arm1_Ixx_1",
  "arm1_Ixy_1",
  "arm1_Iyy_1",
  "arm1_Ixz_1",
  "arm1_Iyz_1",
  "arm1_Izz_1",
  "arm1_m_2",
  "arm1_mx_2",
  "arm1_my_2",
  "arm1_mz_2",
  "arm1_Ixx_2",
  "arm1_Ixy_2",
  "arm1_Iyy_2",
  "arm1_Ixz_2",
  "arm1_Iyz_2",
  "arm1_Izz_2",
  "arm1_m_3",
  "arm1_mx_3",
  "arm1_my_3",
  "arm1_mz_3",
  "arm1_Ixx_3",
  "arm1_Ixy_3",
  "arm1_Iyy_3",
  "arm1_Ixz_3",
  "arm1_Iyz_3",
  "arm1_Izz_3",
  "arm2_m_1",
  "arm2_mx_1",
  "arm2_my_1",
  "arm2_mz_1",
  "arm2_Ixx_1",
  "arm2_Ixy_1",
  "arm2_Iyy_1",
  "arm2_Ixz_1",
  "arm2_Iyz_1",
  "arm2_Izz_1",
  "arm2_m_2",
  "arm2_mx_2",
  "arm2_my_2",
  "arm2_mz_2",
  "arm2_Ixx_2",
  "arm2_Ixy_2",
  "arm2_Iyy_2",
  "arm2_Ixz_2",
  "arm2_Iyz_2",
  "arm2_Izz_2",
  "arm2_m_3",
  "arm2_mx_3",
  "arm2_my_3",
  "arm2_mz_3",
  "arm2_Ixx_3",
  "arm2_Ixy_3",
  "arm2_Iyy_3",
  "arm2_Ixz_3",
  "arm2_Iyz_3",
  "arm2_Izz_3",
  "obj_m",
  "obj_mx",
  "obj_my",
  "obj_mz",
  "obj_Ixx",
  "obj_Ixy",
  "obj_Iyy",
  "obj_Ixz",
  "obj_Iyz",
  "obj_Izz"
};

const char *const dual_planar3_base_param_names[DUAL_PLANAR3_N_BASE_PARAMS] = {
  "arm1_mx_1R",
  "arm1_my_1",
  "arm1_Izz_1R",
  "arm1_mx_2R",
  "arm1_my_2",
  "arm1_Izz_2R",
  "arm1_mx_3R",
  "arm1_my_3R",
  "arm1_Izz_3R",
  "arm2_mx_1R",
  "arm2_my_1",
  "arm2_Izz_1R",
  "arm2_my_2",
  "arm2_Izz_2R"
};

const double dual_planar3_base_map[DUAL_PLANAR3_N_BASE_PARAMS][DUAL_PLANAR3_N_PARAMS] = {
  {1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.25, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.9999999999999901, -1.25, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, -0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6000000000000001, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.4507309206551, 1.8134136508189, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.1265495371342, -0.54030230586815, 0.8414709848078901, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.86327476856711, 0.8775825618903801, -0.47942553860419007, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.79253791404725, 0.9906723925590599, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.28765532316252, -0.8414709848078901, -0.5403023058681401, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.14382766158126, 0.4794255386042, 0.87758256189037, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.36000000000000004, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.9918594445610801, 1.2398243057013, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0530990742685, 0.57531064632503, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.27, 0.6000000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.25, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.25, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}
};

const double dual_planar3_effort_limits[DUAL_PLANAR3_N_JOINTS] = {
  0.0, /* arm1_q1 */
  0.0, /* arm1_q2 */
  0.0, /* arm1_q3 */
  0.0, /* arm2_q1 */
  0.0, /* arm2_q2 */
  0.0 /* arm2_q3 */
};

const double dual_planar3_velocity_limits[DUAL_PLANAR3_N_JOINTS] = {
  0.0, /* arm1_q1 */
  0.0, /* arm1_q2 */
  0.0, /* arm1_q3 */
  0.0, /* arm2_q1 */
  0.0, /* arm2_q2 */
  0.0 /* arm2_q3 */
};

int dual_planar3_E(const double *xc, const double *q, double *E)
{
  const casadi_real *arg[DUAL_PLANAR3_E_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_E_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_E_SZ_IW];
  casadi_real w[DUAL_PLANAR3_E_SZ_W];
  arg[0] = xc;
  arg[1] = q;
  res[0] = E;
  return dual_planar3_E_casadi(arg, res, iw, w, 0);
}

int dual_planar3_E_batch(long n_states, const double *xc, const double *q, double *E)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_E(xc + s * 3, q + s * 6, E + s * 18);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_E_dot(const double *xc, const double *xcd, const double *q, double *E_dot)
{
  const casadi_real *arg[DUAL_PLANAR3_E_DOT_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_E_DOT_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_E_DOT_SZ_IW];
  casadi_real w[DUAL_PLANAR3_E_DOT_SZ_W];
  arg[0] = xc;
  arg[1] = xcd;
  arg[2] = q;
  res[0] = E_dot;
  return dual_planar3_E_dot_casadi(arg, res, iw, w, 0);
}

int dual_planar3_E_dot_batch(long n_states, const double *xc, const double *xcd, const double *q, double *E_dot)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_E_dot(xc + s * 3, xcd + s * 3, q + s * 6, E_dot + s * 18);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_inertia(const double *xc, const double *q, const double *theta, double *D)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_INERTIA_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_INERTIA_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_INERTIA_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_INERTIA_SZ_W];
  arg[0] = xc;
  arg[1] = q;
  arg[2] = theta;
  res[0] = D;
  return dual_planar3_task_inertia_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_inertia_batch(long n_states, const double *xc, const double *q, const double *theta, double *D)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_inertia(xc + s * 3, q + s * 6, theta + s * 70, D + s * 9);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_coriolis(const double *xc, const double *xcd, const double *q, const double *theta, double *C)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_CORIOLIS_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_CORIOLIS_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_CORIOLIS_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_CORIOLIS_SZ_W];
  arg[0] = xc;
  arg[1] = xcd;
  arg[2] = q;
  arg[3] = theta;
  res[0] = C;
  return dual_planar3_task_coriolis_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_coriolis_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *theta, double *C)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_coriolis(xc + s * 3, xcd + s * 3, q + s * 6, theta + s * 70, C + s * 9);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_gravity(const double *xc, const double *q, const double *theta, double *g)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_GRAVITY_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_GRAVITY_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_GRAVITY_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_GRAVITY_SZ_W];
  arg[0] = xc;
  arg[1] = q;
  arg[2] = theta;
  res[0] = g;
  return dual_planar3_task_gravity_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_gravity_batch(long n_states, const double *xc, const double *q, const double *theta, double *g)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_gravity(xc + s * 3, q + s * 6, theta + s * 70, g + s * 3);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_regressor(const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Y)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_REGRESSOR_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_REGRESSOR_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_REGRESSOR_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_REGRESSOR_SZ_W];
  arg[0] = xc;
  arg[1] = xcd;
  arg[2] = q;
  arg[3] = vx;
  arg[4] = vxd;
  res[0] = Y;
  return dual_planar3_task_regressor_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_regressor_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Y)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_regressor(xc + s * 3, xcd + s * 3, q + s * 6, vx + s * 3, vxd + s * 3, Y + s * 210);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_base_regressor(const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Yb)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_BASE_REGRESSOR_SZ_W];
  arg[0] = xc;
  arg[1] = xcd;
  arg[2] = q;
  arg[3] = vx;
  arg[4] = vxd;
  res[0] = Yb;
  return dual_planar3_task_base_regressor_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_base_regressor_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *vx, const double *vxd, double *Yb)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_base_regressor(xc + s * 3, xcd + s * 3, q + s * 6, vx + s * 3, vxd + s * 3, Yb + s * 42);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_task_forward_dynamics(const double *xc, const double *xcd, const double *q, const double *tau, const double *theta, double *xcdd)
{
  const casadi_real *arg[DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TASK_FORWARD_DYNAMICS_SZ_W];
  arg[0] = xc;
  arg[1] = xcd;
  arg[2] = q;
  arg[3] = tau;
  arg[4] = theta;
  res[0] = xcdd;
  return dual_planar3_task_forward_dynamics_casadi(arg, res, iw, w, 0);
}

int dual_planar3_task_forward_dynamics_batch(long n_states, const double *xc, const double *xcd, const double *q, const double *tau, const double *theta, double *xcdd)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_task_forward_dynamics(xc + s * 3, xcd + s * 3, q + s * 6, tau + s * 6, theta + s * 70, xcdd + s * 3);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_grasp_frames(const double *xc, double *T1, double *T2)
{
  const casadi_real *arg[DUAL_PLANAR3_GRASP_FRAMES_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_GRASP_FRAMES_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_GRASP_FRAMES_SZ_IW];
  casadi_real w[DUAL_PLANAR3_GRASP_FRAMES_SZ_W];
  arg[0] = xc;
  res[0] = T1;
  res[1] = T2;
  return dual_planar3_grasp_frames_casadi(arg, res, iw, w, 0);
}

int dual_planar3_grasp_frames_batch(long n_states, const double *xc, double *T1, double *T2)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_grasp_frames(xc + s * 3, T1 + s * 16, T2 + s * 16);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_tool_frames(const double *q, double *T1, double *T2)
{
  const casadi_real *arg[DUAL_PLANAR3_TOOL_FRAMES_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TOOL_FRAMES_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TOOL_FRAMES_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TOOL_FRAMES_SZ_W];
  arg[0] = q;
  res[0] = T1;
  res[1] = T2;
  return dual_planar3_tool_frames_casadi(arg, res, iw, w, 0);
}

int dual_planar3_tool_frames_batch(long n_states, const double *q, double *T1, double *T2)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_tool_frames(q + s * 6, T1 + s * 16, T2 + s * 16);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int dual_planar3_tool_jacobians(const double *q, double *J1, double *J2)
{
  const casadi_real *arg[DUAL_PLANAR3_TOOL_JACOBIANS_SZ_ARG];
  casadi_real *res[DUAL_PLANAR3_TOOL_JACOBIANS_SZ_RES];
  casadi_int iw[DUAL_PLANAR3_TOOL_JACOBIANS_SZ_IW];
  casadi_real w[DUAL_PLANAR3_TOOL_JACOBIANS_SZ_W];
  arg[0] = q;
  res[0] = J1;
  res[1] = J2;
  return dual_planar3_tool_jacobians_casadi(arg, res, iw, w, 0);
}

int dual_planar3_tool_jacobians_batch(long n_states, const double *q, double *J1, double *J2)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = dual_planar3_tool_jacobians(q + s * 6, J1 + s * 9, J2 + s * 9);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}
