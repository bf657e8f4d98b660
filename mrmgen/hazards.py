"""Warnings before it hurts (docs/safety.md): configurations that are legal but unsafe or weak on
the robot, each stated with the number behind it and the documented threshold it crossed.

Only the configuration's types: generation, simulation and the target test all use it."""

from __future__ import annotations

import math

from mrmgen.config import Chain

#: The last joint moves the tool point at |r| m/rad, r its distance from the joint's axis; below
#: this (m) a rotation of that joint hardly moves the point the human holds (URDF tips often
#: lie on the axis), and the inverse kinematics leans on the other joints or stalls.
TOOL_AXIS_DISTANCE_M = 0.01

#: Smallest singular value of J (m/rad) along the human's intended path below which the path
#: passes near a singularity: 1 cm/s of tool speed there needs more than 1 rad/s of joint speed.
PATH_SINGULAR_VALUE_M = 0.01


def tool_axis_distance(chain: Chain) -> float:
    """Distance (m) of the tool point from the last joint's axis: the joint frame's origin along
    the unit axis, and the tool point given in that frame (a rotation about the axis keeps both)."""
    a = [float(v) for v in chain.joints[-1].axis]
    norm = math.sqrt(sum(v * v for v in a))
    t = [float(v) for v in chain.tool_xyz]
    along = sum(ti * ai for ti, ai in zip(t, a)) / norm
    return math.sqrt(max(sum(ti * ti for ti in t) - along * along, 0.0))


def tool_warnings(chain: Chain) -> list[str]:
    """What generate and run report about the configuration's tool point (manifest `warnings`; no
    file name in them, so that the same configuration anywhere gives the same manifest)."""
    d = tool_axis_distance(chain)
    if d < TOOL_AXIS_DISTANCE_M:
        return [
            f"tool.origin_xyz: the tool point lies {d * 1000:.3g} mm from the axis of the last joint "
            f"({chain.joints[-1].name}), below {TOOL_AXIS_DISTANCE_M * 1000:g} mm: that joint can hardly move it"
        ]
    return []


def path_mismatch_warning(controller_path: str, plant_path: str) -> str | None:
    """The controller's interaction path differs from the plant's (docs/explanation/model.md, section 9): a hazard."""
    if controller_path == plant_path:
        return None
    consequence = (
        "the law's - tau_jf acts a second time, against the human: the robot pushes back"
        if controller_path == "motor"
        else "the law leaves the human's motor-side torque uncompensated"
    )
    return (
        f'controller.interaction_path = "{controller_path}" but plant.interaction_path = "{plant_path}": '
        f"{consequence} (docs/explanation/model.md, section 9)"
    )


def singularity_warning(min_singular_value_m: float) -> str | None:
    if min_singular_value_m >= PATH_SINGULAR_VALUE_M:
        return None
    return (
        f"the human's intended path passes near a singularity: smallest singular value of J along it "
        f"{min_singular_value_m:.3g} m, below {PATH_SINGULAR_VALUE_M:g} m"
    )


def substeps_warning(substeps: int, needed: int) -> str | None:
    """A plant integrated with fewer RK4 steps per period than its fastest mode asks for
    (runtime/simulation/stiffness.py): the run is of the integrator, not of the robot."""
    if substeps >= needed:
        return None
    return (
        f"simulation.substeps = {substeps} is below the {needed} the plant's fastest mode needs for a stable "
        f"RK4 step: the run may show the integrator's instability, not the robot's; raise simulation.substeps "
        f"or leave it out (the default is raised for a stiff plant)"
    )


def timing_warning(instructions_per_step: float, clock_hz: float, sample_period: float) -> str | None:
    """A step's measured instructions (each at least one cycle of the target) against T_s at clock_hz."""
    step_s = instructions_per_step / clock_hz
    if not step_s > sample_period:
        return None
    return (
        f"one controller step takes at least {instructions_per_step:.0f} cycles = {step_s * 1e3:.3g} ms at "
        f"{clock_hz / 1e6:g} MHz, more than the sample period T_s = {sample_period * 1e3:g} ms"
    )
