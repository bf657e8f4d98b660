"""Speed of the design stage (target: under 2 s for a 7-joint arm on this machine) and of loading a
configuration (target: under 50 ms for a 7-joint file, neither Pinocchio nor SciPy imported).

For random chains of 2, 3 and 7 joints and the bundled examples: in a new process each, the
seconds to load the file (interpreter start-up apart: measured against `import mrmgen.config`
alone in the same kind of process) and whether Pinocchio or SciPy was imported; then, in this
process, the design's parts one by one with a fresh memo: the rule and its prediction, the
search where it ran, the feasibility, and the whole `design()` (best of `--repeats`).

    python benchmarks/bench_design.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

LOAD = """
import sys, time
t0 = time.perf_counter()
from mrmgen.config import load
t1 = time.perf_counter()
load(sys.argv[1])
t2 = time.perf_counter()
import json
print(json.dumps({"import": t1 - t0, "load": t2 - t1,
                  "pinocchio": "pinocchio" in sys.modules, "scipy": "scipy" in sys.modules}))
"""


def load_in_new_process(path: Path) -> dict:
    out = subprocess.run([sys.executable, "-c", LOAD, str(path)], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def timed_design(chain, repeats: int) -> dict:
    """Best-of-`repeats` seconds of each part of the design, memo cleared each time."""
    import mrmgen.design as d
    from mrmgen.design import feasibility
    from mrmgen.dynamics.pinocchio_model import build_pinocchio

    best: dict[str, float] = {}
    searched = False
    for _ in range(repeats):
        d._GAIN_MEMO.clear()
        t0 = time.perf_counter()
        pc = build_pinocchio(chain)
        t1 = time.perf_counter()
        g = d._gain_design(chain, pc, search=True)
        t2 = time.perf_counter()
        out = d.design(chain)  # the gains memoised: the rest of design()
        t3 = time.perf_counter()
        feasibility.check(out.designed, pc)
        t4 = time.perf_counter()
        d._GAIN_MEMO.clear()
        t5 = time.perf_counter()
        d.design(chain)
        t6 = time.perf_counter()
        searched = g.searched
        for k, v in (("model", t1 - t0), ("gains", t2 - t1), ("rest", t3 - t2), ("feasibility", t4 - t3),
                     ("design", t6 - t5)):  # fmt: skip
            best[k] = min(best.get(k, float("inf")), v)
    best["searched"] = searched
    return best


def main(argv: list[str] | None = None) -> int:
    import tomlkit

    from mrmgen.config import load
    from mrmgen.runtime.testdata.chains import random_config

    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="mrmgen-design-"))
    files = []
    for n in (2, 3, 7):
        path = tmp / f"random{n}.toml"
        path.write_text(tomlkit.dumps(random_config(n, n, name=f"rnd{n}")))
        files.append((f"random {n}", path))
    files += [(p.stem, p) for p in sorted((ROOT / "examples").glob("*.toml"))]
    print("| configuration | joints | load (ms) | Pinocchio / SciPy loaded | model (s) | rule + prediction"
          " + search (s) | searched | feasibility (s) | design() (s) |")  # fmt: skip
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    worst = 0.0
    for label, path in files:
        ld = load_in_new_process(path)
        chain = load(path)
        t = timed_design(chain, args.repeats)
        if chain.n == 7:
            worst = max(worst, t["design"])
        libs = "/".join("yes" if ld[k] else "no" for k in ("pinocchio", "scipy"))
        print(
            f"| {label} | {chain.n} | {1e3 * ld['load']:.1f} | {libs} | {t['model']:.3f} | {t['gains']:.3f} | "
            f"{'yes' if t['searched'] else 'no'} | {t['feasibility']:.3f} | {t['design']:.3f} |",
            flush=True,
        )
    print(f"\n7 joints: design() {worst:.2f} s (target < 2 s)")
    return 0 if worst < 2.0 else 1


if __name__ == "__main__":
    sys.exit(main())
