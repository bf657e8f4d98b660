"""Processor in the loop against the host: wall time of `simulate --controller target` and how
close its metrics come to `--controller c` of the same precision on the host.

Per target and precision: the wall time of the whole run (generate, build, emulator start and
the loop; no figures), the target's cost per step against T_s, and the largest relative
difference of any metric from the host-compiled controller's, with the verdicts of both.

With `--layout modules` every node of the module layout runs on its own emulator (the head and
each module: three for the example), over CAN FD with BUS's latency, jitter, losses and drift, and
the host run is the host-compiled nodes over the same bus; the cost is per node.

    python benchmarks/bench_pil.py [--target cortex-m4] [--precision float] [--duration 30]
    python benchmarks/bench_pil.py --layout modules --target cortex-m4 --precision float double
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from mrmgen.config import load, with_overrides
from mrmgen.runtime.pil import metric_numbers
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.targets import DEFAULT_TARGET, TARGETS

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_2dof.toml"
BUS = {"kind": "can-fd", "latency_s": 0.001, "jitter_s": 0.0002, "loss": 0.01, "drift_ppm": 100.0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", nargs="+", choices=list(TARGETS), default=[DEFAULT_TARGET])
    ap.add_argument("--precision", nargs="+", choices=("float", "double"), default=["float"])
    ap.add_argument("--duration", type=float, default=30.0, help="simulated seconds")
    ap.add_argument("--layout", choices=("central", "modules"), default="central")
    args = ap.parse_args()
    config = load(EXAMPLE)
    if args.layout == "modules":
        config = with_overrides(config, {"controller": {"layout": "modules"}, "bus": BUS})
    for precision in args.precision:
        t0 = time.perf_counter()
        host = simulate(config, controller="c", precision=precision, duration=args.duration, progress=False)
        print(f"host c ({precision}), {args.duration:g} s: {time.perf_counter() - t0:.1f} s wall", flush=True)
        for name in args.target:
            t0 = time.perf_counter()
            pil = simulate(
                config,
                controller="target",
                target=name,
                precision=precision,
                duration=args.duration,
                progress=False,
            )
            wall = time.perf_counter() - t0
            a, b = metric_numbers(host), metric_numbers(pil)
            rel = {k: abs(b[k] - a[k]) / max(abs(a[k]), 1e-300) for k in a if a[k] != b[k]}
            worst = max(rel, key=rel.__getitem__) if rel else None
            c = pil["target"]
            same = {k: v["passed"] for k, v in pil["acceptance"]["criteria"].items()} == {
                k: v["passed"] for k, v in host["acceptance"]["criteria"].items()
            }
            print(
                f"{name} ({precision}), {args.duration:g} s: {wall:.1f} s wall; {c['mean_per_step']:.0f} {c['unit']} "
                f"per step, {c['fraction_of']} {100 * c['fraction_of_period']:.3g} % of T_s; "
                f"metrics identical: {len(a) - len(rel)} of {len(a)}, "
                + (f"largest difference {rel[worst]:.2e} ({worst})" if worst else "all bits equal")
                + f"; verdict {'same' if same else 'DIFFERENT'}",
                flush=True,
            )
            for label, node in c.get("nodes", {}).items():  # the module layout: a processor per node
                print(
                    f"    {label}: {node['mean_per_step']:.0f} {c['unit']} per step, {node['mean_per_period']:.0f} "
                    f"per period of its calls ({node['max_per_period']:.0f} at most, "
                    f"{100 * node['fraction_of_period']:.3g} % of T_s)",
                    flush=True,
                )


if __name__ == "__main__":
    main()
