"""Speed and size of the generated controller.

    python benchmarks/bench_controller.py [--quick | --profile]

Host time per step: a small C driver compiled with -O2 steps the controller over 1000 precomputed,
closed-loop-like input sets in a loop (no ctypes in the timed path). The Python reference steps
through the same inputs. The two are timed in alternating rounds, so that both see the same
machine (shared machines drift by tens of percent within a minute): the C figure is the median
over all rounds' repetitions (the minimum in brackets), the ratio the median of the rounds' ratios.
With valgrind installed, the instructions per step (callgrind, exact and repeatable: the measure
to compare code changes by). Then text/data/bss of the controller and model objects, for the
host (gcc -O2) and for Cortex-M4 (arm-none-eabi-gcc, float), with the state size and an estimate
of the stack depth of one step (-fstack-usage), and the project's targets.
"""

from __future__ import annotations

import argparse
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from mrmgen.codegen.folder import generate_folder
from mrmgen.codegen.render import c_array
from mrmgen.config import load, with_overrides
from mrmgen.runtime.build import TARGETS, compile_objects, compile_program, object_sizes
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.toolchain import STD

ROOT = Path(__file__).resolve().parents[1]
M4_CC, M4_FLAGS = TARGETS["cortex-m4"].cc, [STD, *TARGETS["cortex-m4"].cflags]  # as target-test and build
HOST_FLAGS = [STD, "-O2"]
NSETS = 1000

DRIVER = r"""
#define _POSIX_C_SOURCE 199309L   /* clock_gettime under -std=c99 */
#include <stdio.h>
#include <time.h>
#include "NAME_controller.h"
#define NJ UPPER_CTRL_N
#include "inputs.h"            /* NSETS input sets: IN_Q, IN_QD, IN_TC, IN_F */

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    static NAME_ctrl_state s;
    NAME_real tau[NJ];
    double acc = 0.0, t0;
    long k;
    int rep, bad = 0;
    NAME_ctrl_init(&s, IN_Q[0]);
    for (k = 0; k < WARM; ++k)                                /* warm up */
        bad |= NAME_ctrl_step(&s, IN_Q[k % NSETS], IN_QD[k % NSETS], IN_TC[k % NSETS], IN_F[k % NSETS], tau);
    printf("state %u\n", (unsigned)NAME_ctrl_state_size());
    for (rep = 0; rep < REPS; ++rep) {
        t0 = now();
        for (k = 0; k < STEPS; ++k) {
            bad |= NAME_ctrl_step(&s, IN_Q[k % NSETS], IN_QD[k % NSETS], IN_TC[k % NSETS], IN_F[k % NSETS], tau);
            acc += (double)tau[0];
        }
        printf("ns %.2f\n", (now() - t0) / STEPS * 1e9);
    }
    printf("status %d checksum %g\n", bad, acc);
    return 0;
}
"""


def chains(**controller):
    """The bundled example and a random 7-joint chain; `controller` overrides [controller] keys."""
    paper = with_overrides(load(ROOT / "examples" / "paper_2dof.toml"), {"controller": controller})
    rnd = random_chain(7, 0, sections={"controller": dict(controller)})
    return [
        ("2 joints (paper_2dof)", paper, np.array([0.4, 1.2])),
        ("7 joints (random_chain(7, 0))", rnd, np.linspace(0.3, -0.5, 7)),
    ]


def inputs(chain, q0, count=NSETS, seed=0):
    """Closed-loop-like inputs: smooth joint motion about q0, consistent rates, small forces."""
    rng = np.random.default_rng(seed)
    n, ts = chain.n, chain.controller.sample_period
    t = np.arange(count)[:, None] * ts * 10
    amp, fr, ph = rng.uniform(0.05, 0.2, n), rng.uniform(0.2, 1.0, n), rng.uniform(0, 6.3, n)
    q = q0 + amp * (np.sin(2 * np.pi * fr * t + ph) - np.sin(ph))
    qd = amp * 2 * np.pi * fr * np.cos(2 * np.pi * fr * t + ph)
    tau_c = 0.3 * np.sin(2 * np.pi * 0.5 * t + np.arange(n))
    force = 3.0 * np.sin(2 * np.pi * np.array([0.3, 0.5, 0.7]) * t + np.array([0.0, 1.0, 2.0]))
    f32 = lambda a: a.astype(np.float32).astype(float)  # noqa: E731
    return f32(q), f32(qd), f32(tau_c), f32(force)


