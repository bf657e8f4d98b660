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
  link through fixed joints; that placement is composed).
- what a URDF has no word for (rotor inertia, gear ratio, Stribeck friction) comes from the
  arguments, and the TOML says so next to each value. A URDF <dynamics damping friction> (joint
  side) becomes the motor-side viscous and Coulomb friction divided by the gear ratio, unless
  `urdf_dynamics=False`; a zero there counts as absent.
- mimic joints in the chain are refused (a module is driven on its own); past the tip they are
  locked like any other joint. Where Pinocchio cannot resolve a mimic joint (its primary joint
  comes later in the tree), the URDF is read with mimic joints as ordinary, independent joints.
"""
from __future__ import annotations

import math
import os
import re
import sys
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from .config import _C_RESERVED, FRICTION_KEYS, GRAVITY, ConfigError, from_dict

# Placeholders for what a URDF lacks: a small harmonic-drive module (the values of
# examples/paper_2dof.toml). Motor side, N m: friction = (viscous f_b, coulomb f_c, static f_s,
# stribeck f_t).
DEFAULT_ROTOR_INERTIA = 5.0e-5        # I_m, kg m^2
DEFAULT_GEAR_RATIO = 100.0            # beta
DEFAULT_FRICTION = (0.002, 0.01, 0.005, 20.0)

_TINY = 1e-14                         # |x| below this (m, rad, unit vectors) is written as 0


@dataclass
class _Module:
    urdf_joint: str
    kind: str                          # revolute | continuous
    name: str                          # a C identifier
    axis: list[float]
    xyz: list[float]
    rpy: list[float]
    links: list[str]                   # URDF links carried by this joint (fixed ones merged)
    mass: float
    com: list[float]
    inertia: list[float]               # ixx iyy izz ixy ixz iyz about the com, link frame
    rotor_inertia: float
    gear_ratio: float
    friction: list[float]
    friction_note: list[str]
    locked: list[str] = field(default_factory=list)   # joints past the tip merged here


@dataclass
class _Import:
    file_name: str
    robot: str
    name: str
    base: str
    tip: str
    gravity: list[float]
    modules: list[_Module]
    tool: list[float]
    tool_given: list[float]
    notes: dict[str, str]              # rotor_inertia / gear_ratio: where the values came from


# ----------------------------------------------------------------------------- public API

def urdf_config_dict(urdf_path: str | os.PathLike, base_link: str, tip_link: str, *,
                     tool_xyz: Sequence[float] = (0.0, 0.0, 0.0),
                     rotor_inertia: float | Sequence[float] = DEFAULT_ROTOR_INERTIA,
                     gear_ratio: float | Sequence[float] = DEFAULT_GEAR_RATIO,
                     friction: Sequence[float] | Sequence[Sequence[float]] = DEFAULT_FRICTION,
                     urdf_dynamics: bool = True, name: str | None = None) -> dict:
    """The chain from `base_link` to `tip_link` as plain configuration data (`config.from_dict`).

    `rotor_inertia` and `gear_ratio` are one number or one per joint; `friction` is
    (f_b, f_c, f_s, f_t) or one such 4-tuple per joint. `name` defaults to a C identifier made
    from the URDF robot name. Raises `ConfigError(urdf_path, joint or link, problem)`.
    """
    return _as_dict(_import(urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio,
                            friction, urdf_dynamics, name))


def import_urdf(urdf_path: str | os.PathLike, base_link: str, tip_link: str, *,
                tool_xyz: Sequence[float] = (0.0, 0.0, 0.0),
                rotor_inertia: float | Sequence[float] = DEFAULT_ROTOR_INERTIA,
                gear_ratio: float | Sequence[float] = DEFAULT_GEAR_RATIO,
                friction: Sequence[float] | Sequence[Sequence[float]] = DEFAULT_FRICTION,
                urdf_dynamics: bool = True, name: str | None = None) -> str:
    """The same configuration as `urdf_config_dict`, as commented TOML text."""
    return _as_toml(_import(urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio,
                            friction, urdf_dynamics, name))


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
        os.chmod(tmp, 0o666 & ~umask)          # mkstemp's 0600 would become the file's mode
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def c_identifier(text: str, fallback: str) -> str:
    """`text` made a C identifier: other characters become '_', a leading digit gets
    `fallback_`, a C keyword gets a trailing '_'."""
    s = re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9_]", "_", text)).strip("_") or fallback
    if s[0].isdigit():
        s = f"{fallback}_{s}"
    return s + "_" if s in _C_RESERVED else s


# ----------------------------------------------------------------------------- parsing

@contextmanager
def _stderr_to(buf: list[str]):
    """Collect what C++ (urdfdom's console) writes to fd 2, to quote it in our error message."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            buf.append(tmp.read().decode("utf-8", "replace"))


def _load_model(path: Path):
    import pinocchio as pin

    if not path.is_file():
        raise ConfigError(path, "", "no such file")
    captured: list[str] = []
    try:
        with _stderr_to(captured):
            try:
                model = pin.buildModelFromUrdf(str(path), True)  # mimic=True: mimic joints stay marked
            except ValueError as exc:
                if "mimic" not in str(exc):
                    raise
                # Pinocchio resolves a mimic only when its primary joint comes first in the tree;
                # otherwise read mimic joints as independent joints (documented above).
                model = pin.buildModelFromUrdf(str(path), False)
    except (ValueError, RuntimeError) as exc:
        lines = [ln.strip().removeprefix("Error:").strip() for ln in "".join(captured).splitlines()
                 if ln.strip().startswith("Error:")]
        raise ConfigError(path, "", f"not a valid URDF: {lines[0] if lines else exc}") from None
    if captured and captured[0].strip():
        sys.stderr.write(captured[0])                           # warnings of a successful parse
    return pin, model


def _link(pin, model, path: Path, link: str, role: str) -> int:
    fid = model.getFrameId(link, pin.FrameType.BODY)
    if fid < len(model.frames):
        return fid
    if model.existJointName(link) or model.getFrameId(link, pin.FrameType.FIXED_JOINT) < len(model.frames):
        raise ConfigError(path, link, f"is a joint, not a link: give the {role} as a link name")
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    shown = ", ".join(links[:12]) + (", ..." if len(links) > 12 else "")
    raise ConfigError(path, link, f"no link of that name in the URDF (links: {shown})")


def _kind(model, data, jid: int) -> str:
    """revolute | continuous | prismatic | mimic | floating | planar | <Pinocchio's joint type>."""
    short = model.joints[jid].shortname()
    if "Mimic" in short:
        return "mimic"
    if model.nvs[jid] != 1:
        return {"JointModelFreeFlyer": "floating", "JointModelPlanar": "planar"}.get(short, short)
    S = np.asarray(data.joints[jid].S, float).reshape(6)
    if np.linalg.norm(S[3:]) > 0 and np.linalg.norm(S[:3]) == 0:
        return "continuous" if model.nqs[jid] == 2 else "revolute"
    if np.linalg.norm(S[3:]) == 0:
        return "prismatic"
    return short


def _per_joint(value, n: int, key: str, path: Path, width: int = 0) -> list:
    """One value (or one `width`-tuple) for every joint, or a list of one per joint."""
    if isinstance(value, np.ndarray):
        value = value.tolist()

    def item(v, k):
        if width:
            if not isinstance(v, (list, tuple)) or len(v) != width or not all(_is_num(x) for x in v):
                raise ConfigError(path, k, f"must be {width} numbers (f_b, f_c, f_s, f_t), got {v!r}")
            return [float(x) for x in v]
        if not _is_num(v):
            raise ConfigError(path, k, f"must be a number, got {v!r}")
        return float(v)

    is_seq = isinstance(value, (list, tuple))
    if width:        # one 4-tuple, or a list of them
        one = is_seq and len(value) > 0 and not isinstance(value[0], (list, tuple, np.ndarray))
    else:
        one = not is_seq
    if one:
        return [item(value, key)] * n
    if len(value) != n:
        raise ConfigError(path, key, f"must be one value or a list of {n} (one per joint), got {len(value)}")
    return [item(v, f"{key}[{k}]") for k, v in enumerate(value)]


def _is_num(x) -> bool:
    return isinstance(x, (int, float, np.floating, np.integer)) and not isinstance(x, bool) \
        and math.isfinite(float(x))


def _clean(v, tiny: float = _TINY) -> list[float]:
    return [0.0 if abs(float(x)) < tiny else float(x) for x in np.ravel(v)]


def _import(urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio, friction,
            urdf_dynamics, name) -> _Import:
    path = Path(urdf_path)
    pin, model = _load_model(path)
    data = model.createData()
    q0 = pin.neutral(model)
    pin.forwardKinematics(model, data, q0)
    pin.updateFramePlacements(model, data)

    fb, ft = _link(pin, model, path, base_link, "base"), _link(pin, model, path, tip_link, "tip")
    jb, jt = model.frames[fb].parentJoint, model.frames[ft].parentJoint

    # tip -> base through the moving joints; the base must be an ancestor of the tip
    chain, j = [], jt
    while j != jb and j != 0:
        chain.append(j)
        j = model.parents[j]
    if j != jb:
        raise ConfigError(path, tip_link, f"is not reachable from the base link {base_link!r}: "
                          "the tip must lie past the base in the URDF tree")
    chain.reverse()
    if not chain:
        raise ConfigError(path, tip_link, f"no joint moves it relative to the base link {base_link!r} "
                          "(both are on the same rigid body)")
    for jid in chain:
        kind = _kind(model, data, jid)
        if kind == "mimic":
            raise ConfigError(path, model.names[jid], "mimic joint in the chain: a module is driven "
                              "on its own; choose a tip before it")
        if kind not in ("revolute", "continuous"):
            raise ConfigError(path, model.names[jid], f"{kind} joint in the chain: mrmgen modules are "
                              "revolute; choose a base after it or a tip before it")
    on_chain = set(chain)
    for jid in chain[:-1]:
        for c in model.children[jid]:
            if c not in on_chain:
                raise ConfigError(path, model.names[c], "branches off the chain at link "
                                  f"{_links_of(pin, model, jid)[0]!r} between the base and the tip: "
                                  "a configuration is one serial chain")

    n = len(chain)
    rotor = _per_joint(rotor_inertia, n, "rotor_inertia", path)
    gear = _per_joint(gear_ratio, n, "gear_ratio", path)
    fric = _per_joint(friction, n, "friction", path, width=4)
    for key, vals, test, what in (("rotor_inertia", rotor, lambda x: x > 0, "> 0"),
                                  ("gear_ratio", gear, lambda x: x > 0, "> 0")):
        for v in vals:
            if not test(v):
                raise ConfigError(path, key, f"must be {what}, got {v}")
    for f in fric:
        if min(f) < 0:
            raise ConfigError(path, "friction", f"each value must be >= 0, got {tuple(f)}")
    if not (isinstance(tool_xyz, (list, tuple, np.ndarray)) and len(tool_xyz) == 3
            and all(_is_num(x) for x in tool_xyz)):
        raise ConfigError(path, "tool_xyz", f"must be 3 numbers, got {tool_xyz!r}")

    # placements: the first joint relative to the base link's frame, the others as Pinocchio has them
    placements = [model.frames[fb].placement.inverse() * model.jointPlacements[chain[0]]]
    placements += [model.jointPlacements[jid] for jid in chain[1:]]

    # everything past the tip, locked at its zero position, is carried by the tip's moving link
    past = [c for c in range(1, model.njoints) if c != jt and _is_below(model, c, jt)]
    tip_inertia = model.inertias[jt].copy()
    for c in past:
        tip_inertia = tip_inertia + (data.oMi[jt].inverse() * data.oMi[c]).act(model.inertias[c])

    taken: set[str] = set()
    modules = []
    for k, (jid, M) in enumerate(zip(chain, placements)):
        S = np.asarray(data.joints[jid].S, float).reshape(6)
        inertia = tip_inertia if jid == jt else model.inertias[jid]
        mname = c_identifier(model.names[jid], "joint")
        base_name, i = mname, 2
        while mname in taken:
            mname, i = f"{base_name}_{i}", i + 1
        taken.add(mname)
        f, note = list(fric[k]), ["default"] * 4
        if urdf_dynamics:
            iv = model.idx_vs[jid]
            for slot, value, label in ((0, model.damping[iv], "damping"), (1, model.friction[iv], "friction")):
                if value > 0:
                    f[slot] = float(value) / gear[k]
                    note[slot] = f"URDF <dynamics {label}=\"{float(value):g}\"> / gear_ratio"
        modules.append(_Module(
            urdf_joint=model.names[jid], kind=_kind(model, data, jid), name=mname,
            axis=_clean(S[3:] / np.linalg.norm(S[3:])), xyz=_clean(M.translation),
            rpy=_clean(pin.rpy.matrixToRpy(M.rotation)), links=_links_of(pin, model, jid),
            mass=float(inertia.mass), com=_clean(inertia.lever) if inertia.mass > 0 else [0.0] * 3,
            inertia=_inertia6(inertia), rotor_inertia=rotor[k], gear_ratio=gear[k], friction=f,
            friction_note=note, locked=[model.names[c] for c in past] if jid == jt else []))

    g_base = data.oMf[fb].rotation.T @ np.array(GRAVITY)
    robot = model.name or path.stem
    notes = {key: ("default" if np.allclose(vals, dflt) else "given") for key, vals, dflt in
             (("rotor_inertia", rotor, DEFAULT_ROTOR_INERTIA), ("gear_ratio", gear, DEFAULT_GEAR_RATIO))}
    return _Import(
        file_name=path.name, robot=robot,
        name=name if name is not None else c_identifier(re.sub(r"_description$", "", robot).lower(), "robot"),
        base=base_link, tip=tip_link, gravity=_clean(g_base), modules=modules,
        tool=_clean(model.frames[ft].placement.act(np.asarray(tool_xyz, float))),
        tool_given=[float(x) for x in tool_xyz], notes=notes)


def _is_below(model, c: int, ancestor: int) -> bool:
    while c != 0:
        c = model.parents[c]
        if c == ancestor:
            return True
    return False


def _links_of(pin, model, jid: int) -> list[str]:
    return [f.name for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint == jid]


def _inertia6(inertia) -> list[float]:
    I = np.asarray(inertia.inertia, float)
    scale = max(float(np.max(np.abs(np.diag(I)))), 1e-300)
    return _clean([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]], _TINY * scale)


