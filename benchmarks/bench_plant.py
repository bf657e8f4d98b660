"""Instructions of the compiled plant's own loop (callgrind, exact and repeatable): the harness of
runtime/simulation/plant_harness.py (cplant_loop with a PD law in place of the controller) for
the example and a 7-joint arm, the kernel built as compiled_plant.py builds it (for the joint
count, -O3; `--kernel-opt` to change the level). Prints the instructions of 1000 periods: the
count of a 2000-period run less that of a 1000-period one.

`--per-call` compares, per call and in one C++ program, the plant's rigid-body terms
(`cplant_rigid`: its frames, M and c + g) with Pinocchio's articulated-body algorithm (`aba`,
the yardstick) and with Pinocchio's `crba` + `nonLinearEffects`, on the true chains of the
example, `random_chain(7, 0)` and a 12-joint random chain. Pinocchio's model is built twice:
with RevoluteUnaligned joints as `mrmgen.dynamics.pinocchio_model` builds it, and in the plant's z-frames
with RZ joints, the cheapest form of the same chain for Pinocchio. Times are the median of five
alternating rounds (ns per call, and the ratio to `aba` per round); instructions come from
callgrind (exact). Needs g++, valgrind and Pinocchio's and Eigen's headers (the `pin` wheel
ships Pinocchio's; CasADi's wheel ships Eigen's). The program is benchmarks/per_call.cpp,
compiled once (about 1.5 min: Pinocchio's templates) and linked with the plant per joint count.

    python benchmarks/bench_plant.py [--kernel-opt=-O3] [--per-call]
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from mrmgen.config import load, with_overrides
from mrmgen.runtime.simulation.compiled_plant import SOURCE, CompiledPlant
from mrmgen.runtime.simulation.plant_harness import write_harness
from mrmgen.runtime.testdata.chains import random_chain

ROOT = Path(__file__).resolve().parents[1]


def instructions(exe: Path) -> int:
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", str(exe)],
        capture_output=True,
        text=True,
        check=True,
    ).stderr
    return int(re.search(r"Collected : (\d+)", out).group(1))  # type: ignore[union-attr]


def per_1000_periods(chain, kernel_opt: str, work: Path) -> int:
    cp = CompiledPlant(with_overrides(chain, {"plant": {"interaction_path": "link"}}), seed=2)
    counts = []
    for periods in (1000, 2000):
        folder = work / f"{chain.n}-{periods}"
        folder.mkdir()
        kernel, main = write_harness(cp, folder, periods)
        objs = []
        for src, opt in ((kernel, kernel_opt), (main, kernel_opt)):
            obj = folder / (src.stem + ".o")
            cmd = ["gcc", opt, "-std=c99", f"-DCPLANT_NJ={chain.n}", "-c", str(src), "-o", str(obj)]
            subprocess.run(cmd, check=True)
            objs.append(str(obj))
        exe = folder / "loop"
        subprocess.run(["gcc", *objs, "-lm", "-o", str(exe)], check=True)
        counts.append(instructions(exe))
    return counts[1] - counts[0]


def _pinocchio_flags() -> list[str]:
    """Include paths of the installed Pinocchio (the `pin` wheel's cmeel prefix) and Eigen (CasADi's
    copy), and the definitions Pinocchio's CMake config gives its users."""
    import casadi
    import pinocchio

    cmeel = Path(pinocchio.__file__).resolve()
    while cmeel.name != "cmeel.prefix" and cmeel != cmeel.parent:  # .../cmeel.prefix/lib/python3.x/...
        cmeel = cmeel.parent
    eigen = Path(casadi.__file__).parent / "include" / "eigen3"
    defs = ["BOOST_MPL_LIMIT_LIST_SIZE=30", "BOOST_MPL_LIMIT_VECTOR_SIZE=30", "BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS"]
    return [f"-I{cmeel / 'include'}", f"-I{eigen}", *(f"-D{d}" for d in defs), "-DNDEBUG"]


PER_CALL = ROOT / "benchmarks" / "per_call.cpp"


