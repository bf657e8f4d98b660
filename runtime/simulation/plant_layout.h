/* The structs the plant kernels share with Python: plant_t of the reference kernel
 * (plant_kernel.c), cplant_t, cctrl_t and clog_t of the compiled plant (compiled_plant.c and the
 * harness of plant_harness.py). Their ctypes mirrors are in plant_kernel.py and
 * compiled_plant.py; tests/test_plant_layout.py compares them with the sizes and offsets the C
 * compiler reports (plant_layout / cplant_layout). The two kernels are kept apart on purpose:
 * the reference plant (Pinocchio's M and c + g) checks the compiled one (its own recursions), so
 * they share this layout and nothing of the arithmetic. */
#ifndef MRMGEN_PLANT_LAYOUT_H
#define MRMGEN_PLANT_LAYOUT_H

#include <stddef.h>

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
    int link;                     /* interaction path (docs/explanation/model.md, section 9): 1 link (J^T f on the links, in the
                                   * sensor's tau_c), 0 motor (docs/explanation/model.md, section 7: tau_jf beside tau, unseen) */
    const double *drift;          /* n: friction drift d (perturb.py): friction scale 1 + d S(t / drift_time) */
    double drift_time;
} plant_t;

/* <name>_ctrl_* of a double-precision generated controller (docs/reference/c-api.md) */
typedef int (*step_fn)(void *s, const double *q, const double *qd, const double *tau_c, const double *force,
                       double *tau);
typedef void (*desired_fn)(const void *s, double *q_d, double *x_hd);
typedef void (*internals_fn)(const void *s, double *q_t, double *qd_d, double *qdd_d, double *z, double *tau_jfl);
typedef void (*weights_fn)(const void *s, double *w1, double *w2);

typedef struct {
    int n, nsub, link;            /* joints; RK4 steps per period; 1: interaction path "link" */
    double h;                     /* RK4 step */
    const double *origin, *rot;   /* z-frames (kinematics): 3n joint origins r_k, 9n rotations K_k (row-major) */
    const double *axis, *motor;   /* 3n each: true unit joint axes, joint frame; motor axis k, z-frame k - 1 */
    const double *im, *beta;      /* n each: true rotor inertia, gear ratio */
    const double *fric;           /* 4n: f_b f_c f_s f_t (true) */
    const double *ripple;         /* 3n: amplitude, periods per revolution P, phase: A sin(P q + phase) */
    const double *tool;           /* 3, in z-frame n - 1 */
    double eps, gh, ch, ramp;     /* smooth-sign velocity; G_H, C_H; smooth-start time */
    const double *human;          /* 4n: q0, amplitude, omega, phase of q_H(t) */
    const double *body;           /* 10n: link k's mass, centre of mass (3) and inertia about it (xx yy zz xy
                                   * xz yz), in z-frame k: the true chain's, every inertial parameter */
    const double *gravity;        /* 3, base frame */
    double *y;                    /* 2n: (q, qd) at the last sample instant */
    double *work;                 /* cplant_work_doubles(n) doubles: accel's, then RK4's */
    double xhd_t, xhd_last[3];    /* the last x_Hd(t) computed, when xhd_valid */
    int xhd_valid;
    const double *drift;          /* n: friction drift d (perturb.py): friction scale 1 + d S(t / drift_time) */
    double drift_time;
} cplant_t;

typedef struct {                  /* the controller in the loop */
    void *state;
    step_fn step;
    desired_fn desired;
    internals_fn internals;       /* or NULL */
    weights_fn weights;           /* or NULL */
    double *w1;                   /* scratch for weights: 3 x rules */
} cctrl_t;

typedef struct {                  /* what the loop logs, N rows each (W2: one row per weight_every) */
    double *q, *qd, *q_d, *tau, *tau_c, *force, *x, *x_hd, *x_hat, *z, *w2;
    int *status;
} clog_t;

#endif
