/* generated from codegen/templates/c/cooperative.h.j2, do not edit */
/*
 * Adaptive failure-pattern controller of dual_planar3: 6 actuators (one per joint,
 * arm-major) holding one object, controlled in its 3 task coordinates.
 *
 * Every actuator j carries one block of estimates per failure pattern k (theta_hat_jk,
 * rho_hat_jk, K_hat_jk) and commands u_j = sum_k P_k[j,:] (Y theta_hat_jk - E^T rho_hat_jk -
 * K_hat_jk o r); the law, its options and its discrete step are specified in
 * docs/cooperative.md of failsafe-dyn (the formulas are printed from the one definition in
 * derive/system/law.py). It evaluates dual_planar3_E and dual_planar3_task_base_regressor of
 * dual_planar3.h and computes the projections P_k from E at the measured state in every call
 * (with the online guard of cond(Ebar_k^T Ebar_k) <= cond_max).
 *
 * The pattern list is fixed at init: the caller passes the healthy masks (1.0 working, 0.0
 * failed; the no-failure pattern first) and the pattern weights w_k, and a store of
 * dual_planar3_cooperative_store_size(n_patterns) doubles that holds the estimates, masks and
 * weights. Estimates are row-major blocks b = j * n_patterns + k: theta_hat[b * NP + p],
 * rho_hat[b * NA + i], K_hat[b * NC + c]. An option is off at its "off" value (infinite
 * bounds, zero leakage). Without leakage (sigma = 0) the blocks of an actuator that pattern k
 * counts as failed are skipped once every estimate lies in its box (the row of P_k is zero,
 * so they neither command nor move); set boxed = 0 after writing the estimates directly.
 * No allocation; reentrant (all state is in memory the caller owns).
 */
#ifndef DUAL_PLANAR3_COOPERATIVE_H
#define DUAL_PLANAR3_COOPERATIVE_H

