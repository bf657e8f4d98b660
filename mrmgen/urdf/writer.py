"""The imported chain (`reader.ImportedChain`) as configuration data and as commented TOML text."""

from __future__ import annotations

import re
from typing import Any

from tomlkit.items import Table

from mrmgen.config import FRICTION_KEYS, ConfigError, from_dict
from mrmgen.options import SECTIONS
from mrmgen.toml_writer import array_of_tables, checked, document, nest, put, remark, table, value, write_config
from mrmgen.urdf.motors import LOAD_RATIO
from mrmgen.urdf.reader import ImportedChain

__all__ = ["as_dict", "as_toml", "write_config"]

TORQUE_LIMIT = SECTIONS["controller"]["torque_limit"].default  # where a joint has no <limit effort>


def as_dict(imp: ImportedChain) -> dict:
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


def _c(text: object) -> str:
    """A name inside a TOML comment: as is when printable, else its Python repr (a newline or
    another control character would end the comment or make the file invalid)."""
    s = str(text)
    return s if s.isprintable() else repr(s)


def _floats(x: Any) -> Any:
    """Every number of `x` as a float (the file writes 100.0 for a gear ratio given as 100)."""
    if isinstance(x, dict):
        return {k: _floats(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_floats(e) for e in x]
    return x if isinstance(x, str) else float(x)


def _motor_note(imp: ImportedChain, m, key: str) -> str:
    note = m.notes.get(key, imp.notes[key])
    if note == "sized":
        return (
            f"sized to the load: max M_ii {m.load_inertia:.3g} kg m^2 / ({LOAD_RATIO:g} gear_ratio^2), "
            "more than the URDF's effort suggests (docs/design.md)"
        )
    if note == "estimated":
        limit = f"effort {m.effort:g} N m" if key == "rotor_inertia" else f"velocity {m.velocity:g} rad/s"
        return f"estimated from the URDF <limit {limit}> (docs/design.md)"
    return f"not in a URDF: {note}"


_HEAD = [
    "From the URDF: joint axes and origins (fixed joints composed into the next joint's",
    "origin) and link inertias (links fixed to a moving link, and everything past the tip with",
    "its joints locked at zero, merged into that link). A URDF has no motor data: the values",
    "marked 'default' are placeholders for your drives and those marked 'estimated' follow from",
    "the URDF's joint limits (docs/design.md): edit both for your drives. Friction is motor side",
    "(N m); a URDF <dynamics> value is joint side, so it is divided by the gear ratio.",
]


def _joint_table(imp: ImportedChain, m: Any, j: dict) -> Table:
    """One `[[joints]]` table: the values of `j`, each with where it came from."""
    t = table()
    put(t, "name", j["name"], f"URDF {m.kind} joint {m.urdf_joint!r}")
    put(t, "axis", j["axis"])
    remark(t, "motor_axis: a URDF has none; it defaults to axis (an aligned module)")
    put(t, "origin_xyz", j["origin_xyz"], "in the parent link frame")
    put(t, "origin_rpy", j["origin_rpy"])
    put(t, "rotor_inertia", j["rotor_inertia"], "kg m^2, " + _motor_note(imp, m, "rotor_inertia"))
    put(t, "gear_ratio", j["gear_ratio"], _motor_note(imp, m, "gear_ratio"))
    friction = table()
    for k, note in zip(FRICTION_KEYS, m.friction_note):
        put(friction, k, j["friction"][k], note)
    nest(t, "friction", friction)
    link = table(note=f"URDF link(s): {', '.join(map(_c, m.links))}", header="[joints.link]")
    if m.locked:
        remark(link, f"+ past the tip, locked at 0: {', '.join(map(_c, m.locked))}")
    put(link, "mass", j["link"]["mass"], "kg")
    put(link, "com", j["link"]["com"], "link frame")
    put(link, "inertia", j["link"]["inertia"], "ixx iyy izz ixy ixz iyz about the com")
    nest(t, "link", link)
    return t


def as_toml(imp: ImportedChain) -> str:
    """The imported chain as a commented configuration file, checked to read back as `as_dict`."""
    data = _floats(as_dict(imp))
    doc = document(
        [
            f"mrmgen configuration imported from {_c(imp.file_name)} (URDF robot {imp.robot!r}),",
            f"the chain from link {imp.base!r} (base) to link {imp.tip!r} (tip).",
            *_HEAD,
        ]
    )
    robot = table()
    put(robot, "name", data["robot"]["name"], "a C identifier: prefix of every generated symbol")
    gravity_note = "base link frame; URDF root z up, joints above the base at 0"
    put(robot, "gravity", data["robot"]["gravity"], gravity_note)
    doc.append("robot", robot)
    joints = [_joint_table(imp, m, j) for m, j in zip(imp.modules, data["joints"])]
    doc.append("joints", array_of_tables(joints))
    if "controller" in data:
        controller = table()
        remark(
            controller,
            "estimated: URDF <limit effort> / gear_ratio per joint (docs/design.md), "
            f"{TORQUE_LIMIT:g} where the URDF has none",
        )
        put(controller, "torque_limit", data["controller"]["torque_limit"], "N m, motor side")
        doc.append("controller", controller)
    tool = table()
    given = value(_floats(imp.tool_given)).as_string()
    where = "" if imp.tool_source == "given" else f" ({imp.tool_source})"
    remark(tool, f"the point {given} in the tip link {imp.tip!r}{where}, in the last joint's link frame")
    put(tool, "origin_xyz", data["tool"]["origin_xyz"])
    doc.append("tool", tool)
    # no URDF name can change what the file says
    return checked(doc, data, imp.file_name, "the imported chain")
