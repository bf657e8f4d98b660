"""Module types, and the native TOML catalogue (`[modules.<type>]` tables) that describes them.

A module type is a small tree of rigid bodies joined by revolute joints, with a proximal
connector (where it mounts on the module before it) and a distal connector (where the next one
mounts). Both readers (this one and `timor.py`) produce the same `ModuleType`; `assembly.py`
composes instances of them into per-joint data. Poses are 4x4 homogeneous transforms.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mrmgen.checker import Checker
from mrmgen.modules.poses import FLIP, pose, rpy_matrix
from mrmgen.options import FRICTION_KEYS, JOINT_KEYS


@dataclass(frozen=True)
class Body:
    """A rigid body: mass, centre of mass and inertia about it (3x3), in the body frame."""

    id: str
    mass: float
    com: np.ndarray
    inertia: np.ndarray


@dataclass(frozen=True)
class Connector:
    """A connector's placement in its body's frame, z pointing out of the body."""

    id: str
    body: str
    pose: np.ndarray
    type: str = ""  # connectors of different non-empty types do not mate
    key: str = ""  # where it is defined, for messages
    size: tuple = ()  # nor do connectors of different non-empty sizes (a modules.json's `size`)


@dataclass(frozen=True)
class Value:
    """A parameter as the catalogue gives it, with the checker and key that report it if unusable."""

    value: Any
    ck: Checker
    key: str


@dataclass(frozen=True)
class ModuleJoint:
    """A revolute joint: joint frame = parent body frame * pose_parent; child body frame = joint
    frame * Rot(axis, q) * pose_child (Timor's parent2joint and joint2child). axis (h_q) and
    motor_axis (h_m) in the joint frame."""

    id: str
    parent: str
    child: str
    pose_parent: np.ndarray
    pose_child: np.ndarray
    axis: tuple[float, float, float]
    params: dict[str, Value]  # rotor_inertia, gear_ratio, motor_axis, friction.<key>: motor side
    # the database's joint limits (joint side): position_lower, position_upper, velocity, torque;
    # None where it gives none or an infinite one
    limits: dict[str, float | None] = field(default_factory=dict)


@dataclass(frozen=True)
class ModuleType:
    id: str
    bodies: dict[str, Body]
    joints: tuple[ModuleJoint, ...]
    connectors: dict[str, Connector]
    proximal: tuple[str, ...]  # candidate connector IDs (an instance may name one)
    distal: tuple[str, ...]
    ck: Checker = field(compare=False)
    key: str = ""  # "modules.<type>" or 'module "<ID>"': where the type is defined


# ----------------------------------------------------------------------------- native TOML

_MODULE_KEYS = {"body", "joints", "proximal", "distal"}
_BODY_KEYS = {"mass", "com", "inertia"}
_CONNECTOR_KEYS = {"xyz", "rpy", "type"}
_MODULE_JOINT_KEYS = JOINT_KEYS - {"name"}  # a `[[joints]]` table's keys; the instance names it
# Defaults: the proximal connector at the module frame's origin facing -z, the distal one at the
# last frame's origin facing +z, so that modules with both defaults stack frame on frame.
_PROXIMAL_DEFAULT = pose(rotation=FLIP[:3, :3])
_DISTAL_DEFAULT = pose()


def inertia_matrix(six) -> np.ndarray:
    """ixx iyy izz ixy ixz iyz (URDF order) -> the symmetric 3x3 matrix."""
    ixx, iyy, izz, ixy, ixz, iyz = six
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def body(ck: Checker, raw: Any, key: str, body_id: str) -> Body:
    raw = ck.table(raw, key)
    ck.unknown(raw, _BODY_KEYS, key)
    mass = ck.number(raw.get("mass", 0.0), f"{key}.mass", nonneg=True)
    com = ck.vector(raw.get("com", [0.0] * 3), f"{key}.com", 3)
    inertia = ck.vector(raw.get("inertia", [0.0] * 6), f"{key}.inertia", 6)
    for k, label in enumerate(("ixx", "iyy", "izz")):
        if inertia[k] < 0:
            ck.fail(f"{key}.inertia[{k}]", f"{label} must be >= 0, got {inertia[k]}")
    return Body(body_id, mass, np.array(com), inertia_matrix(inertia))


def _connector(ck: Checker, raw: Any, key: str, body_id: str, default: np.ndarray) -> Connector:
    if raw is None:
        return Connector(key.rsplit(".", 1)[-1], body_id, default, key=key)
    raw = ck.table(raw, key)
    ck.unknown(raw, _CONNECTOR_KEYS, key)
    xyz = ck.vector(raw.get("xyz", [0.0] * 3), f"{key}.xyz", 3)
    rpy = ck.vector(raw.get("rpy", [0.0] * 3), f"{key}.rpy", 3) if "rpy" in raw else None
    kind = raw.get("type", "")
    if not isinstance(kind, str):
        ck.fail(f"{key}.type", f"must be a string, got {type(kind).__name__}")
    rotation = default[:3, :3] if rpy is None else rpy_matrix(rpy)
    return Connector(key.rsplit(".", 1)[-1], body_id, pose(xyz, rotation), kind, key)


def joint_params(ck: Checker, raw: dict, key: str, names: dict[str, str] | None = None) -> dict[str, Value]:
    """The motor-side parameters of a joint (or of an override) that are present in `raw`,
    type-checked; their bounds are checked where the final value is chosen (assembly.py).
    `names` maps mrmgen's names to the source's (the JSON's `motorInertia`, ...)."""
    names = names or {}
    out: dict[str, Value] = {}
    for k in ("rotor_inertia", "gear_ratio"):
        src = names.get(k, k)
        if src in raw:
            out[k] = Value(ck.number(raw[src], f"{key}.{src}"), ck, f"{key}.{src}")
    if "motor_axis" in raw:
        out["motor_axis"] = Value(ck.unit(raw["motor_axis"], f"{key}.motor_axis"), ck, f"{key}.motor_axis")
    if "friction" in raw:
        fr = ck.table(raw["friction"], f"{key}.friction")
        ck.unknown(fr, set(FRICTION_KEYS), f"{key}.friction")
        for k in FRICTION_KEYS:
            if k in fr:
                fkey = f"{key}.friction.{k}"
                out[f"friction.{k}"] = Value(ck.number(fr[k], fkey), ck, fkey)
    return out


def native_module(ck: Checker, type_name: str, raw: Any, key: str) -> ModuleType:
    """`[modules.<type>]`: an optional `body` fixed to the proximal side, `[[...joints]]` base to
    tip (the keys of a `[[joints]]` table but `name`; each origin in the previous joint's link
    frame, the first in the module frame), `proximal` in the module frame, `distal` in the last
    link's frame (the module frame for a passive module); connectors as {xyz, rpy, type}."""
    raw = ck.table(raw, key)
    ck.unknown(raw, _MODULE_KEYS, key)
    bodies = {"body": body(ck, raw.get("body", {}), f"{key}.body", "body")}
    joints = []
    joints_raw = raw.get("joints", [])
    if not isinstance(joints_raw, list):
        ck.fail(f"{key}.joints", "must be an array of tables")
    parent = "body"
    for k, jr in enumerate(joints_raw):
        jkey = f"{key}.joints[{k}]"
        jr = ck.table(jr, jkey)
        ck.unknown(jr, _MODULE_JOINT_KEYS, jkey)
        for required in ("axis", "rotor_inertia", "gear_ratio"):
            if required not in jr:
                ck.fail(f"{jkey}.{required}", "missing key")
        axis = ck.unit(jr["axis"], f"{jkey}.axis")
        xyz = ck.vector(jr.get("origin_xyz", [0.0] * 3), f"{jkey}.origin_xyz", 3)
        rpy = ck.vector(jr.get("origin_rpy", [0.0] * 3), f"{jkey}.origin_rpy", 3)
        child = f"link{k + 1}"
        bodies[child] = body(ck, jr.get("link", {}), f"{jkey}.link", child)
        params = joint_params(ck, jr, jkey)
        for k2 in FRICTION_KEYS:  # a catalogue joint's friction defaults to 0 like a [[joints]] one
            params.setdefault(f"friction.{k2}", Value(0.0, ck, f"{jkey}.friction.{k2}"))
        joints.append(ModuleJoint(str(k + 1), parent, child, pose(xyz, rpy_matrix(rpy)), pose(), axis, params))
        parent = child
    connectors = {
        "proximal": _connector(ck, raw.get("proximal"), f"{key}.proximal", "body", _PROXIMAL_DEFAULT),
        "distal": _connector(ck, raw.get("distal"), f"{key}.distal", parent, _DISTAL_DEFAULT),
    }
    return ModuleType(type_name, bodies, tuple(joints), connectors, ("proximal",), ("distal",), ck, key)


def native_catalogue(ck: Checker, tables: Any, key: str = "modules") -> dict[str, ModuleType]:
    tables = ck.table(tables, key)
    out = {}
    for name, raw in tables.items():
        out[name] = native_module(ck, name, raw, f"{key}.{name}")
    return out