#ifdef __cplusplus
extern "C" {
#endif

#define DUAL_PLANAR3_CO_NA 6
#define DUAL_PLANAR3_CO_NC 3
/* estimated parameters: the 14 task-space base parameters theta_b = BASE_MAP theta
 * (of the 70 standard ones), regressor dual_planar3_task_base_regressor */
#define DUAL_PLANAR3_CO_NP 14

/** Gains and options (set by the caller before init). */
typedef struct {
    int limit_error;  /* 0: off; on: uses e_limit */
    int project_theta;  /* 0: off; on: uses theta_min, theta_max */
    int project_p;  /* 0: off; on: uses p_min, p_max */
    int saturate;  /* 0: off; on: uses u_max */
    double lam[DUAL_PLANAR3_CO_NC];  /* lambda of r = de/dt + lambda sat(e), 1/s, > 0 */
    double e_limit[DUAL_PLANAR3_CO_NC];  /* velocity-limited error: e saturated at e_limit in r, v and vd (lambda e_limit caps the task-space error rate asked for), m | rad, > 0, off: INFINITY */
    double K[DUAL_PLANAR3_CO_NC];  /* K_D, initial feedback gain of the no-failure block, N s/m | N m s/rad, > 0 */
    double Gamma[DUAL_PLANAR3_CO_NA * DUAL_PLANAR3_CO_NP];  /* diagonal Gamma_j of the theta_hat laws, mixed, > 0 */
    double Gamma_rho[DUAL_PLANAR3_CO_NA * DUAL_PLANAR3_CO_NA];  /* diagonal Gamma_rho_j of the rho_hat laws, mixed, > 0 */
    double gamma[DUAL_PLANAR3_CO_NA * DUAL_PLANAR3_CO_NC];  /* gamma_jl of the K_hat laws, mixed, > 0 */
    double sigma;  /* sigma-modification leakage of rho_hat (0: off), 1, >= 0, off: 0.0 */
    double theta_leak;  /* leak rate of theta_hat towards theta_ref (no-failure block) or 0 (0: off), 1/s, >= 0, off: 0.0 */
    double theta_ref[DUAL_PLANAR3_CO_NP];  /* leakage target of the no-failure block's theta_hat (usually theta0 of init; the Python class sets it so), mixed */
    double K_leak;  /* leak rate of K_hat towards K (no-failure block) or 0 (0: off), 1/s, >= 0, off: 0.0 */
    double deadzone;  /* no adaptation while max |r_l| < deadzone (0: off), m/s | rad/s, >= 0, off: 0.0 */
    double theta_min[DUAL_PLANAR3_CO_NP];  /* lower bound of every theta_hat_jk, mixed, off: -INFINITY */
    double theta_max[DUAL_PLANAR3_CO_NP];  /* upper bound of every theta_hat_jk, mixed, off: INFINITY */
    double p_min[DUAL_PLANAR3_CO_NA];  /* lower bound of rho_hat_jk[i], N m | N, off: -INFINITY */
    double p_max[DUAL_PLANAR3_CO_NA];  /* upper bound of rho_hat_jk[i], N m | N, off: INFINITY */
    double K_max;  /* box |K_hat_jkl| <= K_max K_l (inf: off), 1, > 0, off: INFINITY */
    double u_max[DUAL_PLANAR3_CO_NA];  /* command saturation |u_j| <= u_max_j, with anti-windup (inf: off), N m | N, > 0, off: INFINITY */
    double cond_max;  /* online guard: bound on cond(Ebar_k^T Ebar_k), 1, > 0 */
    double vd_delay;  /* weight of the last step's velocity error in vd (0: off, 1: delayed), 1, >= 0, off: 0.0 */
    double dt;  /* control period (forward-Euler step), s, > 0 */
} dual_planar3_cooperative_gains;

/** Controller state: the gains, the pattern count and pointers into the caller's store. */
typedef struct {
    dual_planar3_cooperative_gains g;
    int n_patterns;
    int guarded;          /* patterns damped by the online guard at the last step */
    int boxed;            /* 1 once a step has projected every estimate into its box */
    double *theta_hat;    /* NA * n_patterns * NP */
    double *rho_hat;      /* NA * n_patterns * NA */
    double *K_hat;        /* NA * n_patterns * NC */
    double *h;            /* n_patterns * NA healthy masks */
    double *w;            /* n_patterns pattern weights */
    double ed_last[DUAL_PLANAR3_CO_NC];  /* velocity error xcd - xcd_ref of the last step */
    double u_last[DUAL_PLANAR3_CO_NA];   /* unsaturated command of the last step (anti-windup) */
} dual_planar3_cooperative_state;

/** Doubles of the store for n_patterns patterns. */
long dual_planar3_cooperative_store_size(int n_patterns);

/** Copy the gains, masks and weights into s and the store; theta_hat_j1 = theta0 (14 base
 *  parameters),
 *  K_hat_j1 = K, every other block, every rho_hat, ed_last and u_last zero. Returns 0, or -1 when a gain
 *  violates its condition, n_patterns < 1, a weight is not positive, a mask is not 0 or 1,
 *  or store_len is too small. */
int dual_planar3_cooperative_init(dual_planar3_cooperative_state *s,
    const dual_planar3_cooperative_gains *g, int n_patterns, const double *healthy,
    const double *weights, const double *theta0, double *store, long store_len);

/** Commands u (6, arm-major) at the current estimates, then one forward-Euler step
 *  of the update laws over g.dt (projections and the K box applied after the step).
 *  xc, xcd, xc_ref, xcd_ref, xcdd_ref: 3 each; q: 6 joint positions.
 *  Returns 0 or the status of a model function. */
int dual_planar3_cooperative_step(dual_planar3_cooperative_state *s, const double *xc,
    const double *xcd, const double *q, const double *xc_ref, const double *xcd_ref,
    const double *xcdd_ref, double *u);

/** Continuous-time right-hand side: commands u and the rates dtheta, drho, dK (laid out as
 *  the estimates); the state is not changed. Returns 0 or the status of a model function. */
int dual_planar3_cooperative_rhs(const dual_planar3_cooperative_state *s, const double *xc,
    const double *xcd, const double *q, const double *xc_ref, const double *xcd_ref,
    const double *xcdd_ref, double *u, double *dtheta, double *drho, double *dK);

/** sizeof(dual_planar3_cooperative_state), for foreign-function interfaces. */
long dual_planar3_cooperative_state_size(void);

#ifdef __cplusplus
}
#endif

#endif /* DUAL_PLANAR3_COOPERATIVE_H */
