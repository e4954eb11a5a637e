/* generated from codegen/templates/c/concurrent.h.j2, do not edit */
/*
 * Adaptive actuator-failure compensation for the concurrently actuated joints of planar3.
 *
 * Joint i is driven by m_i actuators in parallel (m = [2, 2, 2], 6 in all),
 * numbered joint-major: actuator a = (all actuators of joint 1, then joint 2, ...). Every
 * actuator, failed or not, commands u_ij = Y_i theta_hat_ij + p_hat_ij^T f(t) - K_ij r_i and
 * adapts its estimates theta_hat_ij, p_hat_ij; f(t) is the failure basis (the constant 1
 * and/or sin, cos of up to PLANAR3_CC_NF frequencies omega, at the state's clock t;
 * the constant alone, a zeroed no_constant and n_freq, is the paper's stuck-at-a-constant
 * model); the law, its options and its discrete step are specified in docs/algorithms.md of failsafe-dyn (its formulas are printed from the one
 * definition in derive/arm/law.py). It evaluates planar3_regressor (standard
 * parameters) or planar3_base_regressor (base parameters) of planar3.h.
 *
 * Estimates: row a of theta_hat (row-major, PLANAR3_CC_NP = 30 per row) is
 * actuator a's estimate of the standard parameters (30, order of PARAM_NAMES) when
 * use_base == 0, or of the base parameters (9, order of BASE_PARAM_NAMES) when
 * use_base == 1; only the first 30 or 9 entries of a row are used. Gamma and
 * theta_min/theta_max follow the same layout. Row a of p_hat (PLANAR3_CC_NB per row)
 * holds actuator a's coefficient of each basis function, in the order 1 (unless no_constant),
 * sin(omega_0 t), cos(omega_0 t), sin(omega_1 t), ...; only the first nb are used, and
 * p_min/p_max follow the same layout. An option with a switch is off while its
 * switch is 0 (its fields are then ignored).
 * Saturation: u_max[a] is actuator a's own limit, not its joint's. A joint's effort limit is
 * the joint's total, shared by its actuators: the package's default rule
 * (ConcurrentController.default_gains) sets u_max[a] to the description's per-actuator
 * actuator_effort where given, else to the joint's effort / m_i (five torque scales where
 * the description gives no limit). Per-actuator limits of this package (N m | N):
 *   q1: none stated
 *   q2: none stated
 *   q3: none stated
 * Units: q in rad | m, torques in N m | N, dt in s. No allocation; reentrant (all state is in
 * the struct the caller owns).
 */
#ifndef PLANAR3_CONCURRENT_H
#define PLANAR3_CONCURRENT_H

