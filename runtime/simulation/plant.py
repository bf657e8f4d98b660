"""The simulation plant (MODEL.md 7): eq. (1) with TRUE parameters, not the controller's model.

- True parameters (`perturbed_chain`): joint and motor axes tilted by the configured angles in
  directions drawn from the seed (alignment errors, eq. 2), friction and rotor inertia scaled by
  the configured relative errors, plus a ripple f_pos = A sin(P q + phi) unknown to the controller.
- tau_c = M(q) qdd + c(q, qd) + g(q) from Pinocchio (crba, nonLinearEffects) built from the true
  chain; eq. (1) and the sensor together are one linear system per evaluation,
      (diag(I_m beta) + L_qdd(q) + M(q)/beta) qdd = tau + tau_jf - f - L_qd(q, qd) - (c + g)/beta,
  with L = L_qdd qdd + L_qd the IDC of eq. (2) at the true axes, tau_jf = J^T f_human.
- sgn(qd) of the true friction is tanh(qd / plant.sign_epsilon): a steep smooth sign, so that the
  ODE has a Lipschitz right-hand side and fixed-step RK4 converges (checked by step halving).
- Time stepping: the motor torque is held over each controller period T_s (zero-order hold);
  inside it `substeps` classical RK4 steps integrate (q, qd); the human force is part of the plant
  and is evaluated at every RK4 stage.
- Sensor: at a sample instant t_k the controller gets tau_c(t_k) = M qdd(t_k^-) + c + g, with
  qdd(t_k^-) the acceleration at the sampled state under the torque held over the period that
  just ended (the command computed from this reading acts only afterwards: no algebraic loop).

Two implementations of the same right-hand side:
- `accel_reference`: NumPy, literal: L_qdd, L_qd from `ReferenceModel(true chain).idc`, M and c + g
  from `pinocchio_model`; the definition the tests check against. Slow (~0.5 ms per call).
- the C kernel below (compiled once with the host compiler, cached): the same equations with the
  IDC as the O(n) recursion of MODEL.md 1a; only M and c + g come from Pinocchio through Python
  per RK4 stage. A 30 s run needs ~0.5 M evaluations, hence the kernel (see
  benchmarks/bench_simulate.py for where the time goes).
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import tempfile
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin

from mrmgen.config import Chain
from mrmgen.runtime.human import Human
from mrmgen.runtime.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.runtime.reference import ReferenceModel, rot_rpy


class PlantError(RuntimeError):
    """The plant's linear system became singular or its state non-finite (a diverged run)."""


# ----------------------------------------------------------------------------- true parameters

