/* The compiled plant of mrmgen.runtime.simulation.compiled_plant (docs/explanation/model.md, sections 7 and 9); the
 * docstring there is the specification. Everything is here, with the chain's parameters read at
 * run time: the kinematics of the true axes, M(q) and c + g of the true chain by O(n) recursions
 * (rigid_terms), the IDC of eq. (2), the friction and ripple, the human, the linear system, RK4
 * and the closed loop. Written apart from plant_kernel.c on purpose (only plant_layout.h is
 * shared): the reference plant, with Pinocchio's M and c + g, is what this one is checked
 * against, so neither borrows the other's code. */
#include <math.h>
#include <stddef.h>
#include <string.h>

/* Compiled for one joint count (-DCPLANT_NJ=n, as compiled_plant.py does), the loops over the
 * joints have a constant trip count the compiler unrolls; without it, p->n. */
#ifdef CPLANT_NJ
#define NJ(p) CPLANT_NJ
#else
#define NJ(p) ((p)->n)
#endif

#include "plant_layout.h"

static void mat3_mul(const double *a, const double *b, double *c)      /* c = a b, 3 x 3 */
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

static void mat3_vec(const double *a, const double *v, double *out)
{
    int i;
    for (i = 0; i < 3; ++i)
        out[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* The frames of the chain at q, in the base frame (as ReferenceModel): world rotations R (9n,
 * row-major, or NULL) of the z-frames after their joints turn, joint origins o, joint axes hq and
 * motor axes hm (3n each, or NULL), and the tool point x. z-frame k is joint k's frame turned by a
 * constant rotation A_k that takes z to its axis, so that Z_k = Z_(k-1) K_k Rz(q_k) with
 * K_k = A_(k-1)^T rot_k A_k (compiled_plant.py): a joint costs one 3 x 3 product and a turn. */
static void frames(const cplant_t *p, const double *q, double *R, double *o, double *hq, double *hm, double *x)
{
    double own[2][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}}, T[9], pos[3] = {0, 0, 0}, v[3];
    const double *prev = own[0];
    int k, i;
    for (k = 0; k < NJ(p); ++k) {
        const double s = sin(q[k]), c = cos(q[k]);
        double *Rk = R ? R + 9 * k : own[(k + 1) & 1];
        mat3_vec(prev, p->origin + 3 * k, v);
        for (i = 0; i < 3; ++i)
            pos[i] += v[i];
        if (hm)
            mat3_vec(prev, p->motor + 3 * k, hm + 3 * k);
        mat3_mul(prev, p->rot + 9 * k, T);
        if (o)
            memcpy(o + 3 * k, pos, sizeof pos);
        for (i = 0; i < 3; ++i) {  /* R_k = T Rz(q_k); the joint axis is T's third column */
            Rk[3 * i] = c * T[3 * i] + s * T[3 * i + 1];
            Rk[3 * i + 1] = c * T[3 * i + 1] - s * T[3 * i];
            Rk[3 * i + 2] = T[3 * i + 2];
            if (hq)
                hq[3 * k + i] = T[3 * i + 2];
        }
        prev = Rk;
    }
    mat3_vec(prev, p->tool, v);
    for (i = 0; i < 3; ++i)
        x[i] = pos[i] + v[i];
}

/* The scratch of rigid_terms, and accel's work with it */
#define RIGID_SCRATCH(n) (18 * (n))
#define ACCEL_WORK(n) (28 * (n) + 2 * (n) * (n) + RIGID_SCRATCH(n))

/* M(q) (n x n, row-major, symmetric) and c + g (n) of the true chain, from its frames at q (R, o,
 * hq of `frames`) and qd, both O(n) recursions in the base frame (docs/campaigns.md, "The
 * compiled plant"): Newton-Euler with qdd = 0 and the base accelerating at -g for c + g, and the
 * composite-rigid-body algorithm for M, M_jk = S_j . (I^C_k S_k) for j <= k with S_k = (hq_k,
 * o_k x hq_k) joint k's motion and I^C_k the inertia of links k..n-1 about the base origin.
 * wd (3n) out: each link's angular acceleration at qdd = 0, for the IDC's L_qd. */
static void rigid_terms(const cplant_t *p, const double *R, const double *o, const double *hq, const double *qd,
                        double *M, double *nle, double *wd, double *scr)
{
    const int n = NJ(p);
    double *F = scr, *Nt = F + 3 * n, *u = Nt + 3 * n, *hp = u + 3 * n, *IO = hp + 3 * n;
    double w[3] = {0, 0, 0}, wdk[3] = {0, 0, 0}, ao[3], op[3] = {0, 0, 0};
    double d[3], t1[3], t2[3], t3[3], cw[3], pk[3], ac[3], L[3], Lw[3], ft[3] = {0, 0, 0}, nt[3] = {0, 0, 0};
    double hC[3] = {0, 0, 0}, IC[6] = {0, 0, 0, 0, 0, 0}, mC = 0, nF[3], fF[3];
    int k, j, i;
    for (i = 0; i < 3; ++i)
        ao[i] = -p->gravity[i];
    for (k = 0; k < n; ++k) {
        const double *Rk = R + 9 * k, *ok = o + 3 * k, *a = hq + 3 * k, *b = p->body + 10 * k;
        const double m = b[0], *Ic = b + 4, v = qd[k];
        double RI[9], Iw[6], pp;
        /* the origin of z-frame k (on joint k's axis, fixed in links k - 1 and k) */
        for (i = 0; i < 3; ++i)
            d[i] = ok[i] - op[i];
        cross(wdk, d, t1);
        cross(w, d, t2);
        cross(w, t2, t3);
        for (i = 0; i < 3; ++i)
            ao[i] += t1[i] + t3[i];
        /* link k: wd += w x hq_k qd_k, w += hq_k qd_k */
        cross(w, a, t1);
        for (i = 0; i < 3; ++i) {
            wdk[i] += t1[i] * v;
            w[i] += a[i] * v;
        }
        memcpy(wd + 3 * k, wdk, sizeof wdk);
        /* its centre of mass and inertia about it in the base frame, Iw = R_k Ic R_k^T */
        mat3_vec(Rk, b + 1, cw);
        for (i = 0; i < 3; ++i) {
            pk[i] = ok[i] + cw[i];
            RI[3 * i] = Rk[3 * i] * Ic[0] + Rk[3 * i + 1] * Ic[3] + Rk[3 * i + 2] * Ic[4];
            RI[3 * i + 1] = Rk[3 * i] * Ic[3] + Rk[3 * i + 1] * Ic[1] + Rk[3 * i + 2] * Ic[5];
            RI[3 * i + 2] = Rk[3 * i] * Ic[4] + Rk[3 * i + 1] * Ic[5] + Rk[3 * i + 2] * Ic[2];
        }
#define RIR(r, c) (RI[3 * (r)] * Rk[3 * (c)] + RI[3 * (r) + 1] * Rk[3 * (c) + 1] + RI[3 * (r) + 2] * Rk[3 * (c) + 2])
        Iw[0] = RIR(0, 0); Iw[1] = RIR(1, 1); Iw[2] = RIR(2, 2); Iw[3] = RIR(0, 1); Iw[4] = RIR(0, 2); Iw[5] = RIR(1, 2);
#undef RIR
        /* Newton-Euler: F = m a_com, N = Iw wd + w x Iw w, moment about the base origin pk x F + N */
        cross(wdk, cw, t1);
        cross(w, cw, t2);
        cross(w, t2, t3);
        for (i = 0; i < 3; ++i)
            ac[i] = ao[i] + t1[i] + t3[i];
#define SYMV(S, x, y) do { \
        (y)[0] = (S)[0] * (x)[0] + (S)[3] * (x)[1] + (S)[4] * (x)[2]; \
        (y)[1] = (S)[3] * (x)[0] + (S)[1] * (x)[1] + (S)[5] * (x)[2]; \
        (y)[2] = (S)[4] * (x)[0] + (S)[5] * (x)[1] + (S)[2] * (x)[2]; } while (0)
        SYMV(Iw, w, Lw);
        SYMV(Iw, wdk, L);
        cross(w, Lw, t1);
        for (i = 0; i < 3; ++i)
            F[3 * k + i] = m * ac[i];
        cross(pk, F + 3 * k, t2);
        for (i = 0; i < 3; ++i)
            Nt[3 * k + i] = L[i] + t1[i] + t2[i];
        /* for M: joint k's motion about the base origin, the link's first moment and inertia there */
        cross(ok, a, u + 3 * k);
        pp = pk[0] * pk[0] + pk[1] * pk[1] + pk[2] * pk[2];
        for (i = 0; i < 3; ++i)
            hp[3 * k + i] = m * pk[i];
        IO[6 * k] = Iw[0] + m * (pp - pk[0] * pk[0]);
        IO[6 * k + 1] = Iw[1] + m * (pp - pk[1] * pk[1]);
        IO[6 * k + 2] = Iw[2] + m * (pp - pk[2] * pk[2]);
        IO[6 * k + 3] = Iw[3] - m * pk[0] * pk[1];
        IO[6 * k + 4] = Iw[4] - m * pk[0] * pk[2];
        IO[6 * k + 5] = Iw[5] - m * pk[1] * pk[2];
        memcpy(op, ok, sizeof op);
    }
    for (k = n - 1; k >= 0; --k) {
        const double *a = hq + 3 * k, *ok = o + 3 * k, *uk = u + 3 * k;
        for (i = 0; i < 3; ++i) {
            ft[i] += F[3 * k + i];
            nt[i] += Nt[3 * k + i];
            hC[i] += hp[3 * k + i];
        }
        for (i = 0; i < 6; ++i)
            IC[i] += IO[6 * k + i];
        mC += p->body[10 * k];
        cross(ok, ft, t1);
        nle[k] = a[0] * (nt[0] - t1[0]) + a[1] * (nt[1] - t1[1]) + a[2] * (nt[2] - t1[2]);
        /* I^C_k S_k: n = I_O hq + h x u, f = m u - h x hq */
        SYMV(IC, a, nF);
        cross(hC, uk, t1);
        cross(hC, a, t2);
        for (i = 0; i < 3; ++i) {
            nF[i] += t1[i];
            fF[i] = mC * uk[i] - t2[i];
        }
        for (j = 0; j <= k; ++j) {
            const double *aj = hq + 3 * j, *uj = u + 3 * j;
            const double mjk = aj[0] * nF[0] + aj[1] * nF[1] + aj[2] * nF[2] + uj[0] * fF[0] + uj[1] * fF[1] + uj[2] * fF[2];
            M[j * n + k] = mjk;
            M[k * n + j] = mjk;
        }
    }
#undef SYMV
}

