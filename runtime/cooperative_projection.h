/*
 * Projection of one failure pattern with the online guard (docs/cooperative.md of failsafe-dyn,
 * "Failure patterns" and "Online guard"), for the generated cooperative controller.
 *
 * Included by <system>_cooperative.c after it defines NA (actuators) and NC (task
 * coordinates). With h the healthy mask of the pattern (1 working, 0 failed) and E (NA x NC,
 * column-major, as the generated <system>_E returns it):
 *
 *     G = E^T diag(h) E  (= E^T E less the failed rows' E_j^T E_j),   mu = max(0, (l_max - cond_max l_min) / (cond_max - 1)),
 *     P = diag(h) E (G + mu 1)^-1        (NA x NC, row-major)
 *
 * with l_min, l_max the extreme eigenvalues of G (l_min clamped at 0): mu = 0, the exact
 * projection, while cond(G) <= cond_max. The eigenvalues are only computed when the cheap
 * certificate ||G||_F ||G^-1||_F <= cond_max (an upper bound of cond(G)) fails; then by cyclic
 * Jacobi rotations. Static functions, no allocation, no state.
 */
#ifndef FAILSAFE_COOPERATIVE_PROJECTION_H
#define FAILSAFE_COOPERATIVE_PROJECTION_H

#include <math.h>

/* Inverse of the symmetric matrix A (NC x NC, row-major) by Cholesky; 0, or -1 when A is not
 * numerically positive definite. */
static int coop_spd_inverse(const double *A, double *Ainv) {
    double L[NC * NC], Linv[NC * NC], d[NC];   /* d: reciprocals of L's diagonal */
    int a, b, c;
    for (a = 0; a < NC; ++a) {
        for (b = 0; b <= a; ++b) {
            double x = A[a * NC + b];
            for (c = 0; c < b; ++c) x -= L[a * NC + c] * L[b * NC + c];
            if (a == b) {
                if (!(x > 1e-300)) return -1;
                L[a * NC + a] = sqrt(x);
                d[a] = 1.0 / L[a * NC + a];
            } else {
                L[a * NC + b] = x * d[b];
            }
        }
        for (b = a + 1; b < NC; ++b) L[a * NC + b] = 0.0;
    }
    for (b = 0; b < NC; ++b)          /* column b of L^-1 (lower triangular) */
        for (a = 0; a < NC; ++a) {
            double x = a == b ? 1.0 : 0.0;
            if (a < b) { Linv[a * NC + b] = 0.0; continue; }
            for (c = b; c < a; ++c) x -= L[a * NC + c] * Linv[c * NC + b];
            Linv[a * NC + b] = x * d[a];
        }
    for (a = 0; a < NC; ++a)          /* A^-1 = L^-T L^-1 */
        for (b = 0; b <= a; ++b) {
            double x = 0.0;
            for (c = a; c < NC; ++c) x += Linv[c * NC + a] * Linv[c * NC + b];
            Ainv[a * NC + b] = x;
            Ainv[b * NC + a] = x;
        }
    return 0;
}

/* Smallest and largest eigenvalue of the symmetric G (NC x NC) by cyclic Jacobi sweeps. */
static void coop_eig_range(const double *G, double *lo, double *hi) {
    double A[NC * NC];
    int a, b, c, sweep;
    for (a = 0; a < NC * NC; ++a) A[a] = G[a];
    for (sweep = 0; sweep < 60; ++sweep) {
        double off = 0.0, diag = 0.0;
        for (a = 0; a < NC; ++a) {
            diag += A[a * NC + a] * A[a * NC + a];
            for (b = a + 1; b < NC; ++b) off += A[a * NC + b] * A[a * NC + b];
        }
        if (!(off > 1e-32 * diag)) break;
        for (a = 0; a < NC; ++a)
            for (b = a + 1; b < NC; ++b) {
                double apq = A[a * NC + b], t, cs, sn, theta;
                if (apq == 0.0) continue;
                theta = (A[b * NC + b] - A[a * NC + a]) / (2.0 * apq);
                t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                cs = 1.0 / sqrt(t * t + 1.0);
                sn = t * cs;
                for (c = 0; c < NC; ++c) {   /* columns a, b */
                    double x = A[c * NC + a], y = A[c * NC + b];
                    A[c * NC + a] = cs * x - sn * y;
                    A[c * NC + b] = sn * x + cs * y;
                }
                for (c = 0; c < NC; ++c) {   /* rows a, b */
                    double x = A[a * NC + c], y = A[b * NC + c];
                    A[a * NC + c] = cs * x - sn * y;
                    A[b * NC + c] = sn * x + cs * y;
                }
            }
    }
    *lo = *hi = A[0];
    for (a = 1; a < NC; ++a) {
        if (A[a * NC + a] < *lo) *lo = A[a * NC + a];
        if (A[a * NC + a] > *hi) *hi = A[a * NC + a];
    }
}

