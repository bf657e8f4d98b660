"""Motor data estimated from a URDF joint's <limit effort velocity> (docs/design.md, "Motor
data"): a URDF names what the joint delivers, not the drive behind it, so these are plausible
values, marked as estimates in the imported TOML.

- gear ratio: the motor's speed MOTOR_SPEED (rad/s, about 2900 rpm, a servo motor's rated speed)
  at the URDF's joint speed limit, beta = MOTOR_SPEED / velocity, rounded, within GEAR_RANGE;
- rotor inertia (motor plus gear input): geometric similarity of the drive, inertia growing as
  torque^(5/3) (torque ~ r^3, inertia ~ r^5), through the default drive REFERENCE (5e-5 kg m^2
  behind 2 N m at a 100:1 gear, i.e. 200 N m at the joint), I_m = 5e-5 (effort / 200)^(5/3);
- motor torque limit: effort / beta (controller.torque_limit).
"""

from __future__ import annotations

import math

MOTOR_SPEED = 300.0  # rad/s at the joint's speed limit
GEAR_RANGE = (30.0, 200.0)  # gear ratios of harmonic and planetary drives of robot joints
REFERENCE = (5.0e-5, 200.0)  # (I_m kg m^2, joint torque N m) of the default drive
INERTIA_EXPONENT = 5.0 / 3.0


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
