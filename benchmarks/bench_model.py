"""Scale and speed of the model pipeline (target: derive + generate + compile under 5 s at n = 24).

For each chain size: seconds to derive (SymPy), to generate (CasADi functions + C text), to
compile (system compiler, -O2, shared library), the arithmetic operations of the generated IDC
function and their increment per added joint, and the IDC time per call from C (a timing loop
compiled with -O2) next to Pinocchio computing the same quantity (second-order forward
kinematics, then I_m h_m . omegadot_{i-1}) in the same run.

    python benchmarks/bench_model.py [--sizes 2 4 7 12 24 48] [--cc gcc]
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

from mrmgen.codegen.model_c import model_sources
from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
from mrmgen.runtime.build import compile_program, compile_shared, host_compiler
from mrmgen.runtime.pinocchio_model import build_pinocchio, idc_pinocchio
from mrmgen.runtime.testdata.chains import random_chain

TIMER = textwrap.dedent("""\
    #define _POSIX_C_SOURCE 199309L
    #include <stdio.h>
    #include <time.h>
    #include "NAME_model.h"
    int main(void) {
        casadi_real q[NJ], qd[NJ], qdd[NJ], L[NJ], acc = 0;
        const casadi_real* arg[NAME_idc_SZ_ARG] = {q, qd, qdd};
        casadi_real* res[NAME_idc_SZ_RES] = {L};
        casadi_int iw[NAME_idc_SZ_IW + 1]; casadi_real w[NAME_idc_SZ_W + 1];
        struct timespec t0, t1;
        long reps = REPS;
        for (int i = 0; i < NJ; ++i) { q[i] = 0.1 * i; qd[i] = 0.2; qdd[i] = 0.3; }
        clock_gettime(CLOCK_MONOTONIC, &t0);
        for (long r = 0; r < reps; ++r) {
            q[r % NJ] += 1e-9;                       /* keep the call from being hoisted */
            NAME_idc(arg, res, iw, w, 0);
            acc += L[NJ - 1];
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        printf("%.6e %g\\n", ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / reps, acc);
        return 0;
    }
""")


def c_time_per_call(folder: Path, name: str, n: int, cc: str) -> float:
    (folder / "timer.c").write_text(
        TIMER.replace("NAME", name).replace("NJ", str(n)).replace("REPS", str(max(20000, 2_000_000 // n)))
    )
    exe = compile_program(
        folder, folder / "timer", folder / "timer.c", cc=cc, cflags=("-O2", "-std=c99"), sources=[f"{name}_model.c"]
    )
    best = min(
        float(subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()[0])
        for _ in range(3)
    )
    return best


def _best_of(fn, reps: int) -> float:
    fn()
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(reps):
            fn()
        best = min(best, (time.perf_counter() - t0) / reps)
    return best


def pinocchio_times(chain, reps: int = 2000) -> tuple[float, float]:
    """(IDC through Pinocchio with the projections, forwardKinematics to second order alone)."""
    pc = build_pinocchio(chain)
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-1, 1, chain.n) for _ in range(3))
    full = _best_of(lambda: idc_pinocchio(pc, chain, q, qd, qdd), reps)
    fk2 = _best_of(lambda: pin.forwardKinematics(pc.model, pc.data, q, qd, qdd), reps)
    return full, fk2


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 4, 7, 12, 24, 48])
    ap.add_argument("--cc", default=None)
    args = ap.parse_args()
    cc = host_compiler(args.cc)
    print(
        f"{'n':>3} {'derive s':>9} {'generate s':>10} {'compile s':>9} {'total s':>8} {'idc ops':>8} "
        f"{'ops/joint':>9} {'C us/call':>10} {'pin us/call':>11} {'pin/C':>7} {'pin FK2 us':>10}"
    )
    prev = None
    for n in args.sizes:
        chain = random_chain(n, 1, name=f"bench{n}")
        t0 = time.perf_counter()
        model = derive_model(chain)
        t1 = time.perf_counter()
        mf = model_functions(model)
        sources = model_sources(mf)
        t2 = time.perf_counter()
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp)
            for fname, text in sources.items():
                (folder / fname).write_text(text)
            compile_shared(folder, folder / "lib.so", cc=cc, sources=[f"{chain.name}_model.c"])
            t3 = time.perf_counter()
            c_us = 1e6 * c_time_per_call(folder, chain.name, n, cc)
        pin_us, fk2_us = (1e6 * t for t in pinocchio_times(chain))
        ops = arithmetic_operations(mf["idc"])
        per = "" if prev is None else f"{(ops - prev[1]) / (n - prev[0]):.1f}"
        prev = (n, ops)
        print(
            f"{n:>3} {t1 - t0:>9.2f} {t2 - t1:>10.2f} {t3 - t2:>9.2f} {t3 - t0:>8.2f} {ops:>8} {per:>9} "
            f"{c_us:>10.3f} {pin_us:>11.2f} {pin_us / c_us:>7.0f} {fk2_us:>10.2f}",
            flush=True,
        )
    print(
        "\nops/joint: increment of the generated IDC's arithmetic operations per added joint "
        "(target <= 60, constant = linear).\npin us/call: Pinocchio forwardKinematics to second "
        "order plus the projections, called from Python (its binding overhead included);\n"
        "pin FK2 us: the forwardKinematics(q, qd, qdd) call alone, the lower bound of that path."
    )


if __name__ == "__main__":
    main()