def _tilt(axis, angle_rad: float, rng) -> np.ndarray:
    """`axis` tilted by exactly `angle_rad` towards a random perpendicular direction."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    while True:
        v = rng.normal(size=3)
        w = v - (v @ a) * a
        if np.linalg.norm(w) > 1e-6:
            break
    w /= np.linalg.norm(w)
    return np.cos(angle_rad) * a + np.sin(angle_rad) * w


def sense_layout(n: int) -> dict[str, slice]:
    """Where Plant.sense() puts each reading in its vector: tau_c (n), qdd (n), f, x, xd, x_hd (3 each)."""
    sizes = (("tau_c", n), ("qdd", n), ("f", 3), ("x", 3), ("xd", 3), ("x_hd", 3))
    starts = np.cumsum([0] + [m for _, m in sizes])
    return {k: slice(int(a), int(a) + m) for (k, m), a in zip(sizes, starts)}


def perturbed_chain(chain: Chain, plant=None, seed: int = 0):
    """(true Chain, ripple (n x 3: amplitude N m, periods per revolution, phase rad)) of the [plant]
    section `plant` (default: the chain's own). Draws, per joint in order: joint axis direction,
    motor axis direction, ripple phase, from numpy default_rng(seed)."""
    p = plant if plant is not None else chain.plant
    rng = np.random.default_rng(seed)
    joints, ripple = [], []
    for k, j in enumerate(chain.joints):
        axis = _tilt(j.axis, np.deg2rad(p.axis_misalignment_deg[k]), rng)
        motor = _tilt(j.motor_axis, np.deg2rad(p.motor_misalignment_deg[k]), rng)
        phase = rng.uniform(0.0, 2.0 * np.pi)
        fr = j.friction
        friction = replace(fr, viscous=fr.viscous * (1 + p.viscous_error[k]),
                           coulomb=fr.coulomb * (1 + p.coulomb_error[k]),
                           static=fr.static * (1 + p.static_error[k]),
                           stribeck=fr.stribeck * (1 + p.stribeck_error[k]))
        joints.append(replace(j, axis=tuple(axis), motor_axis=tuple(motor), friction=friction,
                              rotor_inertia=j.rotor_inertia * (1 + p.rotor_inertia_error[k])))
        ripple.append((p.ripple_amplitude[k], p.ripple_periods[k], phase))   # sin(P q): P per rev
    true = replace(chain, joints=tuple(joints), sections=dict(chain.sections),
                   source=f"{chain.source} (true plant, seed {seed})")
    return true, np.array(ripple, float)


# ----------------------------------------------------------------------------- C kernel

_KERNEL = r"""
/* Plant kernel of mrmgen.runtime.plant (MODEL.md 7); the docstring there is the specification. */
#include <math.h>
#include <string.h>

typedef struct {
    int n, nsub, stage;           /* joints; RK4 steps per period; next stage, 0 .. 4 nsub - 1 */
    double h, t;                  /* RK4 step; time of y (the sample instant) */
    const double *origin, *rot;   /* 3n joint origins, 9n origin rotations (row-major), parent frame */
    const double *axis, *motor;   /* 3n each: true unit joint / motor axes, joint frame */
    const double *im, *beta;      /* n each: true rotor inertia, gear ratio */
    const double *fric;           /* 4n: f_b f_c f_s f_t (true) */
    const double *ripple;         /* 3n: amplitude, periods per revolution P, phase: A sin(P q + phase) */
    const double *tool;           /* 3 */
    double eps, gh, ch, ramp;     /* smooth-sign velocity; G_H, C_H; smooth-start time */
    const double *human;          /* 4n: q0, amplitude, omega, phase of q_H(t) */
    double *y, *ys;               /* 2n: (q, qd) at the sample; the stage state Pinocchio sees */
    const double *M, *nle;        /* Pinocchio at ys: n x n row-major (upper triangle read), n */
    const double *tau;            /* n: motor torque, held over the period */
    double *out;                  /* sense(): tau_c n, qdd n, f 3, x 3, xd 3, x_hd 3 */
    double *work;                 /* 19 n + n n + 12 doubles: accel 14 n + n n, then RK4 */
} plant_t;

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

/* qdd of the linear system of MODEL.md 7 at (t, q, qd) with p->M, p->nle; f, x, xd, xhd (3 each)
 * out. Returns 0, or 1 when the system is singular. */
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
        const double *fr = p->fric + 4 * i, *rp = p->ripple + 3 * i;
        const double v = qd[i], sg = p->eps > 0 ? tanh(v / p->eps) : (v > 0) - (v < 0);
        const double *hmi = hm + 3 * i;
        /* eq. (4) with f_pos, eq. (1) right-hand side */
        double fi = fr[0] * v + (fr[1] + fr[2] * exp(-fr[3] * v * v)) * sg + rp[0] * sin(rp[1] * q[i] + rp[2]);
        double tjf = jac[3 * i] * f[0] + jac[3 * i + 1] * f[1] + jac[3 * i + 2] * f[2];
        /* IDC, eq. (2)-(3): L_i = I_m,i hm_i . (sum_{k<i} hq_k qdd_k + wd_{i-1}) */
        double lqd = p->im[i] * (hmi[0] * wd[0] + hmi[1] * wd[1] + hmi[2] * wd[2]);
        rhs[i] = p->tau[i] + tjf - fi - lqd - p->nle[i] / p->beta[i];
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
    int i, j;
    if (accel(p, p->t, p->y, p->y + n, qdd, f, x, xd, xhd))
        return 1;
    for (i = 0; i < n; ++i) {                       /* tau_c = M qdd + c + g */
        double s = p->nle[i];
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
"""

_D = ctypes.POINTER(ctypes.c_double)


class _PlantStruct(ctypes.Structure):
    _fields_ = [("n", ctypes.c_int), ("nsub", ctypes.c_int), ("stage", ctypes.c_int),
                ("h", ctypes.c_double), ("t", ctypes.c_double),
                ("origin", _D), ("rot", _D), ("axis", _D), ("motor", _D), ("im", _D), ("beta", _D),
                ("fric", _D), ("ripple", _D), ("tool", _D),
                ("eps", ctypes.c_double), ("gh", ctypes.c_double), ("ch", ctypes.c_double),
                ("ramp", ctypes.c_double), ("human", _D),
                ("y", _D), ("ys", _D), ("M", _D), ("nle", _D), ("tau", _D), ("out", _D), ("work", _D)]


_KERNEL_LIB: ctypes.CDLL | None = None


def kernel_library() -> ctypes.CDLL:
    """Compile the kernel once per source version into the temp folder (cached across runs)."""
    global _KERNEL_LIB
    if _KERNEL_LIB is not None:
        return _KERNEL_LIB
    from mrmgen.runtime.build import compile_shared, load_shared

    tag = hashlib.sha256(_KERNEL.encode()).hexdigest()[:12]
    folder = Path(tempfile.gettempdir()) / f"mrmgen-plant-{tag}-{os.getuid() if hasattr(os, 'getuid') else 0}"
    lib = folder / "libmrmgen_plant.so"
    if not lib.exists():
        folder.mkdir(parents=True, exist_ok=True)
        src = folder / "plant_kernel.c"
        src.write_text(_KERNEL)
        part = folder / f"libmrmgen_plant.{os.getpid()}.so"       # atomic: parallel runs race safely
        compile_shared(folder, part, cflags=["-O2", "-std=c99"], sources=[src])   # $CC, gcc, clang
        os.replace(part, lib)
    _KERNEL_LIB = load_shared(lib)
    for name in ("plant_sense", "plant_stage"):
        fn = getattr(_KERNEL_LIB, name)
        fn.restype, fn.argtypes = ctypes.c_int, [ctypes.c_void_p]
    return _KERNEL_LIB


# ----------------------------------------------------------------------------- the plant

class Plant:
    """Eq. (1) of the true chain with the simulated human, advanced one controller period at a
    time. `backend`: "c" (the kernel), "numpy" (`accel_reference`, for checks; ~100 times
    slower) or "auto" (the kernel, or numpy with a warning when no C compiler works)."""

    def __init__(self, chain: Chain, q0=None, *, plant=None, human=None, seed: int = 0,
                 substeps: int | None = None, backend: str = "auto"):
        n = chain.n
        self.chain, self.n = chain, n
        sim = chain.simulation
        self.true_chain, self.ripple = perturbed_chain(chain, plant, seed)
        self.eps = float((plant or chain.plant).sign_epsilon)
        self.ref = ReferenceModel(self.true_chain, sign_epsilon=self.eps)
        self.pc = build_pinocchio(self.true_chain)          # the true axes (misaligned)
        self.q0 = np.array(sim.initial_position if q0 is None else q0, float)
        self.human = Human.from_section(human or chain.human, self.q0)
        self.ts = float(chain.controller.sample_period)
        self.substeps = int(sim.substeps if substeps is None else substeps)
        self.h = self.ts / self.substeps
        if backend == "auto":
            try:
                kernel_library()
                backend = "c"
            except Exception as exc:                 # no compiler: slow but correct
                warnings.warn(f"plant kernel unavailable ({str(exc).splitlines()[0]}); "
                              "using the NumPy plant", RuntimeWarning, stacklevel=2)
                backend = "numpy"
        self.backend = backend
        # state, held torque, stage state
        self.y = np.zeros(2 * n)
        self.ys = np.zeros(2 * n)
        self.tau = np.zeros(n)
        self.M, self.nle = np.zeros((n, n)), np.zeros(n)
        self.out = np.zeros(2 * n + 12)
        if backend == "c":
            self._setup_kernel()
        elif backend != "numpy":
            raise ValueError(f"backend must be c or numpy, got {backend!r}")
        self.reset()

    # ------------------------------------------------------------------ reference right-hand side
    def ripple_torque(self, q) -> np.ndarray:
        a, per, ph = self.ripple.T
        return a * np.sin(per * np.asarray(q, float) + ph)

    def accel_reference(self, t, q, qd, tau):
        """(qdd, tau_c, f, x, xd, x_hd) by MODEL.md 7, literally (NumPy, ReferenceModel, Pinocchio)."""
        ref = self.ref
        q, qd, tau = (np.asarray(v, float) for v in (q, qd, tau))
        A, B = ref.idc_coefficients(q)                                # L = I_m (A qdd + B(qd, qd)), eq. (2)
        l_qd = ref.im * np.einsum("isk,s,k->i", B, qd, qd)            # L(q, qd, 0)
        l_qdd = ref.im[:, None] * A                                   # d L / d qdd
        M, nle = mass_matrix(self.pc, q), nonlinear_effects(self.pc, q, qd)
        x, J = ref.fk(q), ref.jacobian(q)
        xd = J @ qd
        x_hd = self.human.intended_point(t, ref.fk)
        f = self.human.force(x_hd, x, xd)
        fric = ref.friction(q, qd) + self.ripple_torque(q)
        S = np.diag(ref.im * ref.beta) + l_qdd + M / ref.beta[:, None]
        qdd = np.linalg.solve(S, tau + J.T @ f - fric - l_qd - nle / ref.beta)
        return qdd, M @ qdd + nle, f, x, xd, x_hd

    # ------------------------------------------------------------------ kernel plumbing
    def _setup_kernel(self) -> None:
        lib = kernel_library()
        n, tc = self.n, self.true_chain
        hu = self.human
        self._par = {
            "origin": np.array([j.origin_xyz for j in tc.joints], float).ravel(),
            "rot": np.array([rot_rpy(j.origin_rpy) for j in tc.joints], float).ravel(),
            "axis": self.ref.axis_local.T.ravel().copy(),
            "motor": self.ref.motor_local.T.ravel().copy(),
            "im": self.ref.im.copy(), "beta": self.ref.beta.copy(),
            "fric": self.ref.fr.ravel().copy(),
            "ripple": self.ripple.ravel().copy(),
            "tool": np.array(tc.tool_xyz, float),
            "human": np.column_stack([hu.q0, hu.amplitude, 2 * np.pi * hu.frequency, hu.phase]).ravel(),
        }
        self._work = np.zeros(19 * n + n * n + 12)           # plant_t.work
        s = _PlantStruct()
        s.n, s.nsub, s.stage, s.h, s.t = n, self.substeps, 0, self.h, 0.0
        for k, v in self._par.items():
            setattr(s, k, v.ctypes.data_as(_D))
        s.eps, s.gh, s.ch, s.ramp = self.eps, hu.stiffness, hu.damping, hu.ramp_time
        for k in ("y", "ys", "M", "nle", "tau", "out"):
            setattr(s, k, getattr(self, k).ctypes.data_as(_D))
        s.work = self._work.ctypes.data_as(_D)
        self._s, self._sref = s, ctypes.byref(s)
        self._sense_c, self._stage_c = lib.plant_sense, lib.plant_stage

    def _pinocchio_at_ys(self) -> None:
        q, qd = self.ys[: self.n], self.ys[self.n:]
        self.M[...] = pin.crba(self.pc.model, self.pc.data, q)
        self.nle[...] = pin.nonLinearEffects(self.pc.model, self.pc.data, q, qd)

    # ------------------------------------------------------------------ public stepping
    def reset(self, q0=None, qd0=None) -> None:
        n = self.n
        if q0 is not None:
            self.q0 = np.array(q0, float)
        self.y[:n], self.y[n:] = self.q0, (0.0 if qd0 is None else qd0)
        self.ys[:] = self.y
        self.tau[:] = 0.0
        self.t = 0.0
        if self.backend == "c":
            self._s.stage, self._s.t = 0, 0.0
        self._pinocchio_at_ys()

    def sense(self, t: float) -> np.ndarray:
        """Sensor readings at the sample instant t (the current state): a view of
        [tau_c (n), qdd (n), f (3), x (3), xd (3), x_hd (3)], valid until the next call."""
        self.t = t
        if self.backend == "c":
            self._s.t = t
            if self._sense_c(self._sref):
                raise PlantError(f"plant diverged at t = {t:.4f} s")
        else:
            n = self.n
            qdd, tau_c, f, x, xd, x_hd = self.accel_reference(t, self.y[:n], self.y[n:], self.tau)
            self.out[:] = np.concatenate([tau_c, qdd, f, x, xd, x_hd])
        return self.out

    def advance(self, tau) -> None:
        """Hold `tau` over one controller period from the time of the last sense()."""
        self.tau[:] = tau
        if self.backend == "c":
            self._s.t = self.t
            stage, ref = self._stage_c, self._sref
            crba, nle_fn = pin.crba, pin.nonLinearEffects
            model, data = self.pc.model, self.pc.data
            M, nle, qs, qds = self.M, self.nle, self.ys[: self.n], self.ys[self.n:]
            for _ in range(4 * self.substeps):
                if stage(ref):
                    raise PlantError(f"plant diverged after t = {self.t:.4f} s")
                M[...] = crba(model, data, qs)
                nle[...] = nle_fn(model, data, qs, qds)
        else:
            self.y[:] = self._rk4_numpy(self.t, self.y, self.tau)
            self.ys[:] = self.y
            self._pinocchio_at_ys()

    def _rk4_numpy(self, t, y, tau):
        n, h = self.n, self.h

        def f(tt, yy):
            return np.concatenate([yy[n:], self.accel_reference(tt, yy[:n], yy[n:], tau)[0]])

        for s in range(self.substeps):
            ts = t + s * h
            k1 = f(ts, y)
            k2 = f(ts + h / 2, y + h / 2 * k1)
            k3 = f(ts + h / 2, y + h / 2 * k2)
            k4 = f(ts + h, y + h * k3)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(y)):
            raise PlantError(f"plant diverged after t = {t:.4f} s")
        return y
