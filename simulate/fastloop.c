/*
 * The sampled closed loop of simulate/loop.py and simulate/arm/loop.py, in C: zero-order-hold command, RK4 plant
 * with `substeps` steps per control period, failure events splitting a step at their instant,
 * measurement noise from arrays, and the generated concurrent controller.
 *
 * Compiled by simulate/fastloop.py, which documents the timing model (it is the one of
 * simulate/loop.py and simulate/arm/loop.py, step for step) and fills the fl_loop struct. The robot enters only
 * through two function pointers of its generated library:
 *   fd(q, qd, tau, theta, qdd)                        <robot>_forward_dynamics
 *   step(state, q, qd, q_ref, qd_ref, qdd_ref, u)     <robot>_concurrent_step
 * and the controller's state struct, owned by the caller (its estimates are read through
 * the two pointers theta_hat and p_hat into that struct).
 * Units: rad | m, s, N m | N. No allocation.
 */
#include <math.h>

#define FL_MAXJ 16     /* joints */
#define FL_MAXA 64     /* actuators */
#define FL_MAXEV 64    /* failure events */
#define FL_TOL 1e-12   /* time tolerance of the events (s), as simulate/failures.py */
#define FL_MAXPROF 8   /* frequencies of a failure profile */

typedef int (*fl_forward)(const double *q, const double *qd, const double *tau,
                          const double *theta, double *qdd);
typedef int (*fl_step)(void *state, const double *q, const double *qd, const double *q_ref,
                       const double *qd_ref, const double *qdd_ref, double *u);

/* failure modes, in the order of FAILURE_MODES of simulate/failures.py */
enum { FL_STUCK = 0, FL_LOCK = 1, FL_FLOAT = 2, FL_WEAK = 3 };

typedef struct {
    /* configuration */
    int n, n_act, substeps, n_events;
    int np_used, np_stride;          /* estimated entries per row of theta_hat, row stride */
    int nb_used, nb_stride;          /* the same for p_hat: basis functions in use, stride */
    double dt, quantum;              /* control period (s); encoder resolution (0: none) */
    int joint_of[FL_MAXA];           /* 0-based joint of each actuator, joint-major */
    double ev_time[FL_MAXEV];        /* failure instants (s), increasing */
    int ev_index[FL_MAXEV];          /* actuator index of each event */
    int ev_mode[FL_MAXEV];
    double ev_value[FL_MAXEV];       /* stuck torque (FL_STUCK), factor (FL_WEAK) */
    int ev_nprof[FL_MAXEV];          /* frequencies of the event's profile (0: none) */
    double ev_omega[FL_MAXEV][FL_MAXPROF], ev_sin[FL_MAXEV][FL_MAXPROF],
        ev_cos[FL_MAXEV][FL_MAXPROF];  /* + sin_k sin(omega_k t) + cos_k cos(omega_k t) */
    const double *theta;             /* true parameters of the plant */
    fl_forward fd;
    fl_step step;
    void *ctrl;                      /* controller state struct */
    const double *theta_hat;         /* its estimates, n_act rows of np_stride */
    const double *p_hat;             /* n_act rows of nb_stride */
    /* running state */
    long k;                          /* ticks done */
    int next_event, have_prev, status;
    double x[2 * FL_MAXJ];           /* [q, qd] */
    int failed[FL_MAXA];
    double stuck[FL_MAXA], prev_applied[FL_MAXA];
    double gain[FL_MAXA];            /* delivered share of the command: 1, or a weak factor */
    int profile_of[FL_MAXA];         /* event whose profile a failed actuator follows, or -1 */
    int n_profiles;                  /* failed actuators with a profile */
} fl_loop;

long fl_loop_size(void) { return (long)sizeof(fl_loop); }