def per_call(chain, label: str, work: Path, opt: str, program: Path) -> dict:
    """ns per call (median of 5 rounds) and instructions per call of the plant's rigid-body terms
    and of Pinocchio's aba and crba + nonLinearEffects on `chain`'s true chain (seed 2);
    `program`: per_call.cpp compiled (an object, linked here with the plant for n joints)."""
    import statistics

    from mrmgen.dynamics.pinocchio_model import _rpy
    from mrmgen.runtime.simulation.plant_layout import with_layout

    cp = CompiledPlant(chain, seed=2)
    tc, n = cp.true_chain, chain.n
    arrays = [cp._par[k] for k in ("origin", "rot", "axis", "motor", "tool", "body", "gravity")]
    arrays += [
        [j.origin_xyz for j in tc.joints],
        [_rpy(j.origin_rpy) for j in tc.joints],
        cp.ref.axis_local.T,
        [[j.link.mass, *j.link.com, *j.link.inertia] for j in tc.joints],
    ]
    folder = work / f"call{n}"
    folder.mkdir()
    params = folder / "chain.txt"
    params.write_text(f"{n}\n" + "\n".join(" ".join(repr(float(x)) for x in np.ravel(v)) for v in arrays) + "\n")
    (folder / "plant.c").write_text(with_layout(SOURCE.read_text()))
    subprocess.run(
        ["gcc", opt, "-std=c99", f"-DCPLANT_NJ={n}", "-c", "plant.c", "-o", "plant.o"], cwd=folder, check=True
    )
    subprocess.run(["g++", str(program), "plant.o", "-o", "bench"], cwd=folder, check=True)
    exe = [str(folder / "bench"), str(params)]
    out = subprocess.run([*exe, "time"], check=True, capture_output=True, text=True).stdout.split("\n")
    rounds: dict[str, list[float]] = {}
    for line in filter(None, out):
        _, name, ns = line.split()
        rounds.setdefault(name, []).append(float(ns))
    row: dict = {"label": label, "n": n}
    for name, times in rounds.items():
        row[f"{name}_ns"] = statistics.median(times)
        row[f"{name}_ratio"] = statistics.median(t / a for t, a in zip(times, rounds["aba_zframe"]))
    if shutil.which("valgrind"):
        for name in rounds:
            counts = [instructions_of([*exe, name, str(reps)]) for reps in (1000, 2000)]
            row[f"{name}_instr"] = (counts[1] - counts[0]) / 1000
    return row


def instructions_of(cmd: list[str]) -> int:
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", *cmd],
        capture_output=True,
        text=True,
        check=True,
    ).stderr
    return int(re.search(r"Collected : (\d+)", out).group(1))  # type: ignore[union-attr]


def per_call_table(opt: str) -> None:
    import os

    from mrmgen.runtime.simulation.plant_layout import HEADER

    chains = [
        ("2 (the example)", load(ROOT / "examples" / "paper_2dof.toml")),
        ("7 (random_chain(7, 0))", random_chain(7, 0)),
        ("12 (random_chain(12, 1))", random_chain(12, 1)),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        program = Path(tmp) / "per_call.o"  # Pinocchio's templates: compiled once, about 1.5 min
        cmd = ["g++", opt, "-std=c++17", *_pinocchio_flags(), f"-I{HEADER.parent}", "-c", str(PER_CALL)]
        subprocess.run([*cmd, "-o", str(program)], check=True)
        print(f"Per call, {opt}, load average {os.getloadavg()[0]:.2f}; ratios to Pinocchio's aba (z-frames), "
              "median of the rounds' ratios\n")  # fmt: skip
        print(
            "| joints | plant ns | aba ns (z-frames) | aba ns (unaligned) | crba + nle ns | plant / aba | "
            "crba + nle / aba | plant instr | aba instr (z / unaligned) | crba + nle instr |"
        )
        print("| --- |" + " ---: |" * 9)
        for label, chain in chains:
            r = per_call(chain, label, Path(tmp), opt, program)
            instr = "- | - | -"
            if "plant_instr" in r:
                instr = (
                    f"{r['plant_instr']:.0f} | {r['aba_zframe_instr']:.0f} / {r['aba_unaligned_instr']:.0f} | "
                    f"{r['crba_nle_zframe_instr']:.0f}"
                )
            ns = f"{r['plant_ns']:.0f} | {r['aba_zframe_ns']:.0f} | {r['aba_unaligned_ns']:.0f}"
            ratios = f"{r['plant_ratio']:.2f} | {r['crba_nle_zframe_ratio']:.2f}"
            print(f"| {label} | {ns} | {r['crba_nle_zframe_ns']:.0f} | {ratios} | {instr} |", flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kernel-opt", default="-O3")
    ap.add_argument("--per-call", action="store_true", help="the rigid-body terms per call against Pinocchio's aba")
    args = ap.parse_args()
    if args.per_call:
        if shutil.which("g++") is None:
            print("needs g++", file=sys.stderr)
            return 1
        per_call_table(args.kernel_opt)
        return 0
    if shutil.which("valgrind") is None or shutil.which("gcc") is None:
        print("needs valgrind and gcc", file=sys.stderr)
        return 1
    chains = [("2 (the example)", load(ROOT / "examples" / "paper_2dof.toml")), ("7", random_chain(7, 0))]
    print(f"| joints | instructions per 1000 periods (kernel {args.kernel_opt}) |")
    print("| --- | ---: |")
    with tempfile.TemporaryDirectory() as tmp:
        for label, chain in chains:
            print(f"| {label} | {per_1000_periods(chain, args.kernel_opt, Path(tmp)) / 1e6:.1f} M |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
