/* generated from codegen/templates/c/concurrent.c.j2, do not edit */
#include <math.h>
#include "planar3.h"
#include "planar3_concurrent.h"

#define NJ 3
#define NA 6
#define NP 30
#define NB 9
#define NF 4

/* the actuator table: joint of each actuator (0-based) and actuator count of that joint */
static const int joint_of[NA] = { 0, 0, 1, 1, 2, 2 };
static const int m_of[NA] = { 2, 2, 2, 2, 2, 2 };

long planar3_concurrent_state_size(void) { return (long)sizeof(planar3_concurrent_state); }

/* 1 when a value x[i * stride + k], i < count, k < used, violates the condition */
static int violates(const double *x, int count, int stride, int used, int positive) {
    int i, k;
    for (i = 0; i < count; ++i)
        for (k = 0; k < used; ++k) {
            double v = x[i * stride + k];
            if (positive ? !(v > 0.0) : !(v >= 0.0)) return 1;
        }
    return 0;
}

int planar3_concurrent_init(planar3_concurrent_state *s,
    const planar3_concurrent_gains *g, const double *theta0) {
    int a, k, np = g->use_base ? 9 : 30;
    /* the failure basis: the constant and/or 1 .. NF frequencies, at least one function */
    if (g->n_freq < 0 || g->n_freq > NF || (g->no_constant ? 0 : 1) + 2 * g->n_freq < 1)
        return -1;
    if (violates(g->lam, NJ, 1, 1, 1)) return -1;
    if (g->limit_error && violates(g->e_limit, NJ, 1, 1, 1)) return -1;
    if (violates(g->K, NA, 1, 1, 1)) return -1;
    if (violates(g->Gamma, NA, NP, np, 1)) return -1;
    if (violates(g->gamma, NA, 1, 1, 1)) return -1;
    if (violates(&g->sigma, 1, 1, 1, 0)) return -1;
    if (violates(&g->leak, 1, 1, 1, 0)) return -1;
    if (violates(&g->deadzone, 1, 1, 1, 0)) return -1;
    if (g->limit_adaptation && violates(g->adapt_limit, NJ, 1, 1, 1)) return -1;
    if (g->saturate && violates(g->u_max, NA, 1, 1, 1)) return -1;
    if (g->limit_step && violates(&g->step_limit, 1, 1, 1, 1)) return -1;
    if (violates(&g->vd_delay, 1, 1, 1, 0)) return -1;
    if (violates(&g->dt, 1, 1, 1, 1)) return -1;
    if (violates(g->omega, 1, NF, g->n_freq, 1)) return -1;
    s->g = *g;
    for (a = 0; a < NA; ++a) {
        for (k = 0; k < NP; ++k)
            s->theta_hat[a * NP + k] = s->theta_init[a * NP + k] = k < np ? theta0[k] / m_of[a] : 0.0;
        for (k = 0; k < NB; ++k) s->p_hat[a * NB + k] = 0.0;
    }
    for (k = 0; k < NJ; ++k) s->r[k] = s->ed_last[k] = 0.0;
    s->t = 0.0;
    return 0;
}

/* One discrete step: the law's kernels (derive/arm/law.py) with their results stored into
 * the state; the commands use the estimates before the step. */
