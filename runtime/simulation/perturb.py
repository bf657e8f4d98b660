"""The true parameters of the simulated plant (MODEL.md 7): the nominal chain with alignment
errors (eq. 2), friction and rotor-inertia errors and a ripple f_pos, drawn from a seed."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from mrmgen.config import Chain


def _tilt(axis, angle_rad: float, rng) -> np.ndarray:
    """`axis` tilted by exactly `angle_rad` towards a random perpendicular direction."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    while True:
        v = rng.normal(size=3)
        w = v - (v @ a) * a
        if np.linalg.norm(w) > 1e-6:
            break
    w /= np.linalg.norm(w)
    return np.cos(angle_rad) * a + np.sin(angle_rad) * w


def perturbed_chain(chain: Chain, plant=None, seed: int = 0):
    """(true Chain, ripple (n x 3: amplitude N m, periods per revolution, phase rad)) of the [plant]
    section `plant` (default: the chain's own). Draws, per joint in order: joint axis direction,
    motor axis direction, ripple phase, from numpy default_rng(seed)."""
    p = plant if plant is not None else chain.plant
    rng = np.random.default_rng(seed)
    joints, ripple = [], []
    for k, j in enumerate(chain.joints):
        axis = _tilt(j.axis, np.deg2rad(p.axis_misalignment_deg[k]), rng)
        motor = _tilt(j.motor_axis, np.deg2rad(p.motor_misalignment_deg[k]), rng)
        phase = rng.uniform(0.0, 2.0 * np.pi)
        fr = j.friction
        friction = replace(
            fr,
            viscous=fr.viscous * (1 + p.viscous_error[k]),
            coulomb=fr.coulomb * (1 + p.coulomb_error[k]),
            static=fr.static * (1 + p.static_error[k]),
            stribeck=fr.stribeck * (1 + p.stribeck_error[k]),
        )
        joints.append(
            replace(
                j,
                axis=tuple(axis),
                motor_axis=tuple(motor),
                friction=friction,
                rotor_inertia=j.rotor_inertia * (1 + p.rotor_inertia_error[k]),
            )
        )
        ripple.append((p.ripple_amplitude[k], p.ripple_periods[k], phase))  # sin(P q): P per rev
    true = replace(
        chain, joints=tuple(joints), sections=dict(chain.sections), source=f"{chain.source} (true plant, seed {seed})"
    )
    return true, np.array(ripple, float)
