"""Independent NumPy reference of the joint-subsystem model (docs/explanation/model.md, section 1).

Written from the equations with rotation matrices, not from the SymPy derivation, so that the
generated code can be checked against something that shares no code with it. The IDC is the
literal double sum of eq. (2), deliberately not the O(n) recursion the generator uses.
"""

from __future__ import annotations

import numpy as np

from mrmgen.config import Chain


def sgn(x, eps: float = 0.0):
    """sgn(x) with sgn(0) = 0 for eps == 0, the smooth tanh(x / eps) for eps > 0
    (docs/explanation/model.md, section 1b)."""
    x = np.asarray(x, dtype=float)
    return np.tanh(x / eps) if eps > 0 else np.sign(x)


def rot_rpy(rpy) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rot_axis(axis, angle: float) -> np.ndarray:
    """Rodrigues: rotation by `angle` about the unit vector `axis`."""
    k = np.asarray(axis, dtype=float)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * kx + (1 - np.cos(angle)) * (kx @ kx)


class ReferenceModel:
    """Eq. (1)-(10) of one chain. `axes`, `motor_axes` (3 x n, joint frame) and `friction`
    (n x 4: f_b, f_c, f_s, f_t) replace the configured values, e.g. with a plant's true ones."""

    def __init__(self, chain: Chain, axes=None, motor_axes=None, friction=None, sign_epsilon: float | None = None):
        js = chain.joints
        self.chain, self.n = chain, len(js)

        def unit(a):
            return np.asarray(a, dtype=float) / np.linalg.norm(a, axis=0)

        self.axis_local = unit(np.array([j.axis for j in js]).T if axes is None else axes)
        self.motor_local = unit(np.array([j.motor_axis for j in js]).T if motor_axes is None else motor_axes)
        self.fr = np.array([j.friction.as_tuple() for j in js] if friction is None else friction, dtype=float).reshape(
            self.n, 4
        )
        self.im = np.array([j.rotor_inertia for j in js])
        self.beta = np.array([j.gear_ratio for j in js])
        self.origins = [(np.array(j.origin_xyz, float), rot_rpy(j.origin_rpy)) for j in js]
        self.tool = np.array(chain.tool_xyz, dtype=float)
        if sign_epsilon is None:
            sign_epsilon = chain.model.sign_epsilon if "model" in chain.sections else 0.0
        self.eps = float(sign_epsilon)

    # ------------------------------------------------------------------ kinematics
    def _frames(self, q):
        """World joint origins o_k, axes h_q,k, h_m,k (3 x n each) and the tool point p."""
        R, p = np.eye(3), np.zeros(3)
        o, hq, hm = (np.zeros((3, self.n)) for _ in range(3))
        for k, (xyz, r0) in enumerate(self.origins):
            p, R = p + R @ xyz, R @ r0  # joint frame k in the base frame
            o[:, k], hq[:, k], hm[:, k] = p, R @ self.axis_local[:, k], R @ self.motor_local[:, k]
            R = R @ rot_axis(self.axis_local[:, k], q[k])  # child link k: rotated by q_k
        return o, hq, hm, p + R @ self.tool

    def fk(self, q) -> np.ndarray:
        return self._frames(np.asarray(q, float))[3]

    def _frames_many(self, qs):
        """`_frames` of every row of `qs` (m x n) at once: origins o and axes h_q (m x 3 x n), tool
        points p (m x 3); the same chain of frames, batched."""
        qs = np.atleast_2d(np.asarray(qs, float))
        m = len(qs)
        R, p = np.broadcast_to(np.eye(3), (m, 3, 3)), np.zeros((m, 3))
        o, hq = np.zeros((m, 3, self.n)), np.zeros((m, 3, self.n))
        for k, (xyz, r0) in enumerate(self.origins):
            p, R = p + R @ xyz, R @ r0
            a = self.axis_local[:, k]
            o[:, :, k], hq[:, :, k] = p, R @ a
            kx = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
            s, c = np.sin(qs[:, k])[:, None, None], np.cos(qs[:, k])[:, None, None]
            R = R @ (np.eye(3) + s * kx + (1 - c) * (kx @ kx))  # rot_axis, batched
        return o, hq, p + R @ self.tool

    def fk_many(self, qs) -> np.ndarray:
        """`fk` of every row of `qs` (m x n): m x 3."""
        return self._frames_many(qs)[2]

    def jacobian_many(self, qs) -> np.ndarray:
        """`jacobian` of every row of `qs` (m x n): m x 3 x n."""
        o, hq, p = self._frames_many(qs)
        return np.cross(hq, p[:, :, None] - o, axis=1)

    def jacobian(self, q) -> np.ndarray:
        o, hq, _, p = self._frames(np.asarray(q, float))
        return np.cross(hq.T, (p[:, None] - o).T).T  # column k: h_q,k x (p - o_k)

    def motor_axes(self, q) -> np.ndarray:
        return self._frames(np.asarray(q, float))[2]

    # ------------------------------------------------------------------ IDC, eq. (2)-(3)
    def idc_coefficients(self, q):
        """A[i, k] = h_m,i . h_q,k (k < i); B[i, s, k] = h_m,i . (h_q,s x h_q,k) (s < k < i)."""
        _, hq, hm, _ = self._frames(np.asarray(q, float))
        n = self.n
        below = np.tril(np.ones((n, n), bool), -1)  # [i, k]: k < i
        A = np.where(below, hm.T @ hq, 0.0)
        # every h_q,s x h_q,k at once (one np.cross per entry made verify of 24 joints take minutes)
        cross = np.cross(hq.T[:, None, :], hq.T[None, :, :])  # [s, k, :]
        B = np.einsum("ai,ska->isk", hm, cross)
        B[~(below.T[None, :, :] & below[:, None, :])] = 0.0  # keep s < k < i
        return A, B

    def idc(self, q, qd, qdd) -> np.ndarray:
        """L_i = I_m,i (sum_k A_ik qdd_k + sum_{s<k} B_isk qd_s qd_k), eq. (2), as a literal sum."""
        A, B = self.idc_coefficients(q)
        qd, qdd = np.asarray(qd, float), np.asarray(qdd, float)
        return self.im * (A @ qdd + np.einsum("isk,s,k->i", B, qd, qd))

    # ------------------------------------------------------------------ friction, eq. (4)-(7)
    def friction(self, q, qd) -> np.ndarray:
        """f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn(qd), eq. (4) without f_pos."""
        qd = np.asarray(qd, float)
        fb, fc, fs, ft = self.fr.T
        return fb * qd + (fc + fs * np.exp(-ft * qd**2)) * sgn(qd, self.eps)

    def friction_regressor(self, qd) -> np.ndarray:
        """Z (n x 4) of eq. (7) at the nominal f_s, f_t."""
        qd = np.asarray(qd, float)
        _, _, fs, ft = self.fr.T
        s, e = sgn(qd, self.eps), np.exp(-ft * qd**2)
        return np.column_stack([qd, s, e * s, -fs * qd**2 * e * s])

    # ------------------------------------------------------------------ state space, eq. (1), (10)
    def known_dynamics(self, qd, tau_c) -> np.ndarray:
        """C_i = -N_i [ (f_c + f_s exp(-f_t qd^2)) sgn qd + tau_c / beta + f_b qd ], eq. (10)."""
        return -(self.friction(None, qd) + np.asarray(tau_c, float) / self.beta) / (self.im * self.beta)

    def subsystem(self, q, qd, tau, tau_c, tau_jf) -> np.ndarray:
        """qdd from eq. (1), by forward substitution from the base (L_i needs qdd_k, k < i)."""
        A, B = self.idc_coefficients(q)
        qd = np.asarray(qd, float)
        rhs = (
            np.asarray(tau, float)
            + np.asarray(tau_jf, float)
            - self.friction(q, qd)
            - np.asarray(tau_c, float) / self.beta
        )
        qdd = np.zeros(self.n)
        for i in range(self.n):
            L = self.im[i] * (A[i] @ qdd + qd @ B[i] @ qd)
            qdd[i] = (rhs[i] - L) / (self.im[i] * self.beta[i])
        return qdd