/* fail every actuator whose time is <= t + FL_TOL (FailureInjector.activate) */
static void activate(fl_loop *L, double t, const double *command) {
    while (L->next_event < L->n_events && L->ev_time[L->next_event] <= t + FL_TOL) {
        const int e = L->next_event, a = L->ev_index[e];
        double val = 0.0;
        L->next_event++;
        if (L->ev_mode[e] == FL_WEAK) { L->gain[a] = L->ev_value[e]; continue; }
        if (L->ev_mode[e] == FL_STUCK) val = L->ev_value[e];
        else if (L->ev_mode[e] == FL_LOCK) val = L->have_prev ? L->prev_applied[a] : command[a];
        L->failed[a] = 1;
        L->stuck[a] = val;
        if (L->ev_nprof[e] > 0) { L->profile_of[a] = e; L->n_profiles++; }
    }
}

/* applied actuator torques at time t and their joint sums (FailureInjector.apply) */
static void applied_torques(const fl_loop *L, const double *u, double t, double *applied,
                            double *tau) {
    int i, a, k;
    for (i = 0; i < L->n; ++i) tau[i] = 0.0;
    for (a = 0; a < L->n_act; ++a) {
        if (L->failed[a]) {
            const int e = L->profile_of[a];
            double osc = 0.0;
            if (e >= 0)
                for (k = 0; k < L->ev_nprof[e]; ++k)
                    osc += L->ev_sin[e][k] * sin(L->ev_omega[e][k] * t)
                           + L->ev_cos[e][k] * cos(L->ev_omega[e][k] * t);
            applied[a] = e >= 0 ? L->stuck[a] + osc : L->stuck[a];
        } else {
            applied[a] = L->gain[a] * u[a];
        }
        tau[L->joint_of[a]] += applied[a];
    }
}

/* first pending failure instant after t (FailureInjector.next_time, called after activate) */
static double next_time(const fl_loop *L, double t) {
    int e;
    for (e = L->next_event; e < L->n_events; ++e)
        if (L->ev_time[e] > t + FL_TOL) return L->ev_time[e];
    return INFINITY;
}

static int rhs(const fl_loop *L, const double *y, const double *tau, double *dy) {
    int i;
    for (i = 0; i < L->n; ++i) dy[i] = y[L->n + i];
    return L->fd(y, y + L->n, tau, L->theta, dy + L->n);
}

/* one classical RK4 step of length h from t, in the operation order of
 * simulate.loop.rk4_step; the joint torques tau, or with a failure profile active those at
 * each stage's time (u the held command) */
