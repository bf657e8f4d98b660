"""Size and compile time of the generated controller against the number of intention rules (the
product of the label counts of force_centres, position_offsets and velocity_centres): the
measurement behind options.MAX_INTENTION_RULES (docs/limits.md). Rules beyond the bound are
generated here with the load's bound lifted.

    python benchmarks/bench_rules.py [--labels 3 6 10 15] [--cc gcc]
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import time
from pathlib import Path
from unittest import mock

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import from_dict


def main() -> None:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--labels", type=int, nargs="+", default=[3, 6, 10, 15])
    ap.add_argument("--cc", default="gcc")
    a = ap.parse_args()
    print("| labels per input | rules per axis | controller.c (kB) | generate (s) | cc -O2 -c (s) |")
    print("| --- | --- | --- | --- | --- |")
    for m in a.labels:
        data = {
            "robot": {"name": "arm"},
            "joints": [{"name": "j1", "axis": [0, 0, 1], "rotor_inertia": 5e-5, "gear_ratio": 100}],
            "tool": {"origin_xyz": [0.3, 0.0, 0.0]},
            "intention": {
                k: [0.05 * (i - (m - 1) / 2) for i in range(m)]
                for k in ("force_centres", "position_offsets", "velocity_centres")
            },
        }
        with mock.patch("mrmgen.soundness.MAX_INTENTION_RULES", 10**9):
            chain = from_dict(data)
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            folder = generate_folder(chain, Path(tmp) / "g").path
            t1 = time.perf_counter()
            src = folder / "arm_controller.c"
            subprocess.run([a.cc, "-std=c99", "-O2", "-c", str(src), "-o", str(Path(tmp) / "c.o")], check=True)
            t2 = time.perf_counter()
            print(f"| {m} | {m**3} | {src.stat().st_size / 1e3:.0f} | {t1 - t0:.1f} | {t2 - t1:.1f} |", flush=True)


if __name__ == "__main__":
    main()
