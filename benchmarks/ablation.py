"""Evidence that each part matters: the bundled scenario with adaptation off
(W2 frozen), with intention estimation off (the robot holds its start), with the plant
perturbations raised (simulate.RAISED_PLANT) and with a nominal plant; prints markdown tables.

    python benchmarks/ablation.py [--config examples/paper_2dof.toml] [--controller c|python]
                                  [--duration 30] [--seed 0] [--intention KEY=VALUE ...]

`--intention rate=8 velocity_width=0.5` runs every variant with those [intention] values too
(e.g. to compare proposed defaults with the configured ones).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mrmgen.runtime.simulation.ablation import ablation

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "examples" / "paper_2dof.toml"))
    ap.add_argument("--controller", choices=("c", "python"), default="c")
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--intention", nargs="*", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    print("### as configured\n")
    print(ablation(args.config, controller=args.controller, duration=args.duration, seed=args.seed)[1])
    if args.intention:
        values = {k: float(v) for k, v in (kv.split("=", 1) for kv in args.intention)}
        print(f"\n### with [intention] {values}\n")
        print(
            ablation(
                args.config,
                controller=args.controller,
                duration=args.duration,
                seed=args.seed,
                overrides={"intention": values},
            )[1]
        )


if __name__ == "__main__":
    main()