static int rk4(const fl_loop *L, double *x, const double *tau, const double *u, double t,
               double h) {
    double k1[2 * FL_MAXJ], k2[2 * FL_MAXJ], k3[2 * FL_MAXJ], k4[2 * FL_MAXJ], y[2 * FL_MAXJ];
    double ap[FL_MAXA], tm[FL_MAXJ], tq[FL_MAXJ];
    const int m = 2 * L->n, tv = L->n_profiles > 0;
    const double hh = 0.5 * h, h6 = h / 6.0;
    int i, st = 0;
    if (tv) { applied_torques(L, u, t, ap, tq); applied_torques(L, u, t + hh, ap, tm); }
    st |= rhs(L, x, tv ? tq : tau, k1);
    for (i = 0; i < m; ++i) y[i] = x[i] + hh * k1[i];
    st |= rhs(L, y, tv ? tm : tau, k2);
    for (i = 0; i < m; ++i) y[i] = x[i] + hh * k2[i];
    st |= rhs(L, y, tv ? tm : tau, k3);
    for (i = 0; i < m; ++i) y[i] = x[i] + h * k3[i];
    if (tv) applied_torques(L, u, t + h, ap, tq);
    st |= rhs(L, y, tv ? tq : tau, k4);
    for (i = 0; i < m; ++i) x[i] = x[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return st;
}

/*
 * Run `steps` control periods from tick L->k.
 *   ref      steps x 3n: q_ref, qd_ref, qdd_ref at each tick
 *   nq, nqd  steps x n additive noise on q and qd (NULL: none)
 *   red      accumulated reductions (caller zeroes them), n + 4 values:
 *            max |e_i| per joint (true state at the ticks), max |theta_hat| entry, max
 *            ||theta_hat_ij||, max |p_hat_ij| (estimates the command was computed with),
 *            max |u_ij| commanded
 *   x_log    steps x 2n state at the ticks (NULL: not logged)
 *   u_log    steps x n_act commands (NULL: not logged)
 * Returns the ticks done: fewer than `steps` when the state left the finite numbers (the
 * tick that produced it is counted) or a generated function failed (L->status != 0).
 */
long fl_run(fl_loop *L, long steps, const double *ref, const double *nq, const double *nqd,
            double *red, double *x_log, double *u_log) {
    const int n = L->n, na = L->n_act, S = L->substeps > 0 ? L->substeps : 1;
    const double dt = L->dt, h = dt / S;
    double qm[FL_MAXJ], qdm[FL_MAXJ], u[FL_MAXA], applied[FL_MAXA], tau[FL_MAXJ];
    long j;
    int i, a, c, s;
    for (j = 0; j < steps; ++j) {
        const double t = (double)L->k * dt;
        const double *r = ref + j * 3 * n;
        int finite = 1;
        for (i = 0; i < n; ++i) {
            qm[i] = nq ? L->x[i] + nq[j * n + i] : L->x[i];
            qdm[i] = nqd ? L->x[n + i] + nqd[j * n + i] : L->x[n + i];
            if (L->quantum > 0) qm[i] = nearbyint(qm[i] / L->quantum) * L->quantum;
        }
        for (a = 0; a < na; ++a) {  /* estimates before the step */
            double nrm = 0.0, pn = 0.0;
            const double *row = L->theta_hat + a * L->np_stride;
            for (c = 0; c < L->np_used; ++c) {
                const double v = fabs(row[c]);
                if (v > red[n]) red[n] = v;
                nrm += row[c] * row[c];
            }
            nrm = sqrt(nrm);
            if (nrm > red[n + 1]) red[n + 1] = nrm;
            for (c = 0; c < L->nb_used; ++c) {  /* |p_hat_ij|, or its norm over the basis */
                const double v = L->p_hat[a * L->nb_stride + c];
                pn = L->nb_used == 1 ? fabs(v) : pn + v * v;
            }
            if (L->nb_used > 1) pn = sqrt(pn);
            if (pn > red[n + 2]) red[n + 2] = pn;
        }
        L->status = L->step(L->ctrl, qm, qdm, r, r + n, r + 2 * n, u);
        if (L->status != 0) return j;
        activate(L, t, u);
        for (i = 0; i < n; ++i) {
            const double e = fabs(L->x[i] - r[i]);
            if (e > red[i]) red[i] = e;
        }
        for (a = 0; a < na; ++a)
            if (fabs(u[a]) > red[n + 3]) red[n + 3] = fabs(u[a]);
        if (x_log) for (i = 0; i < 2 * n; ++i) x_log[j * 2 * n + i] = L->x[i];
        if (u_log) for (a = 0; a < na; ++a) u_log[j * na + a] = u[a];
        /* integrate over [t, t + dt] on the sub-step grid, split at failure instants */
        for (s = 0; s < S; ++s) {
            double lo = t + s * h;
            const double hi = t + (s + 1) * h;
            for (;;) {
                double stop;
                activate(L, lo, u);
                applied_torques(L, u, lo, applied, tau);
                stop = next_time(L, lo);
                if (hi < stop) stop = hi;
                L->status = rk4(L, L->x, tau, u, lo, stop - lo);
                if (L->n_profiles > 0) applied_torques(L, u, stop, applied, tau);
                for (a = 0; a < na; ++a) L->prev_applied[a] = applied[a];
                L->have_prev = 1;
                if (L->status != 0) return j;
                if (stop >= hi - 1e-15) break;
                lo = stop;
            }
        }
        L->k++;
        for (i = 0; i < 2 * n; ++i) finite &= isfinite(L->x[i]) ? 1 : 0;
        if (!finite) return j + 1;
    }
    return steps;
}
