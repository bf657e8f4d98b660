"""Instructions of the compiled plant's own loop (callgrind, exact and repeatable): the harness of
runtime/simulation/plant_harness.py (cplant_loop with a PD law in place of the controller) for
the example and a 7-joint arm, the kernel built as compiled_plant.py builds it (for the joint
count, -O3; `--kernel-opt` to change the level) and ADAM's function at -O2. Prints the
instructions of 1000 periods: the count of a 2000-period run less that of a 1000-period one.

    python benchmarks/bench_plant.py [--kernel-opt=-O3]
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from mrmgen.config import load, with_overrides
from mrmgen.runtime.simulation.compiled_plant import CompiledPlant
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
        kernel, rigid, main = write_harness(cp, folder, periods)
        objs = []
        for src, opt in ((kernel, kernel_opt), (rigid, "-O2"), (main, kernel_opt)):
            obj = folder / (src.stem + ".o")
            cmd = ["gcc", opt, "-std=c99", f"-DCPLANT_NJ={chain.n}", "-c", str(src), "-o", str(obj)]
            subprocess.run(cmd, check=True)
            objs.append(str(obj))
        exe = folder / "loop"
        subprocess.run(["gcc", *objs, "-lm", "-o", str(exe)], check=True)
        counts.append(instructions(exe))
    return counts[1] - counts[0]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kernel-opt", default="-O3")
    args = ap.parse_args()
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
