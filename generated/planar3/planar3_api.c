/* generated from codegen/templates/c/robot_api.c.j2, do not edit */
/*
 * Flat, reentrant wrappers around the CasADi functions of planar3.c, and the parameter
 * tables. Work arrays live on the stack of each call; nothing is allocated.
 */
#include "planar3.h"

const double planar3_nominal_theta[PLANAR3_N_PARAMS] = {
  3.0, /* m_1 */
  -1.5, /* mx_1 */
  0.0, /* my_1 */
  0.0, /* mz_1 */
  0.0006, /* Ixx_1 */
  0.0, /* Ixy_1 */
  1.0, /* Iyy_1 */
  0.0, /* Ixz_1 */
  0.0, /* Iyz_1 */
  1.0, /* Izz_1 */
  2.0, /* m_2 */
  -0.8, /* mx_2 */
  0.0, /* my_2 */
  0.0, /* mz_2 */
  0.0004, /* Ixx_2 */
  0.0, /* Ixy_2 */
  0.42666666666666675, /* Iyy_2 */
  0.0, /* Ixz_2 */
  0.0, /* Iyz_2 */
  0.42666666666666675, /* Izz_2 */
  1.0, /* m_3 */
  -0.3, /* mx_3 */
  0.0, /* my_3 */
  0.0, /* mz_3 */
  0.0002, /* Ixx_3 */
  0.0, /* Ixy_3 */
  0.12, /* Iyy_3 */
  0.0, /* Ixz_3 */
  0.0, /* Iyz_3 */
  0.12 /* Izz_3 */
};

const char *const planar3_param_names[PLANAR3_N_PARAMS] = {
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
  "Izz_3"
};

const char *const planar3_base_param_names[PLANAR3_N_BASE_PARAMS] = {
  "mx_1R",
  "my_1",
  "Izz_1R",
  "mx_2R",
  "my_2",
  "Izz_2R",
  "mx_3R",
  "my_3",
  "Izz_3R"
};

