/* generated from codegen/templates/c/concurrent.h.j2, do not edit */
/*
 * Adaptive actuator-failure compensation for the concurrently actuated joints of planar3.
 *
 * Joint i is driven by m_i actuators in parallel (m = [2, 2, 2], 6 in all),
 * numbered joint-major: actuator index a = (all actuators of joint 1, then joint 2, ...).
 * Per actuator (i, j), with e = q - q_d, r = de/dt + lam e, v = qd_d - lam e,
 * vd = qdd_d - lam de/dt and Y_i the i-th row of the regressor Y(q, qd, v, vd):
 *
 *     u_ij          = Y_i theta_hat_ij + p_hat_ij - K_ij r_i
 *     d theta_hat_ij/dt = -Gamma_ij (Y_i^T r_i + sigma theta_hat_ij)
 *     d p_hat_ij/dt     = -gamma_ij (r_i + sigma p_hat_ij)
 *
 * Gamma_ij is diagonal (its diagonal is stored). Every actuator keeps integrating its
 * estimates whether it has failed or not: the controller does not know which failed.
 * Options, each off when zero: sigma-modification (sigma), a dead-zone on r (|r_i| <= deadzone
 * stops adaptation), box projection of the estimates (projection != 0: theta_min/theta_max
 * bound each actuator's own estimate theta_hat_ij component-wise, p_min/p_max bound p_hat_ij),
 * and torque saturation (saturate != 0: |u_ij| <= u_max[a]).
 *
 * Estimates are the standard parameters (30, order of PARAM_NAMES) when use_base == 0,
 * or the base parameters (9, order of BASE_PARAM_NAMES) when use_base == 1; the first
 * 30 or 9 entries of each row are used (PLANAR3_CC_NP = 30).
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

/** Gains and options (set by the caller before init). */
typedef struct {
    int use_base;                                   /* 0: standard, 1: base parameters */
    double dt;                                      /* control period, s */
    double lam[3];                              /* lambda per joint, 1/s, > 0 */
    double K[6];                             /* K_ij > 0 */
    double Gamma[6][30];                  /* diagonal of Gamma_ij, > 0 */
    double gamma[6];                         /* gamma_ij > 0 */
    double sigma;                                   /* sigma-modification, 0 = off */
    double deadzone;                                /* dead-zone on |r_i|, 0 = off */
    int projection;                                 /* box projection, 0 = off */
    double theta_min[30], theta_max[30];  /* bounds of each theta_hat_ij */
    double p_min, p_max;                            /* bounds of each p_hat_ij */
    int saturate;                                   /* torque saturation, 0 = off */
    double u_max[6];                         /* |u_ij| <= u_max, N m | N */
} planar3_concurrent_gains;

/** Controller state: gains plus the estimates of every actuator. */
typedef struct {
    planar3_concurrent_gains g;
    double theta_hat[6][30];             /* one row per actuator */
    double p_hat[6];
    double r[3];                                /* last filtered error r */
} planar3_concurrent_state;

/** Copy the gains, set theta_hat_ij = theta0 / m_i and p_hat_ij = 0.
 *  theta0: initial estimate of the whole theta (30 or 9 values per use_base).
 *  Returns 0, or -1 when a gain is not positive or dt <= 0. */
int planar3_concurrent_init(planar3_concurrent_state *s,
    const planar3_concurrent_gains *g, const double *theta0);

/** Commands u (6, joint-major) at the current estimates, then one forward-Euler step
 *  of the update laws over g.dt (projection applied after the step). Returns 0. */
int planar3_concurrent_step(planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u);

/** Continuous-time right-hand side, for users with their own integrators: commands u
 *  (6), dtheta (6 x PLANAR3_CC_NP, row per actuator) and dp (6);
 *  the state is not changed. Returns 0. */
int planar3_concurrent_rhs(const planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u, double *dtheta, double *dp);

/** sizeof(planar3_concurrent_state), for foreign-function interfaces. */
long planar3_concurrent_state_size(void);

#ifdef __cplusplus
}
#endif

#endif /* PLANAR3_CONCURRENT_H */
