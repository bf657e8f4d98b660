"""An assembly (module instances base to tip) -> the per-joint data of a `[[joints]]` file.

Mating (CoBRA/Timor): the distal connector c_a of one module meets the proximal connector c_b of
the next, facing it: c_a Rz(twist) Rx(pi) = c_b in the world, so the next module's proximal body
sits at c_a Rz(twist) Rx(pi) inv(c_b) in the frame that holds c_a. The first module's proximal
connector meets the base frame the same way. Each joint starts a link (mrmgen's link frame is the
joint frame turned by q); every body rigidly fixed to it, in this module or the next ones up to
the next joint, is merged into it: mass, com and inertia about the com by the parallel-axis rule.
Bodies before the first joint are fixed to the base and carry no dynamics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mrmgen.checker import Checker
from mrmgen.modules.catalogue import Body, Connector, ModuleType, Value, joint_params
from mrmgen.modules.poses import FLIP, inverse, matrix_rpy, pose, rot_z
from mrmgen.options import FRICTION_KEYS, SECTIONS

_ENTRY_KEYS = {"module", "name", "twist_deg", "proximal", "distal", "joints"}
_OVERRIDE_KEYS = {"motor_axis", "rotor_inertia", "gear_ratio", "friction"}


@dataclass
class _Link:
    """Bodies fixed to one link: (mass, com, inertia about the com), all in the link frame."""

    parts: list[tuple[float, np.ndarray, np.ndarray]] = field(default_factory=list)

    def add(self, b: Body, T: np.ndarray) -> None:
        if b.mass == 0.0 and not b.inertia.any():
            return
        R = T[:3, :3]
        self.parts.append((b.mass, T[:3, :3] @ b.com + T[:3, 3], R @ b.inertia @ R.T))

    def merged(self) -> dict[str, Any]:
        mass = sum(m for m, _, _ in self.parts)
        if len(self.parts) == 1:  # one body: its own values, without the rounding of m c / m
            mass, com, inertia = self.parts[0]
        else:
            com = sum((m * c for m, c, _ in self.parts), np.zeros(3)) / mass if mass > 0 else np.zeros(3)
            inertia = np.zeros((3, 3))
            for m, c, I_c in self.parts:  # parallel-axis rule about the merged com
                d = c - com
                inertia = inertia + I_c + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
        six = [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]]
        scale = max(abs(x) for x in six[:3]) if self.parts else 0.0
        return {"mass": float(mass), "com": _floats(com), "inertia": _floats(six, TINY * scale)}


# Rounding residue of composed rotations (1e-16 where the database has an exact 0) is written as 0.
TINY = 1e-14


def _floats(v, tiny: float = TINY) -> list[float]:
    return [0.0 if abs(float(x)) < tiny else float(x) + 0.0 for x in v]  # + 0.0: no -0.0


@dataclass
class Expanded:
    joints: list[dict[str, Any]]
    tool: list[float] | None  # the last module's free distal connector, None if it has none
    notes: list[str]  # per joint: which module instance and joint it came from
    # [controller] keys from the database's joint limits, one value per joint (docs/modules.md)
    limits: dict[str, list[float]] = field(default_factory=dict)


def compose(ck: Checker, entries: Any, catalogue, key: str = "assembly.modules") -> Expanded:
    """`entries`: the assembly list (type names, or tables with `module` and overrides)."""
    if not isinstance(entries, list) or not entries:
        ck.fail(key, "must be a non-empty list of module types (base first)")
    T_free = pose()  # the free connector the next module mates with, in the current link's frame
    free: Connector | None = Connector("base", "", pose(), "")
    link: _Link | None = None  # None: the base, whose bodies carry no dynamics
    walk = _Walk([], [], [], [], {})
    for i, raw in enumerate(entries):
        ekey = f"{key}[{i}]"
        entry = _entry(ck, raw, ekey)
        mid = entry["module"]
        if mid not in catalogue:
            ck.fail(f"{ekey}.module" if isinstance(raw, dict) else ekey, f"no module {mid!r} in the catalogue")
        mt: ModuleType = catalogue[mid]
        if free is None:
            ck.fail(ekey, f"the module before has no free distal connector to mount {mid!r} on")
        assert free is not None  # fail() raised otherwise
        prox = _pick(ck, mt, entry, "proximal", ekey, mt.proximal)
        _check_fit(ck, ekey, mid, i, free, prox)
        twist = math.radians(ck.number(entry.get("twist_deg", 0.0), f"{ekey}.twist_deg"))
        T = T_free @ pose(rotation=rot_z(twist)) @ FLIP @ inverse(prox.pose)
        overrides = _overrides(ck, entry, ekey, len(mt.joints))
        link, T, body_id, visited = _walk_module(ck, mt, entry, ekey, mid, overrides, prox.body, link, T, walk)
        left = sorted(set(mt.bodies) - visited)
        if left:
            mt.ck.fail(f"{mt.key}.bodies[{left[0]}]", "is not on the chain from the proximal connector")
        if not mt.distal and not entry.get("distal"):
            free = None
            continue
        dist = _pick(ck, mt, entry, "distal", ekey, mt.distal)
        if dist.body != body_id:
            mt.ck.fail(f"{dist.key}", "is not on the module's last body: only serial chains")
        free, T_free = dist, T @ dist.pose
    if not walk.joints:
        ck.fail(key, "the assembly has no joint")
    for j, lk in zip(walk.joints, walk.links):
        j["link"] = lk.merged()
    tool = _floats(T_free[:3, 3]) if free is not None else None
    return Expanded(walk.joints, tool, walk.notes, _per_key(walk.limits))


def _check_fit(ck: Checker, ekey: str, mid: str, i: int, free: Connector, prox: Connector) -> None:
    """Module `mid` (entry i) mounts with its proximal connector on the free one before it."""
    if i == 0 and prox.type not in ("", "base"):
        # a database marks the modules that mount on the world with a "base" connector
        ck.fail(ekey, f"module {mid!r} cannot be the first: its proximal connector is {prox.type!r}, not a base")
    if i > 0 and free.type and prox.type and free.type != prox.type:
        ck.fail(
            ekey,
            f"the proximal connector of module {mid!r} ({prox.type!r}) does not fit the {free.type!r} before it",
        )
    if i > 0 and free.size and prox.size and free.size != prox.size:
        ck.fail(
            ekey,
            f"the proximal connector of module {mid!r} (size {list(prox.size)}) does not fit the size "
            f"{list(free.size)} before it",
        )


@dataclass
class _Walk:
    """What the walk along the modules has built so far (compose)."""

    joints: list[dict[str, Any]]
    links: list[_Link]
    notes: list[str]
    limits: list[dict[str, float | None]]
    names: dict[str, str]  # joint name -> the entry that named it


def _walk_module(
    ck: Checker,
    mt: ModuleType,
    entry: dict,
    ekey: str,
    mid: str,
    overrides: list,
    body_id: Any,
    link: _Link | None,
    T: np.ndarray,
    chain: _Walk,
) -> tuple[_Link | None, np.ndarray, Any, set]:
    """Follow module `mt` from its proximal body along its joints: each body goes into the
    current link (at pose T), each joint starts a new link. Returns the last link, the pose of
    the last body in it, that body and the bodies visited."""
    visited: set = set()
    while True:
        visited.add(body_id)
        if link is not None:
            link.add(mt.bodies[body_id], T)
        out = [j for j in mt.joints if j.parent == body_id]
        if len(out) > 1:
            mt.ck.fail(f"{mt.key}.bodies[{body_id}]", "branches (two joints leave it): only serial chains")
        if not out:
            break
        mj = out[0]
        if mj.child in visited:
            mt.ck.fail(f"{mt.key}.joints[{mj.id}].child", "closes a loop: only serial chains")
        k = mt.joints.index(mj)
        TJ = T @ mj.pose_parent
        jname = _joint_name(ck, entry, overrides[k], k, len(mt.joints), len(chain.joints), ekey)
        if jname in chain.names:
            ck.fail(f"{ekey}.name", f"duplicate joint name {jname!r} (also {chain.names[jname]})")
        chain.names[jname] = ekey
        params = _params(mt, mj.params, overrides[k], mj.axis)
        chain.joints.append(
            {
                "name": jname,
                "axis": _floats(mj.axis, 0.0),
                "motor_axis": params.pop("motor_axis"),
                "origin_xyz": _floats(TJ[:3, 3]),
                "origin_rpy": _floats(matrix_rpy(TJ[:3, :3])),
                **params,
            }
        )
        chain.notes.append(f"module {mid!r} ({ekey}), joint {mj.id!r}")
        chain.limits.append(_controller_limits(mj.limits, chain.joints[-1]["gear_ratio"]))
        link = _Link()
        chain.links.append(link)
        T = mj.pose_child.copy()  # poseChild: the child body's frame in the joint frame (Timor's joint2child)
        body_id = mj.child
    return link, T, body_id, visited


def _entry(ck: Checker, raw: Any, key: str) -> dict:
    if isinstance(raw, (str, int)) and not isinstance(raw, bool):
        return {"module": str(raw)}
    raw = ck.table(raw, key)
    ck.unknown(raw, _ENTRY_KEYS | _OVERRIDE_KEYS, key)
    if "module" not in raw:
        ck.fail(f"{key}.module", "missing key")
    m = raw["module"]
    if not isinstance(m, (str, int)) or isinstance(m, bool):
        ck.fail(f"{key}.module", f"must be a module type or ID (a string), got {m!r}")
    return {**raw, "module": str(m)}


def _pick(ck: Checker, mt: ModuleType, entry: dict, role: str, key: str, candidates: tuple[str, ...]) -> Connector:
    """The instance's proximal or distal connector: the one the entry names, else the module's only one."""
    if role in entry:
        cid = entry[role]
        if not isinstance(cid, str) or cid not in mt.connectors:
            ck.fail(f"{key}.{role}", f"module {mt.id!r} has no connector {cid!r} (has: {', '.join(mt.connectors)})")
        return mt.connectors[cid]
    if not candidates:
        mt.ck.fail(mt.key, f"has no {role} connector")
    if len(candidates) > 1:
        mt.ck.fail(
            mt.key,
            f"has {len(candidates)} {role} connectors ({', '.join(candidates)}): name one with "
            f'{role} = "..." in the assembly entry',
        )
    return mt.connectors[candidates[0]]


def _overrides(ck: Checker, entry: dict, key: str, n: int) -> list[tuple[dict[str, Value], str | None]]:
    """Per joint of the instance: the parameters the entry overrides, and the joint's name if given."""
    common = joint_params(ck, entry, key)
    per = entry.get("joints")
    if per is None:
        return [(dict(common), None) for _ in range(n)]
    if not isinstance(per, list) or len(per) != n:
        ck.fail(f"{key}.joints", f"must be a list of {n} tables, one per joint of module {entry['module']!r}")
    out = []
    for k, jr in enumerate(per):
        jkey = f"{key}.joints[{k}]"
        jr = ck.table(jr, jkey)
        ck.unknown(jr, _OVERRIDE_KEYS | {"name"}, jkey)
        name = ck.identifier(jr["name"], f"{jkey}.name") if "name" in jr else None
        out.append(({**common, **joint_params(ck, jr, jkey)}, name))
    return out


