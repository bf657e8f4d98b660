"""A generated folder's compiled controller against the Python reference controller, step by
step on independent random inputs (the limits, the rate limit and the projections active), so
that `verify FOLDER` checks the controller's C and its baked-in parameters, not only the model.
The reference (runtime/controller.py) is written from docs/explanation/model.md, not from the templates.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.runtime.ccontroller import CController
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.validation.verify import Row, Worst

# The double C and the reference agree to 1e-9 of each signal's peak over 2,000 such steps
# (tests/test_controller.py::test_c_matches_reference, both test chains).
CONTROLLER_TOLERANCE = 1e-9
CONTROLLER_STEPS = 300


def controller_inputs(chain: Chain, steps: int, seed: int) -> list[tuple[np.ndarray, ...]]:
    """(q, qd, tau_c, force) per step, drawn independently: angles over a turn, speeds and
    forces within half their plausibility bounds, torque readings to 1.5 torque limits."""
    rng, n, c = np.random.default_rng(seed), chain.n, chain.controller
    tau = 1.5 * np.asarray(c.torque_limit, float)
    return [
        (
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-0.5, 0.5, n) * c.joint_speed_limit,
            rng.uniform(-1.0, 1.0, n) * tau,
            rng.uniform(-0.5, 0.5, 3) * c.force_limit,
        )
        for _ in range(steps)
    ]


def compare_controller(chain: Chain, library: Path, steps: int = CONTROLLER_STEPS, seed: int = 0) -> list[Row]:
    """One row per signal (tau, q_d, x_hd, and the status codes): the worst step's difference
    against CONTROLLER_TOLERANCE times the signal's peak over the run."""
    q0 = np.asarray(chain.simulation.initial_position, float)
    ref, got = ReferenceController(chain, q0), CController(library, chain, q0, "double")
    names = ("tau", "q_d", "x_hd")
    want: dict[str, list] = {k: [] for k in (*names, "status")}
    have: dict[str, list] = {k: [] for k in (*names, "status")}
    for inputs in controller_inputs(chain, steps, seed):
        for side, out in ((ref, want), (got, have)):
            tau, status = side.step(*inputs)
            q_d, x_hd = side.desired()
            for k, v in zip((*names, "status"), (tau, q_d, x_hd, status)):
                out[k].append(np.array(v, float))
    rows = []
    labels = {"tau": [j.name for j in chain.joints], "q_d": [j.name for j in chain.joints], "x_hd": ["x", "y", "z"]}
    for k in names:
        peak = float(np.max(np.abs(want[k]), initial=0.0))
        worst = Worst(0.0)
        for s, (g, w) in enumerate(zip(have[k], want[k])):
            worst.add(g, w, CONTROLLER_TOLERANCE * peak, f"step {s}", labels[k])
        row = worst.row(f"ctrl_step {k}", steps)
        row.tolerance = CONTROLLER_TOLERANCE  # the bound is in the floor: relative to the run's peak
        rows.append(row)
    codes = Worst(0.0)
    for s, (g, w) in enumerate(zip(have["status"], want["status"])):
        if g != w:
            codes.fail(f"step {s}: status {int(g)}, reference {int(w)}")
            break
    rows.append(codes.row("ctrl_step status", steps))
    return rows
