"""A chain as MuJoCo MJCF text, in the frames of the URDF export (`mrmgen.urdf.export`): each
module is a body `<joint>_link` placed at the joint frame (origin xyz, rpy), with one hinge joint
about its unit axis at the body origin, and the link's <inertial>; the tool point is the site
`tool` of the last body.

What MuJoCo models and how the writer maps eq. (1) onto it (docs/mujoco.md):
- the rotor's reflected inertia I_m beta^2 is the joint's `armature` (the IDC of eq. (2)-(3),
  the rotor's coupling to the link it sits on, has no MJCF word: the MuJoCo plant adds it);
- with `friction`: MuJoCo's friction acts on the link side, so the motor-side viscous f_b and
  Coulomb f_c of eq. (4) become `damping` = beta f_b (exact) and `frictionloss` = beta f_c (a
  dry-friction constraint: Coulomb only; the Stribeck term f_s, f_t and a ripple have no MJCF
  word and are left out);
- a motor per joint with `gear` = beta: its control is the motor-side torque tau of eq. (1);
- joint ranges from controller.position_lower / position_upper where configured.
MuJoCo refuses a moving body whose mass or a principal moment of inertia is below its mjMINVAL
(1e-15), and principal moments that break A + B >= C by any rounding: such a link (massless, a
point mass, a lamina) is written with FLOOR, or C just below A + B, instead, and the file says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from mrmgen.checker import ConfigError
from mrmgen.config import Chain
from mrmgen.options import MAX_MAGNITUDE

TOOL_SITE, HUMAN_BODY, TABLE_GEOM, TOOL_GEOM = "tool", "human", "scene_plane", "tool_tip"
FLOOR = 1e-12  # kg, kg m^2: the least mass and principal moment written for a moving body


def link_name(chain: Chain, k: int) -> str:
    return f"{chain.joints[k].name}_link"  # as mrmgen.urdf.export


def _v(values) -> str:
    return " ".join(repr(float(v)) for v in values)  # repr: every double round-trips exactly


@dataclass(frozen=True)
class Plane:
    """A rigid plane the tool tip (a sphere of `radius` at the tool point) can touch."""

    point: tuple[float, float, float]
    normal: tuple[float, float, float]  # towards the robot's side
    friction: float  # sliding friction coefficient (MuJoCo's friction[0])
    radius: float  # m
    time_constant: float  # s: MuJoCo's solref[0], with damping ratio 1


def default_timestep(chain: Chain) -> float:
    """MuJoCo's RK4 step for the chain: T_s / simulation.substeps, as mrmgen's own plant steps."""
    return float(chain.controller.sample_period) / int(chain.simulation.substeps)


def scene_plane(chain: Chain, timestep: float | None = None) -> Plane | None:
    """The contact plane of `[scene]` (None for contact = "none"); a zero normal, or a contact
    time constant shorter than two steps of `timestep` (MuJoCo's rule for a stable contact), is a
    ConfigError naming the key."""
    sc = chain.scene
    if sc.contact == "none":
        return None
    normal = [float(v) for v in sc.plane_normal]
    norm = math.sqrt(sum(v * v for v in normal))
    if not norm > 1e-9:
        raise ConfigError(chain.source, "scene.plane_normal", f"must not be zero, got {normal}")
    h = default_timestep(chain) if timestep is None else float(timestep)
    if not float(sc.time_constant) >= 2 * h:
        raise ConfigError(
            chain.source,
            "scene.time_constant",
            f"must be at least two RK4 steps (2 T_s / substeps = {2 * h:g} s), got {sc.time_constant:g}",
        )
    return Plane(
        point=(float(sc.plane_point[0]), float(sc.plane_point[1]), float(sc.plane_point[2])),
        normal=(normal[0] / norm, normal[1] / norm, normal[2] / norm),
        friction=float(sc.friction),
        radius=float(sc.tool_radius),
        time_constant=float(sc.time_constant),
    )


def _quat_zaxis(normal) -> tuple[float, float, float, float]:
    """A unit quaternion (w, x, y, z) turning e_z onto the unit vector `normal`."""
    nx, ny, nz = (float(c) for c in normal)
    norm = math.sqrt(nx * nx + ny * ny + nz * nz)
    nx, ny, nz = nx / norm, ny / norm, nz / norm
    if nz < -1.0 + 1e-12:
        return (0.0, 1.0, 0.0, 0.0)  # a half turn about x
    w = math.sqrt((1.0 + nz) / 2.0)
    return (w, -ny / (2.0 * w), nx / (2.0 * w), 0.0)  # about e_z x n


def _inertial(link) -> tuple[str, bool]:
    """The <inertial> element of a link, and whether it differs from the configuration's: MuJoCo
    refuses a moving body whose mass or a principal moment is below its mjMINVAL (written as
    FLOOR), and principal moments A + B < C however little (the configuration accepts 1e-9
    relative of rounding, e.g. a lamina's: written with C a little below A + B)."""
    import numpy as np

    ixx, iyy, izz, ixy, ixz, iyz = (float(v) for v in link.inertia)
    inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    moments, axes = np.linalg.eigh(inertia)  # ascending
    mass = float(link.mass)
    fixed = np.maximum(moments, FLOOR)
    fixed[2] = min(fixed[2], (fixed[0] + fixed[1]) * (1.0 - 1e-13))  # MuJoCo's check has no tolerance
    changed = mass < FLOOR or bool(np.any(fixed != moments))
    if changed:
        inertia = axes @ np.diag(fixed) @ axes.T
        mass = max(mass, FLOOR)
    full = (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])
    return f'<inertial pos="{_v(link.com)}" mass="{mass!r}" fullinertia="{_v(full)}"/>', changed


def chain_mjcf(
    chain: Chain,
    *,
    timestep: float | None = None,
    friction: bool = True,
    torque_limits: bool = True,
    human: bool = False,
    plane: Plane | None = None,
    nuserdata: int = 0,
    note: str = "",
) -> str:
    """MJCF text of `chain` (see the module docstring). `timestep`: MuJoCo's RK4 step (default
    T_s / simulation.substeps); `friction`: write damping and frictionloss (False for a plant that
    applies eq. (4) itself); `torque_limits`: the motors' ctrlrange from controller.torque_limit;
    `human`: a mocap body for the simulated human's intended point; `plane`: a contact plane and
    the tool-tip sphere that touches it; `nuserdata`: mjData.userdata's size; `note`: a comment."""
    n = chain.n
    ctl = chain.controller
    if timestep is None:
        timestep = default_timestep(chain)
    ranged = [
        float(lo) > -MAX_MAGNITUDE or float(hi) < MAX_MAGNITUDE
        for lo, hi in zip(ctl.position_lower, ctl.position_upper)
    ]
    # nothing to collide, nothing to constrain: MuJoCo skips its collision and constraint stages
    off = ([] if plane is not None else ['contact="disable"']) + (
        [] if plane or any(ranged) else ['constraint="disable"']
    )
    flags = f"\n    <flag {' '.join(off)}/>" if off else ""
    lines = [
        f"<mujoco model={quoteattr(chain.name)}>",
        f"  <!-- {note} -->" if note else None,
        '  <compiler angle="radian" eulerseq="XYZ" inertiafromgeom="false" autolimits="true"/>',
        f'  <option integrator="RK4" timestep="{float(timestep)!r}" gravity="{_v(chain.gravity)}">{flags}',
        "  </option>",
        f'  <size nuserdata="{int(nuserdata)}"/>' if nuserdata else None,
        "  <default>",
        '    <geom contype="0" conaffinity="0" rgba="0.6 0.65 0.7 1"/>',
        "  </default>",
        "  <worldbody>",
    ]
    floored = []
    reach = sum(math.dist((0, 0, 0), j.origin_xyz) for j in chain.joints) + math.dist((0, 0, 0), chain.tool_xyz)
    radius = max(0.005, 0.03 * reach / max(1, n))  # the links' drawing only: no mass, no contact
    for k, j in enumerate(chain.joints):
        ind = "    " + "  " * k
        lo, hi = float(ctl.position_lower[k]), float(ctl.position_upper[k])
        norm = math.sqrt(sum(float(a) ** 2 for a in j.axis))
        fr, beta = j.friction, float(j.gear_ratio)
        attrs = [
            f"name={quoteattr(j.name)}",
            'type="hinge"',
            f'axis="{_v(float(a) / norm for a in j.axis)}"',
            f'armature="{float(j.rotor_inertia) * beta**2!r}"',
        ]
        if friction:
            attrs += [f'damping="{beta * float(fr.viscous)!r}"', f'frictionloss="{beta * float(fr.coulomb)!r}"']
        if ranged[k]:
            attrs.append(f'range="{lo!r} {hi!r}"')
        inertial, floor = _inertial(j.link)
        if floor:
            floored.append(j.name)
        tip = chain.joints[k + 1].origin_xyz if k + 1 < n else chain.tool_xyz
        lines += [
            f'{ind}<body name={quoteattr(link_name(chain, k))} pos="{_v(j.origin_xyz)}" euler="{_v(j.origin_rpy)}">',
            f"{ind}  <joint {' '.join(attrs)}/>",
            f"{ind}  {inertial}",
        ]
        if math.dist((0, 0, 0), tip) > 1e-9:
            lines.append(f'{ind}  <geom type="capsule" fromto="0 0 0 {_v(tip)}" size="{radius!r}"/>')
        else:
            lines.append(f'{ind}  <geom type="sphere" size="{radius!r}"/>')
    ind = "    " + "  " * n
    lines.append(f'{ind}<site name="{TOOL_SITE}" pos="{_v(chain.tool_xyz)}" size="{radius!r}" rgba="1 0.5 0 1"/>')
    if plane is not None:
        lines.append(
            f'{ind}<geom name="{TOOL_GEOM}" type="sphere" pos="{_v(chain.tool_xyz)}" size="{float(plane.radius)!r}" '
            'contype="1" conaffinity="1" condim="3" rgba="1 0.5 0 1"/>'
        )
    lines += [f"    {'  ' * k}</body>" for k in reversed(range(n))]
    if plane is not None:
        lines.append(
            f'    <geom name="{TABLE_GEOM}" type="plane" pos="{_v(plane.point)}" '
            f'quat="{_v(_quat_zaxis(plane.normal))}" size="0 0 1" contype="1" conaffinity="1" condim="3" '
            f'friction="{float(plane.friction)!r} 0.005 0.0001" solref="{float(plane.time_constant)!r} 1" '
            'rgba="0.8 0.75 0.6 1"/>'
        )
    if human:
        lines.append(
            f'    <body name="{HUMAN_BODY}" mocap="true">'
            f'<geom type="sphere" size="{radius!r}" rgba="0.2 0.6 1 0.5"/></body>'
        )
    lines += ["  </worldbody>", "  <actuator>"]
    for k, j in enumerate(chain.joints):
        limit = f' ctrlrange="{-float(ctl.torque_limit[k])!r} {float(ctl.torque_limit[k])!r}"' if torque_limits else ""
        name, joint = quoteattr(j.name + "_motor"), quoteattr(j.name)
        lines.append(f'    <motor name={name} joint={joint} gear="{float(j.gear_ratio)!r}"{limit}/>')
    lines += ["  </actuator>", "</mujoco>"]
    if floored:
        lines.insert(
            2,
            f"  <!-- written as MuJoCo accepts them (mass and principal moments >= {FLOOR:g}, A + B >= C): "
            f"the inertia of {', '.join(floored)} -->",
        )
    return "\n".join(line for line in lines if line is not None) + "\n"
