"""The true parameters of the simulated plant (docs/explanation/model.md, section 7): the nominal chain with alignment
errors (eq. 2), friction and rotor-inertia errors, a payload at the tool and a ripple f_pos,
drawn from a seed; and the drift of the true friction over time.

Every plant backend takes its true chain from `perturbed_chain` (so the payload reaches each
through the last link's mass, centre of mass and inertia) and applies the same true friction,
per joint i, at time t (`friction_scale`):

    f_i(t, q, qd) = s_i(t) [f_b qd + (f_c + f_s exp(-f_t qd^2)) tanh(qd / eps)] + A sin(P q + phi)
    s_i(t) = 1 + d_i S(t / T),   S(u) = 10 u^3 - 15 u^4 + 6 u^5 on [0, 1], 0 before, 1 after

with f_b, f_c, f_s, f_t the true parameters (nominal times 1 + plant.*_error), d_i =
plant.friction_drift[i], T = plant.friction_drift_time (T = 0: S = 1 from the start), eps =
plant.sign_epsilon and the ripple A sin(P q + phi) of `perturbed_chain` (not scaled). The
ripple's amplitude A, where `plant.ripple_amplitude` is left out, is RIPPLE_SHARE of the joint's
nominal Coulomb friction: an absolute default (2 mN m) was a fifth of the paper's f_c and 15 % of
a finger motor's whole torque, which then failed on the ripple alone.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from mrmgen.config import Chain, Link
from mrmgen.runtime.simulation.human import smooth_start

#: the ripple's amplitude left out, as a share of each joint's nominal Coulomb friction f_c
#: (docs/explanation/model.md, section 7): the paper's 2 mN m for its f_c = 0.01 N m
RIPPLE_SHARE = 0.2


def ripple_amplitudes(chain: Chain, plant) -> list[float]:
    """Per joint, the amplitude A of the ripple f_pos (N m, motor side): `plant.ripple_amplitude`
    where the configuration writes it, else RIPPLE_SHARE x the joint's nominal f_c."""
    if "ripple_amplitude" in plant.written:
        return [float(a) for a in plant.ripple_amplitude]
    return [RIPPLE_SHARE * j.friction.coulomb for j in chain.joints]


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
    amplitudes = ripple_amplitudes(chain, p)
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
        ripple.append((amplitudes[k], p.ripple_periods[k], phase))  # sin(P q): P per rev
    if p.payload_mass > 0:  # a point mass at the tool, carried by the last link
        where = np.asarray(chain.tool_xyz, float) + np.asarray(p.payload_com, float)
        joints[-1] = replace(joints[-1], link=with_point_mass(joints[-1].link, p.payload_mass, where))
    true = replace(
        chain, joints=tuple(joints), sections=dict(chain.sections), source=f"{chain.source} (true plant, seed {seed})"
    )
    return true, np.array(ripple, float)


def with_point_mass(link: Link, mass: float, at) -> Link:
    """`link` (URDF <inertial>: inertia about its centre of mass, in the link frame) with a point
    mass `mass` at `at` (link frame) folded in: masses add, the centre of mass is their weighted
    mean and each part's inertia moves to it by the parallel-axis theorem, I + m (|d|^2 E - d d^T)."""
    at, com = np.asarray(at, float), np.asarray(link.com, float)
    total = link.mass + mass
    if not total > 0:
        return link
    c = (link.mass * com + mass * at) / total
    ixx, iyy, izz, ixy, ixz, iyz = link.inertia
    inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], float)
    for m, d in ((link.mass, com - c), (mass, at - c)):
        inertia += m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    (ixx, ixy, ixz), (_, iyy, iyz), (_, _, izz) = (map(float, row) for row in inertia)
    return Link(mass=float(total), com=(float(c[0]), float(c[1]), float(c[2])), inertia=(ixx, iyy, izz, ixy, ixz, iyz))


def friction_drift(plant) -> tuple[np.ndarray, float]:
    """(d per joint, T) of the [plant] section `plant`: the drift of the true friction."""
    return np.array(plant.friction_drift, float), float(plant.friction_drift_time)


def friction_scale(t, drift, drift_time: float) -> np.ndarray:
    """s(t) = 1 + drift S(t / drift_time) per joint (the module docstring): what multiplies the true
    friction f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn qd at time t."""
    return 1.0 + np.asarray(drift, float) * smooth_start(t, drift_time)
