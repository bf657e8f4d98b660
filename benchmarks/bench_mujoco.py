"""The closed loop's speed on the MuJoCo engine against mrmgen's own plant (docs/mujoco.md), side
by side: the two-joint example and a seven-joint arm, the generated C controller (double) in the
loop, the same RK4 step (T_s / substeps).

Per chain, in alternating rounds (this shared machine drifts within a minute; each ratio is the
median of the rounds' ratios):
- loop: seconds of `simulate.run`'s loop for `--duration` simulated seconds, on mrmgen's compiled
  plant as simulate runs it (controller and plant in one compiled call), on the same plant
  stepped from Python one period at a time (as any plant object is driven), and on MuJoCo
  (stepped: MuJoCo's mj_step per period, the callback in C);
- plant: microseconds per period of the plant's `advance` alone (zero torque), mrmgen's compiled
  plant against MuJoCo.

`--metrics` prints instead the metrics of the bundled examples' 30 s runs on both engines, side
by side (what docs/mujoco.md shows), and the largest difference of the logged joint angles.

    python benchmarks/bench_mujoco.py [--duration 10] [--rounds 3]
    python benchmarks/bench_mujoco.py --metrics
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from mrmgen.config import load, with_overrides
from mrmgen.runtime.ccontroller import cached_c_controller
from mrmgen.runtime.simulation.compiled_plant import CompiledPlant
from mrmgen.runtime.simulation.mujoco_plant import MujocoPlant
from mrmgen.runtime.simulation.simulate import run
from mrmgen.runtime.testdata.chains import random_chain

ROOT = Path(__file__).resolve().parents[1]


def loop_seconds(chain, engine: str, duration: float, stepped: bool) -> float:
    chain = with_overrides(chain, {"plant": {"engine": engine}})
    ctrl = cached_c_controller(chain, chain.simulation.initial_position)
    tr = run(chain, controller=ctrl, duration=duration, profile=stepped)  # profile: the stepped loop
    return float(tr.timing["loop_s"])


def advance_us(plant, periods: int) -> float:
    plant.reset()
    zero = np.zeros(plant.n)
    plant.sense(0.0)
    t0 = time.perf_counter()
    for k in range(periods):
        plant.t = k * plant.ts
        plant.advance(zero)
    return (time.perf_counter() - t0) / periods * 1e6


EXAMPLES = ("paper_2dof", "paper_2dof_motor", "improv4", "improv6")
METRICS = ("rms_intention_error_m", "rms_force_end_n", "max_abs_torque_nm", "rms_joint_error_rad")


def metrics_table() -> None:
    from mrmgen.runtime.simulation.metrics import metrics

    print("| example | engine | " + " | ".join(METRICS) + " | accepted | max abs q difference (rad) |")
    print("| --- | --- | " + " | ".join("---:" for _ in METRICS) + " | --- | ---: |")
    for name in EXAMPLES:
        chain = load(ROOT / "examples" / f"{name}.toml")
        trs = {e: run(with_overrides(chain, {"plant": {"engine": e}}), controller="c") for e in ("mrmgen", "mujoco")}
        gap = float(np.max(np.abs(trs["mrmgen"].q - trs["mujoco"].q)))
        for engine, tr in trs.items():
            m = metrics(tr)
            cells = " | ".join(f"{m[k]:.6g}" for k in METRICS)
            accepted = "yes" if m["acceptance"]["passed"] else "no"
            print(f"| {name} | {engine} | {cells} | {accepted} | {gap:.1e} |", flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=10.0, help="simulated seconds per loop")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--metrics", action="store_true", help="the bundled examples' metrics on both engines")
    args = ap.parse_args()
    if args.metrics:
        metrics_table()
        return 0
    chains = [
        ("2 (paper_2dof)", load(ROOT / "examples" / "paper_2dof.toml")),
        ("7 (random)", random_chain(7, 0, sections={"simulation": {"initial_position": 0.3}})),
    ]
    print(f"{args.duration:g} s simulated, {args.rounds} rounds; seconds: median of the rounds\n")
    print("| joints | mrmgen compiled loop s | mrmgen stepped s | MuJoCo s | MuJoCo / compiled loop "
          "| MuJoCo / mrmgen stepped | plant us/period mrmgen | MuJoCo | MuJoCo / mrmgen |")  # fmt: skip
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for label, chain in chains:
        loop_seconds(chain, "mujoco", 0.1, True)  # build and cache everything first
        loop_seconds(chain, "mrmgen", 0.1, False)
        plants = (CompiledPlant(chain, seed=0), MujocoPlant(chain, seed=0))
        rows: dict[str, list[float]] = {k: [] for k in ("compiled", "stepped", "mujoco", "adv_m", "adv_j")}
        for _ in range(args.rounds):
            rows["compiled"].append(loop_seconds(chain, "mrmgen", args.duration, False))
            rows["stepped"].append(loop_seconds(chain, "mrmgen", args.duration, True))
            rows["mujoco"].append(loop_seconds(chain, "mujoco", args.duration, True))
            rows["adv_m"].append(advance_us(plants[0], 2000))
            rows["adv_j"].append(advance_us(plants[1], 2000))

        def ratio(a: str, b: str, rows=rows) -> float:
            return statistics.median(x / y for x, y in zip(rows[a], rows[b]))

        med = {k: statistics.median(v) for k, v in rows.items()}
        print(
            f"| {label} | {med['compiled']:.2f} | {med['stepped']:.2f} | {med['mujoco']:.2f} | "
            f"{ratio('mujoco', 'compiled'):.2f} | {ratio('mujoco', 'stepped'):.2f} | {med['adv_m']:.1f} | "
            f"{med['adv_j']:.1f} | {ratio('adv_j', 'adv_m'):.2f} |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
