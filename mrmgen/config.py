"""Configuration file -> validated, normalised `Chain` (the first stage of the data flow).

A Chain is what the configuration writes, validated, with the documented defaults of the keys it
leaves out and nothing derived: the gains chosen from the arm's dynamics are the design stage's
(mrmgen.design), which gives a designed Chain (`Chain.designed`) to the generators and the
simulation. Every unusable value raises `ConfigError`, which names the file, the key path
(`joints[2].gear_ratio`) and what is wrong. Nothing here knows about SymPy, CasADi or C, and
loading a file imports nothing heavy.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from mrmgen.checker import MAX_NAME_LENGTH, Checker, ConfigError
from mrmgen.inputs import MAX_INPUT_BYTES, read_input, read_text, read_toml
from mrmgen.modules import expand
from mrmgen.options import FRICTION_KEYS, JOINT_KEYS, MAX_JOINTS, SECTIONS, SIMULATION_ONLY, Section, parse_section
from mrmgen.sections import Sections
from mrmgen.soundness import check_chain

# Re-exported: callers read the loader's errors, limits and readers from mrmgen.config.
__all__ = [
    "FRICTION_KEYS",
    "GRAVITY",
    "MAX_INPUT_BYTES",
    "MAX_NAME_LENGTH",
    "Chain",
    "ConfigError",
    "Friction",
    "Joint",
    "Link",
    "as_chain",
    "from_dict",
    "load",
    "read_input",
    "read_text",
    "read_toml",
    "with_overrides",
]

GRAVITY = (0.0, 0.0, -9.81)  # robot.gravity by default: the base's z axis points up (m/s^2)


@dataclass(frozen=True)
class Friction:
    """Nominal friction of eq. (4): f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn(qd)."""

    viscous: float = 0.0  # f_b
    coulomb: float = 0.0  # f_c
    static: float = 0.0  # f_s
    stribeck: float = 0.0  # f_t

    def as_tuple(self) -> tuple[float, float, float, float]:
        return tuple(getattr(self, k) for k in FRICTION_KEYS)


@dataclass(frozen=True)
class Link:
    """The child link of a joint (URDF <inertial> semantics)."""

    mass: float = 0.0
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[float, float, float, float, float, float] = (0.0,) * 6  # ixx iyy izz ixy ixz iyz


@dataclass(frozen=True)
class Joint:
    """One module: joint axis h_q and motor axis h_m (unit, in the joint frame), placement in the
    parent link frame (URDF origin), rotor inertia I_m, gear ratio beta, friction, child link."""

    name: str
    axis: tuple[float, float, float]
    motor_axis: tuple[float, float, float]
    origin_xyz: tuple[float, float, float]
    origin_rpy: tuple[float, float, float]
    rotor_inertia: float
    gear_ratio: float
    friction: Friction
    link: Link

    def as_dict(self) -> dict[str, Any]:
        """The joint as configuration data (a `[[joints]]` table, friction as its table)."""
        return {
            "name": self.name,
            "axis": list(self.axis),
            "motor_axis": list(self.motor_axis),
            "origin_xyz": list(self.origin_xyz),
            "origin_rpy": list(self.origin_rpy),
            "rotor_inertia": self.rotor_inertia,
            "gear_ratio": self.gear_ratio,
            "friction": dict(zip(FRICTION_KEYS, self.friction.as_tuple())),
            "link": {"mass": self.link.mass, "com": list(self.link.com), "inertia": list(self.link.inertia)},
        }


@dataclass(frozen=True)
class Chain(Sections):
    """A validated modular chain, base to tip, plus the optional sections with defaults filled
    (chain.controller, chain.intention, ...: typed properties from mrmgen.sections)."""

    name: str
    joints: tuple[Joint, ...]
    tool_xyz: tuple[float, float, float]
    gravity: tuple[float, float, float] = GRAVITY
    source: str = "<memory>"
    sections: dict[str, Section] = field(default_factory=dict, compare=False)
    catalogues: tuple[tuple[str, str], ...] = field(default=(), compare=False)  # module catalogues: (file, SHA-256)
    #: the design stage's output (mrmgen.design.ControllerDesign) for its designed chain, whose
    #: every designed key holds its chosen value; None for what a file or from_dict gives
    design: Any = field(default=None, compare=False, repr=False)

    @property
    def designed(self) -> bool:
        """Whether this is a design's output (every designed key chosen: mrmgen.design)."""
        return self.design is not None

    @property
    def n(self) -> int:
        return len(self.joints)

    def canonical(self) -> dict[str, Any]:
        """Plain-data form of everything that determines generated output (hashed in manifests):
        the simulation-only sections (human, plant, simulation) are left out."""
        return {
            "name": self.name,
            "gravity": list(self.gravity),
            "tool_xyz": list(self.tool_xyz),
            # friction as the list it has always been hashed as
            "joints": [{**j.as_dict(), "friction": list(j.friction.as_tuple())} for j in self.joints],
            "sections": {k: v.as_dict() for k, v in sorted(self.sections.items()) if k not in SIMULATION_ONLY},
            # the keys a file writes decide what the design may choose (a written default is kept)
            "written": {k: sorted(v.written) for k, v in sorted(self.sections.items()) if k not in SIMULATION_ONLY},
        }

    def config_hash(self) -> str:
        text = json.dumps(self.canonical(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def description_hash(self) -> str:
        """`config_hash` of the configuration as written: of the chain the design started from
        for a designed chain (manifests record it; the design's choices are recorded beside)."""
        return (self.design.chain if self.designed else self).config_hash()


# ----------------------------------------------------------------------------- loading

_TOP_KEYS = {"robot", "joints", "tool", "modules", "assembly"} | set(SECTIONS)
_ROBOT_KEYS = {"name", "gravity", "catalogue"}
_LINK_KEYS = {"mass", "com", "inertia"}
_TOOL_KEYS = {"origin_xyz"}


def load(path: str | Path) -> Chain:
    """Read and validate a configuration file."""
    path = Path(path)
    return from_dict(read_toml(path), source=str(path))


def with_overrides(chain: Chain, overrides: dict | None) -> Chain:
    """`chain` with some keys of its optional sections replaced, validated like the file:
    {"plant": {"axis_misalignment_deg": 5.0}, "human": {...}, ...}."""
    if not overrides:
        return chain
    ck = Checker(chain.source)
    sections = dict(chain.sections)
    for name, values in overrides.items():
        if name not in sections:
            ck.fail(name, "no such section")
        old = sections[name]
        derived = old.derived  # chosen by a design: chosen again from the new values
        raw = {k: v for k, v in old.as_dict().items() if k in old.written and k not in derived}
        raw.update(values)
        sections[name] = parse_section(name, raw, chain.n, ck)
    check_chain(ck, chain.joints, sections)
    return replace(chain, sections=sections, design=None)


def as_chain(config: Chain | str | Path) -> Chain:
    """`config` itself if it is a Chain, else the configuration file it names, loaded."""
    return config if isinstance(config, Chain) else load(config)


def from_dict(data: dict, source: str = "<memory>") -> Chain:
    """Validate plain data (as parsed from TOML) into a Chain."""
    ck = Checker(source)
    ck.table(data, "")
    assembled = expand(data, ck)  # an [assembly] of modules -> the plain joints/tool data, then checked
    data = assembled.data
    ck.unknown(data, _TOP_KEYS, "")

    if "robot" not in data:
        ck.fail("robot", "missing section [robot]")
    robot = ck.table(data["robot"], "robot")
    ck.unknown(robot, _ROBOT_KEYS, "robot")
    if "name" not in robot:
        ck.fail("robot.name", "missing key")
    name = ck.robot_name(robot["name"], "robot.name")
    gravity = ck.vec3(robot.get("gravity", list(GRAVITY)), "robot.gravity")

    joints_raw = data.get("joints")
    if joints_raw is None:
        ck.fail("joints", "no joints: add at least one [[joints]] table")
    if not isinstance(joints_raw, list):
        ck.fail("joints", "must be an array of tables ([[joints]])")
    if len(joints_raw) == 0:
        ck.fail("joints", "no joints: add at least one [[joints]] table")
    if len(joints_raw) > MAX_JOINTS:
        ck.fail("joints", f"at most {MAX_JOINTS} joints (docs/limits.md), got {len(joints_raw)}")
    joints = []
    seen: dict[str, int] = {}
    for i, raw in enumerate(joints_raw):
        joints.append(_joint(ck, raw, f"joints[{i}]"))
        jn = joints[-1].name
        if jn in seen:
            ck.fail(f"joints[{i}].name", f"duplicate joint name {jn!r} (also joints[{seen[jn]}])")
        seen[jn] = i

    # required, not defaulted: a tool point at the last joint's origin lies on its axis, where the
    # human's force hardly moves it, and every later warning would be about a point nobody chose
    if "tool" not in data:
        ck.fail("tool", "missing section [tool]: give the interaction point, [tool] origin_xyz = [x, y, z] (m)")
    tool = ck.table(data["tool"], "tool")
    ck.unknown(tool, _TOOL_KEYS, "tool")
    if "origin_xyz" not in tool:
        ck.fail("tool.origin_xyz", "missing key: the interaction point in the last link's frame, [x, y, z] (m)")
    tool_xyz = ck.vec3(tool["origin_xyz"], "tool.origin_xyz")

    n = len(joints)
    sections = {}
    for sec_name in SECTIONS:
        raw = data.get(sec_name, {})
        ck.table(raw, sec_name)
        sections[sec_name] = parse_section(sec_name, raw, n, ck)
    chain = Chain(
        name=name,
        joints=tuple(joints),
        tool_xyz=tool_xyz,
        gravity=gravity,
        source=source,
        sections=sections,
        catalogues=assembled.catalogues,
    )
    check_chain(ck, joints, chain.sections)
    return chain


def _joint(ck: Checker, raw: Any, key: str) -> Joint:
    raw = ck.table(raw, key)
    ck.unknown(raw, JOINT_KEYS, key)
    for required in ("name", "axis", "rotor_inertia", "gear_ratio"):
        if required not in raw:
            ck.fail(f"{key}.{required}", "missing key")
    name = ck.identifier(raw["name"], f"{key}.name")
    axis = ck.unit(raw["axis"], f"{key}.axis")
    motor_axis = ck.unit(raw["motor_axis"], f"{key}.motor_axis") if "motor_axis" in raw else axis
    origin_xyz = ck.vec3(raw.get("origin_xyz", [0.0, 0.0, 0.0]), f"{key}.origin_xyz")
    origin_rpy = ck.vec3(raw.get("origin_rpy", [0.0, 0.0, 0.0]), f"{key}.origin_rpy")
    rotor_inertia = ck.number(raw["rotor_inertia"], f"{key}.rotor_inertia", positive=True)
    gear_ratio = ck.number(raw["gear_ratio"], f"{key}.gear_ratio", positive=True)

    fr = ck.table(raw.get("friction", {}), f"{key}.friction")
    ck.unknown(fr, set(FRICTION_KEYS), f"{key}.friction")
    friction = Friction(**{k: ck.number(fr.get(k, 0.0), f"{key}.friction.{k}", nonneg=True) for k in FRICTION_KEYS})

    lk = ck.table(raw.get("link", {}), f"{key}.link")
    ck.unknown(lk, _LINK_KEYS, f"{key}.link")
    mass = ck.number(lk.get("mass", 0.0), f"{key}.link.mass", nonneg=True)
    com = ck.vec3(lk.get("com", [0.0, 0.0, 0.0]), f"{key}.link.com")
    ixx, iyy, izz, ixy, ixz, iyz = ck.vector(lk.get("inertia", [0.0] * 6), f"{key}.link.inertia", 6)
    inertia = (ixx, iyy, izz, ixy, ixz, iyz)
    for k, label in enumerate(("ixx", "iyy", "izz")):
        if inertia[k] < 0:
            ck.fail(f"{key}.link.inertia[{k}]", f"{label} must be >= 0, got {inertia[k]}")
    return Joint(
        name=name,
        axis=axis,
        motor_axis=motor_axis,
        origin_xyz=origin_xyz,
        origin_rpy=origin_rpy,
        rotor_inertia=rotor_inertia,
        gear_ratio=gear_ratio,
        friction=friction,
        link=Link(mass=mass, com=com, inertia=inertia),
    )