def inputs_header(sig, real: str) -> str:
    def table(name, a):
        rows = ",\n".join(c_array(r, real) for r in a)
        return f"static const {real} {name}[NSETS][{a.shape[1]}] = {{\n{rows}\n}};\n"

    return f"#define NSETS {len(sig[0])}\n" + "".join(
        table(n, a) for n, a in zip(("IN_Q", "IN_QD", "IN_TC", "IN_F"), sig)
    )


class Drivers:
    """The timing drivers of one generated folder: its sources compiled once (with -fstack-usage,
    which changes no code, so the same objects give the host sizes), each driver only linked."""

    def __init__(self, folder: Path, chain, sig, precision: str):
        self.folder, self.work = folder, folder / "bench"
        self.work.mkdir(exist_ok=True)
        (self.work / "inputs.h").write_text(inputs_header(sig, precision))
        self.main = self.work / "bench_main.c"
        self.main.write_text(DRIVER.replace("UPPER", chain.name.upper()).replace("NAME", chain.name))
        self.sources = [f"{chain.name}_controller.c", f"{chain.name}_model.c"]
        self.objects = compile_objects(
            folder, folder / "host_obj", cflags=HOST_FLAGS + ["-fstack-usage"], sources=self.sources
        )

    def link(self, reps: int, steps: int, warm: int = 20000, tag: str = "bench") -> Path:
        return compile_program(
            self.folder,
            self.work / tag,
            self.main,
            sources=self.objects,
            cflags=HOST_FLAGS + [f"-I{self.work}", f"-DREPS={reps}", f"-DSTEPS={steps}", f"-DWARM={warm}"],
        )

    def _callgrind(self, steps: int, out_file: str) -> int:
        exe = self.link(1, steps, warm=0, tag=f"count{steps}")
        err = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out_file}", str(exe)],
            capture_output=True,
            text=True,
            check=True,
        ).stderr
        return int(re.search(r"Collected : (\d+)", err).group(1))

    def instructions_per_step(self) -> float | None:
        """Instructions of one step under callgrind: (count of 3000 steps - count of 1000) / 2000,
        which leaves out the program's start and the controller's init."""
        if not shutil.which("valgrind"):
            return None
        return (self._callgrind(3000, "/dev/null") - self._callgrind(1000, "/dev/null")) / 2000

    def profile(self) -> dict[str, float]:
        """Instructions per step by function (exclusive: what the function's own code executes;
        functions inlined into ctrl_step count as ctrl_step), by the same difference."""
        per: dict[str, float] = {}
        with tempfile.TemporaryDirectory() as tmp:
            for steps, sign in ((3000, 1), (1000, -1)):
                out_file = f"{tmp}/cg{steps}"
                self._callgrind(steps, out_file)
                text = subprocess.run(
                    ["callgrind_annotate", "--inclusive=no", "--threshold=100", out_file],
                    capture_output=True,
                    text=True,
                    check=True,
                ).stdout
                for count, where in re.findall(r"^\s*([\d,]+) \([^)]*\)\s+(\S+)", text, re.M):
                    if ":" in where:
                        fn = where.rsplit(":", 1)[1]
                        per[fn] = per.get(fn, 0.0) + sign * int(count.replace(",", "")) / 2000
        return {fn: v for fn, v in sorted(per.items(), key=lambda kv: -kv[1]) if v >= 1.0}


LIBM = {"exp", "expm1", "sin", "cos", "sincos", "tanh"}  # what the generated code calls


def _libm_base(fn: str) -> str:
    """glibc's names for a math function (exp@@GLIBC_2.29, __ieee754_exp_fma, __sinf_fma, ...) -> exp, sin"""
    base = re.sub(r"@@.*$", "", fn).removeprefix("__").removeprefix("ieee754_").removesuffix("_fma")
    return base[:-1] if base.endswith("f") and base[:-1] in LIBM else base


