"""A chain as URDF text: the configuration's frames are URDF's (docs/reference/configuration.md), so each module is
one revolute joint (origin xyz rpy, unit axis) and one link with its <inertial>; the tool point is
a massless link on a fixed joint. Rotor inertia, gear ratio and friction have no URDF word and
are left out (the rigid-body part only: what ADAM or Pinocchio read for M(q), c + g)."""

from __future__ import annotations

import numpy as np

from mrmgen.config import Chain

BASE_LINK, TOOL_LINK = "base_link", "tool"


def link_name(chain: Chain, k: int) -> str:
    return f"{chain.joints[k].name}_link"


def _v(values) -> str:
    return " ".join(repr(float(v)) for v in values)  # repr: every double round-trips exactly


def chain_urdf(chain: Chain) -> str:
    """URDF text of `chain` (joints named as in the configuration; links `<joint>_link`)."""
    lines = ['<?xml version="1.0"?>', f'<robot name="{chain.name}">', f'  <link name="{BASE_LINK}"/>']
    parent = BASE_LINK
    for k, j in enumerate(chain.joints):
        child = link_name(chain, k)
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        axis = np.asarray(j.axis, float) / np.linalg.norm(j.axis)
        lines += [
            f'  <joint name="{j.name}" type="continuous">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{child}"/>',
            f'    <origin xyz="{_v(j.origin_xyz)}" rpy="{_v(j.origin_rpy)}"/>',
            f'    <axis xyz="{_v(axis)}"/>',
            "  </joint>",
            f'  <link name="{child}">',
            "    <inertial>",
            f'      <origin xyz="{_v(j.link.com)}" rpy="0 0 0"/>',
            f'      <mass value="{float(j.link.mass)!r}"/>',
            f'      <inertia ixx="{ixx!r}" ixy="{ixy!r}" ixz="{ixz!r}" iyy="{iyy!r}" iyz="{iyz!r}" izz="{izz!r}"/>',
            "    </inertial>",
            "  </link>",
        ]
        parent = child
    lines += [
        '  <joint name="tool_joint" type="fixed">',
        f'    <parent link="{parent}"/>',
        f'    <child link="{TOOL_LINK}"/>',
        f'    <origin xyz="{_v(chain.tool_xyz)}" rpy="0 0 0"/>',
        "  </joint>",
        f'  <link name="{TOOL_LINK}"/>',
        "</robot>",
    ]
    return "\n".join(lines) + "\n"
