"""What each part of the controller does: the full controller and each part of the law switched
off alone (`mrmgen simulate --without PART`), over three seeds, on the bundled example and its
uncertain variant; prints one markdown table per configuration (docs/explanation/ablation.md).

    python benchmarks/ablation.py [--config FILE ...] [--seeds 0 1 2] [--duration 30]
                                  [--controller c|python] [--intention KEY=VALUE ...]

`--intention rate=8 velocity_width=0.5` runs every variant with those [intention] values (e.g. to
compare proposed defaults with the configured ones).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mrmgen.runtime.simulation.ablation import SEEDS, ablation, ablation_table

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [ROOT / "examples" / "paper_2dof.toml", ROOT / "examples" / "paper_2dof_uncertain.toml"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", action="append", default=None, help="a configuration (repeatable)")
    ap.add_argument("--seeds", type=int, nargs="+", default=list(SEEDS))
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--controller", choices=("c", "python"), default="c")
    ap.add_argument("--intention", nargs="*", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    overrides = {"intention": {k: float(v) for k, v in (kv.split("=", 1) for kv in args.intention)}}
    for config in args.config or CONFIGS:
        rows = ablation(
            config,
            seeds=args.seeds,
            controller=args.controller,
            duration=args.duration,
            overrides=overrides if args.intention else None,
        )
        print(f"### {Path(config).name}, seeds {', '.join(map(str, args.seeds))}\n")
        print(ablation_table(rows) + "\n", flush=True)


if __name__ == "__main__":
    main()
