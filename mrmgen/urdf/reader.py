"""URDF -> the modules of one serial chain (`ImportedChain`), parsed by Pinocchio; `writer` turns them
into configuration data and TOML, `mrmgen.urdf` is the public interface."""

from __future__ import annotations

import difflib
import math
import os
import re
import stat
import sys
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mrmgen.checker import C_RESERVED, CASADI_KEYWORDS
from mrmgen.config import GRAVITY, MAX_INPUT_BYTES, MAX_NAME_LENGTH, ConfigError
from mrmgen.urdf import motors
from mrmgen.urdf.sanity import check_urdf

# Placeholders for what a URDF lacks: a small harmonic-drive module (the values of
# examples/paper_2dof.toml). Motor side, N m: friction = (viscous f_b, coulomb f_c, static f_s,
# stribeck f_t).
DEFAULT_ROTOR_INERTIA = 5.0e-5  # I_m, kg m^2
DEFAULT_GEAR_RATIO = 100.0  # beta
DEFAULT_FRICTION = (0.002, 0.01, 0.005, 20.0)

_TINY = 1e-14  # |x| below this (m, rad, unit vectors) is written as 0


@dataclass
class _Module:
    urdf_joint: str
    kind: str  # revolute | continuous
    name: str  # a C identifier
    axis: list[float]
    xyz: list[float]
    rpy: list[float]
    links: list[str]  # URDF links carried by this joint (fixed ones merged)
    mass: float
    com: list[float]
    inertia: list[float]  # ixx iyy izz ixy ixz iyz about the com, link frame
    rotor_inertia: float
    gear_ratio: float
    friction: list[float]
    friction_note: list[str]
    locked: list[str] = field(default_factory=list)  # joints past the tip merged here
    effort: float = 0.0  # URDF <limit effort> (N m), 0: none
    velocity: float = 0.0  # URDF <limit velocity> (rad/s), 0: none
    torque_limit: float | None = None  # effort / gear_ratio: the motor torque limit
    notes: dict[str, str] = field(default_factory=dict)  # rotor_inertia / gear_ratio: "estimated", "sized" or "default"
    load_inertia: float = 0.0  # max over the postures of M_ii (kg m^2), what sizes the rotor


@dataclass
class ImportedChain:
    file_name: str
    source: str  # the URDF path as given: what error messages name
    robot: str
    name: str
    base: str
    tip: str
    gravity: list[float]
    modules: list[_Module]
    tool: list[float]
    tool_given: list[float]
    notes: dict[str, str]  # rotor_inertia / gear_ratio: where the values came from
    tool_source: str = "given"  # "given", or where the automatic tool point was put (_auto_tool)


