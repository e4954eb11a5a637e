/* generated from codegen/templates/c/concurrent.c.j2, do not edit */
#include <math.h>
#include "planar3.h"
#include "planar3_concurrent.h"

#define NJ 3
#define NA 6
#define NP 30

/* joint of each actuator (0-based) and actuator count of that joint */
static const int joint_of[NA] = { 0, 0, 1, 1, 2, 2 };
static const int m_of[NA] = { 2, 2, 2, 2, 2, 2 };

long planar3_concurrent_state_size(void) { return (long)sizeof(planar3_concurrent_state); }

int planar3_concurrent_init(planar3_concurrent_state *s,
    const planar3_concurrent_gains *g, const double *theta0) {
    int a, k, np = g->use_base ? 9 : 30;
    if (g->dt <= 0.0 || g->sigma < 0.0 || g->deadzone < 0.0) return -1;
    for (k = 0; k < NJ; ++k) if (!(g->lam[k] > 0.0)) return -1;
    for (a = 0; a < NA; ++a) {
        if (!(g->K[a] > 0.0) || !(g->gamma[a] > 0.0)) return -1;
        for (k = 0; k < np; ++k) if (!(g->Gamma[a][k] > 0.0)) return -1;
    }
    s->g = *g;
    for (a = 0; a < NA; ++a) {
        for (k = 0; k < NP; ++k) s->theta_hat[a][k] = k < np ? theta0[k] / m_of[a] : 0.0;
        s->p_hat[a] = 0.0;
    }
    for (k = 0; k < NJ; ++k) s->r[k] = 0.0;
    return 0;
}

/* errors and regressor: r (NJ) and Y (NJ x np, column-major) */
static int np_and_regressor(const planar3_concurrent_gains *g, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *r, double *Y) {
    double v[NJ], vd[NJ];
    int i;
    for (i = 0; i < NJ; ++i) {
        double e = q[i] - q_ref[i], ed = qd[i] - qd_ref[i];
        r[i] = ed + g->lam[i] * e;
        v[i] = qd_ref[i] - g->lam[i] * e;
        vd[i] = qdd_ref[i] - g->lam[i] * ed;
    }
    if (g->use_base) {
        planar3_base_regressor(q, qd, v, vd, Y);
        return 9;
    }
    planar3_regressor(q, qd, v, vd, Y);
    return 30;
}

static double command(const planar3_concurrent_gains *g, int a, const double *y, int np,
    const double *th, double p, double ri) {
    double u = p - g->K[a] * ri;
    int k;
    for (k = 0; k < np; ++k) u += y[k] * th[k];
    if (g->saturate) {
        if (u > g->u_max[a]) u = g->u_max[a];
        if (u < -g->u_max[a]) u = -g->u_max[a];
    }
    return u;
}

int planar3_concurrent_rhs(const planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u, double *dtheta, double *dp) {
    const planar3_concurrent_gains *g = &s->g;
    double r[NJ], Y[NJ * NP], y[NP];
    int a, k, np = np_and_regressor(g, q, qd, q_ref, qd_ref, qdd_ref, r, Y), last = -1;
    for (a = 0; a < NA; ++a) {
        int i = joint_of[a];
        double ra = (g->deadzone > 0.0 && fabs(r[i]) <= g->deadzone) ? 0.0 : r[i];
        if (i != last) { for (k = 0; k < np; ++k) y[k] = Y[i + NJ * k]; last = i; }
        u[a] = command(g, a, y, np, s->theta_hat[a], s->p_hat[a], r[i]);
        for (k = 0; k < NP; ++k)
            dtheta[a * NP + k] = k < np
                ? -g->Gamma[a][k] * (y[k] * ra + g->sigma * s->theta_hat[a][k]) : 0.0;
        dp[a] = -g->gamma[a] * (ra + g->sigma * s->p_hat[a]);
    }
    return 0;
}

int planar3_concurrent_step(planar3_concurrent_state *s, const double *q,
    const double *qd, const double *q_ref, const double *qd_ref, const double *qdd_ref,
    double *u) {
    const planar3_concurrent_gains *g = &s->g;
    double Y[NJ * NP], y[NP];
    const double dt = g->dt, sg = g->sigma;
    int a, k, np = np_and_regressor(g, q, qd, q_ref, qd_ref, qdd_ref, s->r, Y), last = -1;
    for (a = 0; a < NA; ++a) {
        int i = joint_of[a];
        double ri = s->r[i];
        double ra = (g->deadzone > 0.0 && fabs(ri) <= g->deadzone) ? 0.0 : ri;
        double *th = s->theta_hat[a];
        const double *G = g->Gamma[a];
        if (i != last) { for (k = 0; k < np; ++k) y[k] = Y[i + NJ * k]; last = i; }
        u[a] = command(g, a, y, np, th, s->p_hat[a], ri);
        if (sg > 0.0) {
            for (k = 0; k < np; ++k) th[k] -= dt * G[k] * (y[k] * ra + sg * th[k]);
        } else {
            for (k = 0; k < np; ++k) th[k] -= dt * G[k] * y[k] * ra;
        }
        s->p_hat[a] -= dt * g->gamma[a] * (ra + sg * s->p_hat[a]);
        if (g->projection) {
            for (k = 0; k < np; ++k) {
                if (th[k] < g->theta_min[k]) th[k] = g->theta_min[k];
                if (th[k] > g->theta_max[k]) th[k] = g->theta_max[k];
            }
            if (s->p_hat[a] < g->p_min) s->p_hat[a] = g->p_min;
            if (s->p_hat[a] > g->p_max) s->p_hat[a] = g->p_max;
        }
    }
    return 0;
}
