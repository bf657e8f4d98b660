"""The CoBRA/Timor module database (`modules.json`), read without the timor-python package.

Schema (as in Timor's IMPROV, PROMODULAR and MODRob databases): `{"modules": [{"header": {"ID":
...}, "bodies": [...], "joints": [...]}]}`. A body has `ID`, `mass`, `r_com` and `inertia` (3x3
about the com) in its frame, and `connectors` with `ID`, a 4x4 `pose` in the body frame (z out of
the body), `gender` ("f" proximal, "m" distal), `type` and `size`. A joint has `ID`, `parent` and
`child` body IDs, `type` ("revolute"), 4x4 `poseParent` and `poseChild`: the joint frame is
parent frame * poseParent (Timor's parent2joint), its axis is the joint frame's z, and the child
body frame is joint frame * Rz(q) * poseChild (Timor's joint2child: the child body's pose in the
joint frame). `gearRatio`, `motorInertia`, `frictionCoulomb` and
`frictionViscous` are joint-side values; mrmgen's friction is motor side, so the two friction
values are divided by the gear ratio (the rule of import-urdf). A joint's `limits` (positionLower,
positionUpper, velocity, peakTorque) become the controller's per-joint plausibility bounds and
torque limit (assembly.py, docs/modules.md). The format has no static or
Stribeck friction, no motor axis and no torque sensor: they default to 0, the joint axis and
"sensor present", and an `[assembly]` entry overrides them (docs/modules.md).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from mrmgen.checker import Checker, ConfigError
from mrmgen.inputs import read_text
from mrmgen.modules.catalogue import Body, Connector, ModuleJoint, ModuleType, Value
from mrmgen.soundness import rigid_inertia

_JOINT_NAMES = {"rotor_inertia": "motorInertia", "gear_ratio": "gearRatio"}


class TimorCatalogue:
    """The modules of one modules.json by header ID; a module is checked when first used, so that
    an entry mrmgen cannot use only matters to an assembly that uses it."""

    def __init__(self, path: Path, shown: str):
        self.ck = Checker(shown)
        text = read_text(path, shown)
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ConfigError(shown, "", f"JSON syntax error: {exc}") from None
        except RecursionError:  # json parses nested arrays and objects recursively
            raise ConfigError(shown, "", "JSON syntax error: arrays or objects nested too deeply") from None
        modules = data.get("modules") if isinstance(data, dict) else None
        if not isinstance(modules, list):
            self.ck.fail("modules", "must be a list of modules (a CoBRA/Timor modules.json)")
        assert isinstance(modules, list)  # fail() raised otherwise
        self.raw: dict[str, dict] = {}
        for k, m in enumerate(modules):
            header = m.get("header") if isinstance(m, dict) else None
            mid = header.get("ID") if isinstance(header, dict) else None
            if not isinstance(mid, (str, int)) or isinstance(mid, bool):
                self.ck.fail(f"modules[{k}].header.ID", "missing module ID")
            mid = str(mid)
            if mid in self.raw:
                self.ck.fail(f"modules[{k}].header.ID", f"duplicate module ID {mid!r}")
            self.raw[mid] = m
        self.parsed: dict[str, ModuleType] = {}

    def __contains__(self, mid: str) -> bool:
        return mid in self.raw

    def __iter__(self):
        return iter(self.raw)

    def __getitem__(self, mid: str) -> ModuleType:
        if mid not in self.parsed:
            self.parsed[mid] = _module(self.ck, mid, self.raw[mid])
        return self.parsed[mid]


def _get(ck: Checker, raw: dict, name: str, key: str) -> Any:
    if name not in raw:
        ck.fail(f"{key}.{name}", "missing field")
    return raw[name]


def _matrix(ck: Checker, value: Any, key: str, rows: int, cols: int) -> np.ndarray:
    if not (isinstance(value, list) and len(value) == rows):
        ck.fail(key, f"must be a {rows}x{cols} matrix (a list of {rows} rows)")
    return np.array([ck.vector(row, f"{key}[{r}]", cols) for r, row in enumerate(value)])


_SIX = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))  # ixx iyy izz ixy ixz iyz
POSE_TOL = 1e-9  # how far a pose's rotation may be from orthonormal (rounded database values)


def _pose(ck: Checker, value: Any, key: str) -> np.ndarray:
    """A rigid transform: the rotation orthonormal to POSE_TOL with determinant +1 (a reflection,
    det -1, is no placement of a body), the last row 0 0 0 1."""
    T = _matrix(ck, value, key, 4, 4)
    R = T[:3, :3]
    off = float(np.abs(R.T @ R - np.eye(3)).max())
    if off > POSE_TOL:
        ck.fail(key, f"rotation is not orthonormal (|R^T R - I| = {off:.3g} > {POSE_TOL:g}): not a rigid transform")
    if np.linalg.det(R) < 0:
        ck.fail(key, "rotation has determinant -1 (a reflection): not a rigid transform")
    if float(np.abs(T[3] - [0.0, 0.0, 0.0, 1.0]).max()) > POSE_TOL:
        ck.fail(key, "last row must be 0 0 0 1: not a homogeneous transform")
    T[3] = [0.0, 0.0, 0.0, 1.0]
    return T


def _id(ck: Checker, raw: dict, key: str) -> str:
    v = _get(ck, raw, "ID", key)
    if not isinstance(v, (str, int)) or isinstance(v, bool):
        ck.fail(f"{key}.ID", f"must be a string, got {v!r}")
    return str(v)


def _module(ck: Checker, mid: str, raw: dict) -> ModuleType:
    key = f"module {mid}"
    bodies: dict[str, Body] = {}
    connectors: dict[str, Connector] = {}
    proximal, distal = [], []
    bodies_raw = _get(ck, raw, "bodies", key)
    if not isinstance(bodies_raw, list) or not bodies_raw:
        ck.fail(f"{key}.bodies", "must be a non-empty list")
    for b in bodies_raw:
        bid = _id(ck, ck.table(b, f"{key}.bodies[]"), f"{key}.bodies[]")
        bkey = f"{key}.bodies[{bid}]"
        if bid in bodies:
            ck.fail(f"{bkey}.ID", "duplicate body ID")
        mass = ck.number(_get(ck, b, "mass", bkey), f"{bkey}.mass", nonneg=True)
        com = np.array(ck.vector(_get(ck, b, "r_com", bkey), f"{bkey}.r_com", 3))
        inertia = _matrix(ck, _get(ck, b, "inertia", bkey), f"{bkey}.inertia", 3, 3)
        if not np.allclose(inertia, inertia.T, rtol=0, atol=1e-12 * max(1.0, float(np.abs(inertia).max()))):
            ck.fail(f"{bkey}.inertia", "must be symmetric")
        if min(np.diag(inertia)) < 0:
            ck.fail(f"{bkey}.inertia", "diagonal entries must be >= 0")
        inertia = (inertia + inertia.T) / 2
        # a body no rigid mass distribution has is refused where it is defined, whatever it merges with
        rigid_inertia(ck, [float(inertia[a, b]) for a, b in _SIX], f"{bkey}.inertia")
        bodies[bid] = Body(bid, mass, com, inertia)
        connectors_raw = b.get("connectors", [])
        if not isinstance(connectors_raw, list):
            ck.fail(f"{bkey}.connectors", f"must be a list of connectors, got {connectors_raw!r}")
        for c in connectors_raw:
            cid = _id(ck, ck.table(c, f"{bkey}.connectors[]"), f"{bkey}.connectors[]")
            ckey = f"{bkey}.connectors[{cid}]"
            if cid in connectors:
                ck.fail(f"{ckey}.ID", "duplicate connector ID in the module")
            gender = c.get("gender", "")
            if not isinstance(gender, str):
                ck.fail(f"{ckey}.gender", f'must be "f", "m" or "h", got {gender!r}')
            kind = c.get("type", "")
            if not isinstance(kind, str):
                ck.fail(f"{ckey}.type", f"must be a string, got {kind!r}")
            size = c.get("size", [])
            if not isinstance(size, list):
                ck.fail(f"{ckey}.size", f"must be a list, got {size!r}")
            T = _pose(ck, _get(ck, c, "pose", ckey), f"{ckey}.pose")
            connectors[cid] = Connector(cid, bid, T, kind, ckey, tuple(size))
            if gender == "f" or kind == "base":
                proximal.append(cid)
            elif gender == "m":
                distal.append(cid)
            elif gender != "h":  # hermaphroditic: either role, the assembly entry names it
                ck.fail(f"{ckey}.gender", f'must be "f", "m" or "h", got {gender!r}')
    joints = []
    joints_raw = raw.get("joints", [])
    if not isinstance(joints_raw, list):  # a null is no joint list: dropping the joints would be another robot
        ck.fail(f"{key}.joints", f"must be a list of joints, got {joints_raw!r}")
    for j in joints_raw:
        jid = _id(ck, ck.table(j, f"{key}.joints[]"), f"{key}.joints[]")
        jkey = f"{key}.joints[{jid}]"
        kind = j.get("type", "revolute")
        if kind != "revolute":
            ck.fail(f"{jkey}.type", f'only "revolute" joints can be generated, got {kind!r}')
        passive = j.get("passive", False)
        if not isinstance(passive, bool):
            ck.fail(f"{jkey}.passive", f"must be true or false, got {passive!r}")
        if passive:
            ck.fail(f"{jkey}.passive", "a passive (unactuated) joint cannot be controlled")
        ends = []
        for end in ("parent", "child"):
            bid = str(_get(ck, j, end, jkey))
            if bid not in bodies:
                ck.fail(f"{jkey}.{end}", f"no body {bid!r} in module {mid}")
            ends.append(bid)
        params = _joint_params(ck, j, jkey)
        limits = _limits(ck, j, jkey)
        pp = _pose(ck, _get(ck, j, "poseParent", jkey), f"{jkey}.poseParent")
        pc = _pose(ck, _get(ck, j, "poseChild", jkey), f"{jkey}.poseChild")
        joints.append(ModuleJoint(jid, ends[0], ends[1], pp, pc, (0.0, 0.0, 1.0), params, limits))
    return ModuleType(mid, bodies, tuple(joints), connectors, tuple(proximal), tuple(distal), ck, key)


def _joint_params(ck: Checker, j: dict, jkey: str) -> dict[str, Value]:
    """Motor-side values; an absent or unusable one is reported when the assembly needs it."""
    out: dict[str, Value] = {}
    for name, src in _JOINT_NAMES.items():
        if src in j:
            out[name] = Value(ck.number(j[src], f"{jkey}.{src}"), ck, f"{jkey}.{src}")
    gear = out.get("gear_ratio")
    for name, src in (("viscous", "frictionViscous"), ("coulomb", "frictionCoulomb")):
        x = ck.number(j.get(src, 0.0), f"{jkey}.{src}", nonneg=True)
        if gear is not None and gear.value > 0:
            # joint side -> motor side, as import-urdf does with URDF <dynamics>
            out[f"friction.{name}"] = Value(x / gear.value, ck, f"{jkey}.{src}")
    for name in ("static", "stribeck"):
        out[f"friction.{name}"] = Value(0.0, ck, f"{jkey} (not in the format)")
    return out


# limits.<field> -> ModuleJoint.limits key, and the infinite value that means "no limit"
_LIMITS = {
    "positionLower": ("position_lower", -math.inf),
    "positionUpper": ("position_upper", math.inf),
    "velocity": ("velocity", math.inf),
    "peakTorque": ("torque", math.inf),
}


def _limits(ck: Checker, j: dict, jkey: str) -> dict[str, float | None]:
    """The joint's `limits` (joint side); an absent or infinite one is None (no limit)."""
    raw = j.get("limits", {})
    if not isinstance(raw, dict):
        ck.fail(f"{jkey}.limits", f"must be a table of limits, got {raw!r}")
    out: dict[str, float | None] = {}
    for src, (name, unbounded) in _LIMITS.items():
        x = raw.get(src)
        if x is None or (isinstance(x, float) and x == unbounded):
            out[name] = None
            continue
        lkey = f"{jkey}.limits.{src}"
        out[name] = ck.number(x, lkey, positive=name in ("velocity", "torque"))
    lo, hi = out["position_lower"], out["position_upper"]
    if lo is not None and hi is not None and not lo < hi:
        ck.fail(f"{jkey}.limits.positionUpper", f"must be > positionLower = {lo:g}, got {hi:g}")
    return out
