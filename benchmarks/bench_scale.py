"""Where generation, verification and simulation stop being reasonable as the chain grows: the
measurement behind the bound on the number of joints (options.MAX_JOINTS, docs/limits.md).

For random chains of n joints: seconds to derive + generate, to verify (`--samples` states per
function), and to simulate `--duration` seconds closed loop with the C controller.

    python benchmarks/bench_scale.py [--joints 8 16 32 48 64] [--samples 20] [--duration 0.05]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from mrmgen.codegen.folder import generate_folder
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.verify import verify_chain


def main() -> None:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--joints", type=int, nargs="+", default=[8, 16, 32, 48, 64])
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--duration", type=float, default=0.05)
    a = ap.parse_args()
    print(f"| n | generate (s) | verify --samples {a.samples} (s) | simulate {a.duration:g} s (s) |")
    print("| --- | --- | --- | --- |")
    for n in a.joints:
        chain = random_chain(n, seed=1)
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            generate_folder(chain, Path(tmp) / "gen")
            t1 = time.perf_counter()
            verify_chain(chain, samples=a.samples, seed=0)
            t2 = time.perf_counter()
            simulate(chain, Path(tmp) / "sim", controller="c", duration=a.duration, progress=False, figures=False)
            t3 = time.perf_counter()
        print(f"| {n} | {t1 - t0:.1f} | {t2 - t1:.1f} | {t3 - t2:.1f} |", flush=True)


if __name__ == "__main__":
    main()
