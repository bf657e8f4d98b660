"""URDF -> mrmgen configuration: the serial chain between two links, as TOML text or plain data.

The URDF is parsed by Pinocchio (urdfdom), already a dependency. Pinocchio's model has one joint
per moving URDF joint, whose frame is the URDF joint frame (so its child link frame is the
configuration's link frame), and it has already composed every fixed joint into the next joint's
placement and merged the inertia of fixed links into the moving link they hang from (the URDF
<inertial> origin rpy included). What this module adds:

- the chain: walked from the tip up to the base; only revolute and continuous joints become
  modules. Prismatic, floating, planar and mimic joints in the chain, a tip that is not past the
  base, or a moving joint branching off a link between them are refused with a `ConfigError`
  naming the URDF file and the joint or link.
- past the tip: any joints there (a gripper's fingers, the rest of an arm) are locked at their
  zero position and their links' inertia is merged into the tip's moving link.
- base: the configuration's base frame is the base link's frame; gravity (the URDF root's -z,
  9.81 m/s^2) is expressed in it, with any joints above the base at their zero position.
- tool: `tool_xyz` is a point in the tip link's frame (the tip may be fixed to the last moving
  link through fixed joints; that placement is composed). Left out (None), it is the tip link's
  origin, or, where that lies on the last joint's axis (a wrist, a leg's knee), the tip link's
  centre of mass (reader._auto_tool; the TOML says which).
- what a URDF has no word for (rotor inertia, gear ratio, Stribeck friction) comes from the
  arguments, or is estimated from the joint's <limit effort velocity> (`motors`: the gear ratio,
  rotor inertia and motor torque limit), and the TOML says so next to each value. A URDF
  <dynamics damping friction> (joint side) becomes the motor-side viscous and Coulomb friction
  divided by the gear ratio, unless
  `urdf_dynamics=False`; a zero there counts as absent.
- mimic joints in the chain are refused (a module is driven on its own); past the tip they are
  locked like any other joint, whatever the order of a mimic joint and its primary (Pinocchio
  resolves a mimic only when its primary comes first in the tree; the URDF's XML marks it still).
"""

from __future__ import annotations

import os
from collections.abc import Sequence

from mrmgen.urdf.reader import (
    DEFAULT_FRICTION,
    DEFAULT_GEAR_RATIO,
    DEFAULT_ROTOR_INERTIA,
    c_identifier,
    link_tree,
    read_chain,
)
from mrmgen.urdf.writer import as_dict, as_toml, write_config

__all__ = [
    "DEFAULT_FRICTION",
    "DEFAULT_GEAR_RATIO",
    "DEFAULT_ROTOR_INERTIA",
    "c_identifier",
    "import_urdf",
    "link_tree",
    "urdf_config_dict",
    "write_config",
]


def urdf_config_dict(
    urdf_path: str | os.PathLike,
    base_link: str,
    tip_link: str,
    *,
    tool_xyz: Sequence[float] | None = None,
    rotor_inertia: float | Sequence[float] | None = None,
    gear_ratio: float | Sequence[float] | None = None,
    friction: Sequence[float] | Sequence[Sequence[float]] | None = None,
    urdf_dynamics: bool = True,
    name: str | None = None,
) -> dict:
    """The chain from `base_link` to `tip_link` as plain configuration data (`config.from_dict`).

    `rotor_inertia` and `gear_ratio` are one number or one per joint; left out (None), they are
    estimated from the URDF's <limit effort velocity> where it has them (`motors`), else
    DEFAULT_ROTOR_INERTIA and DEFAULT_GEAR_RATIO, and a rotor lighter than a tenth of its load
    through the gear is raised to it (`motors.sized_rotor_inertia`); `friction` is
    (f_b, f_c, f_s, f_t) or one such 4-tuple per joint, left out DEFAULT_FRICTION scaled to each
    motor's torque limit (`motors.scaled_friction`). `name` defaults to a C identifier made
    from the URDF robot name. Raises `ConfigError(urdf_path, joint or link, problem)`.
    """
    return as_dict(
        read_chain(urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio, friction, urdf_dynamics, name)
    )


def import_urdf(
    urdf_path: str | os.PathLike,
    base_link: str,
    tip_link: str,
    *,
    tool_xyz: Sequence[float] | None = None,
    rotor_inertia: float | Sequence[float] | None = None,
    gear_ratio: float | Sequence[float] | None = None,
    friction: Sequence[float] | Sequence[Sequence[float]] | None = None,
    urdf_dynamics: bool = True,
    name: str | None = None,
) -> str:
    """The same configuration as `urdf_config_dict`, as commented TOML text."""
    return as_toml(
        read_chain(urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio, friction, urdf_dynamics, name)
    )
