/* generated from codegen/templates/c/cooperative.c.j2, do not edit */
#include <math.h>
#include "dual_planar3.h"
#include "dual_planar3_cooperative.h"

#define NA 6
#define NC 3
#define NP 14

#include "_runtime/cooperative_projection.h"

long dual_planar3_cooperative_state_size(void) { return (long)sizeof(dual_planar3_cooperative_state); }

long dual_planar3_cooperative_store_size(int n_patterns) {
    return (long)n_patterns * (NA * (NP + NA + NC) + NA + 1);
}

/* 1 when one of the count values violates the condition */
static int violates(const double *x, long count, int positive) {
    long a;
    for (a = 0; a < count; ++a)
        if (positive ? !(x[a] > 0.0) : !(x[a] >= 0.0)) return 1;
    return 0;
}

int dual_planar3_cooperative_init(dual_planar3_cooperative_state *s,
    const dual_planar3_cooperative_gains *g, int n_patterns, const double *healthy,
    const double *weights, const double *theta0, double *store, long store_len) {
    long a, nk = n_patterns;
    int j, k, c, p;
    if (violates(g->lam, 3, 1)) return -1;
    if (g->limit_error && violates(g->e_limit, 3, 1)) return -1;
    if (violates(g->K, 3, 1)) return -1;
    if (violates(g->Gamma, 84, 1)) return -1;
    if (violates(g->Gamma_rho, 36, 1)) return -1;
    if (violates(g->gamma, 18, 1)) return -1;
    if (violates(&g->sigma, 1, 0)) return -1;
    if (violates(&g->theta_leak, 1, 0)) return -1;
    if (violates(&g->K_leak, 1, 0)) return -1;
    if (violates(&g->deadzone, 1, 0)) return -1;
    if (violates(&g->K_max, 1, 1)) return -1;
    if (g->saturate && violates(g->u_max, 6, 1)) return -1;
    if (violates(&g->cond_max, 1, 1)) return -1;
    if (violates(&g->vd_delay, 1, 0)) return -1;
    if (violates(&g->dt, 1, 1)) return -1;
    if (n_patterns < 1 || store_len < dual_planar3_cooperative_store_size(n_patterns)) return -1;
    if (violates(weights, nk, 1)) return -1;
    for (a = 0; a < nk * NA; ++a)
        if (healthy[a] != 0.0 && healthy[a] != 1.0) return -1;
    s->g = *g;
    s->n_patterns = n_patterns;
    s->guarded = 0;
    s->boxed = 0;
    s->theta_hat = store;
    s->rho_hat = s->theta_hat + NA * nk * NP;
    s->K_hat = s->rho_hat + NA * nk * NA;
    s->h = s->K_hat + NA * nk * NC;
    s->w = s->h + nk * NA;
    for (a = 0; a < nk * NA; ++a) s->h[a] = healthy[a];
    for (a = 0; a < nk; ++a) s->w[a] = weights[a];
    for (c = 0; c < NC; ++c) s->ed_last[c] = 0.0;
    for (j = 0; j < NA; ++j) s->u_last[j] = 0.0;
    for (j = 0; j < NA; ++j)
        for (k = 0; k < n_patterns; ++k) {
            a = (long)j * nk + k;
            for (p = 0; p < NP; ++p) s->theta_hat[a * NP + p] = k == 0 ? theta0[p] : 0.0;
            for (c = 0; c < NA; ++c) s->rho_hat[a * NA + c] = 0.0;
            for (c = 0; c < NC; ++c) s->K_hat[a * NC + c] = k == 0 ? g->K[c] : 0.0;
        }
    return 0;
}

/* One discrete step: the law's kernels (derive/system/law.py) with the Euler step stored
 * into the estimates; the commands use the estimates before the step. */