static double smooth_start(double t, double ramp)
{
    double u;
    if (ramp <= 0)
        return 1.0;
    u = t / ramp;
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/* The true friction of joint i at time t, the law of perturb.py's docstring: eq. (4) scaled by
 * the drift 1 + d_i S(t / T) (S the smooth start), plus the ripple f_pos = A sin(P q + phi). */
static double true_friction(const cplant_t *p, int i, double t, double q, double v)
{
    const double *fr = p->fric + 4 * i, *rp = p->ripple + 3 * i;
    const double sg = p->eps > 0 ? tanh(v / p->eps) : (v > 0) - (v < 0);
    const double scale = p->drift[i] != 0.0 ? 1.0 + p->drift[i] * smooth_start(t, p->drift_time) : 1.0;
    return scale * (fr[0] * v + (fr[1] + fr[2] * exp(-fr[3] * v * v)) * sg) + rp[0] * sin(rp[1] * q + rp[2]);
}

/* x_Hd(t) = fk(q_H(t)); the last value is kept, as RK4's two middle stages share their time. */
static void intended_point(cplant_t *p, double t, double *xhd, double *qh)
{
    const double s = smooth_start(t, p->ramp);
    int k;
    if (p->xhd_valid && p->xhd_t == t) {
        memcpy(xhd, p->xhd_last, sizeof p->xhd_last);
        return;
    }
    for (k = 0; k < NJ(p); ++k) {
        const double *hu = p->human + 4 * k;
        qh[k] = hu[0] + s * hu[1] * sin(hu[2] * t + hu[3]);
    }
    frames(p, qh, NULL, NULL, NULL, NULL, xhd);
    memcpy(p->xhd_last, xhd, sizeof p->xhd_last);
    p->xhd_t = t;
    p->xhd_valid = 1;
}

/* qdd of the linear system of docs/explanation/model.md, section 7 (path "motor") or 9 (path "link") at (t, q, qd) under
 * tau; f, x, xd, xhd (3 each) and the torque sensor's reading tau_s (n) out. Returns 0, or 1 when
 * the system is singular or the result not finite. */
static int accel(cplant_t *p, double t, const double *q, const double *qd, const double *tau, double *qdd,
                 double *tau_s, double *f, double *x, double *xd, double *xhd)
{
    const int n = NJ(p);
    double *R = p->work, *o = R + 9 * n, *hq = o + 3 * n, *hm = hq + 3 * n, *jac = hm + 3 * n, *wdl = jac + 3 * n,
           *rhs = wdl + 3 * n, *qh = rhs + n, *tjf = qh + n, *M = tjf + n, *nle = M + n * n, *S = nle + n,
           *scr = S + n * n;
    double d[3], tmp;
    int i, j, k, piv;

    frames(p, q, R, o, hq, hm, x);
    rigid_terms(p, R, o, hq, qd, M, nle, wdl, scr);
    intended_point(p, t, xhd, qh);
    for (i = 0; i < 3; ++i)
        xd[i] = 0;
    for (k = 0; k < n; ++k) {                       /* J column k = hq_k x (x - o_k) */
        for (i = 0; i < 3; ++i)
            d[i] = x[i] - o[3 * k + i];
        cross(hq + 3 * k, d, jac + 3 * k);
        for (i = 0; i < 3; ++i)
            xd[i] += jac[3 * k + i] * qd[k];
    }
    for (i = 0; i < 3; ++i)                          /* the human, eq. (15) */
        f[i] = p->gh * (xhd[i] - x[i]) - p->ch * xd[i];

    for (i = 0; i < n; ++i) {
        const double v = qd[i];
        const double *hmi = hm + 3 * i;
        /* eq. (4) with f_pos and the drift */
        double fi = true_friction(p, i, t, q[i], v);
        /* IDC, eq. (2)-(3): L_i = I_m,i hm_i . (sum_{k<i} hq_k qdd_k + wd_{i-1}), wd of link i - 1 at qdd = 0 */
        const double *wp = wdl + 3 * (i > 0 ? i - 1 : 0);
        double lqd = i ? p->im[i] * (hmi[0] * wp[0] + hmi[1] * wp[1] + hmi[2] * wp[2]) : 0.0;
        tjf[i] = jac[3 * i] * f[0] + jac[3 * i + 1] * f[1] + jac[3 * i + 2] * f[2];
        if (p->link) /* docs/explanation/model.md, section 9: the human's torque reaches the motor through the links */
            rhs[i] = tau[i] - fi - lqd - (nle[i] - tjf[i]) / p->beta[i];
        else         /* the paper's eq. (1): tau_jf on the motor side */
            rhs[i] = tau[i] + tjf[i] - fi - lqd - nle[i] / p->beta[i];
        for (j = 0; j < n; ++j)
            S[i * n + j] = M[i * n + j] / p->beta[i];
        S[i * n + i] += p->im[i] * p->beta[i];
        for (k = 0; k < i; ++k)
            S[i * n + k] += p->im[i] * (hmi[0] * hq[3 * k] + hmi[1] * hq[3 * k + 1] + hmi[2] * hq[3 * k + 2]);
    }
    /* Gaussian elimination with partial pivoting */
    for (k = 0; k < n; ++k) {
        piv = k;
        for (i = k + 1; i < n; ++i)
            if (fabs(S[i * n + k]) > fabs(S[piv * n + k]))
                piv = i;
        if (!(fabs(S[piv * n + k]) > 0))
            return 1;
        if (piv != k) {
            for (j = 0; j < n; ++j) {
                tmp = S[k * n + j]; S[k * n + j] = S[piv * n + j]; S[piv * n + j] = tmp;
            }
            tmp = rhs[k]; rhs[k] = rhs[piv]; rhs[piv] = tmp;
        }
        for (i = k + 1; i < n; ++i) {
            const double m = S[i * n + k] / S[k * n + k];
            for (j = k; j < n; ++j)
                S[i * n + j] -= m * S[k * n + j];
            rhs[i] -= m * rhs[k];
        }
    }
    for (i = n - 1; i >= 0; --i) {
        tmp = rhs[i];
        for (j = i + 1; j < n; ++j)
            tmp -= S[i * n + j] * qdd[j];
        qdd[i] = tmp / S[i * n + i];
    }
    for (i = 0; i < n; ++i) {
        if (!isfinite(qdd[i]))
            return 1;
        if (tau_s) { /* the torque sensor: M qdd + c + g, less J^T f where the links carry it */
            double s = nle[i] - (p->link ? tjf[i] : 0.0);
            for (j = 0; j < n; ++j)
                s += M[i * n + j] * qdd[j];
            tau_s[i] = s;
        }
    }
    return 0;
}

/* The readings at the sample instant t (state y, torque tau held over the period that just
 * ended): out = tau_s n, qdd n, f 3, x 3, xd 3, x_hd 3. */
int cplant_sense(cplant_t *p, double t, const double *tau, double *out)
{
    const int n = NJ(p);
    double *ts = out, *qdd = ts + n, *f = qdd + n, *x = f + 3, *xd = x + 3, *xhd = xd + 3;
    return accel(p, t, p->y, p->y + n, tau, qdd, ts, f, x, xd, xhd);
}

/* One controller period from time t: nsub classical RK4 steps with tau held; y advances. */
int cplant_period(cplant_t *p, double t, const double *tau)
{
    const int n = NJ(p);
    double *y0 = p->work + ACCEL_WORK(n), *ys = y0 + 2 * n, *ks = ys + 2 * n, *qdd = ks + 2 * n,
           *scr = qdd + n;
    int sub, r, i;
    for (sub = 0; sub < p->nsub; ++sub) {
        memcpy(y0, p->y, (size_t)(2 * n) * sizeof(double));
        memcpy(ys, p->y, (size_t)(2 * n) * sizeof(double));
        for (r = 0; r < 4; ++r) {
            const double cs = r == 0 ? 0.0 : (r == 3 ? 1.0 : 0.5), wk = (r == 0 || r == 3) ? 1.0 : 2.0;
            const double ah = (r == 2) ? p->h : 0.5 * p->h;
            /* as the next step's first stage writes it: the intended point there is reused */
            const double ti = t + (sub + cs) * p->h;
            if (accel(p, ti, ys, ys + n, tau, qdd, NULL, scr, scr + 3, scr + 6, scr + 9))
                return 1;
            for (i = 0; i < n; ++i) {               /* k = (qd, qdd) at the stage state */
                const double kq = ys[n + i], kv = qdd[i];
                ks[i] = (r == 0 ? 0.0 : ks[i]) + wk * kq;
                ks[n + i] = (r == 0 ? 0.0 : ks[n + i]) + wk * kv;
                if (r < 3) {
                    ys[i] = y0[i] + ah * kq;
                    ys[n + i] = y0[n + i] + ah * kv;
                }
            }
        }
        for (i = 0; i < 2 * n; ++i) {
            p->y[i] = y0[i] + p->h / 6.0 * ks[i];
            if (!isfinite(p->y[i]))
                return 1;
        }
    }
    return 0;
}

/* The closed loop of docs/explanation/model.md, section 7, periods k0 .. k1 - 1 of ts: sense at t_k, the controller reads
 * q, qd, tau_s, f plus `noise` row k (N x (3n + 3), added to those readings in that order), its
 * torque is held over the period. `tau` (n) holds the torque before t_k0 (zeros at t_0) and the
 * last command after; the log rows are indexed by k. Returns -1 when done, or the period k at
 * which the plant diverged. */
int cplant_loop(cplant_t *p, const cctrl_t *c, int k0, int k1, double ts, int weight_every, const double *noise,
                double *tau, double *out, double *meas, clog_t *log)
{
    const int n = NJ(p), m = 3 * n + 3;
    int k, i;
    for (k = k0; k < k1; ++k) {
        const double t = k * ts;
        const double *nz = noise + (size_t)k * (size_t)m;
        if (cplant_sense(p, t, tau, out))
            return k;
        for (i = 0; i < n; ++i) {
            meas[i] = p->y[i] + nz[i];
            meas[n + i] = p->y[n + i] + nz[n + i];
            meas[2 * n + i] = out[i] + nz[2 * n + i];
        }
        for (i = 0; i < 3; ++i)
            meas[3 * n + i] = out[2 * n + i] + nz[3 * n + i];
        log->status[k] = c->step(c->state, meas, meas + n, meas + 2 * n, meas + 3 * n, tau);
        c->desired(c->state, log->q_d + (size_t)k * (size_t)n, log->x_hat + 3 * (size_t)k);
        memcpy(log->q + (size_t)k * (size_t)n, p->y, (size_t)n * sizeof(double));
        memcpy(log->qd + (size_t)k * (size_t)n, p->y + n, (size_t)n * sizeof(double));
        memcpy(log->tau_c + (size_t)k * (size_t)n, out, (size_t)n * sizeof(double));
        memcpy(log->tau + (size_t)k * (size_t)n, tau, (size_t)n * sizeof(double));
        memcpy(log->force + 3 * (size_t)k, out + 2 * n, 3 * sizeof(double));
        memcpy(log->x + 3 * (size_t)k, out + 2 * n + 3, 3 * sizeof(double));
        memcpy(log->x_hd + 3 * (size_t)k, out + 2 * n + 9, 3 * sizeof(double));
        if (c->internals)
            c->internals(c->state, NULL, NULL, NULL, log->z + (size_t)k * (size_t)n, NULL);
        if (c->weights && k % weight_every == 0)
            c->weights(c->state, c->w1, log->w2 + (size_t)(k / weight_every) * (size_t)(25 * n));
        if (cplant_period(p, t, tau))
            return k;
    }
    return -1;
}

/* M (row-major) and c + g of the true chain at (q, qd) alone, for the checks against Pinocchio and
 * the benchmark (benchmarks/bench_plant.py) */
void cplant_rigid(cplant_t *p, const double *q, const double *qd, double *M, double *nle)
{
    const int n = NJ(p);
    double *R = p->work, *o = R + 9 * n, *hq = o + 3 * n, *wdl = hq + 3 * n, *scr = wdl + 3 * n, x[3];
    frames(p, q, R, o, hq, NULL, x);
    rigid_terms(p, R, o, hq, qd, M, nle, wdl, scr);
}

/* The doubles cplant_t.work must hold for n joints: accel's, then RK4's (7 n + 12) */
int cplant_work_doubles(int n)
{
    return ACCEL_WORK(n) + 7 * n + 12;
}

/* The sizes of cplant_t, cctrl_t, clog_t and offsets of their members past the first few, for the
 * layout check against the ctypes mirrors (tests/test_plant_layout.py) */
void cplant_layout(size_t *out)
{
    out[0] = sizeof(cplant_t);
    out[1] = offsetof(cplant_t, h);
    out[2] = offsetof(cplant_t, eps);
    out[3] = offsetof(cplant_t, body);
    out[4] = offsetof(cplant_t, xhd_last);
    out[5] = offsetof(cplant_t, xhd_valid);
    out[6] = sizeof(cctrl_t);
    out[7] = offsetof(cctrl_t, w1);
    out[8] = sizeof(clog_t);
    out[9] = offsetof(clog_t, status);
    out[10] = offsetof(cplant_t, drift_time);
}