def print_profile(label: str, prof: dict[str, float]) -> None:
    libm = sum(v for fn, v in prof.items() if _libm_base(fn) in LIBM)
    print(f"Instructions per step by function, {label} (callgrind; functions inlined into ctrl_step count there)")
    print("| function | instructions/step |")
    print("| --- | ---: |")
    for fn, v in prof.items():
        print(f"| {fn} | {v:,.0f} |")
    print(f"| all of libm ({', '.join(sorted(LIBM))}) | {libm:,.0f} |")
    print()


def run_driver(exe: Path) -> tuple[list[float], int]:
    """ns per step of each repetition, and the state size."""
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    assert "status 0 " in out, out
    return (
        [float(x) for x in re.findall(r"^ns ([\d.]+)", out, re.M)],
        int(re.search(r"^state (\d+)", out, re.M).group(1)),
    )


def time_python(chain, sig, steps: int) -> float:
    """ns per step of the Python reference over the first `steps` inputs."""
    ref = ReferenceController(chain, sig[0][0])
    t0 = time.perf_counter()
    for k in range(steps):
        ref.step(sig[0][k], sig[1][k], sig[2][k], sig[3][k])
    return (time.perf_counter() - t0) / steps * 1e9


def sizes(objs: list[Path], size_tool: str, name: str) -> dict:
    """text/data/bss of the objects, and the stack estimate from their .su files."""
    rows = dict(zip((o.stem for o in objs), object_sizes(objs, size_tool)))
    return {"objects": rows, "stack": _stack_estimate(objs[0].parent, name)}


def measure(label: str, chain, q0, tmp: Path, precisions, rounds: int, reps: int, steps: int) -> list[tuple]:
    """(label, precision, C median ns, C min ns, Python median ns, median ratio, instructions, state
    bytes, drivers) per precision; C and the Python reference timed in alternating rounds."""
    sig = inputs(chain, q0)
    drivers, exes = {}, {}
    for prec in precisions:
        folder = tmp / f"{chain.name}_{chain.controller.ik_iterations}_{prec}"
        generate_folder(chain, folder, precision=prec)
        drivers[prec] = Drivers(folder, chain, sig, prec)
        exes[prec] = drivers[prec].link(reps, steps)
    ns, ratios, state, py = {p: [] for p in exes}, {p: [] for p in exes}, {}, []
    for _ in range(rounds):  # Python, then each C build, on the same machine state
        py.append(time_python(chain, sig, 300 if chain.n <= 3 else 150))
        for prec, exe in exes.items():
            got, state[prec] = run_driver(exe)
            ns[prec] += got
            ratios[prec].append(py[-1] / statistics.median(got))
    return [
        (
            label,
            prec,
            statistics.median(ns[prec]),
            min(ns[prec]),
            statistics.median(py),
            statistics.median(ratios[prec]),
            drivers[prec].instructions_per_step(),
            state[prec],
            drivers[prec],
        )
        for prec in exes
    ]