const double planar3_base_map[PLANAR3_N_BASE_PARAMS][PLANAR3_N_PARAMS] = {
  {1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.6400000000000001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6000000000000001, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
  {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.36000000000000004, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}
};

const double planar3_effort_limits[PLANAR3_N_JOINTS] = {
  0.0, /* q1 */
  0.0, /* q2 */
  0.0 /* q3 */
};

const double planar3_velocity_limits[PLANAR3_N_JOINTS] = {
  0.0, /* q1 */
  0.0, /* q2 */
  0.0 /* q3 */
};

int planar3_fk(const double *q, double *T)
{
  const casadi_real *arg[PLANAR3_FK_SZ_ARG];
  casadi_real *res[PLANAR3_FK_SZ_RES];
  casadi_int iw[PLANAR3_FK_SZ_IW];
  casadi_real w[PLANAR3_FK_SZ_W];
  arg[0] = q;
  res[0] = T;
  return planar3_fk_casadi(arg, res, iw, w, 0);
}

int planar3_fk_batch(long n_states, const double *q, double *T)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_fk(q + s * 3, T + s * 16);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_jacobian(const double *q, double *J)
{
  const casadi_real *arg[PLANAR3_JACOBIAN_SZ_ARG];
  casadi_real *res[PLANAR3_JACOBIAN_SZ_RES];
  casadi_int iw[PLANAR3_JACOBIAN_SZ_IW];
  casadi_real w[PLANAR3_JACOBIAN_SZ_W];
  arg[0] = q;
  res[0] = J;
  return planar3_jacobian_casadi(arg, res, iw, w, 0);
}

int planar3_jacobian_batch(long n_states, const double *q, double *J)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_jacobian(q + s * 3, J + s * 18);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_inertia(const double *q, const double *theta, double *D)
{
  const casadi_real *arg[PLANAR3_INERTIA_SZ_ARG];
  casadi_real *res[PLANAR3_INERTIA_SZ_RES];
  casadi_int iw[PLANAR3_INERTIA_SZ_IW];
  casadi_real w[PLANAR3_INERTIA_SZ_W];
  arg[0] = q;
  arg[1] = theta;
  res[0] = D;
  return planar3_inertia_casadi(arg, res, iw, w, 0);
}

int planar3_inertia_batch(long n_states, const double *q, const double *theta, double *D)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_inertia(q + s * 3, theta + s * 30, D + s * 9);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_coriolis(const double *q, const double *qd, const double *theta, double *C)
{
  const casadi_real *arg[PLANAR3_CORIOLIS_SZ_ARG];
  casadi_real *res[PLANAR3_CORIOLIS_SZ_RES];
  casadi_int iw[PLANAR3_CORIOLIS_SZ_IW];
  casadi_real w[PLANAR3_CORIOLIS_SZ_W];
  arg[0] = q;
  arg[1] = qd;
  arg[2] = theta;
  res[0] = C;
  return planar3_coriolis_casadi(arg, res, iw, w, 0);
}

int planar3_coriolis_batch(long n_states, const double *q, const double *qd, const double *theta, double *C)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_coriolis(q + s * 3, qd + s * 3, theta + s * 30, C + s * 9);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_gravity(const double *q, const double *theta, double *g)
{
  const casadi_real *arg[PLANAR3_GRAVITY_SZ_ARG];
  casadi_real *res[PLANAR3_GRAVITY_SZ_RES];
  casadi_int iw[PLANAR3_GRAVITY_SZ_IW];
  casadi_real w[PLANAR3_GRAVITY_SZ_W];
  arg[0] = q;
  arg[1] = theta;
  res[0] = g;
  return planar3_gravity_casadi(arg, res, iw, w, 0);
}

int planar3_gravity_batch(long n_states, const double *q, const double *theta, double *g)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_gravity(q + s * 3, theta + s * 30, g + s * 3);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_inverse_dynamics(const double *q, const double *qd, const double *qdd, const double *theta, double *tau)
{
  const casadi_real *arg[PLANAR3_INVERSE_DYNAMICS_SZ_ARG];
  casadi_real *res[PLANAR3_INVERSE_DYNAMICS_SZ_RES];
  casadi_int iw[PLANAR3_INVERSE_DYNAMICS_SZ_IW];
  casadi_real w[PLANAR3_INVERSE_DYNAMICS_SZ_W];
  arg[0] = q;
  arg[1] = qd;
  arg[2] = qdd;
  arg[3] = theta;
  res[0] = tau;
  return planar3_inverse_dynamics_casadi(arg, res, iw, w, 0);
}

int planar3_inverse_dynamics_batch(long n_states, const double *q, const double *qd, const double *qdd, const double *theta, double *tau)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_inverse_dynamics(q + s * 3, qd + s * 3, qdd + s * 3, theta + s * 30, tau + s * 3);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_forward_dynamics(const double *q, const double *qd, const double *tau, const double *theta, double *qdd)
{
  const casadi_real *arg[PLANAR3_FORWARD_DYNAMICS_SZ_ARG];
  casadi_real *res[PLANAR3_FORWARD_DYNAMICS_SZ_RES];
  casadi_int iw[PLANAR3_FORWARD_DYNAMICS_SZ_IW];
  casadi_real w[PLANAR3_FORWARD_DYNAMICS_SZ_W];
  arg[0] = q;
  arg[1] = qd;
  arg[2] = tau;
  arg[3] = theta;
  res[0] = qdd;
  return planar3_forward_dynamics_casadi(arg, res, iw, w, 0);
}

int planar3_forward_dynamics_batch(long n_states, const double *q, const double *qd, const double *tau, const double *theta, double *qdd)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_forward_dynamics(q + s * 3, qd + s * 3, tau + s * 3, theta + s * 30, qdd + s * 3);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_regressor(const double *q, const double *qd, const double *v, const double *vd, double *Y)
{
  const casadi_real *arg[PLANAR3_REGRESSOR_SZ_ARG];
  casadi_real *res[PLANAR3_REGRESSOR_SZ_RES];
  casadi_int iw[PLANAR3_REGRESSOR_SZ_IW];
  casadi_real w[PLANAR3_REGRESSOR_SZ_W];
  arg[0] = q;
  arg[1] = qd;
  arg[2] = v;
  arg[3] = vd;
  res[0] = Y;
  return planar3_regressor_casadi(arg, res, iw, w, 0);
}

int planar3_regressor_batch(long n_states, const double *q, const double *qd, const double *v, const double *vd, double *Y)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_regressor(q + s * 3, qd + s * 3, v + s * 3, vd + s * 3, Y + s * 90);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}

int planar3_base_regressor(const double *q, const double *qd, const double *v, const double *vd, double *Yb)
{
  const casadi_real *arg[PLANAR3_BASE_REGRESSOR_SZ_ARG];
  casadi_real *res[PLANAR3_BASE_REGRESSOR_SZ_RES];
  casadi_int iw[PLANAR3_BASE_REGRESSOR_SZ_IW];
  casadi_real w[PLANAR3_BASE_REGRESSOR_SZ_W];
  arg[0] = q;
  arg[1] = qd;
  arg[2] = v;
  arg[3] = vd;
  res[0] = Yb;
  return planar3_base_regressor_casadi(arg, res, iw, w, 0);
}

int planar3_base_regressor_batch(long n_states, const double *q, const double *qd, const double *v, const double *vd, double *Yb)
{
  long s;
  for (s = 0; s < n_states; ++s) {
    int status = planar3_base_regressor(q + s * 3, qd + s * 3, v + s * 3, vd + s * 3, Yb + s * 27);
    if (status != 0) {
      return status;
    }
  }
  return 0;
}
