"""What the controller reads (docs/explanation/model.md, section 7): reading = true value + bias +
noise, per sensor kind.

`[plant]` keys: `position_*` (encoders, rad), `velocity_*` (rad/s), `torque_*` (the joint torque
sensors, N m), `force_*` (the force sensor, N, base frame): `*_bias` a constant offset, `*_noise`
the standard deviation of white Gaussian noise drawn anew at every sample instant. The noise is
drawn from its own stream of the seed (numpy default_rng([seed, 1])), so that the misalignment
directions and ripple phases of a seed (perturb.py) are the same with and without noise.
"""

from __future__ import annotations

import numpy as np

NOISE_STREAM = 1  # default_rng([seed, NOISE_STREAM])


def sensor_errors(plant, n: int, seed: int, periods: int) -> np.ndarray:
    """(periods, 3n + 3): what is added to [q (n), qd (n), tau_c (n), f (3)] at each sample."""
    bias = np.concatenate([plant.position_bias, plant.velocity_bias, plant.torque_bias, plant.force_bias])
    sigma = np.concatenate(
        [plant.position_noise, plant.velocity_noise, plant.torque_noise, (plant.force_noise,) * 3]
    ).astype(float)
    out = np.tile(np.asarray(bias, float), (periods, 1))
    if np.any(sigma > 0):
        out += np.random.default_rng([seed, NOISE_STREAM]).standard_normal((periods, 3 * n + 3)) * sigma
    return out
