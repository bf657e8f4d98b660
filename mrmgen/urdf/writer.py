"""The imported chain (`reader._Import`) as configuration data and as commented TOML text."""

from __future__ import annotations

import json
import os
import re
import tempfile
import tomllib
from pathlib import Path

from mrmgen.config import FRICTION_KEYS, ConfigError, from_dict
from mrmgen.errors import naming
from mrmgen.options import SECTIONS
from mrmgen.urdf.reader import _Import

TORQUE_LIMIT = SECTIONS["controller"]["torque_limit"].default  # where a joint has no <limit effort>


def write_config(text: str, path: str | os.PathLike) -> Path:
    """Write configuration text to `path` (replacing a file there) through a temporary file in
    the same folder, so that a reader never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would become the file's mode
        os.replace(tmp, path)
    except OSError as exc:  # a full disk: name the file the user asked for (write() names none)
        Path(tmp).unlink(missing_ok=True)
        raise naming(exc, path) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def as_dict(imp: _Import) -> dict:
    data = {
        "robot": {"name": imp.name, "gravity": imp.gravity},
        "joints": [
            {
                "name": m.name,
                "axis": m.axis,
                "origin_xyz": m.xyz,
                "origin_rpy": m.rpy,
                "rotor_inertia": m.rotor_inertia,
                "gear_ratio": m.gear_ratio,
                "friction": dict(zip(FRICTION_KEYS, m.friction)),
                "link": {"mass": m.mass, "com": m.com, "inertia": m.inertia},
            }
            for m in imp.modules
        ],
        "tool": {"origin_xyz": imp.tool},
    }
    limits = [m.torque_limit for m in imp.modules]
    if any(v is not None for v in limits):  # the motor torque that gives the URDF's effort
        data["controller"] = {"torque_limit": [TORQUE_LIMIT if v is None else v for v in limits]}
    try:
        from_dict(data, source=imp.source)  # what we hand out must be a valid configuration
    except ConfigError as exc:
        m = re.match(r"joints\[(\d+)\]", exc.key)
        if m is None:
            raise
        joint = imp.modules[int(m.group(1))].urdf_joint  # the element of the URDF it came from
        raise ConfigError(exc.file, exc.key, f"{exc.problem} (URDF joint {joint!r})") from None
    return data


_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f", "\r": "\\r"}


def _toml_string(text: str) -> str:
    """A TOML basic string: quotes, backslashes and every control character escaped."""
    out = []
    for ch in text:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _c(text: object) -> str:
    """A name inside a TOML comment: as is when printable, else its Python repr (a newline or
    another control character would end the comment or make the file invalid)."""
    s = str(text)
    return s if s.isprintable() else repr(s)


def _v(x) -> str:
    if isinstance(x, str):
        return _toml_string(x)
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_v(e) for e in x) + "]"
    return repr(float(x))


def _line(key: str, value, comment: str = "") -> str:
    text = f"{key} = {_v(value)}"
    return f"{text:<40} # {comment}" if comment else text


def _motor_note(imp: _Import, m, key: str) -> str:
    note = m.notes.get(key, imp.notes[key])
    if note == "estimated":
        limit = f"effort {m.effort:g} N m" if key == "rotor_inertia" else f"velocity {m.velocity:g} rad/s"
        return f"estimated from the URDF <limit {limit}> (docs/stability.md)"
    return f"not in a URDF: {note}"


def as_toml(imp: _Import) -> str:
    data = as_dict(imp)
    out = [
        f"# mrmgen configuration imported from {_c(imp.file_name)} (URDF robot {imp.robot!r}),",
        f"# the chain from link {imp.base!r} (base) to link {imp.tip!r} (tip).",
        "# From the URDF: joint axes and origins (fixed joints composed into the next joint's",
        "# origin) and link inertias (links fixed to a moving link, and everything past the tip with",
        "# its joints locked at zero, merged into that link). A URDF has no motor data: the values",
        "# marked 'default' are placeholders for your drives and those marked 'estimated' follow from",
        "# the URDF's joint limits (docs/stability.md): edit both for your drives. Friction is motor side",
        "# (N m); a URDF <dynamics> value is joint side, so it is divided by the gear ratio.",
        "",
        "[robot]",
        _line("name", imp.name, "a C identifier: prefix of every generated symbol"),
        _line("gravity", imp.gravity, "base link frame; URDF root z up, joints above the base at 0"),
    ]
    for m, j in zip(imp.modules, data["joints"]):
        out += [
            "",
            "[[joints]]",
            _line("name", j["name"], f"URDF {m.kind} joint {m.urdf_joint!r}"),
            _line("axis", j["axis"]),
            "# motor_axis: a URDF has none; it defaults to axis (an aligned module)",
            _line("origin_xyz", j["origin_xyz"], "in the parent link frame"),
            _line("origin_rpy", j["origin_rpy"]),
            _line("rotor_inertia", j["rotor_inertia"], "kg m^2, " + _motor_note(imp, m, "rotor_inertia")),
            _line("gear_ratio", j["gear_ratio"], _motor_note(imp, m, "gear_ratio")),
            "[joints.friction]",
        ]
        out += [_line(k, j["friction"][k], note) for k, note in zip(FRICTION_KEYS, m.friction_note)]
        out.append(f"[joints.link]{'':<27} # URDF link(s): {', '.join(map(_c, m.links))}")
        if m.locked:
            out.append(f"# + past the tip, locked at 0: {', '.join(map(_c, m.locked))}")
        out += [
            _line("mass", j["link"]["mass"], "kg"),
            _line("com", j["link"]["com"], "link frame"),
            _line("inertia", j["link"]["inertia"], "ixx iyy izz ixy ixz iyz about the com"),
        ]
    if "controller" in data:
        out += [
            "",
            "[controller]",
            "# estimated: URDF <limit effort> / gear_ratio per joint (docs/stability.md), "
            f"{TORQUE_LIMIT:g} where the URDF has none",
            _line("torque_limit", data["controller"]["torque_limit"], "N m, motor side"),
        ]
    out += [
        "",
        "[tool]",
        f"# the point {_v(imp.tool_given)} in the tip link {imp.tip!r}, in the last joint's link frame",
        _line("origin_xyz", data["tool"]["origin_xyz"]),
    ]
    text = "\n".join(out) + "\n"
    if tomllib.loads(text) != json.loads(json.dumps(data)):  # no URDF name can change what the file says
        raise ConfigError(imp.file_name, "", "the configuration text does not read back as the imported chain")
    return text
