"""A chain as a MuJoCo model (MJCF text): `chain_mjcf`. Imports nothing heavier than the
configuration layer (MuJoCo itself is imported by the MuJoCo plant only)."""

from mrmgen.mjcf.writer import (
    FLOOR,
    HUMAN_BODY,
    TOOL_GEOM,
    TOOL_SITE,
    Plane,
    chain_mjcf,
    default_timestep,
    link_name,
    scene_plane,
)

__all__ = [
    "FLOOR",
    "HUMAN_BODY",
    "TOOL_GEOM",
    "TOOL_SITE",
    "Plane",
    "chain_mjcf",
    "default_timestep",
    "link_name",
    "scene_plane",
]