def _joint_name(ck: Checker, entry: dict, ov, k: int, n_module: int, n_before: int, key: str) -> str:
    if ov[1] is not None:
        return ov[1]
    if "name" in entry:
        base = ck.identifier(entry["name"], f"{key}.name")
        return base if n_module == 1 else f"{base}_{k + 1}"
    return f"j{n_before + 1}"


def _params(mt: ModuleType, params: dict[str, Value], ov, axis) -> dict[str, Any]:
    """The joint's motor-side parameters: the entry's override, else the catalogue's value; each
    checked where it comes from."""
    chosen = {**params, **ov[0]}

    def get(name: str, label: str, **bound) -> Any:
        v = chosen.get(name)
        if v is None:
            mt.ck.fail(mt.key, f"gives no {label}: add {name.split('.')[-1]} to the assembly entry")
        assert v is not None  # fail() raised otherwise
        return v.ck.number(v.value, v.key, **bound)

    out: dict[str, Any] = {
        "rotor_inertia": get("rotor_inertia", "rotor inertia", positive=True),
        "gear_ratio": get("gear_ratio", "gear ratio", positive=True),
        "friction": {k: get(f"friction.{k}", f"{k} friction", nonneg=True) for k in FRICTION_KEYS},
    }
    out["motor_axis"] = _floats(chosen["motor_axis"].value if "motor_axis" in chosen else axis, 0.0)
    return out


def _controller_limits(lim: dict[str, float | None], gear_ratio: float) -> dict[str, float | None]:
    """A joint's database limits as [controller] values: the joint-side peak torque divided by the
    gear ratio is the motor torque limit (tau is motor side, eq. 1); None: the database gives none."""
    torque = lim.get("torque")
    return {
        "position_lower": lim.get("position_lower"),
        "position_upper": lim.get("position_upper"),
        "velocity_limit": lim.get("velocity"),
        "torque_limit": None if torque is None else torque / gear_ratio,
    }


def _per_key(limits: list[dict[str, float | None]]) -> dict[str, list[float]]:
    """Per [controller] key, one value per joint, where the database gives it for any joint (the
    key's default for the others)."""
    out = {}
    for key in ("torque_limit", "position_lower", "position_upper", "velocity_limit"):
        values = [lim.get(key) for lim in limits]
        if any(v is not None for v in values):
            default = SECTIONS["controller"][key].default
            out[key] = [float(default) if v is None else float(v) for v in values]
    return out
