"""Footprint and cost of the generated model + controller on Cortex-M4 (QEMU mps2-an386).

Per configuration and precision: flash (text + data of the model and controller objects,
arm-none-eabi-gcc -O2, hard-float fpv4-sp-d16), RAM (data + bss of those objects, plus the
state struct the caller owns, plus the deepest stack one step uses, measured by painting the
stack on the target), and instructions per controller step (QEMU -icount shift=0 with SysTick,
averaged over the recorded 500-step sequence; repeatable: the same binary gives the same count).

    python benchmarks/bench_target.py
"""

from __future__ import annotations

from pathlib import Path

from mrmgen.config import load
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import target_test

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_2dof.toml"


def main() -> None:
    chains = [("paper_2dof (2 joints)", load(EXAMPLE)), ("random 7 joints", random_chain(7, 3, name="arm7"))]
    print(
        f"{'configuration':<24} {'precision':<9} {'flash B':>8} {'RAM B':>7} {'(state':>7} {'stack':>6} "
        f"{'static)':>7} {'instr/step':>11} {'agrees':>7}"
    )
    for label, chain in chains:
        for precision in ("float", "double"):
            r = target_test(chain, precision)
            flash = sum(s["text"] + s["data"] for s in r.footprint.values())
            static = sum(s["data"] + s["bss"] for s in r.footprint.values())
            ram = static + r.state_bytes + r.step_stack_bytes
            print(
                f"{label:<24} {precision:<9} {flash:>8} {ram:>7} {r.state_bytes:>7} {r.step_stack_bytes:>6} "
                f"{static:>7} {r.instructions_per_step:>11.0f} {'yes' if r.ok else 'NO':>7}",
                flush=True,
            )
    print("\ntargets (2-joint float): flash < 16384 B, RAM < 2048 B")


if __name__ == "__main__":
    main()
