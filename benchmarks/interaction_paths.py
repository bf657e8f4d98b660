"""The 2 x 2 matrix of docs/explanation/model.md, section 9: the bundled scenario with each control law (controller
interaction_path) on each plant (plant interaction_path), the generated C controller; prints a
markdown table (docs/safety.md).

    python benchmarks/interaction_paths.py [--config examples/paper_2dof.toml] [--duration 30] [--seed 0]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mrmgen.config import load, with_overrides
from mrmgen.runtime.ccontroller import build_c_controller
from mrmgen.runtime.simulation.ablation import ABLATION_COLUMNS
from mrmgen.runtime.simulation.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
PATHS = ("link", "motor")
_SHOWN = ("intention_error_ratio", "rms_force_end_n", "force_ratio_end", "max_abs_torque_nm")
_SHOWN += ("torque_saturation_fraction", "rms_joint_error_rad")
COLUMNS = tuple(c for key in _SHOWN for c in ABLATION_COLUMNS if c[0] == key)  # the ablation's labels


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "examples" / "paper_2dof.toml"))
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--seed", type=int, default=None)
    args = ap.parse_args()
    chain = load(args.config)
    print("| law (controller) | plant | " + " | ".join(c[1] for c in COLUMNS) + " | verdict |")
    print("|" + " --- |" * (len(COLUMNS) + 3))
    for law in PATHS:
        ctrl = build_c_controller(
            with_overrides(chain, {"controller": {"interaction_path": law}}), chain.simulation.initial_position
        )
        for plant in PATHS:
            m = simulate(
                chain,
                None,
                controller=ctrl,
                duration=args.duration,
                seed=args.seed,
                progress=False,
                figures=False,
                overrides={"controller": {"interaction_path": law}, "plant": {"interaction_path": plant}},
            )
            cells = " | ".join(fmt.format(m[k]) for k, _, fmt in COLUMNS)
            print(f"| {law} | {plant} | {cells} | {m['acceptance']['verdict'].split(':')[0]} |", flush=True)


if __name__ == "__main__":
    main()