#ifdef __cplusplus
extern "C" {
#endif

#define PLANAR3_CC_NJ 3
#define PLANAR3_CC_NA 6
#define PLANAR3_CC_NP 30
#define PLANAR3_CC_NB 9  /* most failure basis functions */
#define PLANAR3_CC_NF 4  /* most frequencies of the failure basis */

/** Gains and options (set by the caller before init). */
typedef struct {
    int use_base;      /* 0: standard, 1: base parameters */
    int no_constant;   /* 0: the constant f = 1 is the first basis function; 1: not in it */
    int n_freq;        /* 0 .. NF: then sin(omega_j t), cos(omega_j t), j < n_freq */
    int limit_error;  /* 0: off; on: uses e_limit */
    int limit_adaptation;  /* 0: off; on: uses adapt_limit */
    int project_theta;  /* 0: off; on: uses theta_min, theta_max */
    int project_p;  /* 0: off; on: uses p_min, p_max */
    int saturate;  /* 0: off; on: uses u_max */
    int limit_step;  /* 0: off; on: uses step_limit */
    double lam[PLANAR3_CC_NJ];  /* lambda of r = de/dt + lambda sat(e), 1/s, > 0 */
    double e_limit[PLANAR3_CC_NJ];  /* velocity-limited error: e in r, v and vd is e itself up to e_limit / 2 and bends towards e_limit beyond (lambda e_limit caps the error rate asked for), rad | m, > 0 */
    double K[PLANAR3_CC_NA];  /* feedback gain K_ij, N m s/rad | N s/m, > 0 */
    double Gamma[PLANAR3_CC_NA * PLANAR3_CC_NP];  /* diagonal of the adaptation gain Gamma_ij, mixed, > 0 */
    double gamma[PLANAR3_CC_NA];  /* adaptation gain gamma_ij of p_hat_ij, mixed, > 0 */
    double sigma;  /* sigma-modification leakage (0: off), 1, >= 0 */
    double leak;  /* leak rate of theta_hat_ij towards theta_init_ij and of p_hat_ij towards 0 (0: off), 1/s, >= 0 */
    double deadzone;  /* no adaptation while |r_i| <= deadzone (0: off), rad/s | m/s, >= 0 */
    double adapt_limit[PLANAR3_CC_NJ];  /* theta_hat learns from r_i saturated at adapt_limit (a transient's large r drives the parameter estimates no faster than an error of that size), rad/s | m/s, > 0 */
    double theta_min[PLANAR3_CC_NP];  /* lower bound of every theta_hat_ij, mixed */
    double theta_max[PLANAR3_CC_NP];  /* upper bound of every theta_hat_ij, mixed */
    double p_min[PLANAR3_CC_NA * PLANAR3_CC_NB];  /* lower bound of p_hat_ijk, N m | N */
    double p_max[PLANAR3_CC_NA * PLANAR3_CC_NB];  /* upper bound of p_hat_ijk, N m | N */
    double u_max[PLANAR3_CC_NA];  /* torque saturation |u_ij| <= u_max, with anti-windup, N m | N, > 0 */
    double step_limit;  /* cap of the step ratio dt (Y_i Gamma_ij Y_i^T + gamma_ij |f|^2) / K_ij, 1, > 0 */
    double vd_delay;  /* weight of the last step's velocity error in vd (0: off, 1: delayed), 1, >= 0 */
    double dt;  /* control period (forward-Euler step), s, > 0 */
    double omega[PLANAR3_CC_NF];  /* frequencies of the failure basis sin(omega_j t), cos(omega_j t), j < n_freq, rad/s, > 0 */
} planar3_concurrent_gains;

/** Controller state: gains plus the estimates of every actuator. */
typedef struct {
    planar3_concurrent_gains g;
    double theta_hat[PLANAR3_CC_NA * PLANAR3_CC_NP];  /* row a: actuator a */
    double p_hat[PLANAR3_CC_NA * PLANAR3_CC_NB];  /* row a: actuator a, nb used */
    double r[PLANAR3_CC_NJ];                    /* filtered error r of the last step */
    double ed_last[PLANAR3_CC_NJ];              /* velocity error of the last step */
    double theta_init[PLANAR3_CC_NA * PLANAR3_CC_NP];  /* theta_hat at init: the leak's target */
    double t;                                    /* the controller's clock (s), + dt per step */
} planar3_concurrent_state;

/** Copy the gains, set theta_hat_ij = theta_init_ij = theta0 / m_i, p_hat_ij = 0 and t = 0.
 *  theta0: initial estimate of the whole theta (30 or 9 values per use_base).
 *  Returns 0, or -1 when a gain in use violates its condition (see the struct) or the basis
 *  is empty or has more than PLANAR3_CC_NF frequencies. */
int planar3_concurrent_init(planar3_concurrent_state *s,
    const planar3_concurrent_gains *g, const double *theta0);

/** Commands u (6, joint-major) at the current estimates, then one forward-Euler step
 *  of the update laws over g.dt (projection applied after the step), t += dt. Returns 0 or the
 *  status of the regressor. */
int planar3_concurrent_step(planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u);

/** Continuous-time right-hand side, for users with their own integrators: commands u
 *  (6), dtheta (6 x PLANAR3_CC_NP, row per actuator) and dp (6 x PLANAR3_CC_NB);
 *  the state is not changed. Returns 0 or the status of the regressor. */
int planar3_concurrent_rhs(const planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u, double *dtheta, double *dp);

/** sizeof(planar3_concurrent_state), for foreign-function interfaces. */
long planar3_concurrent_state_size(void);

#ifdef __cplusplus
}
#endif

#endif /* PLANAR3_CONCURRENT_H */
