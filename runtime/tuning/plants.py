"""The plants a gain set is judged on: the configured plant, then draws of its perturbations.

Plant j > 0 draws (campaign.spec.draw, seeded by the tune's seed and j) the plant seed (the
misalignment directions, ripple phases, sensor noise) and each friction and rotor-inertia error
uniformly within plus or minus its configured size, so that the gains must hold whichever way
the true plant differs from the model.
"""

from __future__ import annotations

from typing import Any

from mrmgen.config import Chain
from mrmgen.runtime.campaign.spec import Vary, draw

ERROR_KEYS = ("viscous_error", "coulomb_error", "static_error", "stribeck_error", "rotor_inertia_error")
LOWEST_ERROR = -0.9  # the errors must stay > -1 (a true value of zero or less)


def perturbations(chain: Chain, count: int, seed: int) -> list[tuple[int, dict[str, Any]]]:
    """(plant seed, {"plant.<key>": value}) of each of the `count` plants, the configured one first."""
    varies = []
    for key in ERROR_KEYS:
        size = max(abs(x) for x in getattr(chain.plant, key))
        if size > 0:
            varies.append(Vary(f"plant.{key}", max(-size, LOWEST_ERROR), size))
    return [(int(chain.simulation.seed), {})] + [draw(varies, seed, j) for j in range(1, count)]