/* G0 = E^T E (NC x NC), the Gram matrix of the no-failure pattern. */
static void coop_gram(const double *E, double *G0) {
    int a, b, j;
    for (a = 0; a < NC; ++a)
        for (b = 0; b <= a; ++b) {
            double x = 0.0;
            for (j = 0; j < NA; ++j) x += E[j + NA * a] * E[j + NA * b];
            G0[a * NC + b] = x;
            G0[b * NC + a] = x;
        }
}

/* P (NA x NC, row-major) of the pattern with healthy mask h (0 or 1 each), from G0 of
 * coop_gram less the rows of the failed actuators; returns 1 when the guard damped it
 * (mu > 0), else 0. */
static int coop_projection(const double *E, const double *G0, const double *h,
                           double cond_max, double *P) {
    double G[NC * NC], Ainv[NC * NC], Pc[NC * NA];   /* Pc: P column by column */
    int a, b, j, guarded = 0, failed = 0;
    for (j = 0; j < NA; ++j) failed += h[j] == 0.0;
    if (2 * failed <= NA) {          /* few failed rows: take them out of G0 */
        for (a = 0; a < NC * NC; ++a) G[a] = G0[a];
        for (j = 0; j < NA; ++j)
            if (h[j] == 0.0)
                for (a = 0; a < NC; ++a)
                    for (b = 0; b < NC; ++b) G[a * NC + b] -= E[j + NA * a] * E[j + NA * b];
    } else {                         /* else sum the healthy ones */
        for (a = 0; a < NC * NC; ++a) G[a] = 0.0;
        for (j = 0; j < NA; ++j)
            if (h[j] != 0.0)
                for (a = 0; a < NC; ++a)
                    for (b = 0; b < NC; ++b) G[a * NC + b] += E[j + NA * a] * E[j + NA * b];
    }
    if (coop_spd_inverse(G, Ainv) == 0) {
        double fg = 0.0, fi = 0.0;
        for (a = 0; a < NC * NC; ++a) { fg += G[a] * G[a]; fi += Ainv[a] * Ainv[a]; }
        if (!(sqrt(fg * fi) <= cond_max)) guarded = -1;   /* not certified: decide exactly */
    } else {
        guarded = -1;
    }
    if (guarded < 0) {
        double lo, hi, mu;
        coop_eig_range(G, &lo, &hi);
        if (lo < 0.0) lo = 0.0;
        mu = (hi - cond_max * lo) / (cond_max - 1.0);
        guarded = mu > 0.0;
        if (!guarded) mu = 0.0;
        for (a = 0; a < NC; ++a) G[a * NC + a] += mu;
        if (coop_spd_inverse(G, Ainv) != 0)
            for (a = 0; a < NC * NC; ++a) Ainv[a] = 0.0;   /* G = 0: no healthy actuator */
    }
    for (a = 0; a < NC; ++a) {       /* contiguous over j: E is column-major */
        for (j = 0; j < NA; ++j) Pc[a * NA + j] = 0.0;
        for (b = 0; b < NC; ++b) {
            const double x = Ainv[a * NC + b];
            for (j = 0; j < NA; ++j) Pc[a * NA + j] += x * E[j + NA * b];
        }
    }
    for (j = 0; j < NA; ++j)
        for (a = 0; a < NC; ++a) P[j * NC + a] = h[j] * Pc[a * NA + j];
    return guarded;
}

#endif /* FAILSAFE_COOPERATIVE_PROJECTION_H */