int dual_planar3_cooperative_step(dual_planar3_cooperative_state *s, const double *xc,
    const double *xcd, const double *q, const double *xc_ref, const double *xcd_ref,
    const double *xcdd_ref, double *restrict u) {
    const dual_planar3_cooperative_gains *g = &s->g;
    double E[NA * NC], G0[NC * NC], Y[NC * NP], Yr[NC * NP], P[NA * NC], r[NC], v[NC], vd[NC];
    double sa[NA];
    double u_raw[NA], u_raw_p[NA * NP], u_raw_i[NA * NA], u_raw_c[NA * NC];
    double rmax = 0.0, first, wk;
    double *restrict th = s->theta_hat, *restrict rh = s->rho_hat, *restrict kh = s->K_hat;
    const long nk = s->n_patterns;
    long b;
    int i, j, k, c, p, status, guarded = 0;
    const int skip = g->sigma == 0.0 && g->theta_leak == 0.0 && g->K_leak == 0.0 && s->boxed;
    const double g_sigma = g->sigma, g_theta_leak = g->theta_leak, g_K_leak = g->K_leak, g_deadzone = g->deadzone, g_K_max = g->K_max, g_vd_delay = g->vd_delay, g_dt = g->dt;
    const int g_limit_error = g->limit_error, g_project_theta = g->project_theta, g_project_p = g->project_p, g_saturate = g->saturate;
    if (g_limit_error && g_vd_delay != 0.0) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double e_limit_r = g->e_limit[c];
            const double lam_r = g->lam[c];
            const double ed_last_r = s->ed_last[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = ((e_sat_raw_ < -e_limit_r) ? (-e_limit_r) : (e_sat_raw_));
            const double e_sat_ = ((e_sat_lo_ > e_limit_r) ? (e_limit_r) : (e_sat_lo_));
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*((fabs(xc_r - xc_ref_r) < e_limit_r) ? (ed_ + g_vd_delay*(-ed_ + ed_last_r)) : (0)) + xcdd_ref_r;
            s->ed_last[c] = ed_;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else if (g_limit_error && !(g_vd_delay != 0.0)) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double e_limit_r = g->e_limit[c];
            const double lam_r = g->lam[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = ((e_limit_r < -e_sat_raw_) ? (-e_limit_r) : (e_sat_raw_));
            const double e_sat_ = ((e_limit_r < e_sat_lo_) ? (e_limit_r) : (e_sat_lo_));
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*((e_limit_r > fabs(xc_r - xc_ref_r)) ? (ed_) : (0)) + xcdd_ref_r;
            s->ed_last[c] = ed_;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else if (!(g_limit_error) && g_vd_delay != 0.0) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double lam_r = g->lam[c];
            const double ed_last_r = s->ed_last[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = e_sat_raw_;
            const double e_sat_ = e_sat_lo_;
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*(ed_ + g_vd_delay*(-ed_ + ed_last_r)) + xcdd_ref_r;
            s->ed_last[c] = ed_;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double lam_r = g->lam[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = e_sat_raw_;
            const double e_sat_ = e_sat_lo_;
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -ed_*lam_r + xcdd_ref_r;
            s->ed_last[c] = ed_;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    }
    status = dual_planar3_E(xc, q, E);
    if (status != 0) return status;
    status = dual_planar3_task_base_regressor(xc, xcd, q, v, vd, Y);
    if (status != 0) return status;
    for (c = 0; c < NC; ++c)          /* the regressor row by row: Yr[c * NP + p] */
        for (p = 0; p < NP; ++p) Yr[c * NP + p] = Y[c + NC * p];
    for (c = 0; c < NC; ++c) if (fabs(r[c]) > rmax) rmax = fabs(r[c]);
    if (g_deadzone != 0.0 && g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_last_r = s->u_last[j];
            const double u_max_r = g->u_max[j];
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((rmax < g_deadzone) ? (0) : ((u_last_r >= u_max_r && s_ < 0) ? (0) : ((u_last_r <= -u_max_r && s_ > 0) ? (0) : (s_))));
            sa[j] = sa_;
        }
    } else if (g_deadzone != 0.0 && !(g_saturate)) {
        for (j = 0; j < NA; ++j) {
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((g_deadzone > rmax) ? (0) : (s_));
            sa[j] = sa_;
        }
    } else if (!(g_deadzone != 0.0) && g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_last_r = s->u_last[j];
            const double u_max_r = g->u_max[j];
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = (((u_last_r >= u_max_r || s_ > 0 || rmax < 0) && (u_last_r >= u_max_r || u_last_r <= -u_max_r || rmax < 0) && (s_ > 0 || rmax < 0 || s_ < 0) && (u_last_r <= -u_max_r || rmax < 0 || s_ < 0)) ? (0) : (s_));
            sa[j] = sa_;
        }
    } else {
        for (j = 0; j < NA; ++j) {
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((rmax < 0) ? (0) : (s_));
            sa[j] = sa_;
        }
    }
    coop_gram(E, G0);
    for (j = 0; j < NA; ++j) u_raw[j] = 0.0;
    for (b = 0; b < NA * NP; ++b) u_raw_p[b] = 0.0;
    for (b = 0; b < NA * NA; ++b) u_raw_i[b] = 0.0;
    for (b = 0; b < NA * NC; ++b) u_raw_c[b] = 0.0;
    for (k = 0; k < nk; ++k) {
        first = k == 0 ? 1.0 : 0.0;
        wk = s->w[k];
        guarded += coop_projection(E, G0, s->h + k * NA, g->cond_max, P);
        for (j = 0; j < NA; ++j) {
            b = (long)j * nk + k;
            if (s->h[k * NA + j] == 0.0) {   /* zero row of P_k */
                if (skip) {                  /* no leakage, already boxed: nothing moves */
                    continue;
                }
                if (g_theta_leak != 0.0 && g_project_theta) {
                    const double dtheta_k = -g_theta_leak;
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_ref_r = g->theta_ref[p];
                        const double theta_min_r = g->theta_min[p];
                        const double theta_max_r = g->theta_max[p];
                        const double dtheta_ = dtheta_k*(-first*theta_ref_r + theta_hat_r);
                        const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                        const double theta_next_lo_ = ((theta_next_raw_ < theta_min_r) ? (theta_min_r) : (theta_next_raw_));
                        const double theta_next_ = ((theta_next_lo_ > theta_max_r) ? (theta_max_r) : (theta_next_lo_));
                        th[b * NP + p] = theta_next_;
                    }
                } else if (g_theta_leak != 0.0 && !(g_project_theta)) {
                    const double dtheta_k = -g_theta_leak;
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_ref_r = g->theta_ref[p];
                        const double dtheta_ = dtheta_k*(-first*theta_ref_r + theta_hat_r);
                        const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                        const double theta_next_lo_ = theta_next_raw_;
                        const double theta_next_ = theta_next_lo_;
                        th[b * NP + p] = theta_next_;
                    }
                } else if (!(g_theta_leak != 0.0) && g_project_theta) {
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_min_r = g->theta_min[p];
                        const double theta_max_r = g->theta_max[p];
                        const double theta_next_raw_ = theta_hat_r;
                        const double theta_next_lo_ = ((theta_min_r > theta_next_raw_) ? (theta_min_r) : (theta_next_raw_));
                        const double theta_next_ = ((theta_max_r < theta_next_lo_) ? (theta_max_r) : (theta_next_lo_));
                        th[b * NP + p] = theta_next_;
                    }
                } else {
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_next_raw_ = theta_hat_r;
                        const double theta_next_lo_ = theta_next_raw_;
                        const double theta_next_ = theta_next_lo_;
                        th[b * NP + p] = theta_next_;
                    }
                }
                if (g_sigma != 0.0 && g_project_p) {
                    const double drho_k = -g_sigma*wk;
                    for (i = 0; i < NA; ++i) {
                        const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                        const double rho_hat_r = rh[b * NA + i];
                        const double p_min_r = g->p_min[i];
                        const double p_max_r = g->p_max[i];
                        const double drho_ = Gamma_rho_r*drho_k*rho_hat_r;
                        const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                        const double rho_next_lo_ = ((rho_next_raw_ < p_min_r) ? (p_min_r) : (rho_next_raw_));
                        const double rho_next_ = ((rho_next_lo_ > p_max_r) ? (p_max_r) : (rho_next_lo_));
                        rh[b * NA + i] = rho_next_;
                    }
                } else if (g_sigma != 0.0 && !(g_project_p)) {
                    const double drho_k = -g_sigma*wk;
                    for (i = 0; i < NA; ++i) {
                        const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                        const double rho_hat_r = rh[b * NA + i];
                        const double drho_ = Gamma_rho_r*drho_k*rho_hat_r;
                        const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                        const double rho_next_lo_ = rho_next_raw_;
                        const double rho_next_ = rho_next_lo_;
                        rh[b * NA + i] = rho_next_;
                    }
                } else if (!(g_sigma != 0.0) && g_project_p) {
                    for (i = 0; i < NA; ++i) {
                        const double rho_hat_r = rh[b * NA + i];
                        const double p_min_r = g->p_min[i];
                        const double p_max_r = g->p_max[i];
                        const double rho_next_raw_ = rho_hat_r;
                        const double rho_next_lo_ = ((p_min_r > rho_next_raw_) ? (p_min_r) : (rho_next_raw_));
                        const double rho_next_ = ((p_max_r < rho_next_lo_) ? (p_max_r) : (rho_next_lo_));
                        rh[b * NA + i] = rho_next_;
                    }
                } else {
                    for (i = 0; i < NA; ++i) {
                        const double rho_hat_r = rh[b * NA + i];
                        const double rho_next_raw_ = rho_hat_r;
                        const double rho_next_lo_ = rho_next_raw_;
                        const double rho_next_ = rho_next_lo_;
                        rh[b * NA + i] = rho_next_;
                    }
                }
                if (g_K_leak != 0.0) {
                    const double dK_k = -g_K_leak*wk;
                    for (c = 0; c < NC; ++c) {
                        const double K_r = g->K[c];
                        const double K_hat_r = kh[b * NC + c];
                        const double dK_ = dK_k*(-K_r*first + K_hat_r);
                        const double K_next_raw_ = K_hat_r + dK_*g_dt;
                        const double K_next_lo_ = ((K_next_raw_ < -K_r*g_K_max) ? (-K_r*g_K_max) : (K_next_raw_));
                        const double K_next_ = ((K_next_lo_ > K_r*g_K_max) ? (K_r*g_K_max) : (K_next_lo_));
                        kh[b * NC + c] = K_next_;
                    }
                } else {
                    for (c = 0; c < NC; ++c) {
                        const double K_hat_r = kh[b * NC + c];
                        const double K_r = g->K[c];
                        const double K_next_raw_ = K_hat_r;
                        const double K_next_lo_ = ((K_next_raw_ < -K_r*g_K_max) ? (-K_r*g_K_max) : (K_next_raw_));
                        const double K_next_ = ((K_next_lo_ > K_r*g_K_max) ? (K_r*g_K_max) : (K_next_lo_));
                        kh[b * NC + c] = K_next_;
                    }
                }
                continue;
            }
            if (g_theta_leak != 0.0 && g_project_theta) {
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double sa_r = sa[j];
                    const double theta_ref_r = g->theta_ref[p];
                    const double theta_min_r = g->theta_min[p];
                    const double theta_max_r = g->theta_max[p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = -Gamma_r*PY_*sa_r*wk - g_theta_leak*(-first*theta_ref_r + theta_hat_r);
                    const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                    const double theta_next_lo_ = ((theta_next_raw_ < theta_min_r) ? (theta_min_r) : (theta_next_raw_));
                    const double theta_next_ = ((theta_next_lo_ > theta_max_r) ? (theta_max_r) : (theta_next_lo_));
                    u_raw_p[j * NP + p] += u_th_;
                    th[b * NP + p] = theta_next_;
                }
            } else if (g_theta_leak != 0.0 && !(g_project_theta)) {
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double sa_r = sa[j];
                    const double theta_ref_r = g->theta_ref[p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = -Gamma_r*PY_*sa_r*wk - g_theta_leak*(-first*theta_ref_r + theta_hat_r);
                    const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                    const double theta_next_lo_ = theta_next_raw_;
                    const double theta_next_ = theta_next_lo_;
                    u_raw_p[j * NP + p] += u_th_;
                    th[b * NP + p] = theta_next_;
                }
            } else if (!(g_theta_leak != 0.0) && g_project_theta) {
                const double dtheta_k = -sa[j]*wk;
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double theta_min_r = g->theta_min[p];
                    const double theta_max_r = g->theta_max[p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = Gamma_r*PY_*dtheta_k;
                    const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                    const double theta_next_lo_ = ((theta_min_r > theta_next_raw_) ? (theta_min_r) : (theta_next_raw_));
                    const double theta_next_ = ((theta_max_r < theta_next_lo_) ? (theta_max_r) : (theta_next_lo_));
                    u_raw_p[j * NP + p] += u_th_;
                    th[b * NP + p] = theta_next_;
                }
            } else {
                const double dtheta_k = -sa[j]*wk;
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = Gamma_r*PY_*dtheta_k;
                    const double theta_next_raw_ = g_dt*dtheta_ + theta_hat_r;
                    const double theta_next_lo_ = theta_next_raw_;
                    const double theta_next_ = theta_next_lo_;
                    u_raw_p[j * NP + p] += u_th_;
                    th[b * NP + p] = theta_next_;
                }
            }
            if (g_sigma != 0.0 && g_project_p) {
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double sa_r = sa[j];
                    const double p_min_r = g->p_min[i];
                    const double p_max_r = g->p_max[i];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*wk*(PE_*sa_r - rho_hat_r*g_sigma);
                    const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                    const double rho_next_lo_ = ((rho_next_raw_ < p_min_r) ? (p_min_r) : (rho_next_raw_));
                    const double rho_next_ = ((rho_next_lo_ > p_max_r) ? (p_max_r) : (rho_next_lo_));
                    u_raw_i[j * NA + i] += u_rho_;
                    rh[b * NA + i] = rho_next_;
                }
            } else if (g_sigma != 0.0 && !(g_project_p)) {
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double sa_r = sa[j];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*wk*(PE_*sa_r - rho_hat_r*g_sigma);
                    const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                    const double rho_next_lo_ = rho_next_raw_;
                    const double rho_next_ = rho_next_lo_;
                    u_raw_i[j * NA + i] += u_rho_;
                    rh[b * NA + i] = rho_next_;
                }
            } else if (!(g_sigma != 0.0) && g_project_p) {
                const double drho_k = sa[j]*wk;
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double p_min_r = g->p_min[i];
                    const double p_max_r = g->p_max[i];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*PE_*drho_k;
                    const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                    const double rho_next_lo_ = ((p_min_r > rho_next_raw_) ? (p_min_r) : (rho_next_raw_));
                    const double rho_next_ = ((p_max_r < rho_next_lo_) ? (p_max_r) : (rho_next_lo_));
                    u_raw_i[j * NA + i] += u_rho_;
                    rh[b * NA + i] = rho_next_;
                }
            } else {
                const double drho_k = sa[j]*wk;
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*PE_*drho_k;
                    const double rho_next_raw_ = drho_*g_dt + rho_hat_r;
                    const double rho_next_lo_ = rho_next_raw_;
                    const double rho_next_ = rho_next_lo_;
                    u_raw_i[j * NA + i] += u_rho_;
                    rh[b * NA + i] = rho_next_;
                }
            }
            if (g_K_leak != 0.0) {
                for (c = 0; c < NC; ++c) {
                    const double K_hat_r = kh[b * NC + c];
                    const double P_r = P[j * NC + c];
                    const double r_r = r[c];
                    const double K_r = g->K[c];
                    const double gamma_r = g->gamma[j * NC + c];
                    const double sa_r = sa[j];
                    const double u_K_ = -K_hat_r*P_r*r_r;
                    const double dK_ = wk*(-g_K_leak*(-K_r*first + K_hat_r) + P_r*gamma_r*r_r*sa_r);
                    const double K_next_raw_ = K_hat_r + dK_*g_dt;
                    const double K_next_lo_ = ((K_next_raw_ < -K_r*g_K_max) ? (-K_r*g_K_max) : (K_next_raw_));
                    const double K_next_ = ((K_next_lo_ > K_r*g_K_max) ? (K_r*g_K_max) : (K_next_lo_));
                    u_raw_c[j * NC + c] += u_K_;
                    kh[b * NC + c] = K_next_;
                }
            } else {
                const double dK_k = sa[j]*wk;
                for (c = 0; c < NC; ++c) {
                    const double K_hat_r = kh[b * NC + c];
                    const double P_r = P[j * NC + c];
                    const double r_r = r[c];
                    const double gamma_r = g->gamma[j * NC + c];
                    const double K_r = g->K[c];
                    const double u_K_ = -K_hat_r*P_r*r_r;
                    const double dK_ = P_r*dK_k*gamma_r*r_r;
                    const double K_next_raw_ = K_hat_r + dK_*g_dt;
                    const double K_next_lo_ = ((K_next_raw_ < -K_r*g_K_max) ? (-K_r*g_K_max) : (K_next_raw_));
                    const double K_next_ = ((K_next_lo_ > K_r*g_K_max) ? (K_r*g_K_max) : (K_next_lo_));
                    u_raw_c[j * NC + c] += u_K_;
                    kh[b * NC + c] = K_next_;
                }
            }
        }
    }
    for (j = 0; j < NA; ++j) {       /* the partial sums of the blocks' loops */
        double x = 0.0;
        for (p = 0; p < NP; ++p) x += u_raw_p[j * NP + p];
        for (i = 0; i < NA; ++i) x += u_raw_i[j * NA + i];
        for (c = 0; c < NC; ++c) x += u_raw_c[j * NC + c];
        u_raw[j] += x;
    }
    if (g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_max_r = g->u_max[j];
            const double u_unsat_ = u_raw[j];
            const double u_raw_ = u_raw[j];
            const double u_lo_ = ((u_raw_ < -u_max_r) ? (-u_max_r) : (u_raw_));
            const double u_ = ((u_lo_ > u_max_r) ? (u_max_r) : (u_lo_));
            s->u_last[j] = u_unsat_;
            u_raw[j] = u_raw_;
            u[j] = u_;
        }
    } else {
        for (j = 0; j < NA; ++j) {
            const double u_unsat_ = u_raw[j];
            const double u_raw_ = u_raw[j];
            const double u_lo_ = u_raw_;
            const double u_ = u_lo_;
            s->u_last[j] = u_unsat_;
            u_raw[j] = u_raw_;
            u[j] = u_;
        }
    }
    s->guarded = guarded;
    s->boxed = 1;
