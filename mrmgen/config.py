"""Configuration file -> validated, normalised `Chain` (the first stage of the data flow).

Every unusable value raises `ConfigError`, which names the file, the key path
(`joints[2].gear_ratio`) and what is wrong. Nothing here knows about SymPy, CasADi or C.
"""

from __future__ import annotations

import difflib
import errno
import hashlib
import json
import math
import os
import re
import stat
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, NoReturn

from mrmgen.options import MAX_JOINTS, MAX_MAGNITUDE, MIN_MAGNITUDE, SECTIONS, SIMULATION_ONLY, Section, parse_section
from mrmgen.soundness import check_chain, check_joints

_C_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")  # used with fullmatch: `$` would accept a trailing newline
# The robot name prefixes every CasADi function (`<name>_idc`) and file (`<name>_controller.c`):
# CasADi 3.8's Function::check_name wants a letter first, then letters, digits and single
# underscores, and refuses the keywords null, jac, hess; a trailing '_' would make '<name>__idc'.
_CASADI_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*")
_CASADI_KEYWORDS = {"null", "jac", "hess"}
# Robot and joint names: at most this many characters (file names stay far below the 255 bytes
# of a file name: CasADi fails with "Error opening stream" from a 248-character robot name on)
MAX_NAME_LENGTH = 64
# C keywords and names the generated code uses itself: a robot named like one would not compile.
_C_RESERVED = {
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "casadi",
}

# Robot names N for which a generated name N_<suffix> is one the templates or CasADi emit on their
# own (ctl_real, model_fk, casadi_real): the build would fail on a redefinition.
# tests/test_faults_config.py recomputes this set from the generated sources.
_C_COLLIDING = {"casadi", "ctl", "model"}

GRAVITY = (0.0, 0.0, -9.81)  # robot.gravity by default: the base's z axis points up (m/s^2)


class ConfigError(ValueError):
    """An unusable configuration: `str()` is the one-line message shown to the user."""

    def __init__(self, file: str | Path, key: str, problem: str):
        self.file, self.key, self.problem = str(file), key, problem
        super().__init__(f"{self.file}: {key}: {problem}" if key else f"{self.file}: {problem}")


@dataclass(frozen=True)
class Friction:
    """Nominal friction of eq. (4): f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn(qd)."""

    viscous: float = 0.0  # f_b
    coulomb: float = 0.0  # f_c
    static: float = 0.0  # f_s
    stribeck: float = 0.0  # f_t

    def as_tuple(self) -> tuple[float, float, float, float]:
        return tuple(getattr(self, k) for k in FRICTION_KEYS)