int planar3_concurrent_step(planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u) {
    const planar3_concurrent_gains *g = &s->g;
    double v[3], vd[3], rho_sat[3], rho_p[3], y[30], f_sin[4], f_cos[4], f[9], Y_theta[6], YGY[6], p_f[6], gff[6], h[6], Y[NJ * NP];
    const int np = g->use_base ? 9 : 30;
    int i, a, k, b, j, nb = 0, status, last = -1;
    for (j = 0; j < g->n_freq; ++j) {
        {
            const double f_sin_ = sin(g->omega[j]*s->t);
            const double f_cos_ = cos(g->omega[j]*s->t);
            f_sin[j] = f_sin_;
            f_cos[j] = f_cos_;
        }
    }
    /* the basis f(t): 1 (when in use), then sin, cos of each frequency */
    if (!g->no_constant) f[nb++] = 1.0;
    for (j = 0; j < g->n_freq; ++j) { f[nb++] = f_sin[j]; f[nb++] = f_cos[j]; }
    for (i = 0; i < NJ; ++i) {
        if (g->limit_error && g->deadzone != 0.0 && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((fabs(q[i] - q_ref[i]) <= (1.0/2.0)*g->e_limit[i]) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((fabs(q[i] - q_ref[i]) <= (1.0/2.0)*g->e_limit[i]) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= g->deadzone) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((rho_sat_raw_ < -g->adapt_limit[i]) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((rho_sat_lo_ > g->adapt_limit[i]) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            s->ed_last[i] = ed_;
            s->r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        }
    }
    status = g->use_base ? planar3_base_regressor(q, qd, v, vd, Y) : planar3_regressor(q, qd, v, vd, Y);
    if (status != 0) return status;
    for (a = 0; a < NA; ++a) {
        i = joint_of[a];
        if (i != last) { for (k = 0; k < np; ++k) y[k] = Y[i + NJ * k]; last = i; }
        {
            double Y_theta_ = 0.0;
            for (k = 0; k < np; ++k) Y_theta_ += s->theta_hat[a * NP + k]*y[k];
            Y_theta[a] = Y_theta_;
        }
        {
            double YGY_ = 0.0;
            for (k = 0; k < np; ++k) YGY_ += g->Gamma[a * NP + k]*y[k]*y[k];
            YGY[a] = YGY_;
        }
        {
            double p_f_ = 0.0;
            for (b = 0; b < nb; ++b) p_f_ += f[b]*s->p_hat[a * NB + b];
            p_f[a] = p_f_;
        }
        {
            double gff_ = 0.0;
            for (b = 0; b < nb; ++b) gff_ += f[b]*f[b]*g->gamma[a];
            gff[a] = gff_;
        }
        if (g->saturate && g->limit_step) {
            const double u_raw_ = -g->K[a]*s->r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = ((u_raw_ < -g->u_max[a]) ? (-g->u_max[a]) : (u_raw_));
            const double u_ = ((u_lo_ > g->u_max[a]) ? (g->u_max[a]) : (u_lo_));
            const double ratio_ = g->dt*(YGY[a] + gff[a])/g->K[a];
            const double h_ = ((u_raw_ >= g->u_max[a] && s->r[i] < 0) ? (0) : ((u_raw_ <= -g->u_max[a] && s->r[i] > 0) ? (0) : ((ratio_ > g->step_limit) ? (g->dt*g->step_limit/ratio_) : (g->dt))));
            u[a] = u_;
            h[a] = h_;
        } else
        if (g->saturate && !(g->limit_step)) {
            const double u_raw_ = -g->K[a]*s->r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = ((g->u_max[a] < -u_raw_) ? (-g->u_max[a]) : (u_raw_));
            const double u_ = ((u_lo_ > g->u_max[a]) ? (g->u_max[a]) : (u_lo_));
            const double h_ = (((g->u_max[a] <= -u_raw_ || g->u_max[a] <= u_raw_) && (g->u_max[a] <= u_raw_ || s->r[i] > 0) && (s->r[i] > 0 || s->r[i] < 0) && (g->u_max[a] <= -u_raw_ || s->r[i] < 0)) ? (0) : (g->dt));
            u[a] = u_;
            h[a] = h_;
        } else
        if (!(g->saturate) && g->limit_step) {
            const double u_raw_ = -g->K[a]*s->r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = u_raw_;
            const double u_ = u_lo_;
            const double ratio_ = g->dt*(YGY[a] + gff[a])/g->K[a];
            const double h_ = ((ratio_ > g->step_limit) ? (g->dt*g->step_limit/ratio_) : (g->dt));
            u[a] = u_;
            h[a] = h_;
        } else
        {
            const double u_raw_ = -g->K[a]*s->r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = u_raw_;
            const double u_ = u_lo_;
            const double h_ = g->dt;
            u[a] = u_;
            h[a] = h_;
        }
        if (g->sigma != 0.0 && g->leak != 0.0 && g->project_p) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma) - g->leak*s->p_hat[a * NB + b];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = ((p_next_raw_ < g->p_min[a * NB + b]) ? (g->p_min[a * NB + b]) : (p_next_raw_));
                const double p_next_ = ((p_next_lo_ > g->p_max[a * NB + b]) ? (g->p_max[a * NB + b]) : (p_next_lo_));
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (g->sigma != 0.0 && g->leak != 0.0 && !(g->project_p)) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma) - g->leak*s->p_hat[a * NB + b];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = p_next_raw_;
                const double p_next_ = p_next_lo_;
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0) && g->project_p) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma);
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = ((g->p_min[a * NB + b] > p_next_raw_) ? (g->p_min[a * NB + b]) : (p_next_raw_));
                const double p_next_ = ((g->p_max[a * NB + b] < p_next_lo_) ? (g->p_max[a * NB + b]) : (p_next_lo_));
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0) && !(g->project_p)) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma);
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = p_next_raw_;
                const double p_next_ = p_next_lo_;
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0 && g->project_p) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i] - g->leak*s->p_hat[a * NB + b];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = ((g->p_min[a * NB + b] > p_next_raw_) ? (g->p_min[a * NB + b]) : (p_next_raw_));
                const double p_next_ = ((g->p_max[a * NB + b] < p_next_lo_) ? (g->p_max[a * NB + b]) : (p_next_lo_));
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0 && !(g->project_p)) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i] - g->leak*s->p_hat[a * NB + b];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = p_next_raw_;
                const double p_next_ = p_next_lo_;
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        if (!(g->sigma != 0.0) && !(g->leak != 0.0) && g->project_p) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = ((g->p_min[a * NB + b] > p_next_raw_) ? (g->p_min[a * NB + b]) : (p_next_raw_));
                const double p_next_ = ((g->p_max[a * NB + b] < p_next_lo_) ? (g->p_max[a * NB + b]) : (p_next_lo_));
                s->p_hat[a * NB + b] = p_next_;
            }
        } else
        {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i];
                const double p_next_raw_ = dp_*h[a] + s->p_hat[a * NB + b];
                const double p_next_lo_ = p_next_raw_;
                const double p_next_ = p_next_lo_;
                s->p_hat[a * NB + b] = p_next_;
            }
        }
        if (g->sigma != 0.0 && g->leak != 0.0 && g->project_theta) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]) - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = ((theta_next_raw_ < g->theta_min[k]) ? (g->theta_min[k]) : (theta_next_raw_));
                const double theta_next_ = ((theta_next_lo_ > g->theta_max[k]) ? (g->theta_max[k]) : (theta_next_lo_));
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (g->sigma != 0.0 && g->leak != 0.0 && !(g->project_theta)) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]) - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = theta_next_raw_;
                const double theta_next_ = theta_next_lo_;
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0) && g->project_theta) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = ((g->theta_min[k] > theta_next_raw_) ? (g->theta_min[k]) : (theta_next_raw_));
                const double theta_next_ = ((g->theta_max[k] < theta_next_lo_) ? (g->theta_max[k]) : (theta_next_lo_));
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0) && !(g->project_theta)) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = theta_next_raw_;
                const double theta_next_ = theta_next_lo_;
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0 && g->project_theta) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k] - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = ((g->theta_min[k] > theta_next_raw_) ? (g->theta_min[k]) : (theta_next_raw_));
                const double theta_next_ = ((g->theta_max[k] < theta_next_lo_) ? (g->theta_max[k]) : (theta_next_lo_));
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0 && !(g->project_theta)) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k] - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = theta_next_raw_;
                const double theta_next_ = theta_next_lo_;
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        if (!(g->sigma != 0.0) && !(g->leak != 0.0) && g->project_theta) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k];
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = ((g->theta_min[k] > theta_next_raw_) ? (g->theta_min[k]) : (theta_next_raw_));
                const double theta_next_ = ((g->theta_max[k] < theta_next_lo_) ? (g->theta_max[k]) : (theta_next_lo_));
                s->theta_hat[a * NP + k] = theta_next_;
            }
        } else
        {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k];
                const double theta_next_raw_ = dtheta_*h[a] + s->theta_hat[a * NP + k];
                const double theta_next_lo_ = theta_next_raw_;
                const double theta_next_ = theta_next_lo_;
                s->theta_hat[a * NP + k] = theta_next_;
            }
        }
}
    {
        const double t_next_ = g->dt + s->t;
        s->t = t_next_;
    }
    return 0;
}

