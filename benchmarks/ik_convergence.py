"""How many damped least-squares steps of inverse kinematics a period needs (`ik_iterations`).

    python benchmarks/ik_convergence.py [--seconds S]

The bundled closed loop is simulated once (C controller, defaults). Its logged inputs are then
replayed through Python reference controllers that differ only in `ik_iterations`, and each
step's target q_t is compared with that of a controller running 50 iterations (converged to
rounding) on the same inputs: the joint-space error |q_t - q_t(50)| and what it means at the
tool, |fk(q_t) - fk(q_t(50))|. Then the closed-loop metrics of a full simulation per setting.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from mrmgen.config import load, with_overrides
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run

ROOT = Path(__file__).resolve().parents[1]
SETTINGS = (1, 2, 3, 5)
CONVERGED = 50


def replay_targets(chain, tr, iterations: int, steps: int) -> np.ndarray:
    ctl = ReferenceController(with_overrides(chain, {"controller": {"ik_iterations": iterations}}), tr.q[0])
    out = np.empty((steps, chain.n))
    for k in range(steps):
        ctl.step(tr.q[k], tr.qd[k], tr.tau_c[k], tr.force[k])
        out[k] = ctl.q_t
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="length of the replayed record")
    args = ap.parse_args(argv)
    chain = load(ROOT / "examples" / "paper_2dof.toml")
    model = ReferenceModel(chain)
    tr = run(chain, controller="c")
    steps = min(len(tr.t), int(round(args.seconds / chain.controller.sample_period)))
    ref = replay_targets(chain, tr, CONVERGED, steps)
    x_ref = np.array([model.fk(q) for q in ref])

    print(
        f"Inverse kinematics of the bundled closed loop, {steps} steps replayed, against "
        f"{CONVERGED} iterations per step"
    )
    print(
        "| ik_iterations | max abs q_t error (rad) | max tool error (m) | rms intention error (m) | "
        "rms force, last fifth (N) | max abs torque (N m) | rms joint error (rad) |"
    )
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for it in SETTINGS:
        q_t = replay_targets(chain, tr, it, steps)
        dx = np.linalg.norm(np.array([model.fk(q) for q in q_t]) - x_ref, axis=1)
        same = it == chain.controller.ik_iterations  # the default: the record itself
        m = metrics(tr if same else run(chain, controller="c", overrides={"controller": {"ik_iterations": it}}))
        print(
            f"| {it} | {np.max(np.abs(q_t - ref)):.1e} | {np.max(dx):.1e} | {m['rms_intention_error_m']:.6f} | "
            f"{m['rms_force_end_n']:.6f} | {m['max_abs_torque_nm']:.6f} | {m['rms_joint_error_rad']:.6f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
