"""Homogeneous transforms (4x4, numpy) for composing modules: placements, the mating flip, rpy."""

from __future__ import annotations

import math

import numpy as np


def pose(xyz=(0.0, 0.0, 0.0), rotation: np.ndarray | None = None) -> np.ndarray:
    T = np.eye(4)
    if rotation is not None:
        T[:3, :3] = rotation
    T[:3, 3] = xyz
    return T


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# Two connectors mate when c_a Rx(pi) = c_b (CoBRA/Timor): their z axes point into each other.
# Rx(pi) written exactly, so that a connector posed as Rx(pi) cancels without rounding.
FLIP = pose(rotation=np.diag([1.0, -1.0, -1.0]))


def rpy_matrix(rpy) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    return rot_z(y) @ rot_y(p) @ rot_x(r)


def matrix_rpy(R: np.ndarray) -> list[float]:
    """Inverse of `rpy_matrix`, exact to rounding everywhere, gimbal lock included: the yaw is
    taken from the elements that do not vanish with cos(pitch) (sy = sr R02 - cr R01,
    cy = cr R11 - sr R12 hold for any roll), so the returned angles reproduce R."""
    r = math.atan2(R[2, 1], R[2, 2])
    p = math.atan2(-R[2, 0], math.hypot(R[2, 1], R[2, 2]))
    sr, cr = math.sin(r), math.cos(r)
    y = math.atan2(sr * R[0, 2] - cr * R[0, 1], cr * R[1, 1] - sr * R[1, 2])
    return [r, p, y]


def inverse(T: np.ndarray) -> np.ndarray:
    R = T[:3, :3]
    return pose(-R.T @ T[:3, 3], R.T)
