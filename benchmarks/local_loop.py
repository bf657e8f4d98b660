"""The real loop linearised at the states one run reaches, beside the design's map.

Where the prediction and the loop part: the real sampled loop (reference controller and the
simulation's plant) linearised by central differences at the states one run reaches
(runtime/validation/loop_jacobian.py), beside the design's map at the same posture (W2 at Table
I's W2_0, W2 at zero, and W2 at W2_0 exp(-lambda sigma t), where the sigma modification has
taken the start's weights by then). docs/design.md keeps what it showed.

    python benchmarks/local_loop.py CONFIG [--keep-gains] [--set KEY=VALUE ...] --at 0,2,5 [--reset w1,w2]

--keep-gains writes the file's designed gains as given before --set, as bench_prediction.py
builds its configurations (a changed T_s then keeps the gains instead of the rule following it).

--reset puts the learned weights back to the start's at each time before the map is taken
(w1: the intention estimate's W1 uniform; w2: Table I's W2_0), to tell which learned part makes
the difference. A row whose |qd| is near plant.sign_epsilon is the friction relay's map.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np


def main(argv: list[str] | None = None) -> int:
    from mrmgen.config import load, with_overrides
    from mrmgen.design import ensure_designed
    from mrmgen.design.loop import Gains, linear_loop
    from mrmgen.design.stability import Analysis, radius
    from mrmgen.overrides import as_overrides, parse_assignment
    from mrmgen.runtime.validation.loop_jacobian import local_loops

    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("config")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--at", required=True, help="times of the run, s, comma separated")
    ap.add_argument("--reset", default="", help="w1, w2 or w1,w2")
    ap.add_argument("--keep-gains", action="store_true", help="the file's designed gains written as given")
    args = ap.parse_args(argv)
    chain = load(args.config)
    if args.keep_gains:
        from mrmgen.design import design

        chain = with_overrides(chain, design(chain).as_written())
    if args.set:
        chain = with_overrides(chain, as_overrides(dict(parse_assignment(a, "--set") for a in args.set)))
    chain = ensure_designed(chain)
    times = sorted(float(x) for x in args.at.split(","))
    reset = tuple(p for p in args.reset.split(",") if p)
    c = chain.controller
    decay = np.array(c.adaptation_gain, float) * np.array(c.sigma, float)
    gains = Gains.of(chain)
    head = ["t (s)", "real loop's radius", "its mode", "max abs(qd) (rad/s)"]
    head += ["design, W2_0", "design, 0", "design, W2_0 exp(-lambda sigma t)"]
    print("| " + " | ".join(head) + " |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    locs = local_loops(chain, times, reset)
    a = Analysis(chain, [loc.posture for loc in locs])  # one Pinocchio model for every row
    for k, loc in enumerate(locs):
        sp = a.plant(k, gains.ts)
        design = [radius(linear_loop(sp, gains.with_(fuzzy_slope=s))) for s in (1.0, 0.0, np.exp(-decay * loc.t))]
        mode = ", ".join(f"{name} {v:.2f}" for name, v in loc.mode(4))
        print(
            f"| {loc.t:.3f} | {loc.radius:.6f} | {mode} | {np.max(np.abs(loc.velocity)):.3g} | "
            + " | ".join(f"{r:.6f}" for r in design)
            + " |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
