"""How a run starts (docs/explanation/model.md, section 7): the arm at rest at q0, held (by its
brakes, or by its drives before the experiment) until the controller's first command. So the
torque sensor's first reading is the static load, not the reaction of an arm falling free: the
plant's held torque at t = 0 is the motor torque with which the arm rests there (qdd = 0), and
the controller's first command replaces it over the first period.

Started at zero torque instead, an arm whose motors carry much of their limit in gravity dropped
for the first periods while the controller took the load up, and the coupling carried the jolt to
joints that need almost nothing: Romeo's hip yaw swung its sensor +-4 N m at about 40 Hz in the
first 30 ms, to 5.5 times the torque its task needs (docs/design.md).
"""

from __future__ import annotations

import numpy as np

from mrmgen.runtime.simulation.plant_layout import sense_layout


def holding_torque(pl) -> np.ndarray:
    """The motor torque (n) with which the plant `pl` rests at its current state at t = 0: its
    acceleration is affine in the held torque at rest (the friction's smooth sign is zero there),
    so n + 1 readings of it give the torque that makes it zero. `pl.tau` is left as it was."""
    n = pl.n
    qdd = sense_layout(n)["qdd"]
    kept = pl.tau.copy()
    pl.tau[:] = 0.0
    free = pl.sense(0.0)[qdd].copy()
    B = np.empty((n, n))
    for i in range(n):
        pl.tau[:] = 0.0
        pl.tau[i] = 1.0
        B[:, i] = pl.sense(0.0)[qdd] - free
    pl.tau[:] = kept
    return np.linalg.solve(B, -free)


def hold_at_rest(pl) -> None:
    """Hold the plant `pl` at rest until the controller's first command (the module docstring)."""
    pl.tau[:] = holding_torque(pl)
