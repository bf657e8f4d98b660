/* Plant kernel of mrmgen.runtime.simulation.plant (docs/explanation/model.md, section 7); the docstring there is the
 * specification, plant_kernel.py loads it. Written apart from compiled_plant.c on purpose (only
 * plant_layout.h is shared): this reference plant is what the compiled plant is checked against. */
#include <math.h>
#include <string.h>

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

/* World joint origins o, axes hq, hm (3n each, or NULL) and the tool point x (as ReferenceModel). */
static void kinematics(const plant_t *p, const double *q, double *o, double *hq, double *hm, double *x)
{
    double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, T[9], Q[9], pos[3] = {0, 0, 0}, v[3];
    int k, i;
    for (k = 0; k < p->n; ++k) {
        const double *a = p->axis + 3 * k;
        double s = sin(q[k]), c = cos(q[k]), K[9], K2[9];
        mat3_vec(R, p->origin + 3 * k, v);
        for (i = 0; i < 3; ++i)
            pos[i] += v[i];
        mat3_mul(R, p->rot + 9 * k, T);
        if (o)
            memcpy(o + 3 * k, pos, sizeof pos);
        if (hq)
            mat3_vec(T, a, hq + 3 * k);
        if (hm)
            mat3_vec(T, p->motor + 3 * k, hm + 3 * k);
        /* Rodrigues: rotation by q_k about the joint axis */
        K[0] = 0; K[1] = -a[2]; K[2] = a[1];
        K[3] = a[2]; K[4] = 0; K[5] = -a[0];
        K[6] = -a[1]; K[7] = a[0]; K[8] = 0;
        mat3_mul(K, K, K2);
        for (i = 0; i < 9; ++i)
            Q[i] = (i % 4 == 0 ? 1.0 : 0.0) + s * K[i] + (1 - c) * K2[i];
        mat3_mul(T, Q, R);
    }
    mat3_vec(R, p->tool, v);
    for (i = 0; i < 3; ++i)
        x[i] = pos[i] + v[i];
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
static double true_friction(const plant_t *p, int i, double t, double q, double v)
{
    const double *fr = p->fric + 4 * i, *rp = p->ripple + 3 * i;
    const double sg = p->eps > 0 ? tanh(v / p->eps) : (v > 0) - (v < 0);
    const double scale = p->drift[i] != 0.0 ? 1.0 + p->drift[i] * smooth_start(t, p->drift_time) : 1.0;
    return scale * (fr[0] * v + (fr[1] + fr[2] * exp(-fr[3] * v * v)) * sg) + rp[0] * sin(rp[1] * q + rp[2]);
}

static void intended_point(const plant_t *p, double t, double *xhd, double *qh)
{
    const double s = smooth_start(t, p->ramp);
    int k;
    for (k = 0; k < p->n; ++k) {
        const double *hu = p->human + 4 * k;
        qh[k] = hu[0] + s * hu[1] * sin(hu[2] * t + hu[3]);
    }
    kinematics(p, qh, NULL, NULL, NULL, xhd);
}

/* qdd of the linear system of docs/explanation/model.md, section 7 (motor path) or 9 (link path) at (t, q, qd) with p->M,
 * p->nle; f, x, xd, xhd (3 each) out; J (3 x n, column k at work + 9 n + 3 k) stays in work.
 * Returns 0, or 1 when the system is singular. */
static int accel(const plant_t *p, double t, const double *q, const double *qd, double *qdd,
                 double *f, double *x, double *xd, double *xhd)
{
    const int n = p->n;
    double *o = p->work, *hq = o + 3 * n, *hm = hq + 3 * n, *jac = hm + 3 * n, *rhs = jac + 3 * n,
           *qh = rhs + n, *S = qh + n;
    double w[3] = {0, 0, 0}, wd[3] = {0, 0, 0}, d[3], c[3], tmp;
    int i, j, k, piv;

    kinematics(p, q, o, hq, hm, x);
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
        /* eq. (4) with f_pos and the drift, eq. (1) right-hand side */
        double fi = true_friction(p, i, t, q[i], v);
        double tjf = jac[3 * i] * f[0] + jac[3 * i + 1] * f[1] + jac[3 * i + 2] * f[2];
        /* IDC, eq. (2)-(3): L_i = I_m,i hm_i . (sum_{k<i} hq_k qdd_k + wd_{i-1}) */
        double lqd = p->im[i] * (hmi[0] * wd[0] + hmi[1] * wd[1] + hmi[2] * wd[2]);
        /* motor: tau + tau_jf - ... - (c + g) / beta; link: the links take J^T f, - (c + g - J^T f) / beta */
        rhs[i] = p->link ? p->tau[i] - fi - lqd - (p->nle[i] - tjf) / p->beta[i]
                         : p->tau[i] + tjf - fi - lqd - p->nle[i] / p->beta[i];
        for (j = 0; j < n; ++j) {
            const double mij = i <= j ? p->M[i * n + j] : p->M[j * n + i];
            S[i * n + j] = mij / p->beta[i];
        }
        S[i * n + i] += p->im[i] * p->beta[i];
        for (k = 0; k < i; ++k)
            S[i * n + k] += p->im[i] * (hmi[0] * hq[3 * k] + hmi[1] * hq[3 * k + 1] + hmi[2] * hq[3 * k + 2]);
        /* recursion to link i: wd += w x hq_i qd_i, w += hq_i qd_i */
        cross(w, hq + 3 * i, c);
        for (j = 0; j < 3; ++j) {
            wd[j] += c[j] * v;
            w[j] += hq[3 * i + j] * v;
        }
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
    for (i = 0; i < n; ++i)
        if (!isfinite(qdd[i]))
            return 1;
    return 0;
}

/* The sensor readings at the sample instant t, state y (ys == y, M and nle evaluated there). */
int plant_sense(plant_t *p)
{
    const int n = p->n;
    double *tc = p->out, *qdd = tc + n, *f = qdd + n, *x = f + 3, *xd = x + 3, *xhd = xd + 3;
    const double *jac = p->work + 9 * n;           /* J of the accel call above */
    int i, j;
    if (accel(p, p->t, p->y, p->y + n, qdd, f, x, xd, xhd))
        return 1;
    for (i = 0; i < n; ++i) {                       /* tau_c = M qdd + c + g, - J^T f on the link path */
        double s = p->nle[i];
        if (p->link)
            s -= jac[3 * i] * f[0] + jac[3 * i + 1] * f[1] + jac[3 * i + 2] * f[2];
        for (j = 0; j < n; ++j)
            s += (i <= j ? p->M[i * n + j] : p->M[j * n + i]) * qdd[j];
        tc[i] = s;
    }
    return 0;
}

/* One RK4 stage at ys (with M, nle there); leaves in ys the state of the next stage. After the
 * last stage of the period, y = ys = the state at t + T_s. */
int plant_stage(plant_t *p)
{
    static const double cs[4] = {0.0, 0.5, 0.5, 1.0};
    const int n = p->n, r = p->stage % 4, sub = p->stage / 4;
    double *y0 = p->work + 14 * n + n * n, *ks = y0 + 2 * n, *qdd = ks + 2 * n, *scr = qdd + n;
    const double t = p->t + (sub + cs[r]) * p->h;
    const double wk = (r == 0 || r == 3) ? 1.0 : 2.0, ah = (r == 2) ? p->h : 0.5 * p->h;
    int i;
    if (r == 0)
        memcpy(y0, p->ys, (size_t)(2 * n) * sizeof(double));
    if (accel(p, t, p->ys, p->ys + n, qdd, scr, scr + 3, scr + 6, scr + 9))
        return 1;
    for (i = 0; i < n; ++i) {                       /* k = (qd, qdd) at the stage state */
        const double kq = p->ys[n + i], kv = qdd[i];
        ks[i] = (r == 0 ? 0.0 : ks[i]) + wk * kq;
        ks[n + i] = (r == 0 ? 0.0 : ks[n + i]) + wk * kv;
        if (r < 3) {
            p->ys[i] = y0[i] + ah * kq;
            p->ys[n + i] = y0[n + i] + ah * kv;
        }
    }
    if (r == 3)
        for (i = 0; i < 2 * n; ++i)
            p->ys[i] = y0[i] + p->h / 6.0 * ks[i];
    if (++p->stage == 4 * p->nsub) {
        p->stage = 0;
        memcpy(p->y, p->ys, (size_t)(2 * n) * sizeof(double));
        for (i = 0; i < 2 * n; ++i)
            if (!isfinite(p->y[i]))
                return 1;
    }
    return 0;
}

/* sizeof(plant_t) and the offsets of its first and last members after the pointers, for the
 * layout check against the ctypes mirror (tests/test_plant_layout.py) */
void plant_layout(size_t *out)
{
    out[0] = sizeof(plant_t);
    out[1] = offsetof(plant_t, h);
    out[2] = offsetof(plant_t, eps);
    out[3] = offsetof(plant_t, y);
    out[4] = offsetof(plant_t, link);
    out[5] = offsetof(plant_t, drift_time);
}