def _stack_estimate(outdir: Path, name: str) -> int:
    """ctrl_step's frame plus the deepest chain it can call: ik_step, a model wrapper, the CasADi
    entry point and its evaluation function (an upper bound: frames of inlined calls count twice)."""
    su = {}
    for f in outdir.glob("*.su"):
        for line in f.read_text().splitlines():
            loc, size, _ = line.rsplit(None, 2)
            su[loc.rsplit(":", 1)[-1]] = max(su.get(loc.rsplit(":", 1)[-1], 0), int(size))
    model = max((su.get(f"{name}_{fn}", 0) for fn in ("fk", "jacobian", "known_dynamics")), default=0)
    wrapper = max((v for k, v in su.items() if k.startswith("model_")), default=0)
    evals = max((v for k, v in su.items() if k.startswith("casadi_f")), default=0)
    return su.get(f"{name}_ctrl_step", 0) + su.get("ik_step", 0) + wrapper + model + evals


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument(
        "--profile",
        action="store_true",
        help="only the instructions per step by function of the 2-joint double step (valgrind)",
    )
    args = ap.parse_args(argv)
    if args.profile:
        label, chain, q0 = chains()[0]
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp) / chain.name
            generate_folder(chain, folder)
            print_profile(f"{label}, double", Drivers(folder, chain, inputs(chain, q0), "double").profile())
        return 0
    rounds, reps, steps = (3, 3, 20000) if args.quick else (5, 5, 100000)
    have_arm = shutil.which("arm-none-eabi-gcc") and shutil.which("arm-none-eabi-size")

    timing, size_rows = [], []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for label, chain, q0 in chains():
            rows = measure(label, chain, q0, tmp, ("double", "float"), rounds, reps, steps)
            timing += rows
            for _, prec, *_, state, drv in rows:
                host = sizes(drv.objects, "size", chain.name)
                size_rows.append((label, f"host x86-64 gcc -O2, {prec}", host, state))
                if prec == "float" and have_arm:
                    m4_objs = compile_objects(
                        drv.folder,
                        drv.folder / "m4_obj",
                        cc=M4_CC,
                        cflags=M4_FLAGS + ["-fstack-usage"],
                        sources=drv.sources,
                    )
                    size_rows.append(
                        (
                            label,
                            "Cortex-M4F arm-none-eabi-gcc -O2, float",
                            sizes(m4_objs, "arm-none-eabi-size", chain.name),
                            state,
                        )
                    )
        # the share of the inverse kinematics (with the default 2 iterations: 2 of the 4 model calls per step)
        ik0 = [
            row
            for label, chain, q0 in chains(ik_iterations=0)
            for row in measure(f"{label}, ik_iterations = 0", chain, q0, tmp, ("double",), rounds, reps, steps)
        ]

    print(
        f"Host time per step (C: median of repetitions [min]; Python: ReferenceController; {rounds} alternating rounds)"
    )
    print("| chain | precision | C ns/step | Python us/step | Python / C | instructions/step |")
    print("| --- | --- | ---: | ---: | ---: | ---: |")
    for label, prec, med, best, py, ratio, count, *_ in timing + ik0:
        ins = f"{count:,.0f}" if count is not None else "(no valgrind)"
        print(f"| {label} | {prec} | {med:.0f} [{best:.0f}] | {py / 1000:.0f} | {ratio:,.0f}x | {ins} |")
    print()
    print("Size (bytes) of the controller and model objects; RAM = data + bss + state + stack estimate")
    print(
        "| chain | target | controller text/data/bss | model text/data/bss | flash (text+data) | state | stack | RAM |"
    )
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, target, s, state in size_rows:
        ctl = next(v for k, v in s["objects"].items() if k.endswith("_controller"))
        mdl = next(v for k, v in s["objects"].items() if k.endswith("_model"))
        flash = ctl[0] + ctl[1] + mdl[0] + mdl[1]
        ram = ctl[1] + ctl[2] + mdl[1] + mdl[2] + state + s["stack"]
        print(
            f"| {label} | {target} | {'/'.join(map(str, ctl))} | {'/'.join(map(str, mdl))} | "
            f"{flash} | {state} | {s['stack']} | {ram} |"
        )
    print()
    t2 = [t for t in timing if t[0].startswith("2 joints")]
    m4 = [r for r in size_rows if r[0].startswith("2 joints") and "Cortex" in r[1]]
    checks = [(f"2 joints host < 1000 ns/step ({prec})", med < 1000) for _, prec, med, *_ in t2]
    checks += [
        (f"Python / C >= 1000 ({label.split(' (')[0]}, {prec})", ratio >= 1000)
        for label, prec, _, _, _, ratio, *_ in timing
    ]
    for _, _, s, state in m4:
        flash = sum(v[0] + v[1] for v in s["objects"].values())
        ram = sum(v[1] + v[2] for v in s["objects"].values()) + state + s["stack"]
        checks += [("2 joints Cortex-M4 flash < 16 KiB", flash < 16384), ("2 joints Cortex-M4 RAM < 2 KiB", ram < 2048)]
    for what, ok in checks:
        print(f"{'met ' if ok else 'MISS'}  {what}")
    if not have_arm:
        print("(arm-none-eabi-gcc not found: no Cortex-M4 figures)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
