"""Motor data estimated from a URDF joint's <limit effort velocity> (docs/design.md, "Motor
data"): a URDF names what the joint delivers, not the drive behind it, so these are plausible
values, marked as estimates in the imported TOML.

- gear ratio: the motor's speed MOTOR_SPEED (rad/s, about 2900 rpm, a servo motor's rated speed)
  at the URDF's joint speed limit, beta = MOTOR_SPEED / velocity, rounded, within GEAR_RANGE;
- rotor inertia (motor plus gear input): geometric similarity of the drive, inertia growing as
  torque^(5/3) (torque ~ r^3, inertia ~ r^5), through the default drive REFERENCE (5e-5 kg m^2
  behind 2 N m at a 100:1 gear, i.e. 200 N m at the joint), I_m = 5e-5 (effort / 200)^(5/3);
- motor torque limit: effort / beta (controller.torque_limit);
- servo sizing: a drive is chosen so that its load's inertia seen through the gear, max_q
  M_ii(q) / beta^2, is at most LOAD_RATIO times its rotor's (the servo makers' load-to-motor
  inertia ratio); the similarity law above gives a far lighter rotor for a small joint (a
  pan-tilt head, a finger: 1e-8 kg m^2 behind 2 N m), which no drive has and which would leave
  the torque loop of eq. (37) a rotor hundreds of times lighter than its link, so I_m is raised
  to max_q M_ii / (LOAD_RATIO beta^2) where the law falls below it;
- friction: the default drive's (reader.DEFAULT_FRICTION, for FRICTION_TORQUE of motor torque)
  scaled with the motor's torque limit, as the drive's size scales it.
"""

from __future__ import annotations

import math

MOTOR_SPEED = 300.0  # rad/s at the joint's speed limit
GEAR_RANGE = (30.0, 200.0)  # gear ratios of harmonic and planetary drives of robot joints
REFERENCE = (5.0e-5, 200.0)  # (I_m kg m^2, joint torque N m) of the default drive
INERTIA_EXPONENT = 5.0 / 3.0
LOAD_RATIO = 10.0  # largest load-to-rotor inertia ratio, through the gear, of a sized drive
FRICTION_TORQUE = 2.0  # N m: the motor torque limit of the drive whose friction is the default


def gear_ratio(velocity: float) -> float | None:
    """beta from the URDF's joint speed limit (rad/s); None when the URDF gives none (0)."""
    if not velocity > 0 or not math.isfinite(velocity):
        return None
    return float(min(max(round(MOTOR_SPEED / velocity), GEAR_RANGE[0]), GEAR_RANGE[1]))


def rotor_inertia(effort: float) -> float | None:
    """I_m from the URDF's joint torque limit (N m); None when the URDF gives none (0)."""
    if not effort > 0 or not math.isfinite(effort):
        return None
    i_ref, e_ref = REFERENCE
    return float(f"{i_ref * (effort / e_ref) ** INERTIA_EXPONENT:.3g}")


def torque_limit(effort: float, beta: float) -> float | None:
    """The motor torque (N m) that gives the URDF's joint torque limit through the gear."""
    if not effort > 0 or not math.isfinite(effort):
        return None
    return float(f"{effort / beta:.4g}")


def sized_rotor_inertia(inertia: float, load: float, beta: float) -> float:
    """`inertia` raised to load / (LOAD_RATIO beta^2) where it is below (kg m^2).

    :param inertia: the rotor inertia estimated from the effort, or the default
    :param load: max over the postures of M_ii, the inertia joint i moves (kg m^2, joint side)
    :param beta: the gear ratio
    """
    least = load / (LOAD_RATIO * beta * beta)
    return inertia if inertia >= least else float(f"{least:.3g}")


def scaled_friction(default: tuple[float, ...], torque_limit: float | None) -> list[float]:
    """The default (f_b, f_c, f_s, f_t) for a drive of `torque_limit` (N m, motor side; None: the
    default drive's): f_b, f_c, f_s scaled by torque_limit / FRICTION_TORQUE, f_t kept."""
    k = 1.0 if torque_limit is None else torque_limit / FRICTION_TORQUE
    return [float(f"{default[0] * k:.3g}"), float(f"{default[1] * k:.3g}"), float(f"{default[2] * k:.3g}"), default[3]]
