"""A C program that runs the compiled plant's `cplant_loop` with a PD law about the start in
place of the controller and prints the final state: the sanitizer test of the plant
(tests/test_compiled_plant.py) and its instruction count (benchmarks/bench_plant.py) build it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mrmgen.runtime.simulation.compiled_plant import SOURCE, CompiledPlant
from mrmgen.runtime.simulation.plant_layout import with_layout

HARNESS = r"""
#include <stdio.h>
#include <string.h>
#include "plant_layout.h"
int cplant_work_doubles(int);
int cplant_loop(cplant_t *, const cctrl_t *, int, int, double, int, const double *, double *, double *, double *,
                clog_t *);
enum { N = @NJ@, P = @PERIODS@ };
static int pd(void *s, const double *q, const double *qd, const double *tc, const double *f, double *tau)
{   /* a PD law about the start: enough to exercise every path of the loop */
    const double *q0 = (const double *)s; int i; (void)tc; (void)f;
    for (i = 0; i < N; ++i) tau[i] = -0.5 * (q[i] - q0[i]) - 0.05 * qd[i];
    return 0;
}
static void desired(const void *s, double *q_d, double *x_hd)
{   memcpy(q_d, s, N * sizeof(double)); x_hd[0] = x_hd[1] = x_hd[2] = 0.0; }
@PARAMETERS@
static double y[2 * N], work[@WORK@], noise[P * (3 * N + 3)];
static double lq[P * N], lqd[P * N], lqdd[P * N], ltau[P * N], ltc[P * N], lf[P * 3], lx[P * 3], lxh[P * 3], lxe[P * 3];
static int lst[P];
int main(void)
{
    cplant_t p; cctrl_t c; clog_t g; double tau[N] = {0}, out[2 * N + 12], meas[3 * N + 3]; int i;
    memset(&p, 0, sizeof p);
    p.n = N; p.nsub = @NSUB@; p.link = @LINK@; p.h = @H@;
    p.origin = origin; p.rot = rot; p.axis = axis; p.motor = motor; p.im = im; p.beta = beta; p.fric = fric;
    p.ripple = ripple; p.tool = tool; p.eps = @EPS@; p.gh = @GH@; p.ch = @CH@; p.ramp = @RAMP@; p.human = human;
    p.body = body; p.gravity = gravity; p.y = y; p.work = work; p.drift = drift; p.drift_time = @DRIFT_T@;
    if (cplant_work_doubles(N) > (int)(sizeof work / sizeof work[0])) return 3;
    memcpy(y, q0, sizeof q0);
    c.state = (void *)q0; c.step = pd; c.desired = desired; c.internals = NULL; c.weights = NULL;
    c.w1 = NULL;
    g.q = lq; g.qd = lqd; g.q_d = lqdd; g.tau = ltau; g.tau_c = ltc; g.force = lf; g.x = lx; g.x_hd = lxh;
    g.x_hat = lxe; g.z = NULL; g.w2 = NULL; g.status = lst;
    if (cplant_loop(&p, &c, 0, P, @TS@, 10, noise, tau, out, meas, &g) != -1) return 2;
    for (i = 0; i < 2 * N; ++i) printf("%.17g\n", y[i]);
    return 0;
}
"""


def write_harness(cp: CompiledPlant, folder: Path, periods: int) -> list[Path]:
    """The harness of `cp` (its parameters, path and step) for `periods` periods in `folder`:
    the C sources to compile together (the plant, the program)."""
    n = cp.n

    def arr(name, v):
        return f"static const double {name}[] = {{{', '.join(repr(float(x)) for x in np.ravel(v))}}};"

    params = "\n".join(arr(k, v) for k, v in cp._par.items()) + "\n" + arr("q0", cp.q0)
    defs = {
        "NJ": n, "PERIODS": periods, "NSUB": cp.substeps, "LINK": int(cp.interaction_path == "link"),
        "H": repr(cp.h), "EPS": repr(cp.eps), "GH": repr(cp.human.stiffness), "CH": repr(cp.human.damping),
        "RAMP": repr(cp.human.ramp_time), "TS": repr(cp.ts), "WORK": len(cp._work),
        "DRIFT_T": repr(cp.drift_time),
    }  # fmt: skip
    text = with_layout(HARNESS).replace("@PARAMETERS@", params)
    for k, v in defs.items():
        text = text.replace(f"@{k}@", str(v))
    (folder / "main.c").write_text(text)
    return [SOURCE, folder / "main.c"]