def c_identifier(text: str, fallback: str) -> str:
    """`text` made a name the configuration accepts (a C identifier and a CasADi name prefix, at
    most MAX_NAME_LENGTH characters): other characters become single '_', none at either end; a
    leading digit, a C keyword or CasADi keyword gets `fallback_` in front."""
    s = re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9_]", "_", text)).strip("_") or fallback
    if s[0].isdigit() or s in C_RESERVED or s in CASADI_KEYWORDS:
        s = f"{fallback}_{s}"
    return s[:MAX_NAME_LENGTH].rstrip("_")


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
    """Pinocchio, the URDF's model, and the names of its mimic joints (from the XML: Pinocchio
    keeps them marked only where it could resolve them)."""
    import pinocchio as pin

    try:
        st = path.stat()
    except FileNotFoundError:
        raise ConfigError(path, "", "no such file") from None
    except OSError as exc:
        raise ConfigError(path, "", f"cannot read: {exc.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        raise ConfigError(path, "", "cannot read: not a regular file (a FIFO, a device or a folder)")
    if st.st_size > MAX_INPUT_BYTES:
        raise ConfigError(path, "", f"cannot read: larger than {MAX_INPUT_BYTES // (1024 * 1024)} MiB")
    mimics = check_urdf(path)
    captured: list[str] = []
    try:
        with _stderr_to(captured):
            try:
                model = pin.buildModelFromUrdf(str(path), True)  # mimic=True: mimic joints stay marked
            except ValueError as exc:
                if "mimic" not in str(exc):
                    raise
                # Pinocchio resolves a mimic only when its primary joint comes first in the tree;
                # otherwise read without mimics: the XML's (`mimics`) still mark them (_kind)
                model = pin.buildModelFromUrdf(str(path), False)
    except (ValueError, RuntimeError) as exc:
        lines = [
            ln.strip().removeprefix("Error:").strip()
            for ln in "".join(captured).splitlines()
            if ln.strip().startswith("Error:")
        ]
        raise ConfigError(path, "", f"not a valid URDF: {lines[0] if lines else exc}") from None
    if captured and captured[0].strip():
        sys.stderr.write(captured[0])  # warnings of a successful parse
    return pin, model, frozenset(mimics)


def _link(pin, model, path: Path, link: str, role: str) -> int:
    fid = model.getFrameId(link, pin.FrameType.BODY)
    if fid < len(model.frames):
        return fid
    if model.existJointName(link) or model.getFrameId(link, pin.FrameType.FIXED_JOINT) < len(model.frames):
        raise ConfigError(path, link, f"is a joint, not a link: give the {role} as a link name")
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    close = difflib.get_close_matches(link, links, n=3, cutoff=0.6)
    if close:
        hint = "did you mean " + " or ".join(repr(c) for c in close) + "?"
    elif len(links) <= 12:
        hint = "links: " + ", ".join(links)
    else:
        hint = f"{len(links)} links: see mrmgen import-urdf {path} --list"
    raise ConfigError(path, link, f"no link of that name in the URDF ({hint})")


def link_tree(urdf_path: str | os.PathLike) -> str:
    """The URDF's links and joints as an indented tree: the root link, then per joint one line
    `joint (kind) -> child link`, indented under its parent link (fixed joints included)."""
    path = Path(urdf_path)
    pin, model, mimics = _load_model(path)
    data = model.createData()
    children: dict[int, list[int]] = {}
    for k, f in enumerate(model.frames):
        if k:
            children.setdefault(f.parentFrame, []).append(k)
    lines: list[str] = []

    def walk(link: int, depth: int) -> None:
        for jf in children.get(link, []):
            f = model.frames[jf]
            if f.type == pin.FrameType.BODY:  # a link placed directly on another (no joint frame)
                continue
            kind = "fixed" if f.type == pin.FrameType.FIXED_JOINT else _kind(model, data, f.parentJoint, mimics)
            for child in children.get(jf, []):
                lines.append(f"{'  ' * depth}{f.name} ({kind}) -> {model.frames[child].name}")
                walk(child, depth + 1)

    for k in children.get(0, []):
        if model.frames[k].type == pin.FrameType.BODY:
            lines.append(model.frames[k].name)
            walk(k, 1)
    return "\n".join(lines) + "\n"


def _kind(model, data, jid: int, mimics: frozenset[str] = frozenset()) -> str:
    """revolute | continuous | prismatic | mimic | floating | planar | <Pinocchio's joint type>. A
    joint the URDF marks <mimic> is "mimic" even where Pinocchio could not resolve it."""
    short = model.joints[jid].shortname()
    if "Mimic" in short or model.names[jid] in mimics:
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
    if width:  # one 4-tuple, or a list of them
        one = is_seq and len(value) > 0 and not isinstance(value[0], (list, tuple, np.ndarray))
    else:
        one = not is_seq
    if one:
        return [item(value, key)] * n
    if len(value) != n:
        raise ConfigError(path, key, f"must be one value or a list of {n} (one per joint), got {len(value)}")
    return [item(v, f"{key}[{k}]") for k, v in enumerate(value)]


def _is_num(x) -> bool:
    return isinstance(x, (int, float, np.floating, np.integer)) and not isinstance(x, bool) and math.isfinite(float(x))


def _clean(v, tiny: float = _TINY) -> list[float]:
    return [0.0 if abs(float(x)) < tiny else float(x) for x in np.ravel(v)]


def read_chain(
    urdf_path, base_link, tip_link, tool_xyz, rotor_inertia, gear_ratio, friction, urdf_dynamics, name
) -> ImportedChain:
    path = Path(urdf_path)
    pin, model, mimics = _load_model(path)
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateFramePlacements(model, data)

    fb, ft = _link(pin, model, path, base_link, "base"), _link(pin, model, path, tip_link, "tip")
    jb, jt = model.frames[fb].parentJoint, model.frames[ft].parentJoint
    chain = _serial_chain(pin, model, data, path, (base_link, tip_link), (jb, jt), mimics)
    efforts, speeds, found, rotor, gear, limits, fric, loads = _motor_data(
        pin, model, chain, path, rotor_inertia, gear_ratio, friction
    )
    if tool_xyz is not None:
        _check_tool(path, tool_xyz)  # the other ranges are the configuration's to check (writer.as_dict)

    # placements: the first joint relative to the base link's frame, the others as Pinocchio has them
    placements = [model.frames[fb].placement.inverse() * model.jointPlacements[chain[0]]]
    placements += [model.jointPlacements[jid] for jid in chain[1:]]
    past, tip_inertia = _past_the_tip(model, data, jt)
    modules = []
    for k, (jid, mname, M) in enumerate(zip(chain, _unique_names(model, chain), placements)):
        f, note = _friction(model, jid, fric[k], gear[k], urdf_dynamics, scaled=friction is None)
        modules.append(
            _Module(
                urdf_joint=model.names[jid],
                kind=_kind(model, data, jid, mimics),
                name=mname,
                axis=_axis(data, jid),
                xyz=_clean(M.translation),
                rpy=_clean(pin.rpy.matrixToRpy(M.rotation)),
                links=_links_of(pin, model, jid),
                **_link_inertia(tip_inertia if jid == jt else model.inertias[jid]),
                rotor_inertia=rotor[k],
                gear_ratio=gear[k],
                effort=efforts[k],
                velocity=speeds[k],
                torque_limit=limits[k],
                friction=f,
                friction_note=note,
                load_inertia=loads[k],
                locked=[model.names[c] for c in past] if jid == jt else [],
            )
        )
    placement = model.frames[ft].placement  # the tip link frame in the last joint's frame
    if tool_xyz is None:
        tool_xyz, tool_source = _auto_tool(placement, np.array(_axis(data, jt)), tip_inertia)
    else:
        tool_source = "given"
    for key, how in found.items():  # per joint: estimated from the URDF, sized, or the default
        for m, note in zip(modules, how):
            m.notes[key] = note
    robot = model.name or path.stem
    return ImportedChain(
        file_name=path.name,
        source=str(path),
        robot=robot,
        name=name if name is not None else c_identifier(re.sub(r"_description$", "", robot).lower(), "robot"),
        base=base_link,
        tip=tip_link,
        gravity=_clean(data.oMf[fb].rotation.T @ np.array(GRAVITY)),  # in the base link frame
        modules=modules,
        tool=_clean(placement.act(np.asarray(tool_xyz, float))),
        tool_given=[float(x) for x in tool_xyz],
        notes=dict.fromkeys(("rotor_inertia", "gear_ratio"), "given"),  # the joints' own notes where not given
        tool_source=tool_source,
    )


def _axis_distance(p, axis) -> float:
    p = np.asarray(p, float)
    return float(np.linalg.norm(p - (p @ axis) * axis))


def _auto_tool(placement, axis, tip_inertia) -> tuple[list[float], str]:
    """The tool point when none is given, in the tip link's frame: the tip link's origin, unless
    it lies on the last joint's axis (a chain ending at a wrist or at a leg's knee, whose link
    frame sits on the joint), where that joint could not move it and the human's force along the
    directions the tool cannot move would leave the intention estimate to drift: then the centre
    of mass of the tip link (with what is locked past it), where it lies off the axis."""
    from mrmgen.hazards import TOOL_AXIS_DISTANCE_M

    origin = placement.translation
    com = np.asarray(tip_inertia.lever, float)  # in the last joint's frame
    unit = axis / np.linalg.norm(axis)
    at_origin = _axis_distance(origin, unit)
    if at_origin >= TOOL_AXIS_DISTANCE_M or _axis_distance(com, unit) <= at_origin:
        return [0.0, 0.0, 0.0], "the tip link's origin"
    return _clean(placement.inverse().act(com)), "its centre of mass: the link's origin lies on the last joint's axis"


def _check_tool(path: Path, tool_xyz) -> None:
    if not (
        isinstance(tool_xyz, (list, tuple, np.ndarray)) and len(tool_xyz) == 3 and all(_is_num(x) for x in tool_xyz)
    ):
        raise ConfigError(path, "tool_xyz", f"must be 3 numbers, got {tool_xyz!r}")


def _past_the_tip(model, data, jt: int):
    """The joints past the tip and the tip's inertia with everything past it, locked at its zero
    position, carried by the tip's moving link."""
    past = [c for c in range(1, model.njoints) if c != jt and _is_below(model, c, jt)]
    inertia = model.inertias[jt].copy()
    for c in past:
        inertia = inertia + (data.oMi[jt].inverse() * data.oMi[c]).act(model.inertias[c])
    return past, inertia


def _unique_names(model, chain: list[int]) -> list[str]:
    """A C identifier per joint of the chain, `_2`, `_3`, ... added where two would be the same."""
    taken: set[str] = set()
    names = []
    for jid in chain:
        mname = c_identifier(model.names[jid], "joint")
        base_name, i = mname, 2
        while mname in taken:
            mname, i = f"{base_name}_{i}", i + 1
        taken.add(mname)
        names.append(mname)
    return names


def _friction(
    model, jid: int, nominal, gear: float, urdf_dynamics: bool, scaled: bool
) -> tuple[list[float], list[str]]:
    """The motor-side friction of one joint and where each value came from: a URDF <dynamics>
    damping (f_b) or friction (f_c) is joint side, divided by the gear ratio; the rest `nominal`,
    the default drive's scaled to the torque limit when `scaled`."""
    base = "default, scaled to the torque limit (docs/design.md)" if scaled else "default"
    f, note = list(nominal), [base] * 3 + ["default"]
    if urdf_dynamics:
        iv = model.idx_vs[jid]
        for slot, value, label in ((0, model.damping[iv], "damping"), (1, model.friction[iv], "friction")):
            if value > 0 and gear > 0:  # a gear ratio <= 0 is refused by the configuration check
                f[slot] = float(value) / gear
                note[slot] = f'URDF <dynamics {label}="{float(value):g}"> / gear_ratio'
    return f, note


def _axis(data, jid: int) -> list[float]:
    S = np.asarray(data.joints[jid].S, float).reshape(6)
    return _clean(S[3:] / np.linalg.norm(S[3:]))


def _link_inertia(inertia) -> dict:
    """mass, com and inertia of a Pinocchio inertia, as `_Module` keeps them."""
    return {
        "mass": float(inertia.mass),
        "com": _clean(inertia.lever) if inertia.mass > 0 else [0.0] * 3,
        "inertia": _inertia6(inertia),
    }


def _serial_chain(pin, model, data, path: Path, links: tuple[str, str], ends: tuple[int, int], mimics) -> list[int]:
    """The moving joints from the base link to the tip link (`links`, their joints `ends`), base
    first: one serial chain of revolute joints, else a ConfigError naming the joint or link at
    fault (`mimics`: the URDF's mimic joints)."""
    (base_link, tip_link), (jb, jt) = links, ends
    # tip -> base through the moving joints; the base must be an ancestor of the tip
    chain, j = [], jt
    while j != jb and j != 0:
        chain.append(j)
        j = model.parents[j]
    if j != jb:
        raise ConfigError(
            path,
            tip_link,
            f"is not reachable from the base link {base_link!r}: the tip must lie past the base in the URDF tree",
        )
    chain.reverse()
    if not chain:
        raise ConfigError(
            path,
            tip_link,
            f"no joint moves it relative to the base link {base_link!r} (both are on the same rigid body)",
        )
    for jid in chain:
        kind = _kind(model, data, jid, mimics)
        if kind == "mimic":
            raise ConfigError(
                path,
                model.names[jid],
                "mimic joint in the chain: a module is driven on its own; choose a tip before it",
            )
        if kind not in ("revolute", "continuous"):
            raise ConfigError(
                path,
                model.names[jid],
                f"{kind} joint in the chain: mrmgen modules are revolute; choose a base after it or a tip before it",
            )
    on_chain = set(chain)
    for jid in chain[:-1]:
        for c in model.children[jid]:
            if c not in on_chain:
                raise ConfigError(
                    path,
                    model.names[c],
                    "branches off the chain at link "
                    f"{_links_of(pin, model, jid)[0]!r} between the base and the tip: "
                    "a configuration is one serial chain",
                )

    return chain


def _motor_data(pin, model, chain: list[int], path: Path, rotor_inertia, gear_ratio, friction):
    """Per joint of `chain`: the URDF's effort and velocity limits, how each motor value left out
    was found (motors.py: "estimated" from the limits, "sized" to the load, "default"), rotor
    inertia, gear ratio, torque limit, friction and the load inertia max_q M_ii."""
    n = len(chain)
    # motor data left out: estimated from the URDF's <limit effort velocity> where it has them
    efforts = [float(model.effortLimit[model.idx_vs[j]]) for j in chain]
    speeds = [float(model.velocityLimit[model.idx_vs[j]]) for j in chain]
    found: dict[str, list[str]] = {}
    if gear_ratio is None:
        guesses = [motors.gear_ratio(v) for v in speeds]
        found["gear_ratio"] = ["estimated" if g is not None else "default" for g in guesses]
        gear_ratio = [DEFAULT_GEAR_RATIO if g is None else g for g in guesses]
    gear = _per_joint(gear_ratio, n, "gear_ratio", path)
    loads = _load_inertias(pin, model, chain)
    if rotor_inertia is None:
        guesses = [motors.rotor_inertia(e) for e in efforts]
        first = [DEFAULT_ROTOR_INERTIA if g is None else g for g in guesses]
        rotor_inertia = [  # a gear ratio the configuration will refuse sizes nothing
            motors.sized_rotor_inertia(i, m, b) if isinstance(b, (int, float)) and b > 0 else i
            for i, m, b in zip(first, loads, gear)
        ]
        found["rotor_inertia"] = [
            "sized" if r != i else ("estimated" if g is not None else "default")
            for r, i, g in zip(rotor_inertia, first, guesses)
        ]
    rotor = _per_joint(rotor_inertia, n, "rotor_inertia", path)
    limits = [
        motors.torque_limit(e, b) if isinstance(b, (int, float)) and b > 0 else None for e, b in zip(efforts, gear)
    ]
    if friction is None:  # the default drive's, scaled to each motor's torque limit
        fric = [motors.scaled_friction(DEFAULT_FRICTION, t) for t in limits]
    else:
        fric = _per_joint(friction, n, "friction", path, width=4)
    return efforts, speeds, found, rotor, gear, limits, fric, loads


def _load_inertias(pin, model, chain: list[int], postures: int = 32) -> list[float]:
    """max over postures of M_ii (kg m^2): the inertia each joint of `chain` moves, everything
    beyond it included, at the neutral posture and `postures` seeded ones within the joints'
    ranges (at most +-pi; the other joints of the model at neutral)."""
    data = model.createData()
    rng = np.random.default_rng(0)
    q = pin.neutral(model)
    best = np.zeros(len(chain))
    for k in range(postures + 1):
        for jid in chain:
            iq, nq = model.idx_qs[jid], model.nqs[jid]
            lo = max(float(model.lowerPositionLimit[iq]), -math.pi) if nq == 1 else -math.pi
            hi = min(float(model.upperPositionLimit[iq]), math.pi) if nq == 1 else math.pi
            t = 0.0 if k == 0 else float(rng.uniform(min(lo, hi), max(lo, hi)))
            if nq == 2:  # a continuous joint: (cos, sin)
                q[iq], q[iq + 1] = math.cos(t), math.sin(t)
            else:
                q[iq] = t if k else min(max(0.0, lo), hi)
        M = pin.crba(model, data, q)
        best = np.maximum(best, [M[model.idx_vs[j], model.idx_vs[j]] for j in chain])
    return [float(m) for m in best]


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
