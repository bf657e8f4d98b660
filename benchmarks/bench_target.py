"""Footprint and cost of the generated model + controller on a target (mrmgen targets), or with
`--layout modules` of every node of the module layout (docs/targets.md).

Per configuration and precision: flash (text + data of the model and controller objects, the
target's compiler at -O2 with its own flags), RAM (data + bss of those objects, plus the state
struct the caller owns, plus the deepest stack one step uses, measured by painting the stack on
the target), and the cost per controller step in the target's unit (instructions under QEMU
-icount shift=0, averaged over the recorded 500-step sequence and repeatable: the same binary
gives the same count; emulated ns on qemu-user, which varies from run to run).

With `--layout modules` one row per node (the head, module 1 .. n), each its own firmware alone:
flash and RAM of its two objects, its state struct, the deepest stack of a period, the cost of a
step and of all its calls of a period (sense, the messages it hears, step), and whether that
period fits T_s at the target's clock. The chains: the example over CAN FD, a random 7-joint chain
(random_chain(7, 0)) over EtherCAT (its messages do not fit 1 ms on CAN FD).

    python benchmarks/bench_target.py [--target T ...] [--joints 2 7] [--precision float double]
    python benchmarks/bench_target.py --layout modules --target cortex-m4 cortex-m3 --precision float
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mrmgen.config import load, with_overrides
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import target_test
from mrmgen.targets import DEFAULT_TARGET, TARGETS

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_2dof.toml"


def central(args) -> None:
    chains = {2: ("paper_2dof (2 joints)", load(EXAMPLE)), 7: ("random 7 joints", random_chain(7, 3, name="arm7"))}
    print(
        f"{'target':<14} {'configuration':<22} {'precision':<9} {'flash B':>8} {'RAM B':>7} {'(state':>7} "
        f"{'stack':>6} {'static)':>7} {'cost/step':>10} {'unit':<12} {'fits T_s':>8} {'agrees':>6}"
    )
    for name in args.target:
        t = TARGETS[name]
        for joints in args.joints:
            label, chain = chains[joints]
            for precision in args.precision:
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
    print("2-joint float budget: flash < 16384 B, RAM < 2048 B")


def modules(args) -> None:
    from mrmgen.runtime.validation.node_target import NodesReport

    def modular(chain, kind):
        return with_overrides(chain, {"controller": {"layout": "modules"}, "bus": {"kind": kind}})

    chains = {
        2: ("paper_2dof, can-fd", modular(load(EXAMPLE), "can-fd")),
        7: ("random 7 joints, ethercat", modular(random_chain(7, 0), "ethercat")),
    }
    print(
        f"{'target':<14} {'configuration':<26} {'precision':<9} {'node':<10} {'flash B':>8} {'RAM B':>6} "
        f"{'state B':>8} {'stack B':>8} {'cost/step':>10} {'cost/period':>12} {'unit':<12} {'of T_s':>7} {'agrees':>6}"
    )
    for name in args.target:
        t = TARGETS[name]
        scale = (1.0 / t.clock_hz) if t.counts_cycles else 1e-9
        for joints in args.joints:
            label, chain = chains[joints]
            for precision in args.precision:
                r = target_test(chain, precision, target_name=name)
                assert isinstance(r, NodesReport)
                for node in r.nodes:
                    share = node.period_cost * scale / r.sample_period
                    print(
                        f"{name:<14} {label:<26} {precision:<9} {node.label:<10} {node.flash:>8} "
                        f"{node.static_ram:>6} {node.state_bytes:>8} {node.stack_bytes:>8} {node.step_cost:>10.0f} "
                        f"{node.period_cost:>12.0f} {t.unit:<12} {100 * share:>6.3g}% {'yes' if node.ok else 'NO':>6}",
                        flush=True,
                    )
    print("a module's float step on the Cortex-M4F, 7 joints: < 2500 instructions")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", nargs="+", choices=list(TARGETS), default=[DEFAULT_TARGET])
    ap.add_argument("--joints", nargs="+", type=int, choices=(2, 7), default=[2, 7])
    ap.add_argument("--precision", nargs="+", choices=("float", "double"), default=["float", "double"])
    ap.add_argument("--layout", choices=("central", "modules"), default="central")
    args = ap.parse_args()
    (modules if args.layout == "modules" else central)(args)
    clocks = ", ".join(f"{n} {TARGETS[n].clock_hz / 1e6:g} MHz" for n in args.target)
    print(f"fits T_s / of T_s: a step (a node's calls of a period) within the sample period at the clock ({clocks})")


if __name__ == "__main__":
    main()
