"""Random, valid test chains (skewed axes, tilted motors, random links), reproducible by seed."""

from __future__ import annotations

import numpy as np

from mrmgen.config import Chain, from_dict


def _unit(v) -> np.ndarray:
    return v / np.linalg.norm(v)


def _skewed_axis(rng) -> np.ndarray:
    """A random unit vector at least ~8 degrees away from every coordinate axis."""
    while True:
        a = _unit(rng.normal(size=3))
        if np.max(np.abs(a)) < 0.99:
            return a


def _tilted(axis, rng) -> np.ndarray:
    """`axis` tilted by 3..30 degrees towards a random perpendicular direction."""
    perp = _unit(np.cross(axis, _skewed_axis(rng)))
    t = np.deg2rad(rng.uniform(3.0, 30.0))
    return np.cos(t) * axis + np.sin(t) * perp


def _inertia(rng) -> list[float]:
    """ixx iyy izz ixy ixz iyz of a physically valid (triangle inequality) rotated inertia."""
    x = rng.uniform(2e-4, 5e-3, size=3)  # second moments along principal axes
    d = np.array([x[1] + x[2], x[0] + x[2], x[0] + x[1]])
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    m = q @ np.diag(d) @ q.T
    return [float(m[0, 0]), float(m[1, 1]), float(m[2, 2]), float(m[0, 1]), float(m[0, 2]), float(m[1, 2])]


def random_config(n: int, seed: int, *, skewed: bool = True, misaligned_motors: bool = True, name: str = "rnd") -> dict:
    """Plain configuration data (as parsed from TOML) of a random n-joint chain."""
    rng = np.random.default_rng(seed)

    def lst(v):
        return [float(x) for x in v]

    joints = []
    for k in range(n):
        axis = _skewed_axis(rng) if skewed else np.eye(3)[rng.integers(3)]
        motor = _tilted(axis, rng) if misaligned_motors else axis
        joints.append(
            {
                "name": f"j{k + 1}",
                "axis": lst(axis),
                "motor_axis": lst(motor),
                "origin_xyz": lst(rng.uniform(-0.3, 0.3, 3)),
                "origin_rpy": lst(rng.uniform(-np.pi, np.pi, 3)),
                "rotor_inertia": float(10 ** rng.uniform(-5, -4)),
                "gear_ratio": float(rng.uniform(50, 160)),
                "friction": {
                    "viscous": float(rng.uniform(0, 0.05)),
                    "coulomb": float(rng.uniform(0, 0.1)),
                    "static": float(rng.uniform(0, 0.05)),
                    "stribeck": float(rng.uniform(5, 50)),
                },
                "link": {
                    "mass": float(rng.uniform(0.2, 2.0)),
                    "com": lst(rng.uniform(-0.15, 0.15, 3)),
                    "inertia": _inertia(rng),
                },
            }
        )
    return {
        "robot": {"name": name, "gravity": [0.0, 0.0, -9.81]},
        "joints": joints,
        "tool": {"origin_xyz": lst(rng.uniform(-0.3, 0.3, 3))},
    }


def random_chain(
    n: int,
    seed: int,
    *,
    skewed: bool = True,
    misaligned_motors: bool = True,
    name: str = "rnd",
    sections: dict | None = None,
) -> Chain:
    """A validated random Chain; `sections` adds optional tables, e.g. {"model": {"sign_epsilon": 0.01}}."""
    data = random_config(n, seed, skewed=skewed, misaligned_motors=misaligned_motors, name=name)
    data.update(sections or {})
    return from_dict(data, source=f"<random_chain n={n} seed={seed}>")
