"""`mrmgen tune` wall time (goal: a 7-joint arm tuned in under 2 minutes on 2 cores) and what it
found: per chain, the wall time (a fresh LocalCluster, its workers' imports and every
controller's compilation included), the workers' CPU seconds in the loops and in the
compilations, the configured gains' worst margin on the configured plant and the tuned gains'
worst margin over every plant, then each rung of the search.

The chains are random_chain(n, 0) of runtime/testdata/chains.py (bench_simulate.py's 7-joint arm
for n = 7), written to a configuration file as `mrmgen assemble` would.

    python benchmarks/bench_tune.py [--joints 7] [--budget 27] [--plants 9] [--duration 10]
                                    [--workers 2] [--config FILE]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from mrmgen.config import load
from mrmgen.expanded import expanded_toml
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.tuning.search import TuneOptions, tune


def one(config: Path, tmp: Path, args) -> dict:
    out = tmp / f"{config.stem}_tuned.toml"
    t0 = time.perf_counter()
    chain = load(config)
    r = tune(
        chain,
        out,
        args.budget,
        TuneOptions(
            plants=args.plants,
            duration=args.duration,
            workers=args.workers,
            log=lambda line: print(f"  {config.stem}: {line}", flush=True),
        ),
    )
    wall = time.perf_counter() - t0
    load(out)  # the file written is a configuration
    return {"chain": config.stem, "n": chain.n, "wall": wall, "result": r}


def main() -> None:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--joints", type=int, nargs="+", default=[7])
    ap.add_argument("--config", type=Path, nargs="*", default=[], help="configurations to tune as well")
    ap.add_argument("--budget", type=int, default=27)
    ap.add_argument("--plants", type=int, default=9)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-tune-") as d:
        tmp = Path(d)
        configs = list(args.config)
        for n in args.joints:
            path = tmp / f"random{n}.toml"
            path.write_text(expanded_toml(random_chain(n, 0, name=f"random{n}")))
            configs.append(path)
        for config in configs:
            rows.append(one(config, tmp, args))
    print(
        f"\nbudget {args.budget} gain sets, {args.plants} plants, {args.duration:g} s loops, {args.workers} workers\n"
    )
    print(
        "| chain | joints | wall s | loop CPU s | build CPU s | configured worst margin | tuned worst margin "
        "| accepted on every plant |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for row in rows:
        r = row["result"]
        print(
            f"| {row['chain']} | {row['n']} | {row['wall']:.1f} | {r.loop_cpu_s:.1f} | {r.build_cpu_s:.1f} "
            f"| {r.configured_score:.3g} | {r.score:.3g} | {'yes' if r.accepted else 'no'} |"
        )
    print(
        "\nwall s includes the cluster's start and its workers' imports; the CPU columns are the workers' own"
        " (a busy machine stretches the wall time, not them)"
    )
    for row in rows:
        r = row["result"]
        print(f"\n{row['chain']}: {r.gains}\n{r.table()}")


if __name__ == "__main__":
    main()