FRICTION_KEYS = ("viscous", "coulomb", "static", "stribeck")  # the order of f_b, f_c, f_s, f_t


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
class Chain:
    """A validated modular chain, base to tip, plus the optional sections with defaults filled."""

    name: str
    joints: tuple[Joint, ...]
    tool_xyz: tuple[float, float, float]
    gravity: tuple[float, float, float] = GRAVITY
    source: str = "<memory>"
    sections: dict[str, Section] = field(default_factory=dict, compare=False)
    catalogues: tuple[tuple[str, str], ...] = field(default=(), compare=False)  # module catalogues: (file, SHA-256)

    @property
    def n(self) -> int:
        return len(self.joints)

    def __getattr__(self, name: str) -> Any:
        # chain.controller, chain.intention, ...: the optional sections by name.
        sections = self.__dict__.get("sections", {})
        if name in sections:
            return sections[name]
        raise AttributeError(name)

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
        }

    def config_hash(self) -> str:
        text = json.dumps(self.canonical(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


# ----------------------------------------------------------------------------- value checks


class _Checker:
    """Value checks that raise ConfigError naming the file and key path."""

    def __init__(self, file: str | Path):
        self.file = str(file)

    def fail(self, key: str, problem: str) -> NoReturn:
        raise ConfigError(self.file, key, problem)

    def table(self, value: Any, key: str) -> dict:
        if not isinstance(value, dict):
            self.fail(key, f"must be a table, got {_kind(value)}")
        return value

    def unknown(self, table: dict, allowed: set[str], key: str) -> None:
        extra = sorted(set(table) - allowed)
        if extra:
            where = f"{key}." if key else ""
            close = difflib.get_close_matches(extra[0], sorted(allowed), n=1, cutoff=0.6)
            hint = f"did you mean {where}{close[0]}? " if close else ""
            self.fail(f"{where}{extra[0]}", f"unknown key ({hint}allowed: " + ", ".join(sorted(allowed)) + ")")

    def number(
        self, value: Any, key: str, *, positive: bool = False, nonneg: bool = False, bounded: bool = True
    ) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, f"must be a number, got {_kind(value)}")
        try:
            x = float(value)
        except OverflowError:  # an integer beyond the range of double
            x = math.inf
        if not math.isfinite(x):
            self.fail(key, f"must be finite, got {_short(value)}")
        if positive and not x > 0:
            self.fail(key, f"must be > 0, got {value}")
        if nonneg and x < 0:
            self.fail(key, f"must be >= 0, got {value}")
        if bounded and abs(x) > MAX_MAGNITUDE:
            self.fail(key, f"must be within +-{MAX_MAGNITUDE:g} (docs/limits.md), got {x:g}")
        if bounded and (positive or nonneg) and 0 < x < MIN_MAGNITUDE:
            self.fail(key, f"must be 0 or at least {MIN_MAGNITUDE:g} (docs/limits.md), got {x:g}")
        return x

    def vector(self, value: Any, key: str, length: int, *, bounded: bool = True) -> tuple[float, ...]:
        if not isinstance(value, list):
            self.fail(key, f"must be a list of {length} numbers, got {_kind(value)}")
        if len(value) != length:
            self.fail(key, f"must have {length} entries, got {len(value)}")
        return tuple(self.number(x, f"{key}[{k}]", bounded=bounded) for k, x in enumerate(value))

    def vec3(self, value: Any, key: str) -> tuple[float, float, float]:
        x, y, z = self.vector(value, key, 3)
        return x, y, z

    def unit(self, value: Any, key: str) -> tuple[float, float, float]:
        """A direction of any finite length, normalised; scaled by its largest component first,
        so that neither the squares of [0, 0, 1e200] overflow nor those of [0, 0, 1e-200] vanish."""
        v = self.vector(value, key, 3, bounded=False)
        big = max(abs(x) for x in v)
        if big == 0.0:
            self.fail(key, "must not be the zero vector")
        s = tuple(x / big for x in v)
        norm = math.sqrt(sum(x * x for x in s))
        return tuple(x / norm for x in s)  # type: ignore[return-value]

    def identifier(self, value: Any, key: str, casadi: bool = False) -> str:
        """A C identifier of at most MAX_NAME_LENGTH characters; `casadi`: also a valid CasADi
        function name prefix (see _CASADI_NAME)."""
        if not isinstance(value, str) or not _C_IDENT.fullmatch(value):
            self.fail(key, f"must be a C identifier (letters, digits, _; not starting with a digit), got {value!r}")
        if len(value) > MAX_NAME_LENGTH:
            self.fail(key, f"must be at most {MAX_NAME_LENGTH} characters, got {len(value)}")
        if value in _C_RESERVED:
            self.fail(key, f"{value!r} is a reserved word in C")
        if casadi and (not _CASADI_NAME.fullmatch(value) or value in _CASADI_KEYWORDS):
            self.fail(
                key,
                "must start with a letter and use single underscores between letters and digits "
                f"(no leading, trailing or double '_'; not null, jac, hess: CasADi's function names), got {value!r}",
            )
        return value

    def robot_name(self, value: Any, key: str) -> str:
        name = self.identifier(value, key, casadi=True)
        if name in _C_COLLIDING:
            self.fail(key, f"{name!r} would collide with the generated code's own names ({name}_...)")
        return name


def _short(value: Any) -> str:
    """A value for a message: an integer of 309 digits as its length, not its digits."""
    text = str(value)
    return text if len(text) <= 40 else f"{text[:12]}... ({len(text)} digits)"


def _kind(value: Any) -> str:
    return {
        bool: "a boolean",
        str: "a string",
        list: "a list",
        dict: "a table",
        int: "a number",
        float: "a number",
    }.get(type(value), type(value).__name__)


# ----------------------------------------------------------------------------- loading

_TOP_KEYS = {"robot", "joints", "tool", "modules", "assembly"} | set(SECTIONS)
_ROBOT_KEYS = {"name", "gravity", "catalogue"}
_JOINT_KEYS = {
    "name",
    "axis",
    "motor_axis",
    "origin_xyz",
    "origin_rpy",
    "rotor_inertia",
    "gear_ratio",
    "friction",
    "link",
}
_LINK_KEYS = {"mass", "com", "inertia"}
_TOOL_KEYS = {"origin_xyz"}


# Input files (configurations, catalogues, URDFs) are read whole: beyond this they are refused
# rather than read until memory runs out (/dev/zero); the largest real ones are a few hundred KB.
MAX_INPUT_BYTES = 64 * 1024 * 1024


def read_input(path: Path) -> bytes:
    """The bytes of the regular file `path`; OSError for what cannot be read, and for a FIFO, a
    device or a file over MAX_INPUT_BYTES (opened without blocking: a FIFO with no writer would
    hang the read)."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise OSError(errno.EINVAL, "not a regular file (a FIFO, a device or a folder)", str(path))
        data = f.read(MAX_INPUT_BYTES + 1)
    if len(data) > MAX_INPUT_BYTES:
        raise OSError(errno.EFBIG, f"larger than {MAX_INPUT_BYTES // (1024 * 1024)} MiB", str(path))
    return data


def read_text(path: Path, shown: str | Path | None = None) -> str:
    """The text of `path`, or a ConfigError naming `shown` (default: the path)."""
    shown = path if shown is None else shown
    try:
        return read_input(path).decode("utf-8")
    except FileNotFoundError:
        raise ConfigError(shown, "", "no such file") from None
    except OSError as exc:
        raise ConfigError(shown, "", f"cannot read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(shown, "", f"cannot read: {exc}") from None


def read_toml(path: Path) -> dict[str, Any]:
    """The TOML data of `path`, or a ConfigError naming it."""
    text = read_text(path)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(path, "", f"TOML syntax error: {exc}") from None
    except RecursionError:  # tomllib parses nested arrays and inline tables recursively
        raise ConfigError(path, "", "TOML syntax error: arrays or tables nested too deeply") from None


def load(path: str | Path) -> Chain:
    """Read and validate a configuration file."""
    path = Path(path)
    return from_dict(read_toml(path), source=str(path))


def with_overrides(chain: Chain, overrides: dict | None) -> Chain:
    """`chain` with some keys of its optional sections replaced, validated like the file:
    {"plant": {"axis_misalignment_deg": 5.0}, "human": {...}, ...}."""
    if not overrides:
        return chain
    ck = _Checker(chain.source)
    sections = dict(chain.sections)
    for name, values in overrides.items():
        if name not in sections:
            ck.fail(name, "no such section")
        derived = sections[name].derived  # left out of the file: chosen again from the new values
        raw = {k: v for k, v in sections[name].as_dict().items() if k not in derived}
        raw.update(values)
        sections[name] = parse_section(name, raw, chain.n, ck)
    if "controller" in overrides:
        written = set(chain.controller.as_dict()) - set(chain.controller.derived) | set(overrides.get("controller", {}))
        sections["controller"] = derived_gains(replace(chain, sections=sections), written)
    else:
        sections["controller"] = chain.controller
    check_chain(ck, chain.joints, sections)
    return replace(chain, sections=sections)


def as_chain(config: Chain | str | Path) -> Chain:
    """`config` itself if it is a Chain, else the configuration file it names, loaded."""
    return config if isinstance(config, Chain) else load(config)


def from_dict(data: dict, source: str = "<memory>") -> Chain:
    """Validate plain data (as parsed from TOML) into a Chain."""
    ck = _Checker(source)
    ck.table(data, "")
    from mrmgen.modules import expand  # an [assembly] of modules -> the plain joints/tool data

    assembled = expand(data, ck)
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

    tool = ck.table(data.get("tool", {}), "tool")
    ck.unknown(tool, _TOOL_KEYS, "tool")
    tool_xyz = ck.vec3(tool.get("origin_xyz", [0.0, 0.0, 0.0]), "tool.origin_xyz")

    n = len(joints)
    sections = {}
    for sec_name in SECTIONS:
        raw = data.get(sec_name, {})
        ck.table(raw, sec_name)
        sections[sec_name] = parse_section(sec_name, raw, n, ck)
    sections["controller"] = _derived_bounds(sections["controller"], sections["intention"], joints)
    chain = Chain(
        name=name,
        joints=tuple(joints),
        tool_xyz=tool_xyz,
        gravity=gravity,
        source=source,
        sections=sections,
        catalogues=assembled.catalogues,
    )
    check_joints(ck, joints)  # before the dynamics the gains are chosen from
    sections["controller"] = derived_gains(chain, set(data.get("controller", {})))
    check_chain(ck, joints, sections)
    return chain


def derived_gains(chain: Chain, written: set[str]) -> Section:
    """[controller] with the gains the file leaves out chosen from the arm (mrmgen.defaults)."""
    from mrmgen.defaults import apply

    return apply(chain, written)


def _derived_bounds(c: Section, it: Section, joints: list[Joint]) -> Section:
    """The plausibility bounds of the controller's inputs left at 0 (options.SECTIONS: force_limit,
    joint_speed_limit), derived from the fuzzy labels: far beyond the last label, where the
    memberships no longer change and no hand-guided motion goes; torque_sensor_limit from what
    the motor can hold through the gear (tau_c / beta against tau, MODEL.md 1), ten times over."""
    values = c.as_dict()
    if values["force_limit"] == 0.0:
        values["force_limit"] = 20.0 * (max(abs(x) for x in it.force_centres) + it.force_width)
    if values["joint_speed_limit"] == 0.0:
        values["joint_speed_limit"] = 10.0 * (max(abs(x) for x in c.rate_centres) + c.rate_width)
    values["torque_sensor_limit"] = [
        lim if lim > 0.0 else 10.0 * j.gear_ratio * tau
        for lim, j, tau in zip(c.torque_sensor_limit, joints, c.torque_limit)
    ]
    return Section("controller", {k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})


def _joint(ck: _Checker, raw: Any, key: str) -> Joint:
    raw = ck.table(raw, key)
    ck.unknown(raw, _JOINT_KEYS, key)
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
