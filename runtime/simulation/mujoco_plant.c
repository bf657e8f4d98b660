/* What MuJoCo's model of the chain leaves out of eq. (1), added as a passive force at every
 * evaluation of MuJoCo's dynamics (so at every RK4 stage): the friction of eq. (4) with its
 * ripple, the rotor's coupling to the link it sits on (the IDC of eq. (2)-(3)), and the
 * simulated human's spring-damper at the tool. The specification is the docstring of
 * mujoco_plant.py; the plant's parameters and this callback's outputs live in mjData.userdata
 * (layout below, the same as mujoco_plant.LAYOUT), so one callback serves every model of the
 * process and leaves models without the mark alone. */
#include <math.h>
#include <string.h>

#include <mujoco/mujoco.h>

#define MJP_MAGIC 1297566319.0 /* userdata[0] of a model this callback serves */
#define MJP_MAXJ 48            /* options.MAX_JOINTS */

/* userdata: a header, then per-joint blocks in this order (n values each, or 3n, 9n), then outputs */
enum { H_MAGIC, H_N, H_LINK, H_EPS, H_GH, H_CH, H_RAMP, H_SITE, H_DRIFT_T, H_COUNT };
enum {
    B_BETA, B_IM, B_FB, B_FC, B_FS, B_FT, B_RA, B_RP, B_RPH, B_HQ0, B_HAMP, B_HW, B_HPH, B_DRIFT, /* n each */
    B_HMB, B_ORIG, B_AXIS,                                                             /* 3n each */
    B_ROT,                                                                             /* 9n */
    B_TOOL, B_F, B_XHD, B_X, B_XD,                                                     /* 3 each */
    B_MOTOR, B_L, B_FRIC, B_QACC,                                                      /* n each */
    B_END
};

static int block_size(int b, int n)
{
    if (b < B_HMB)
        return n;
    if (b < B_ROT)
        return 3 * n;
    if (b == B_ROT)
        return 9 * n;
    if (b < B_MOTOR)
        return 3;
    return n;
}

/* offsets[b] for every block b of B_END (offsets[B_END]: the userdata size); checked by Python */
int mjp_layout(int n, int *offsets);
int mjp_layout(int n, int *offsets)
{
    int b, at = H_COUNT;
    for (b = 0; b < B_END; ++b) {
        offsets[b] = at;
        at += block_size(b, n);
    }
    offsets[B_END] = at;
    return B_END;
}

typedef void (*full_m_fn)(const mjModel *, const mjData *, mjtNum *);
typedef void (*rne_fn)(const mjModel *, mjData *, int, mjtNum *);
static full_m_fn full_m;
static rne_fn rne;

