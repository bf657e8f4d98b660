"""The simulated human (docs/explanation/model.md, sections 3 and 7): a limb model at the tool point with a smooth
intended motion that the robot never sees.

    f = G_H (x_Hd(t) - x) - C_H xd,     x_Hd(t) = fk_true(q_H(t)),
    q_H(t) = q0 + s(t) A sin(2 pi nu t + phi),   s = quintic smooth start over `ramp_time`

`f` is the force the human applies to the robot (the convention of eq. 15). The intended motion
is defined in joint space and mapped through the TRUE plant's kinematics, so it is reachable and
inside the workspace by construction. The fast plant kernel (runtime/plant.py) evaluates the same
formulas in C; this module is their definition and the reference the tests compare against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def smooth_start(t, ramp: float):
    """s(t) = 10u^3 - 15u^4 + 6u^5, u = clip(t / ramp, 0, 1): s, s', s'' vanish at t = 0."""
    t = np.asarray(t, float)
    if ramp <= 0:
        return np.ones_like(t)
    u = np.clip(t / ramp, 0.0, 1.0)
    return u**3 * (10.0 + u * (-15.0 + 6.0 * u))


@dataclass
class Human:
    """[human] section values, per joint arrays of length n, and the start q0."""

    stiffness: float  # G_H, N/m
    damping: float  # C_H, N s/m
    q0: np.ndarray
    amplitude: np.ndarray  # rad
    frequency: np.ndarray  # Hz
    phase: np.ndarray  # rad
    ramp_time: float  # s

    @classmethod
    def from_section(cls, sec, q0) -> Human:
        return cls(
            stiffness=float(sec.stiffness),
            damping=float(sec.damping),
            q0=np.array(q0, float),
            amplitude=np.array(sec.amplitude, float),
            frequency=np.array(sec.frequency, float),
            phase=np.deg2rad(np.array(sec.phase_deg, float)),
            ramp_time=float(sec.ramp_time),
        )

    def intended_joints(self, t) -> np.ndarray:
        """q_H(t): shape (n,) for a scalar t, (len(t), n) for an array."""
        t = np.asarray(t, float)
        s = smooth_start(t, self.ramp_time)[..., None]
        w = 2.0 * np.pi * self.frequency
        return self.q0 + s * self.amplitude * np.sin(w * t[..., None] + self.phase)

    def intended_point(self, t, fk) -> np.ndarray:
        """x_Hd(t) = fk(q_H(t)) with the plant's (true) forward kinematics `fk`."""
        qh = self.intended_joints(t)
        return fk(qh) if qh.ndim == 1 else np.array([fk(q) for q in qh])

    def force(self, x_hd, x, xd) -> np.ndarray:
        """f = G_H (x_Hd - x) - C_H xd: what the human applies at the tool, base frame."""
        return self.stiffness * (np.asarray(x_hd) - x) - self.damping * np.asarray(xd)