/* The continuous-time right-hand side: the same kernels, results stored to the outputs. */
int planar3_concurrent_rhs(const planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u, double *dtheta, double *dp) {
    const planar3_concurrent_gains *g = &s->g;
    double v[3], vd[3], rho_sat[3], rho_p[3], y[30], f_sin[4], f_cos[4], f[9], Y_theta[6], p_f[6], r[3], Y[NJ * NP];
    const int np = g->use_base ? 9 : 30;
    int i, a, k, b, j, nb = 0, status, last = -1;
    for (j = 0; j < g->n_freq; ++j) {
        {
            const double f_sin_ = sin(g->omega[j]*s->t);
            const double f_cos_ = cos(g->omega[j]*s->t);
            f_sin[j] = f_sin_;
            f_cos[j] = f_cos_;
        }
    }
    /* the basis f(t): 1 (when in use), then sin, cos of each frequency */
    if (!g->no_constant) f[nb++] = 1.0;
    for (j = 0; j < g->n_freq; ++j) { f[nb++] = f_sin[j]; f[nb++] = f_cos[j]; }
    for (i = 0; i < NJ; ++i) {
        if (g->limit_error && g->deadzone != 0.0 && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((fabs(q[i] - q_ref[i]) <= (1.0/2.0)*g->e_limit[i]) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((fabs(q[i] - q_ref[i]) <= (1.0/2.0)*g->e_limit[i]) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= g->deadzone) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((rho_sat_raw_ < -g->adapt_limit[i]) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((rho_sat_lo_ > g->adapt_limit[i]) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && g->deadzone != 0.0 && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (g->limit_error && !(g->deadzone != 0.0) && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (q[i] - q_ref[i]) : (-pow(g->e_limit[i], 2)/(4*q[i] - 4*q_ref[i]) + g->e_limit[i]*(((q[i] - q_ref[i]) > 0) - ((q[i] - q_ref[i]) < 0))));
            const double e_slope_ = ((g->e_limit[i] >= 2*fabs(q[i] - q_ref[i])) ? (1) : (pow(g->e_limit[i], 2)/((q[i] - q_ref[i])*(4*q[i] - 4*q_ref[i]))));
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -g->e_limit[i]*g->lam[i]) ? (-g->e_limit[i]*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > g->e_limit[i]*g->lam[i]) ? (g->e_limit[i]*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && g->deadzone != 0.0 && !(g->limit_adaptation) && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((g->deadzone >= fabs(r_)) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && g->limit_adaptation && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && g->limit_adaptation && !(g->vd_delay != 0.0)) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = ((g->adapt_limit[i] < -rho_sat_raw_) ? (-g->adapt_limit[i]) : (rho_sat_raw_));
            const double rho_sat_ = ((g->adapt_limit[i] < rho_sat_lo_) ? (g->adapt_limit[i]) : (rho_sat_lo_));
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        if (!(g->limit_error) && !(g->deadzone != 0.0) && !(g->limit_adaptation) && g->vd_delay != 0.0) {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*g->lam[i]*(ed_ + g->vd_delay*(-ed_ + s->ed_last[i])) + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        } else
        {
            const double ed_ = qd[i] - qd_ref[i];
            const double e_sat_ = q[i] - q_ref[i];
            const double e_slope_ = 1;
            const double r_ = e_sat_*g->lam[i] + ed_;
            const double v_ = -e_sat_*g->lam[i] + qd_ref[i];
            const double vd_ = -e_slope_*ed_*g->lam[i] + qdd_ref[i];
            const double rho_ = ((fabs(r_) <= 0) ? (0) : (r_));
            const double rho_sat_raw_ = rho_;
            const double rho_sat_lo_ = rho_sat_raw_;
            const double rho_sat_ = rho_sat_lo_;
            const double rho_p_raw_ = rho_;
            const double rho_p_lo_ = ((rho_p_raw_ < -INFINITY*g->lam[i]) ? (-INFINITY*g->lam[i]) : (rho_p_raw_));
            const double rho_p_ = ((rho_p_lo_ > INFINITY*g->lam[i]) ? (INFINITY*g->lam[i]) : (rho_p_lo_));
            r[i] = r_;
            v[i] = v_;
            vd[i] = vd_;
            rho_sat[i] = rho_sat_;
            rho_p[i] = rho_p_;
        }
    }
    status = g->use_base ? planar3_base_regressor(q, qd, v, vd, Y) : planar3_regressor(q, qd, v, vd, Y);
    if (status != 0) return status;
    for (a = 0; a < NA; ++a) {
        i = joint_of[a];
        if (i != last) { for (k = 0; k < np; ++k) y[k] = Y[i + NJ * k]; last = i; }
        {
            double Y_theta_ = 0.0;
            for (k = 0; k < np; ++k) Y_theta_ += s->theta_hat[a * NP + k]*y[k];
            Y_theta[a] = Y_theta_;
        }
        {
            double p_f_ = 0.0;
            for (b = 0; b < nb; ++b) p_f_ += f[b]*s->p_hat[a * NB + b];
            p_f[a] = p_f_;
        }
        if (g->saturate) {
            const double u_raw_ = -g->K[a]*r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = ((u_raw_ < -g->u_max[a]) ? (-g->u_max[a]) : (u_raw_));
            const double u_ = ((u_lo_ > g->u_max[a]) ? (g->u_max[a]) : (u_lo_));
            u[a] = u_;
        } else
        {
            const double u_raw_ = -g->K[a]*r[i] + Y_theta[a] + p_f[a];
            const double u_lo_ = u_raw_;
            const double u_ = u_lo_;
            u[a] = u_;
        }
        if (g->sigma != 0.0 && g->leak != 0.0) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma) - g->leak*s->p_hat[a * NB + b];
                dp[a * NB + b] = dp_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0)) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -g->gamma[a]*(f[b]*rho_p[i] + s->p_hat[a * NB + b]*g->sigma);
                dp[a * NB + b] = dp_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0) {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i] - g->leak*s->p_hat[a * NB + b];
                dp[a * NB + b] = dp_;
            }
        } else
        {
            for (b = 0; b < nb; ++b) {
                const double dp_ = -f[b]*g->gamma[a]*rho_p[i];
                dp[a * NB + b] = dp_;
            }
        }
        if (g->sigma != 0.0 && g->leak != 0.0) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]) - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                dtheta[a * NP + k] = dtheta_;
            }
        } else
        if (g->sigma != 0.0 && !(g->leak != 0.0)) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*(rho_sat[i]*y[k] + g->sigma*s->theta_hat[a * NP + k]);
                dtheta[a * NP + k] = dtheta_;
            }
        } else
        if (!(g->sigma != 0.0) && g->leak != 0.0) {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k] - g->leak*(s->theta_hat[a * NP + k] - s->theta_init[a * NP + k]);
                dtheta[a * NP + k] = dtheta_;
            }
        } else
        {
            for (k = 0; k < np; ++k) {
                const double dtheta_ = -g->Gamma[a * NP + k]*rho_sat[i]*y[k];
                dtheta[a * NP + k] = dtheta_;
            }
        }
        for (k = np; k < NP; ++k) dtheta[a * NP + k] = 0.0;  /* entries not estimated */
        for (b = nb; b < NB; ++b) dp[a * NB + b] = 0.0;     /* basis functions not in use */
}
    return 0;
}