/* MuJoCo's mj_fullM and mj_rne, from the library the Python bindings loaded */
void mjp_setup(void *fullm, void *rn);
void mjp_setup(void *fullm, void *rn)
{
    memcpy(&full_m, &fullm, sizeof full_m);
    memcpy(&rne, &rn, sizeof rne);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void mat3_vec(const double *a, const double *v, double *out)
{
    int i;
    for (i = 0; i < 3; ++i)
        out[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

static void mat3_mul(const double *a, const double *b, double *c)
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

/* s(t) = 10u^3 - 15u^4 + 6u^5, u = clip(t / ramp, 0, 1): the quintic smooth start (human.py) */
static double smooth_start(double t, double ramp)
{
    double w;
    if (!(ramp > 0))
        return 1.0;
    w = t / ramp;
    w = w < 0 ? 0 : (w > 1 ? 1 : w);
    return w * w * w * (10.0 + w * (-15.0 + 6.0 * w));
}

/* The true friction of joint i at time t, motor side (eq. (4), sgn as tanh(qd / eps), scaled by
 * the drift 1 + d_i S(t / T) of perturb.py, plus the ripple f_pos). */
static double friction(const double *u, const int *o, int i, double q, double qd, double t)
{
    const double d = u[o[B_DRIFT] + i], scale = d != 0.0 ? 1.0 + d * smooth_start(t, u[H_DRIFT_T]) : 1.0;
    return scale * (u[o[B_FB] + i] * qd
                    + (u[o[B_FC] + i] + u[o[B_FS] + i] * exp(-u[o[B_FT] + i] * qd * qd)) * tanh(qd / u[H_EPS]))
         + u[o[B_RA] + i] * sin(u[o[B_RP] + i] * q + u[o[B_RPH] + i]);
}

/* x_Hd(t) = fk_true(q_H(t)), q_H = q0 + s(t) A sin(w t + phi), s the quintic start (human.py) */
static void intended_point(const double *u, const int *o, int n, double t, double *x)
{
    double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, T[9], K[9], p[3] = {0, 0, 0}, v[3];
    double ramp = u[H_RAMP], s = 1.0, w;
    int k, i;
    if (ramp > 0) {
        w = t / ramp;
        w = w < 0 ? 0 : (w > 1 ? 1 : w);
        s = w * w * w * (10.0 + w * (-15.0 + 6.0 * w));
    }
    for (k = 0; k < n; ++k) {
        const double *a = u + o[B_AXIS] + 3 * k;
        const double qh = u[o[B_HQ0] + k] + s * u[o[B_HAMP] + k] * sin(u[o[B_HW] + k] * t + u[o[B_HPH] + k]);
        const double sn = sin(qh), c1 = 1.0 - cos(qh);
        mat3_vec(R, u + o[B_ORIG] + 3 * k, v);
        for (i = 0; i < 3; ++i)
            p[i] += v[i];
        mat3_mul(R, u + o[B_ROT] + 9 * k, T);
        /* Rodrigues: I + sin K + (1 - cos) K^2, K the cross-product matrix of the unit axis a */
        K[0] = 1 - c1 * (a[1] * a[1] + a[2] * a[2]);
        K[4] = 1 - c1 * (a[0] * a[0] + a[2] * a[2]);
        K[8] = 1 - c1 * (a[0] * a[0] + a[1] * a[1]);
        K[1] = -sn * a[2] + c1 * a[0] * a[1];
        K[3] = sn * a[2] + c1 * a[0] * a[1];
        K[2] = sn * a[1] + c1 * a[0] * a[2];
        K[6] = -sn * a[1] + c1 * a[0] * a[2];
        K[5] = -sn * a[0] + c1 * a[1] * a[2];
        K[7] = sn * a[0] + c1 * a[1] * a[2];
        mat3_mul(T, K, R);
    }
    mat3_vec(R, u + o[B_TOOL], v);
    for (i = 0; i < 3; ++i)
        x[i] = p[i] + v[i];
}

/* x = A^-1 b by Gaussian elimination with partial pivoting (A n x n row-major, overwritten);
 * 1 if A is singular */
static int solve(int n, double *A, double *b, double *x)
{
    int i, j, k, piv;
    for (k = 0; k < n; ++k) {
        piv = k;
        for (i = k + 1; i < n; ++i)
            if (fabs(A[i * n + k]) > fabs(A[piv * n + k]))
                piv = i;
        if (!(fabs(A[piv * n + k]) > 0.0))
            return 1;
        if (piv != k) {
            for (j = 0; j < n; ++j) {
                const double tmp = A[k * n + j];
                A[k * n + j] = A[piv * n + j];
                A[piv * n + j] = tmp;
            }
            {
                const double tmp = b[k];
                b[k] = b[piv];
                b[piv] = tmp;
            }
        }
        for (i = k + 1; i < n; ++i) {
            const double f = A[i * n + k] / A[k * n + k];
            for (j = k; j < n; ++j)
                A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (i = n - 1; i >= 0; --i) {
        double s = b[i];
        for (j = i + 1; j < n; ++j)
            s -= A[i * n + j] * x[j];
        x[i] = s / A[i * n + i];
    }
    return 0;
}

/* mjcb_passive. With K the IDC's qdd part (K_ik = beta_i I_m,i h_m,i . h_q,k, k < i), MuJoCo
 * solves (M + armature) qacc = F + P; this adds P = P0 - K x, x solving (M + armature + K) x = F + P0,
 * so that MuJoCo's qacc is x: eq. (1) exactly, the constraint forces (contact, joint limits) taken
 * from the evaluation before. */
void mjp_passive(const mjModel *m, mjData *d);
void mjp_passive(const mjModel *m, mjData *d)
{
    double *u = d->userdata;
    int o[B_END + 1], n, i, k, site, link;
    double J[3 * MJP_MAXJ], hm[3 * MJP_MAXJ], A[MJP_MAXJ * MJP_MAXJ], S[MJP_MAXJ * MJP_MAXJ];
    double F[MJP_MAXJ], P0[MJP_MAXJ], x[MJP_MAXJ], bias[MJP_MAXJ], act[MJP_MAXJ], Lqd[MJP_MAXJ];
    double wacc[3] = {0, 0, 0}, r[3], xd[3], f[3];
    double *xs;
    if (m->nuserdata < H_COUNT || u[H_MAGIC] != MJP_MAGIC || !full_m || !rne)
        return;
    n = (int)u[H_N];
    if (n < 1 || n > MJP_MAXJ || m->nv != n || m->njnt < n)
        return;
    mjp_layout(n, o);
    if (m->nuserdata < o[B_END])
        return;
    site = (int)u[H_SITE];
    link = u[H_LINK] != 0.0;
    xs = d->site_xpos + 3 * site;

    /* the human at the tool: f = G_H (x_Hd - x) - C_H xd, J the tool point's (3 x n) */
    intended_point(u, o, n, d->time, u + o[B_XHD]);
    for (k = 0; k < n; ++k) {
        for (i = 0; i < 3; ++i)
            r[i] = xs[i] - d->xanchor[3 * k + i];
        cross3(d->xaxis + 3 * k, r, xd);
        for (i = 0; i < 3; ++i)
            J[i * n + k] = xd[i];
    }
    for (i = 0; i < 3; ++i) {
        xd[i] = 0.0;
        for (k = 0; k < n; ++k)
            xd[i] += J[i * n + k] * d->qvel[k];
        f[i] = u[H_GH] * (u[o[B_XHD] + i] - xs[i]) - u[H_CH] * xd[i];
        u[o[B_F] + i] = f[i];
        u[o[B_X] + i] = xs[i];
        u[o[B_XD] + i] = xd[i];
    }
    if (m->nmocap > 0)
        memcpy(d->mocap_pos, u + o[B_XHD], 3 * sizeof(double));

    /* motor axes h_m,i (fixed in the parent link) and the IDC: L_i = I_m,i h_m,i . omegadot_(i-1),
     * omegadot_(i-1) = sum_(k<i) h_q,k qdd_k + (omega_(k-1) x h_q,k) qd_k, the second term
     * MuJoCo's cdof_dot (angular part) */
    for (i = 0; i < n; ++i) {
        const int parent = m->body_parentid[m->jnt_bodyid[i]];
        mat3_vec(d->xmat + 9 * parent, u + o[B_HMB] + 3 * i, hm + 3 * i);
        Lqd[i] = u[o[B_IM] + i] * dot3(hm + 3 * i, wacc);
        for (k = 0; k < 3; ++k)
            wacc[k] += d->cdof_dot[6 * i + k] * d->qvel[i];
        for (k = 0; k < n; ++k)
            A[i * n + k] = k < i ? u[o[B_IM] + i] * dot3(hm + 3 * i, d->xaxis + 3 * k) : 0.0;
    }

    /* P0: the rotor's friction and IDC velocity part through the gear, and the human's torque */
    for (i = 0; i < n; ++i) {
        const double beta = u[o[B_BETA] + i];
        double tjf = 0.0;
        for (k = 0; k < 3; ++k)
            tjf += J[k * n + i] * f[k];
        u[o[B_FRIC] + i] = friction(u, o, i, d->qpos[m->jnt_qposadr[i]], d->qvel[i], d->time);
        P0[i] = -beta * (u[o[B_FRIC] + i] + Lqd[i]) + (link ? tjf : beta * tjf);
        act[i] = link ? 0.0 : beta * tjf; /* the motor path: the human's torque is motor side */
    }

    /* the rest of MuJoCo's smooth force, as mj_fwdAcceleration will sum it */
    rne(m, d, 0, bias);
    full_m(m, d, S);
    for (i = 0; i < n; ++i)
        F[i] = d->qfrc_applied[i] + d->qfrc_passive[i] - bias[i] + d->qfrc_constraint[i] + P0[i];
    for (k = 0; k < m->nu; ++k)
        if (m->actuator_trntype[k] == mjTRN_JOINT) {
            const int dof = m->jnt_dofadr[m->actuator_trnid[2 * k]];
            const double g = m->actuator_gear[6 * k] * d->ctrl[k];
            F[dof] += g;
            act[dof] += g;
        }
    for (i = 0; i < n; ++i)
        for (k = 0; k < n; ++k)
            S[i * n + k] += u[o[B_BETA] + i] * A[i * n + k];
    if (solve(n, S, F, x)) {
        for (i = 0; i < n; ++i)
            x[i] = NAN;
    }
    for (i = 0; i < n; ++i) {
        const double beta = u[o[B_BETA] + i];
        double ax = 0.0;
        for (k = 0; k < i; ++k)
            ax += A[i * n + k] * x[k];
        u[o[B_L] + i] = Lqd[i] + ax;
        u[o[B_QACC] + i] = x[i];
        d->qfrc_passive[i] += P0[i] - beta * ax;
        /* what reaches the link through the gear and the torque sensor, but the rotor's own inertia */
        u[o[B_MOTOR] + i] = act[i] - beta * (u[o[B_FRIC] + i] + u[o[B_L] + i]);
    }
}
