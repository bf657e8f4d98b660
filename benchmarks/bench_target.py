"""Footprint and cost of the generated model + controller on a target (mrmgen targets).

Per configuration and precision: flash (text + data of the model and controller objects, the
target's compiler at -O2 with its own flags), RAM (data + bss of those objects, plus the state
struct the caller owns, plus the deepest stack one step uses, measured by painting the stack on
the target), and the cost per controller step in the target's unit (instructions under QEMU
-icount shift=0, averaged over the recorded 500-step sequence and repeatable: the same binary
gives the same count; emulated ns on qemu-user, which varies from run to run).

    python benchmarks/bench_target.py [--target T ...] [--joints 2 7]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mrmgen.config import load
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import target_test
from mrmgen.targets import DEFAULT_TARGET, TARGETS

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_2dof.toml"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", nargs="+", choices=list(TARGETS), default=[DEFAULT_TARGET])
    ap.add_argument("--joints", nargs="+", type=int, choices=(2, 7), default=[2, 7])
    args = ap.parse_args()
    chains = {2: ("paper_2dof (2 joints)", load(EXAMPLE)), 7: ("random 7 joints", random_chain(7, 3, name="arm7"))}
    print(
        f"{'target':<14} {'configuration':<22} {'precision':<9} {'flash B':>8} {'RAM B':>7} {'(state':>7} "
        f"{'stack':>6} {'static)':>7} {'cost/step':>10} {'unit':<12} {'fits T_s':>8} {'agrees':>6}"
    )
    for name in args.target:
        t = TARGETS[name]
        for joints in args.joints:
            label, chain = chains[joints]
            for precision in ("float", "double"):
                r = target_test(chain, precision, target_name=name)
                flash = sum(s["text"] + s["data"] for s in r.footprint.values())
                static = sum(s["data"] + s["bss"] for s in r.footprint.values())
                ram = static + r.state_bytes + r.step_stack_bytes
                fits = f"{'yes' if r.fits else 'NO'}"
                print(
                    f"{name:<14} {label:<22} {precision:<9} {flash:>8} {ram:>7} {r.state_bytes:>7} "
                    f"{r.step_stack_bytes:>6} {static:>7} {r.cost_per_step:>10.0f} {t.unit:<12} {fits:>8} "
                    f"{'yes' if r.ok else 'NO':>6}",
                    flush=True,
                )
    clocks = ", ".join(f"{n} {TARGETS[n].clock_hz / 1e6:g} MHz" for n in args.target)
    print(f"\nfits T_s: a step within the sample period at the target's clock ({clocks})")
    print("2-joint float budget: flash < 16384 B, RAM < 2048 B")


if __name__ == "__main__":
    main()
