"""The constant (q-independent) geometry of a chain, computed numerically once.

Each joint gets a "z-frame": its joint frame turned by a fixed rotation Ra so that the joint axis
is z. Between consecutive z-frames sits a constant rotation K_i = Ra_{i-1}^T R0_i Ra_i, so the
only symbolic rotation per joint is Rz(q_i).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain

# Constants this close to 0 or +-1 are rounding residue of the compositions (cos(pi/2) ~ 6e-17);
# snapping them keeps axis-aligned chains free of dead multiplications.
_SNAP = 1e-14


def rpy_matrix(rpy) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp_, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
            [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
            [-sp_, cp * sr, cp * cr],
        ]
    )


def z_to_axis(axis) -> np.ndarray:
    """A fixed rotation taking e_z to the unit `axis` (shortest arc; a half turn about x for -z)."""
    a = np.asarray(axis, dtype=float)
    ez = np.array([0.0, 0.0, 1.0])
    c = float(ez @ a)
    if c > 1.0 - 1e-15:
        return np.eye(3)
    if c < -1.0 + 1e-15:
        return np.diag([1.0, -1.0, -1.0])
    v = np.cross(ez, a)
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


def _snap(x: np.ndarray) -> np.ndarray:
    x = np.array(x, dtype=float)
    for target in (0.0, 1.0, -1.0):
        x[np.abs(x - target) < _SNAP] = target
    return x


@dataclass(frozen=True)
class JointGeometry:
    K: np.ndarray  # z-frame i in z-frame i-1, before Rz(q_i)
    r: np.ndarray  # origin of joint i in z-frame i-1
    motor_in_parent: np.ndarray  # h_m,i in z-frame i-1 (the motor sits on the parent link)


class ChainGeometry(list):
    tool: np.ndarray  # the tool point in z-frame n


def chain_geometry(chain: Chain) -> ChainGeometry:
    geo = ChainGeometry()
    Ra_prev = np.eye(3)  # the base frame is z-frame 0
    for j in chain.joints:
        R0 = rpy_matrix(j.origin_rpy)
        Ra = z_to_axis(j.axis)
        geo.append(
            JointGeometry(
                K=_snap(Ra_prev.T @ R0 @ Ra),
                r=_snap(Ra_prev.T @ np.asarray(j.origin_xyz)),
                motor_in_parent=_snap(Ra_prev.T @ R0 @ np.asarray(j.motor_axis)),
            )
        )
        Ra_prev = Ra
    geo.tool = _snap(Ra_prev.T @ np.asarray(chain.tool_xyz))
    return geo
