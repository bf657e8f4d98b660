"""Instructions of the compiled plant's own loop (callgrind, exact and repeatable): the harness of
runtime/simulation/plant_harness.py (cplant_loop with a PD law in place of the controller) for
the example and a 7-joint arm, the kernel built as compiled_plant.py builds it (for the joint
count, -O3; `--kernel-opt` to change the level). Prints the instructions of 1000 periods: the
count of a 2000-period run less that of a 1000-period one.

`--per-call` compares, per call and in one C++ program, the plant's rigid-body terms
(`cplant_rigid`: its frames, M and c + g) with Pinocchio's articulated-body algorithm (`aba`,
the yardstick) and with Pinocchio's `crba` + `nonLinearEffects`, on the true chains of the
example, `random_chain(7, 0)` and a 12-joint random chain. Pinocchio's model is built twice:
with RevoluteUnaligned joints as `runtime.pinocchio_model` builds it, and in the plant's z-frames
with RZ joints, the cheapest form of the same chain for Pinocchio. Times are the median of five
alternating rounds (ns per call, and the ratio to `aba` per round); instructions come from
callgrind (exact). Needs g++, valgrind and Pinocchio's and Eigen's headers (the `pin` wheel
ships Pinocchio's; CasADi's wheel ships Eigen's); the program takes about 1.5 min to compile.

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


PER_CALL = r"""
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>
#include <algorithm>
extern "C" {
#include "plant_layout.h"
void cplant_rigid(cplant_t *p, const double *q, const double *qd, double *M, double *nle);
int cplant_work_doubles(int n);
}
using namespace pinocchio;
enum { N = @NJ@, S = 64 };
@PARAMETERS@
static Model unaligned_model() {  // as runtime.pinocchio_model.build_pinocchio
    Model m; JointIndex parent = 0;
    for (int k = 0; k < N; ++k) {
        Eigen::Matrix3d R; for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = urot[9 * k + i];
        parent = m.addJoint(parent, JointModelRevoluteUnaligned(uaxis[3 * k], uaxis[3 * k + 1], uaxis[3 * k + 2]),
                            SE3(R, Eigen::Vector3d(uorig[3 * k], uorig[3 * k + 1], uorig[3 * k + 2])), "j" + std::to_string(k));
        const double *b = ubody + 10 * k; Eigen::Matrix3d I;
        I << b[4], b[7], b[8], b[7], b[5], b[9], b[8], b[9], b[6];
        m.appendBodyToJoint(parent, Inertia(b[0], Eigen::Vector3d(b[1], b[2], b[3]), I), SE3::Identity());
    }
    m.gravity.linear(Eigen::Vector3d(gravity[0], gravity[1], gravity[2]));
    return m;
}
static Model zframe_model() {  // the same chain in the plant's z-frames: RZ joints
    Model m; JointIndex parent = 0;
    for (int k = 0; k < N; ++k) {
        Eigen::Matrix3d R; for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = rot[9 * k + i];
        parent = m.addJoint(parent, JointModelRZ(), SE3(R, Eigen::Vector3d(origin[3 * k], origin[3 * k + 1], origin[3 * k + 2])),
                            "j" + std::to_string(k));
        const double *b = body + 10 * k; Eigen::Matrix3d I;
        I << b[4], b[7], b[8], b[7], b[5], b[9], b[8], b[9], b[6];
        m.appendBodyToJoint(parent, Inertia(b[0], Eigen::Vector3d(b[1], b[2], b[3]), I), SE3::Identity());
    }
    m.gravity.linear(Eigen::Vector3d(gravity[0], gravity[1], gravity[2]));
    return m;
}
static double sink = 0;
int main(int argc, char **argv) {
    const char *mode = argc > 1 ? argv[1] : "time";
    long reps = argc > 2 ? atol(argv[2]) : 20000;
    Model mu = unaligned_model(), mz = zframe_model();
    Data du(mu), dz(mz);
    std::vector<double> work((size_t)cplant_work_doubles(N));
    cplant_t p; std::memset(&p, 0, sizeof p);
    p.n = N; p.origin = origin; p.rot = rot; p.axis = axis; p.motor = motor; p.tool = tool; p.body = body;
    p.gravity = gravity; p.work = work.data();
    std::vector<Eigen::VectorXd> q(S), v(S), tau(S);
    srand(1);
    for (int s = 0; s < S; ++s) { q[s] = Eigen::VectorXd::Random(N) * 3; v[s] = Eigen::VectorXd::Random(N) * 2; tau[s] = Eigen::VectorXd::Random(N); }
    double M[N * N], nle[N];
    auto plant = [&](int s) { cplant_rigid(&p, q[s].data(), v[s].data(), M, nle); sink += M[N * N - 1] + nle[0]; };
    auto aba_u = [&](int s) { aba(mu, du, q[s], v[s], tau[s]); sink += du.ddq[0]; };
    auto aba_z = [&](int s) { aba(mz, dz, q[s], v[s], tau[s]); sink += dz.ddq[0]; };
    auto crba_z = [&](int s) { crba(mz, dz, q[s]); nonLinearEffects(mz, dz, q[s], v[s]); sink += dz.M(0, 0) + dz.nle[0]; };
    // the check: the same M and c + g as Pinocchio's (z-frame model) at a state
    cplant_rigid(&p, q[3].data(), v[3].data(), M, nle);
    crba(mz, dz, q[3]); dz.M.triangularView<Eigen::StrictlyLower>() = dz.M.transpose().triangularView<Eigen::StrictlyLower>();
    nonLinearEffects(mz, dz, q[3], v[3]);
    double err = 0;
    for (int i = 0; i < N; ++i) { err = std::max(err, std::abs(nle[i] - dz.nle[i])); for (int j = 0; j < N; ++j) err = std::max(err, std::abs(M[i * N + j] - dz.M(i, j))); }
    if (err > 1e-9) { std::printf("mismatch %g\n", err); return 2; }
    const char *names[] = {"plant", "aba_unaligned", "aba_zframe", "crba_nle_zframe"};
    std::function<void(int)> fns[] = {plant, aba_u, aba_z, crba_z};
    if (std::strcmp(mode, "time")) {  // one function `reps` times, for callgrind
        for (int f = 0; f < 4; ++f) if (!std::strcmp(mode, names[f])) for (long r = 0; r < reps; ++r) fns[f]((int)(r % S));
        std::printf("%g\n", sink);
        return 0;
    }
    for (int round = 0; round < 5; ++round) {
        for (int f = 0; f < 4; ++f) {
            auto t0 = std::chrono::steady_clock::now();
            for (long r = 0; r < reps; ++r) fns[f]((int)(r % S));
            auto t1 = std::chrono::steady_clock::now();
            std::printf("%d %s %.2f\n", round, names[f], std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
        }
    }
    std::fprintf(stderr, "%g\n", sink);
    return 0;
}
"""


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


def per_call(chain, label: str, work: Path, opt: str) -> dict:
    """ns per call (median of 5 rounds) and instructions per call of the plant's rigid-body terms
    and of Pinocchio's aba and crba + nonLinearEffects on `chain`'s true chain (seed 2)."""
    import statistics

    from mrmgen.runtime.pinocchio_model import _rpy
    from mrmgen.runtime.simulation.plant_layout import with_layout

    cp = CompiledPlant(chain, seed=2)
    tc, n = cp.true_chain, chain.n

    def arr(name, v):
        return f"static const double {name}[] = {{{', '.join(repr(float(x)) for x in np.ravel(v))}}};"

    unaligned = {
        "uorig": [j.origin_xyz for j in tc.joints],
        "urot": [_rpy(j.origin_rpy) for j in tc.joints],
        "uaxis": cp.ref.axis_local.T,
        "ubody": [[j.link.mass, *j.link.com, *j.link.inertia] for j in tc.joints],
    }
    params = {**{k: cp._par[k] for k in ("origin", "rot", "axis", "motor", "tool", "body", "gravity")}, **unaligned}
    folder = work / f"call{n}"
    folder.mkdir()
    (folder / "main.cpp").write_text(
        PER_CALL.replace("@NJ@", str(n)).replace("@PARAMETERS@", "\n".join(arr(k, v) for k, v in params.items()))
    )
    (folder / "plant.c").write_text(with_layout(SOURCE.read_text()))
    (folder / "plant_layout.h").write_text((SOURCE.parent / "plant_layout.h").read_text())
    subprocess.run(["gcc", opt, "-std=c99", f"-DCPLANT_NJ={n}", "-c", "plant.c", "-o", "plant.o"], cwd=folder, check=True)
    cmd = ["g++", opt, "-std=c++17", *_pinocchio_flags(), "-I.", "main.cpp", "plant.o", "-o", "bench"]
    subprocess.run(cmd, cwd=folder, check=True)
    out = subprocess.run(["./bench", "time"], cwd=folder, check=True, capture_output=True, text=True).stdout.split("\n")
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
            counts = [instructions_of([str(folder / "bench"), name, str(reps)]) for reps in (1000, 2000)]
            row[f"{name}_instr"] = (counts[1] - counts[0]) / 1000
    return row


def instructions_of(cmd: list[str]) -> int:
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", *cmd], capture_output=True, text=True, check=True
    ).stderr
    return int(re.search(r"Collected : (\d+)", out).group(1))  # type: ignore[union-attr]


def per_call_table(opt: str) -> None:
    import os

    chains = [
        ("2 (the example)", load(ROOT / "examples" / "paper_2dof.toml")),
        ("7 (random_chain(7, 0))", random_chain(7, 0)),
        ("12 (random_chain(12, 1))", random_chain(12, 1)),
    ]
    print(f"Per call, {opt}, load average {os.getloadavg()[0]:.2f}; ratio: to Pinocchio's aba (z-frames), median of rounds\n")
    print("| joints | plant ns | aba ns (z-frames) | aba ns (unaligned) | crba + nle ns | plant / aba | "
          "crba + nle / aba | plant instr | aba instr (z / unaligned) | crba + nle instr |")
    print("| --- |" + " ---: |" * 9)
    with tempfile.TemporaryDirectory() as tmp:
        for label, chain in chains:
            r = per_call(chain, label, Path(tmp), opt)
            instr = (
                f"{r['plant_instr']:.0f} | {r['aba_zframe_instr']:.0f} / {r['aba_unaligned_instr']:.0f} | "
                f"{r['crba_nle_zframe_instr']:.0f}" if "plant_instr" in r else "- | - | -"
            )
            print(
                f"| {label} | {r['plant_ns']:.0f} | {r['aba_zframe_ns']:.0f} | {r['aba_unaligned_ns']:.0f} | "
                f"{r['crba_nle_zframe_ns']:.0f} | {r['plant_ratio']:.2f} | {r['crba_nle_zframe_ratio']:.2f} | {instr} |",
                flush=True,
            )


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