return 0;
}

/* The continuous-time right-hand side: the same kernels, the rates stored to the outputs. */
int dual_planar3_cooperative_rhs(const dual_planar3_cooperative_state *s, const double *xc,
    const double *xcd, const double *q, const double *xc_ref, const double *xcd_ref,
    const double *xcdd_ref, double *restrict u, double *restrict dtheta,
    double *restrict drho, double *restrict dK) {
    const dual_planar3_cooperative_gains *g = &s->g;
    double E[NA * NC], G0[NC * NC], Y[NC * NP], Yr[NC * NP], P[NA * NC], r[NC], v[NC], vd[NC];
    double sa[NA];
    double u_raw[NA], u_raw_p[NA * NP], u_raw_i[NA * NA], u_raw_c[NA * NC];
    double rmax = 0.0, first, wk;
    double *restrict th = s->theta_hat, *restrict rh = s->rho_hat, *restrict kh = s->K_hat;
    const long nk = s->n_patterns;
    long b;
    int i, j, k, c, p, status, guarded = 0;
    const int skip = g->sigma == 0.0 && g->theta_leak == 0.0 && g->K_leak == 0.0 && s->boxed;
    const double g_sigma = g->sigma, g_theta_leak = g->theta_leak, g_K_leak = g->K_leak, g_deadzone = g->deadzone, g_vd_delay = g->vd_delay;
    const int g_limit_error = g->limit_error, g_project_theta = g->project_theta, g_project_p = g->project_p, g_saturate = g->saturate;
    if (g_limit_error && g_vd_delay != 0.0) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double e_limit_r = g->e_limit[c];
            const double lam_r = g->lam[c];
            const double ed_last_r = s->ed_last[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = ((e_sat_raw_ < -e_limit_r) ? (-e_limit_r) : (e_sat_raw_));
            const double e_sat_ = ((e_sat_lo_ > e_limit_r) ? (e_limit_r) : (e_sat_lo_));
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*((fabs(xc_r - xc_ref_r) < e_limit_r) ? (ed_ + g_vd_delay*(-ed_ + ed_last_r)) : (0)) + xcdd_ref_r;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else if (g_limit_error && !(g_vd_delay != 0.0)) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double e_limit_r = g->e_limit[c];
            const double lam_r = g->lam[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = ((e_limit_r < -e_sat_raw_) ? (-e_limit_r) : (e_sat_raw_));
            const double e_sat_ = ((e_limit_r < e_sat_lo_) ? (e_limit_r) : (e_sat_lo_));
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*((e_limit_r > fabs(xc_r - xc_ref_r)) ? (ed_) : (0)) + xcdd_ref_r;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else if (!(g_limit_error) && g_vd_delay != 0.0) {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double lam_r = g->lam[c];
            const double ed_last_r = s->ed_last[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = e_sat_raw_;
            const double e_sat_ = e_sat_lo_;
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -lam_r*(ed_ + g_vd_delay*(-ed_ + ed_last_r)) + xcdd_ref_r;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    } else {
        for (c = 0; c < NC; ++c) {
            const double xcd_r = xcd[c];
            const double xcd_ref_r = xcd_ref[c];
            const double xc_r = xc[c];
            const double xc_ref_r = xc_ref[c];
            const double lam_r = g->lam[c];
            const double xcdd_ref_r = xcdd_ref[c];
            const double ed_ = xcd_r - xcd_ref_r;
            const double e_sat_raw_ = xc_r - xc_ref_r;
            const double e_sat_lo_ = e_sat_raw_;
            const double e_sat_ = e_sat_lo_;
            const double r_ = e_sat_*lam_r + ed_;
            const double v_ = -e_sat_*lam_r + xcd_ref_r;
            const double vd_ = -ed_*lam_r + xcdd_ref_r;
            r[c] = r_;
            v[c] = v_;
            vd[c] = vd_;
        }
    }
    status = dual_planar3_E(xc, q, E);
    if (status != 0) return status;
    status = dual_planar3_task_base_regressor(xc, xcd, q, v, vd, Y);
    if (status != 0) return status;
    for (c = 0; c < NC; ++c)          /* the regressor row by row: Yr[c * NP + p] */
        for (p = 0; p < NP; ++p) Yr[c * NP + p] = Y[c + NC * p];
    for (c = 0; c < NC; ++c) if (fabs(r[c]) > rmax) rmax = fabs(r[c]);
    if (g_deadzone != 0.0 && g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_last_r = s->u_last[j];
            const double u_max_r = g->u_max[j];
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((rmax < g_deadzone) ? (0) : ((u_last_r >= u_max_r && s_ < 0) ? (0) : ((u_last_r <= -u_max_r && s_ > 0) ? (0) : (s_))));
            sa[j] = sa_;
        }
    } else if (g_deadzone != 0.0 && !(g_saturate)) {
        for (j = 0; j < NA; ++j) {
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((g_deadzone > rmax) ? (0) : (s_));
            sa[j] = sa_;
        }
    } else if (!(g_deadzone != 0.0) && g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_last_r = s->u_last[j];
            const double u_max_r = g->u_max[j];
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = (((u_last_r >= u_max_r || s_ > 0 || rmax < 0) && (u_last_r >= u_max_r || u_last_r <= -u_max_r || rmax < 0) && (s_ > 0 || rmax < 0 || s_ < 0) && (u_last_r <= -u_max_r || rmax < 0 || s_ < 0)) ? (0) : (s_));
            sa[j] = sa_;
        }
    } else {
        for (j = 0; j < NA; ++j) {
            const double s_ = E[j + NA * 0]*r[0] + E[j + NA * 1]*r[1] + E[j + NA * 2]*r[2];
            const double sa_ = ((rmax < 0) ? (0) : (s_));
            sa[j] = sa_;
        }
    }
    coop_gram(E, G0);
    for (j = 0; j < NA; ++j) u_raw[j] = 0.0;
    for (b = 0; b < NA * NP; ++b) u_raw_p[b] = 0.0;
    for (b = 0; b < NA * NA; ++b) u_raw_i[b] = 0.0;
    for (b = 0; b < NA * NC; ++b) u_raw_c[b] = 0.0;
    for (k = 0; k < nk; ++k) {
        first = k == 0 ? 1.0 : 0.0;
        wk = s->w[k];
        guarded += coop_projection(E, G0, s->h + k * NA, g->cond_max, P);
        for (j = 0; j < NA; ++j) {
            b = (long)j * nk + k;
            if (s->h[k * NA + j] == 0.0) {   /* zero row of P_k */
                if (skip) {                  /* no leakage, already boxed: nothing moves */
                    for (p = 0; p < NP; ++p) dtheta[b * NP + p] = 0.0;
                    for (i = 0; i < NA; ++i) drho[b * NA + i] = 0.0;
                    for (c = 0; c < NC; ++c) dK[b * NC + c] = 0.0;
                    continue;
                }
                if (g_theta_leak != 0.0 && g_project_theta) {
                    const double dtheta_k = -g_theta_leak;
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_ref_r = g->theta_ref[p];
                        const double dtheta_ = dtheta_k*(-first*theta_ref_r + theta_hat_r);
                        dtheta[b * NP + p] = dtheta_;
                    }
                } else if (g_theta_leak != 0.0 && !(g_project_theta)) {
                    const double dtheta_k = -g_theta_leak;
                    for (p = 0; p < NP; ++p) {
                        const double theta_hat_r = th[b * NP + p];
                        const double theta_ref_r = g->theta_ref[p];
                        const double dtheta_ = dtheta_k*(-first*theta_ref_r + theta_hat_r);
                        dtheta[b * NP + p] = dtheta_;
                    }
                } else if (!(g_theta_leak != 0.0) && g_project_theta) {
                    for (p = 0; p < NP; ++p) {
                        const double dtheta_ = 0;
                        dtheta[b * NP + p] = dtheta_;
                    }
                } else {
                    for (p = 0; p < NP; ++p) {
                        const double dtheta_ = 0;
                        dtheta[b * NP + p] = dtheta_;
                    }
                }
                if (g_sigma != 0.0 && g_project_p) {
                    const double drho_k = -g_sigma*wk;
                    for (i = 0; i < NA; ++i) {
                        const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                        const double rho_hat_r = rh[b * NA + i];
                        const double drho_ = Gamma_rho_r*drho_k*rho_hat_r;
                        drho[b * NA + i] = drho_;
                    }
                } else if (g_sigma != 0.0 && !(g_project_p)) {
                    const double drho_k = -g_sigma*wk;
                    for (i = 0; i < NA; ++i) {
                        const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                        const double rho_hat_r = rh[b * NA + i];
                        const double drho_ = Gamma_rho_r*drho_k*rho_hat_r;
                        drho[b * NA + i] = drho_;
                    }
                } else if (!(g_sigma != 0.0) && g_project_p) {
                    for (i = 0; i < NA; ++i) {
                        const double drho_ = 0;
                        drho[b * NA + i] = drho_;
                    }
                } else {
                    for (i = 0; i < NA; ++i) {
                        const double drho_ = 0;
                        drho[b * NA + i] = drho_;
                    }
                }
                if (g_K_leak != 0.0) {
                    const double dK_k = -g_K_leak*wk;
                    for (c = 0; c < NC; ++c) {
                        const double K_r = g->K[c];
                        const double K_hat_r = kh[b * NC + c];
                        const double dK_ = dK_k*(-K_r*first + K_hat_r);
                        dK[b * NC + c] = dK_;
                    }
                } else {
                    for (c = 0; c < NC; ++c) {
                        const double dK_ = 0;
                        dK[b * NC + c] = dK_;
                    }
                }
                continue;
            }
            if (g_theta_leak != 0.0 && g_project_theta) {
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double sa_r = sa[j];
                    const double theta_ref_r = g->theta_ref[p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = -Gamma_r*PY_*sa_r*wk - g_theta_leak*(-first*theta_ref_r + theta_hat_r);
                    u_raw_p[j * NP + p] += u_th_;
                    dtheta[b * NP + p] = dtheta_;
                }
            } else if (g_theta_leak != 0.0 && !(g_project_theta)) {
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double sa_r = sa[j];
                    const double theta_ref_r = g->theta_ref[p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = -Gamma_r*PY_*sa_r*wk - g_theta_leak*(-first*theta_ref_r + theta_hat_r);
                    u_raw_p[j * NP + p] += u_th_;
                    dtheta[b * NP + p] = dtheta_;
                }
            } else if (!(g_theta_leak != 0.0) && g_project_theta) {
                const double dtheta_k = -sa[j]*wk;
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = Gamma_r*PY_*dtheta_k;
                    u_raw_p[j * NP + p] += u_th_;
                    dtheta[b * NP + p] = dtheta_;
                }
            } else {
                const double dtheta_k = -sa[j]*wk;
                for (p = 0; p < NP; ++p) {
                    const double theta_hat_r = th[b * NP + p];
                    const double Gamma_r = g->Gamma[j * NP + p];
                    const double PY_ = P[j * NC + 0]*Yr[0 * NP + p] + P[j * NC + 1]*Yr[1 * NP + p] + P[j * NC + 2]*Yr[2 * NP + p];
                    const double u_th_ = PY_*theta_hat_r;
                    const double dtheta_ = Gamma_r*PY_*dtheta_k;
                    u_raw_p[j * NP + p] += u_th_;
                    dtheta[b * NP + p] = dtheta_;
                }
            }
            if (g_sigma != 0.0 && g_project_p) {
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double sa_r = sa[j];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*wk*(PE_*sa_r - rho_hat_r*g_sigma);
                    u_raw_i[j * NA + i] += u_rho_;
                    drho[b * NA + i] = drho_;
                }
            } else if (g_sigma != 0.0 && !(g_project_p)) {
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double sa_r = sa[j];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*wk*(PE_*sa_r - rho_hat_r*g_sigma);
                    u_raw_i[j * NA + i] += u_rho_;
                    drho[b * NA + i] = drho_;
                }
            } else if (!(g_sigma != 0.0) && g_project_p) {
                const double drho_k = sa[j]*wk;
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*PE_*drho_k;
                    u_raw_i[j * NA + i] += u_rho_;
                    drho[b * NA + i] = drho_;
                }
            } else {
                const double drho_k = sa[j]*wk;
                for (i = 0; i < NA; ++i) {
                    const double rho_hat_r = rh[b * NA + i];
                    const double Gamma_rho_r = g->Gamma_rho[j * NA + i];
                    const double PE_ = E[i + NA * 0]*P[j * NC + 0] + E[i + NA * 1]*P[j * NC + 1] + E[i + NA * 2]*P[j * NC + 2];
                    const double u_rho_ = -PE_*rho_hat_r;
                    const double drho_ = Gamma_rho_r*PE_*drho_k;
                    u_raw_i[j * NA + i] += u_rho_;
                    drho[b * NA + i] = drho_;
                }
            }
            if (g_K_leak != 0.0) {
                for (c = 0; c < NC; ++c) {
                    const double K_hat_r = kh[b * NC + c];
                    const double P_r = P[j * NC + c];
                    const double r_r = r[c];
                    const double K_r = g->K[c];
                    const double gamma_r = g->gamma[j * NC + c];
                    const double sa_r = sa[j];
                    const double u_K_ = -K_hat_r*P_r*r_r;
                    const double dK_ = wk*(-g_K_leak*(-K_r*first + K_hat_r) + P_r*gamma_r*r_r*sa_r);
                    u_raw_c[j * NC + c] += u_K_;
                    dK[b * NC + c] = dK_;
                }
            } else {
                const double dK_k = sa[j]*wk;
                for (c = 0; c < NC; ++c) {
                    const double K_hat_r = kh[b * NC + c];
                    const double P_r = P[j * NC + c];
                    const double r_r = r[c];
                    const double gamma_r = g->gamma[j * NC + c];
                    const double u_K_ = -K_hat_r*P_r*r_r;
                    const double dK_ = P_r*dK_k*gamma_r*r_r;
                    u_raw_c[j * NC + c] += u_K_;
                    dK[b * NC + c] = dK_;
                }
            }
        }
    }
    for (j = 0; j < NA; ++j) {       /* the partial sums of the blocks' loops */
        double x = 0.0;
        for (p = 0; p < NP; ++p) x += u_raw_p[j * NP + p];
        for (i = 0; i < NA; ++i) x += u_raw_i[j * NA + i];
        for (c = 0; c < NC; ++c) x += u_raw_c[j * NC + c];
        u_raw[j] += x;
    }
    if (g_saturate) {
        for (j = 0; j < NA; ++j) {
            const double u_max_r = g->u_max[j];
            const double u_raw_ = u_raw[j];
            const double u_lo_ = ((u_raw_ < -u_max_r) ? (-u_max_r) : (u_raw_));
            const double u_ = ((u_lo_ > u_max_r) ? (u_max_r) : (u_lo_));
            u_raw[j] = u_raw_;
            u[j] = u_;
        }
    } else {
        for (j = 0; j < NA; ++j) {
            const double u_raw_ = u_raw[j];
            const double u_lo_ = u_raw_;
            const double u_ = u_lo_;
            u_raw[j] = u_raw_;
            u[j] = u_;
        }
    }
    (void)guarded;
return 0;
}
