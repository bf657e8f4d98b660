"""Scale and speed of the model pipeline (target: derive + generate + compile under 1 s at n = 24).

For each chain size: seconds to derive (SymPy), to generate (CasADi functions + C text), to
compile (the check build's compiler, `check_compiler`, at the -O level verify uses, shared
library), the arithmetic operations of the generated IDC function and their increment per added
joint, and the IDC time per call from C
(a timing loop compiled with -O2) next to Pinocchio computing the same quantity (second-order
forward kinematics, then I_m h_m . omegadot_{i-1}) in the same run.

--compare also runs the pipeline as it was before (`<name>_jacobian` and `<name>_fk` translated
on their own instead of calling `<name>_kinematics`, compile at -O2) in the same run, and prints before and
after side by side: total seconds (wall) and the CPU seconds of compiling (load-independent),
with their ratios, and the IDC and kinematics times per call of the model file compiled at each
level. Both derive and translate with today's code (built unevaluated, CasADi's operation codes):
before is the model file's shape and compile level of before, not its derivation's speed.

    python benchmarks/bench_model.py [--sizes 2 4 7 12 24 48] [--cc gcc] [--compare]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
from sympy.core.cache import clear_cache

from mrmgen.codegen.model_c import model_sources
from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
from mrmgen.dynamics.pinocchio_model import build_pinocchio, idc_pinocchio
from mrmgen.runtime.build import check_compiler, compile_program, compile_shared
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.toolchain import MODEL_CHECK_OPT

TIMER = textwrap.dedent("""\
    #define _POSIX_C_SOURCE 199309L
    #include <stdio.h>
    #include <time.h>
    #include "NAME_model.h"
    int main(void) {
        casadi_real q[NJ], qd[NJ], qdd[NJ], L[NJ], p[3], J[3 * NJ], acc = 0;
        const casadi_real* arg[NAME_idc_SZ_ARG] = {q, qd, qdd};
        casadi_real* res[NAME_idc_SZ_RES] = {L};
        const casadi_real* karg[NAME_kinematics_SZ_ARG] = {q};
        casadi_real* kres[NAME_kinematics_SZ_RES] = {p, J};
        casadi_int iw[NAME_idc_SZ_IW + NAME_kinematics_SZ_IW + 1];
        casadi_real w[NAME_idc_SZ_W + NAME_kinematics_SZ_W + 1];
        struct timespec t0, t1, t2;
        long reps = REPS;
        for (int i = 0; i < NJ; ++i) { q[i] = 0.1 * i; qd[i] = 0.2; qdd[i] = 0.3; }
        clock_gettime(CLOCK_MONOTONIC, &t0);
        for (long r = 0; r < reps; ++r) {
            q[r % NJ] += 1e-9;                       /* keep the call from being hoisted */
            NAME_idc(arg, res, iw, w, 0);
            acc += L[NJ - 1];
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        for (long r = 0; r < reps; ++r) {
            q[r % NJ] += 1e-9;
            NAME_kinematics(karg, kres, iw, w, 0);
            acc += J[3 * NJ - 1];
        }
        clock_gettime(CLOCK_MONOTONIC, &t2);
        printf("%.6e %.6e %g\\n", ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / reps,
               ((t2.tv_sec - t1.tv_sec) + 1e-9 * (t2.tv_nsec - t1.tv_nsec)) / reps, acc);
        return 0;
    }
""")


def timer_program(folder: Path, name: str, n: int, cc: str, opt: str = "-O2") -> Path:
    """The timing loop of <name>_idc and <name>_kinematics, with the model file, at `opt`."""
    (folder / "timer.c").write_text(
        TIMER.replace("NAME", name).replace("NJ", str(n)).replace("REPS", str(max(20000, 2_000_000 // n)))
    )
    return compile_program(
        folder, folder / f"timer{opt}", folder / "timer.c", cc=cc, cflags=(opt, "-std=c99"), sources=[f"{name}_model.c"]
    )


def best_times(programs: list[Path], rounds: int = 3) -> list[tuple[float, float]]:
    """Per program: the best seconds per call of idc and kinematics, the programs taking turns
    so that a change in the machine's load affects them alike."""
    best = [[float("inf")] * 2 for _ in programs]
    for _ in range(rounds):
        for k, exe in enumerate(programs):
            out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()
            best[k] = [min(b, float(x)) for b, x in zip(best[k], out[:2])]
    return [(b[0], b[1]) for b in best]


def c_times_per_call(folder: Path, name: str, n: int, cc: str, opt: str = "-O2") -> tuple[float, float]:
    """Seconds per call of <name>_idc and <name>_kinematics, best of 3, model file at `opt`."""
    return best_times([timer_program(folder, name, n, cc, opt)])[0]


def _children_cpu() -> float:
    t = os.times()
    return t.children_user + t.children_system


def pipeline(n: int, cc: str, folder: Path, before: bool = False) -> dict:
    """derive, generate and compile one random n-joint chain into `folder`: seconds per stage
    (wall) and the compiler's CPU seconds; `before`: the Jacobian and fk translated on their own, -O2."""
    chain = random_chain(n, 1, name=f"bench{n}")
    clear_cache()  # every run derives from a cold SymPy cache, as a fresh `mrmgen generate` does
    p0 = time.process_time() + _children_cpu()
    t0 = time.perf_counter()
    model = derive_model(chain)
    t1 = time.perf_counter()
    mf = model_functions(model, jacobian_from_kinematics=not before)
    sources = model_sources(mf)
    t2 = time.perf_counter()
    for fname, text in sources.items():
        (folder / fname).write_text(text)
    c0 = _children_cpu()
    opt = "-O2" if before else MODEL_CHECK_OPT
    compile_shared(folder, folder / "lib.so", cc=cc, cflags=(opt,), sources=[f"{chain.name}_model.c"])
    t3 = time.perf_counter()
    return {
        "chain": chain,
        "mf": mf,
        "derive": t1 - t0,
        "generate": t2 - t1,
        "compile": t3 - t2,
        "total": t3 - t0,
        "compile_cpu": _children_cpu() - c0,
        "total_cpu": time.process_time() + _children_cpu() - p0,
    }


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
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--sizes", type=int, nargs="+", default=[2, 4, 7, 12, 24, 48])
    ap.add_argument("--cc", default=None)
    ap.add_argument("--compare", action="store_true", help="also the pipeline before, in the same run")
    args = ap.parse_args()
    cc = check_compiler(args.cc)
    if args.compare:
        compare(args.sizes, cc)
        return
    print(
        f"{'n':>3} {'derive s':>9} {'generate s':>10} {'compile s':>9} {'total s':>8} {'idc ops':>8} "
        f"{'ops/joint':>9} {'C us/call':>10} {'pin us/call':>11} {'pin/C':>7} {'pin FK2 us':>10}"
    )
    prev = None
    for n in args.sizes:
        with tempfile.TemporaryDirectory() as tmp:
            r = pipeline(n, cc, Path(tmp))
            c_us = 1e6 * c_times_per_call(Path(tmp), r["chain"].name, n, cc)[0]
        pin_us, fk2_us = (1e6 * t for t in pinocchio_times(r["chain"]))
        ops = arithmetic_operations(r["mf"]["idc"])
        per = "" if prev is None or n == prev[0] else f"{(ops - prev[1]) / (n - prev[0]):.1f}"
        prev = (n, ops)
        print(
            f"{n:>3} {r['derive']:>9.2f} {r['generate']:>10.2f} {r['compile']:>9.2f} {r['total']:>8.2f} {ops:>8} "
            f"{per:>9} {c_us:>10.3f} {pin_us:>11.2f} {pin_us / c_us:>7.0f} {fk2_us:>10.2f}",
            flush=True,
        )
    print(
        f"\ncompile: {MODEL_CHECK_OPT}, as verify. ops/joint: increment of the generated IDC's arithmetic operations "
        "per added joint (target <= 60, constant = linear).\npin us/call: Pinocchio forwardKinematics to second "
        "order plus the projections, called from Python (its binding overhead included);\n"
        "pin FK2 us: the forwardKinematics(q, qd, qdd) call alone, the lower bound of that path."
    )


def compare(sizes: list[int], cc: str) -> None:
    """Before (Jacobian and fk on their own, -O2) and after, alternating in one run."""
    print(
        f"{'n':>3} | {'total s':>7} {'after':>6} {'ratio':>5} | {'total cpu s':>11} {'after':>6} {'ratio':>5} | "
        f"{'compile cpu s':>13} {'after':>6} {'ratio':>5} | {'idc us -O2':>10} {MODEL_CHECK_OPT:>6} {'ratio':>5} | "
        f"{'kin us -O2':>10} {MODEL_CHECK_OPT:>6} {'ratio':>5}"
    )
    for n in sizes:
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            old = pipeline(n, cc, Path(a), before=True)
            new = pipeline(n, cc, Path(b))
            name = new["chain"].name
            exes = [timer_program(Path(b), name, n, cc, opt) for opt in ("-O2", MODEL_CHECK_OPT)]
            (idc2, kin2), (idc1, kin1) = best_times(exes, rounds=7)
        cols = [
            f"{old[k]:>{w}.2f} {new[k]:>6.2f} {new[k] / old[k]:>5.2f}"
            for k, w in (("total", 7), ("total_cpu", 11), ("compile_cpu", 13))
        ]
        cols += [f"{1e6 * a2:>10.3f} {1e6 * a1:>6.3f} {a1 / a2:>5.2f}" for a2, a1 in ((idc2, idc1), (kin2, kin1))]
        print(f"{n:>3} | " + " | ".join(cols), flush=True)
    print(
        "\nbefore: <name>_jacobian and <name>_fk translated on their own, model file at -O2; after: both call "
        f"<name>_kinematics, {MODEL_CHECK_OPT}.\ntotal: derive + generate + compile, wall seconds; cpu: this "
        "process's and the compiler's user + system seconds (what other load on the machine does not stretch);\n"
        "us per call: the after model file compiled with its timing loop at each level, best of 7 taking turns."
    )


if __name__ == "__main__":
    main()
