"""The serial chains of example-robot-data (a test dependency): every arm, leg, finger and neck of
2 to 7 revolute joints that its URDFs hold, listed from the package itself, for the benchmarks that
try mrmgen's defaults on arms nobody here tuned (benchmarks/bench_arms.py) and their fast subset in
the tests.

A chain is an unbranched segment of the kinematic tree: from its root or a branch point to the
next branch point (a wrist that carries fingers) or a leaf, split where a joint is not revolute.
A segment of more than 7 revolute joints (an arm behind a torso) is taken from its last 7.
"""

from __future__ import annotations

import importlib.metadata
from dataclasses import dataclass
from pathlib import Path

MIN_JOINTS, MAX_JOINTS = 2, 7


@dataclass(frozen=True)
class RobotChain:
    """One serial chain: `urdf` (a file of example-robot-data), its base and tip links."""

    robot: str  # the URDF's file stem, then the tip link: "panda/panda_link8"
    urdf: Path
    base: str
    tip: str
    joints: int
    signature: tuple = ()  # _signature: equal for the same limb in two URDFs or mirrored

    @property
    def slug(self) -> str:
        """A file-name-safe name."""
        return "".join(c if c.isalnum() else "_" for c in self.robot)


def urdf_files() -> list[Path]:
    """Every URDF of the installed example-robot-data, in name order."""
    dist = importlib.metadata.distribution("example-robot-data")
    files = [Path(str(dist.locate_file(f))) for f in dist.files or [] if str(f).endswith(".urdf")]
    return sorted(files, key=lambda p: p.name)


def serial_chains(urdf: Path) -> list[RobotChain]:
    """The limbs of `urdf` of MIN_JOINTS..MAX_JOINTS revolute (or continuous) joints, by Pinocchio's
    parse. A URDF Pinocchio cannot read, or with no such limb, gives none."""
    import pinocchio as pin

    try:
        model = pin.buildModelFromUrdf(str(urdf))
    except Exception:  # noqa: BLE001 (a URDF of the package that Pinocchio refuses is skipped)
        return []
    revolute = {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned"}
    revolute |= {"JointModelRUBX", "JointModelRUBY", "JointModelRUBZ", "JointModelRevoluteUnboundedUnaligned"}
    kinds = [model.joints[j].shortname() for j in range(model.njoints)]
    children: dict[int, list[int]] = {j: [] for j in range(model.njoints)}
    for j in range(1, model.njoints):
        children[model.parents[j]].append(j)
    out = []
    for start in range(1, model.njoints):
        if len(children[model.parents[start]]) == 1 and model.parents[start] > 0:
            continue  # not the first joint of an unbranched segment
        path = [start]  # down while the tree does not branch
        while len(children[path[-1]]) == 1:
            path.append(children[path[-1]][0])
        for run in _revolute_runs(path, kinds, revolute):
            run = run[-MAX_JOINTS:]
            if len(run) < MIN_JOINTS:
                continue
            base = _link_of(model, model.parents[run[0]], pin)
            tip = _link_of(model, run[-1], pin)
            out.append(RobotChain(f"{urdf.stem}/{tip}", urdf, base, tip, len(run), _signature(model, run)))
    return out


def _revolute_runs(path: list[int], kinds: list[str], revolute: set[str]) -> list[list[int]]:
    """The stretches of `path` between its joints that are not revolute (prismatic, free)."""
    runs: list[list[int]] = [[]]
    for j in path:
        if kinds[j] in revolute:
            runs[-1].append(j)
        elif runs[-1]:
            runs.append([])
    return [r for r in runs if r]


def _signature(model, path: list[int]) -> tuple:
    """What makes two chains the same arm for the benchmarks: the joints' placements (their
    magnitudes, so that a left limb and its mirror image match) and the links' masses, rounded."""
    return tuple(
        (
            tuple(round(abs(float(x)), 4) for x in model.jointPlacements[j].translation),
            round(float(model.inertias[j].mass), 3),
        )
        for j in path
    )


def _link_of(model, joint: int, pin) -> str:
    """The body (link) frame that joint `joint` moves (the universe's first frame for 0)."""
    for f in model.frames:
        if f.type == pin.FrameType.BODY and f.parentJoint == joint:
            return f.name
    return model.frames[0].name


def all_chains() -> list[RobotChain]:
    """Every serial chain of every URDF of example-robot-data, each limb once: the same chain in
    two URDFs (a reduced or collision variant of a robot) or mirrored (left and right) counted
    once, the first in file order."""
    seen, out = set(), []
    for urdf in urdf_files():
        for c in serial_chains(urdf):
            if c.signature not in seen:
                seen.add(c.signature)
                out.append(c)
    return out