# ----------------------------------------------------------------------------- output

def _as_dict(imp: _Import) -> dict:
    data = {
        "robot": {"name": imp.name, "gravity": imp.gravity},
        "joints": [{
            "name": m.name, "axis": m.axis, "origin_xyz": m.xyz, "origin_rpy": m.rpy,
            "rotor_inertia": m.rotor_inertia, "gear_ratio": m.gear_ratio,
            "friction": dict(zip(FRICTION_KEYS, m.friction)),
            "link": {"mass": m.mass, "com": m.com, "inertia": m.inertia},
        } for m in imp.modules],
        "tool": {"origin_xyz": imp.tool},
    }
    from_dict(data, source=imp.file_name)      # what we hand out must be a valid configuration
    return data


def _v(x) -> str:
    if isinstance(x, str):
        return '"' + x.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_v(e) for e in x) + "]"
    return repr(float(x))


def _line(key: str, value, comment: str = "") -> str:
    text = f"{key} = {_v(value)}"
    return f"{text:<40} # {comment}" if comment else text


def _as_toml(imp: _Import) -> str:
    data = _as_dict(imp)
    out = [
        f"# mrmgen configuration imported from {imp.file_name} (URDF robot {imp.robot!r}),",
        f"# the chain from link {imp.base!r} (base) to link {imp.tip!r} (tip).",
        "# From the URDF: joint axes and origins (fixed joints composed into the next joint's",
        "# origin) and link inertias (links fixed to a moving link, and everything past the tip with",
        "# its joints locked at zero, merged into that link). A URDF has no motor data: the values",
        "# marked 'default' are placeholders for your drives, edit them. Friction is motor side",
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
            _line("rotor_inertia", j["rotor_inertia"], f"kg m^2, not in a URDF: {imp.notes['rotor_inertia']}"),
            _line("gear_ratio", j["gear_ratio"], f"not in a URDF: {imp.notes['gear_ratio']}"),
            "[joints.friction]",
        ]
        out += [_line(k, j["friction"][k], note) for k, note in zip(FRICTION_KEYS, m.friction_note)]
        out.append(f"[joints.link]{'':<27} # URDF link(s): {', '.join(m.links)}")
        if m.locked:
            out.append(f"# + past the tip, locked at 0: {', '.join(m.locked)}")
        out += [_line("mass", j["link"]["mass"], "kg"), _line("com", j["link"]["com"], "link frame"),
                _line("inertia", j["link"]["inertia"], "ixx iyy izz ixy ixz iyz about the com")]
    out += [
        "",
        "[tool]",
        f"# the point {_v(imp.tool_given)} in the tip link {imp.tip!r}, in the last joint's link frame",
        _line("origin_xyz", data["tool"]["origin_xyz"]),
    ]
    return "\n".join(out) + "\n"
