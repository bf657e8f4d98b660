"""The postures the design stage looks at (docs/design.md):

- the robot's workspace: the zero posture and postures drawn from the joint ranges (fixed seed),
  where the predicted loop must be stable: a person may move the arm anywhere it can go, so the
  gains, and so the generated code, depend on the robot and the controller only;
- the experiment's workspace: the path of the simulated human's intended motion, q_H(t) =
  q0 + s(t) A sin(2 pi nu t + phi) ([simulation] initial_position, [human]), where the arm must be
  able to hold itself and the design human's force (feasibility).
"""

from __future__ import annotations

import math

import numpy as np

from mrmgen.config import Chain
from mrmgen.options import MAX_MAGNITUDE

#: postures drawn from the joint ranges besides the zero posture
ROBOT_POSTURES = 16
#: samples of one period of the intended motion (the slowest joint's), and of its ramp
PATH_SAMPLES = 48


def joint_ranges(chain: Chain) -> tuple[np.ndarray, np.ndarray]:
    """Each joint's range: controller.position_lower, position_upper where the configuration
    bounds them, else [-pi, pi] (a revolute joint's every angle)."""
    c = chain.controller
    lo = np.array([x if x > -MAX_MAGNITUDE else -math.pi for x in c.position_lower])
    hi = np.array([x if x < MAX_MAGNITUDE else math.pi for x in c.position_upper])
    return lo, np.maximum(hi, lo)


def robot_postures(chain: Chain, count: int = ROBOT_POSTURES, seed: int = 0) -> list[np.ndarray]:
    """The zero posture (clipped into the ranges) and `count` postures drawn uniformly from the
    joint ranges (fixed seed)."""
    lo, hi = joint_ranges(chain)
    rng = np.random.default_rng(seed)
    return [np.clip(np.zeros(chain.n), lo, hi)] + [rng.uniform(lo, hi) for _ in range(count)]


def smooth_start(t, ramp: float):
    """The intended motion's quintic start s(t) = 10u^3 - 15u^4 + 6u^5, u = clip(t / ramp, 0, 1)."""
    t = np.asarray(t, float)
    if ramp <= 0:
        return np.ones_like(t)
    u = np.clip(t / ramp, 0.0, 1.0)
    return u**3 * (10.0 + u * (-15.0 + 6.0 * u))


def intended_path(chain: Chain, samples: int = PATH_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """(t, q_H(t)) over the ramp and one period of the slowest joint's motion after it: every
    posture the intended motion visits (the same formula as the simulated human's)."""
    h, q0 = chain.human, np.array(chain.simulation.initial_position, float)
    amp, nu = np.array(h.amplitude, float), np.array(h.frequency, float)
    phase = np.deg2rad(np.array(h.phase_deg, float))
    moving = nu[(nu > 0) & (amp > 0)]
    period = 1.0 / float(np.min(moving)) if len(moving) else 0.0
    t = np.linspace(0.0, h.ramp_time + period, samples)
    s = smooth_start(t, h.ramp_time)[:, None]
    return t, q0 + s * amp * np.sin(2 * math.pi * nu * t[:, None] + phase)


def intended_speed(chain: Chain) -> np.ndarray:
    """The intended motion's largest joint speed, per joint: A 2 pi nu (rad/s)."""
    h = chain.human
    return np.abs(np.array(h.amplitude, float)) * 2 * math.pi * np.array(h.frequency, float)
