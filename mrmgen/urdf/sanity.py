"""Checks of the URDF's XML before Pinocchio reads it: what its parser accepts but turns into a
different robot (a `nan` mass read as 0, a link with two parent joints read as one joint, a mimic
joint whose primary is missing read as an independent joint, an axis of zero length read as a
prismatic joint's). `check_urdf` also returns the mimic joints by name: Pinocchio resolves a
mimic only when its primary comes first in the tree, and reads the URDF without them otherwise."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from mrmgen.config import ConfigError

# Pinocchio's URDF parser recurses once per link along a branch: a chain 4,000 links deep
# overflows the default 8 MiB stack (exit 139), 3,000 parse. No robot comes near this bound.
MAX_URDF_DEPTH = 1000
MIN_AXIS_LENGTH = 1e-12  # a shorter <axis xyz> is no direction (Pinocchio reads 1e-300 as 0)
_MOVING = ("revolute", "continuous", "prismatic")

# The numeric attributes the import uses, per element path below <link> or <joint>.
_LINK_NUMBERS = {
    "inertial/mass": ("value",),
    "inertial/inertia": ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"),
    "inertial/origin": ("xyz", "rpy"),
}
_JOINT_NUMBERS = {"origin": ("xyz", "rpy"), "axis": ("xyz",), "dynamics": ("damping", "friction")}


def check_urdf(path: Path) -> dict[str, str]:
    """Raise ConfigError naming the element for the first of the problems above; else the mimic
    joints, {name: the joint it mimics}. A file that is not XML at all is left to Pinocchio's
    parser and its message."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError):
        return {}
    for kind, table in (("link", _LINK_NUMBERS), ("joint", _JOINT_NUMBERS)):
        for el in root.iter(kind):
            name = el.get("name", "?")
            for sub, attrs in table.items():
                for node in el.findall(sub):
                    for attr in attrs:
                        text = node.get(attr)
                        if text is not None and not _finite_numbers(text):
                            raise ConfigError(
                                path, f"{kind} {name!r}: <{sub.split('/')[-1]} {attr}>", f"must be finite, got {text!r}"
                            )
    _check_depth(path, root)
    _check_axes(path, root)
    parents: dict[str, str] = {}
    joints = {j.get("name") for j in root.iter("joint")}
    mimics: dict[str, str] = {}
    for j in root.iter("joint"):
        child = j.find("child")
        link = child.get("link") if child is not None else None
        if link is not None and link in parents:
            raise ConfigError(
                path,
                f"link {link!r}",
                f"is the child of two joints ({parents[link]!r} and {j.get('name')!r}): a URDF link has one parent",
            )
        if link is not None:
            parents[link] = j.get("name", "?")
        mimic = j.find("mimic")
        if mimic is not None and mimic.get("joint") not in joints:
            raise ConfigError(
                path,
                f"joint {j.get('name')!r}",
                f"mimics joint {mimic.get('joint')!r}, which the URDF does not have",
            )
        if mimic is not None:
            mimics[str(j.get("name"))] = str(mimic.get("joint"))
    return mimics


def _check_axes(path: Path, root: ET.Element) -> None:
    """A moving joint's <axis xyz> must be a direction: a length of 0 (or below MIN_AXIS_LENGTH)
    is refused, naming the joint (Pinocchio would make it a joint that moves nothing)."""
    for j in root.iter("joint"):
        axis = j.find("axis")
        if j.get("type") not in _MOVING or axis is None or axis.get("xyz") is None:
            continue
        xyz = [float(x) for x in str(axis.get("xyz")).split()]  # finite numbers: checked above
        length = math.hypot(*xyz)
        if len(xyz) != 3 or length < MIN_AXIS_LENGTH:
            raise ConfigError(
                path,
                f"joint {j.get('name', '?')!r}: <axis xyz>",
                f"must be a direction (3 numbers of length >= {MIN_AXIS_LENGTH:g}), got {axis.get('xyz')!r}, "
                f"of length {length:g}",
            )


def _finite_numbers(text: str) -> bool:
    try:
        return all(math.isfinite(float(x)) for x in text.split())
    except ValueError:
        return False


def _check_depth(path: Path, root: ET.Element) -> None:
    """Refuse a link tree deeper than MAX_URDF_DEPTH (counted without recursion; a loop of
    joints is left to the checks and the parser that report it)."""
    parent: dict[str, str] = {}
    for j in root.iter("joint"):
        p, c = j.find("parent"), j.find("child")
        if p is not None and c is not None and p.get("link") and c.get("link"):
            parent.setdefault(str(c.get("link")), str(p.get("link")))
    depth: dict[str, int] = {}
    for start in parent:
        walk: list[str] = []
        link = start
        while link in parent and link not in depth and len(walk) <= len(parent):
            walk.append(link)
            link = parent[link]
        d = depth.get(link, 0)
        for name in reversed(walk):
            d += 1
            depth[name] = d
        if d > MAX_URDF_DEPTH:
            raise ConfigError(
                path,
                f"link {start!r}",
                f"is {d} links below the root; more than {MAX_URDF_DEPTH} are refused (Pinocchio's parser "
                "would overflow its stack)",
            )
