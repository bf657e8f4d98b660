"""The largest bus latency the loop of controller.layout = "modules" tolerates, predicted
(docs/bus.md, "Latency"); benchmarks/bench_bus.py checks it by simulation.

What the bus delays (runtime/simulation/bus_loop.py): a module steps when its target arrives and
reads its own q, qd and tau_c then, so its inner loop (K_g1 z, the joint torque feedback) has no
delay. Everything the head computes does: the head samples the force when the states are in and
its target needs the latency and its frames to reach the module, so a module uses at tau_k what
the head made of the force at tau_k - D, D = bus.latency_s + the targets' bus time. The head's
part of the loop, linearised at the rest posture, is linear and driven by the force alone (the
intention's W1_0 are all x0, so the estimate moves with W1 only, eq. 17, 21, and only where the
force can push it, in the range of J; J is the posture's),
so delaying its outputs by D is delaying its input: the model runs the head on the force sample
D old. The loop: the design's (mrmgen.design.loop: the plant linearised at the posture and
sampled exactly, the torque sensor, the impedance filter, the adaptation linearised), re-timed
at the modules' steps, plus the head: the intention estimate (omega_i = (W1_i - W1_0)^T zeta0,
omega_i += T_s a |zeta0|^2 f_i), `ik_iterations` damped least-squares steps, the reference filter,
tau_jf = J^T f and the IDC feed-forward of qdd_d. D = d T_s - r: the force sampled r into the
period d steps back, from the plant's state then; the samples wait in a FIFO of the state. The
loop is stable at the posture when the spectral radius of its one-period map is below 1; the
largest stable latency is bracketed by doubling, then bisected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mrmgen.buses import bus_budget
from mrmgen.config import Chain

MAX_DELAY_PERIODS = 256  # the search stops there: "tolerates at least"
RESOLUTION = 0.02  # relative, of the latency found


@dataclass(frozen=True)
class LatencyTolerance:
    """The prediction for one chain, bus and posture."""

    max_latency_s: float  # the largest latency with a stable loop (a lower bound when not `bounded`)
    bounded: bool  # False: stable up to the search's end, max_latency_s is where it stopped
    max_latency_frozen_intention_s: float  # the same with the intention estimate frozen (--without intention)
    target_bus_time_s: float  # the targets' frames, added to the latency
    radius_at_configured: float  # the spectral radius at [bus] latency_s (1 or more: unstable)
    radius_without_delay: float  # the same loop with no delay: the central controller's
    sample_period_s: float
    posture: tuple[float, ...]
    method: str = "spectral radius of the sampled loop at the posture, the head's part delayed (docs/bus.md)"


class DelayedLoop:
    """The sampled loop of `chain` linearised at posture `q`, the head's part delayed."""

    def __init__(self, chain: Chain, q=None):
        from mrmgen.design import ensure_designed
        from mrmgen.design.loop import DESIGN_HUMAN, Arm, Gains, expm, posture
        from mrmgen.dynamics.fuzzy import fuzzy_basis
        from mrmgen.dynamics.pinocchio_model import build_pinocchio

        chain = ensure_designed(chain)  # its gains
        self.chain, self.n, n = chain, chain.n, chain.n
        self.q = np.asarray(chain.simulation.initial_position if q is None else q, float)
        p = posture(build_pinocchio(chain), chain, self.q)
        arm = Arm.of(chain)
        self.gains = Gains.of(chain)
        self.ts = ts = chain.controller.sample_period
        self.motor = chain.controller.interaction_path == "motor"
        im, beta = arm.im, arm.beta
        self.beta, self.fb = beta, arm.fb
        self.idc = im[:, None] * p.A  # L_hat = idc qdd_d at rest (eq. 2)
        # docs/explanation/model.md, sections 7 and 9
        mt_inv = np.linalg.inv(np.diag(im * beta) + self.idc + p.M / beta[:, None])
        J = p.J
        self.J = J
        self.force = -DESIGN_HUMAN[0] * np.hstack([J, np.zeros((3, n))]) - DESIGN_HUMAN[1] * np.hstack(
            [np.zeros((3, n)), J]
        )  # f from (q, qd): the limb model at x_Hd held
        K_h, C_h = DESIGN_HUMAN[0] * J.T @ J, DESIGN_HUMAN[1] * J.T @ J
        human = (-K_h, -C_h)  # J^T f
        # the link-side torques the sensor reads beside M qdd, and the motor side's human torque
        sense_q, sense_qd = (p.G, np.zeros((n, n))) if self.motor else (p.G + K_h, C_h)
        motor_q, motor_qd = human if self.motor else (np.zeros((n, n)), np.zeros((n, n)))
        self.F = np.hstack(
            [
                mt_inv @ (motor_q - sense_q / beta[:, None]),
                mt_inv @ (motor_qd - np.diag(self.fb) - sense_qd / beta[:, None]),
                mt_inv,
            ]
        )  # qdd = F (q, qd, tau) within a period
        self.sense = (p.M, sense_q, sense_qd)
        self.Ac = np.zeros((3 * n, 3 * n))
        self.Ac[:n, n : 2 * n] = np.eye(n)
        self.Ac[n : 2 * n] = self.F
        self.expm = expm
        self.E = expm(self.Ac * ts)[: 2 * n]  # (q, qd)_{k+1} from (q, qd, tau_k)
        c, it = chain.controller, chain.intention
        centres = (np.array(it.force_centres), np.array(it.position_offsets), np.array(it.velocity_centres))
        zeta0 = fuzzy_basis(np.zeros(3), centres, (it.force_width, it.position_width, it.velocity_width))
        self.intention_gain = ts * it.rate * float(zeta0 @ zeta0)
        # the estimate moves where the force can push it, in the range of J (of a planar chain,
        # its plane): omega = U w, U an orthonormal basis; the rest of W1 never moves
        left, sv, _ = np.linalg.svd(J)
        self.U = left[:, : int(np.sum(sv > 1e-9 * sv[0]))]
        # one damped least-squares step of eq. (24) at the posture: dq <- P dq + K omega
        K = J.T @ np.linalg.inv(J @ J.T + c.ik_damping * np.eye(3))
        P = np.eye(n) - K @ J
        if n > 3:  # the null-space pull towards q0
            P = (1.0 - c.ik_posture_gain) * P
        self.ik = (P, K, c.ik_iterations)
        x = c.reference_bandwidth * ts
        e = math.exp(-x)
        self.rf = (e * (1 + x), e * ts, -e * c.reference_bandwidth**2 * ts, e * (1 - x), c.reference_bandwidth)

    def one_period_map(self, delay: float, intention: bool = True) -> np.ndarray:
        """The map of (q, qd, tau_prev, tau_jfl, w, omega (in U's coordinates), q_t, q_d, qd_d,
        the FIFO of force samples) over one period, the head's input `delay` seconds old."""
        n, ts, gn = self.n, self.ts, self.gains
        d = int(math.ceil(delay / ts - 1e-9)) if delay > 0 else 0
        r = d * ts - delay  # the sample lies r into the period d steps back
        if r < 1e-12 * ts:
            r = 0.0
        m = self.U.shape[1]
        base = 8 * n + m
        X = np.eye(base + 3 * d)
        x, u_prev, jfl, w = X[: 2 * n], X[2 * n : 3 * n], X[3 * n : 4 * n], X[4 * n : 5 * n]
        head = [X[5 * n + m + i * n : 6 * n + m + i * n] for i in range(3)]
        omega, (q_t, q_d, qd_d) = X[5 * n : 5 * n + m], head
        samples = [X[base + 3 * i : base + 3 * (i + 1)] for i in range(d)]  # newest first
        col = lambda v: np.asarray(v, float)[:, None]  # noqa: E731
        f = self.force @ x if d == 0 else samples[-1]  # what the head reads
        # the head: the estimate of the start of the step, then its update (eq. 17, 21); the
        # inverse kinematics from the last q_t; the reference filter; J^T f
        P, K, iterations = self.ik
        for _ in range(iterations):
            q_t = P @ q_t + K @ self.U @ omega
        omega_next = omega + self.intention_gain * self.U.T @ f if intention else 0.0 * omega
        a11, a12, a21, a22, wn = self.rf
        dev = q_d - q_t
        q_d = q_t + a11 * dev + a12 * qd_d
        qd_d = a21 * dev + a22 * qd_d
        qdd_d = wn * wn * (q_t - q_d) - 2 * wn * qd_d
        tau_jf = self.J.T @ f
        # the module, eq. (29), (30), (35), (36)
        k_a, g, h = gn.impedance()
        fuzzy_e, fuzzy_ed, s1_sq = gn.fuzzy_slopes()
        lp0 = np.exp(-h * ts)
        lp1 = k_a * (1 - lp0) / h
        jfl = col(lp0) * jfl + col(lp1) * tau_jf
        q, qd = x[:n], x[n:]
        e, ed = q_d - q, qd_d - qd
        z = ed + col(g) * e + jfl
        M, sense_q, sense_qd = self.sense
        tau_s = M @ (self.F @ np.vstack([x, u_prev])) + sense_q @ q + sense_qd @ qd
        u = col(fuzzy_e) * e + col(fuzzy_ed) * ed + w + col(gn.k_g1) * z + col(self.fb) * qd
        u = u + tau_s / col(self.beta) + self.idc @ qdd_d - (tau_jf if self.motor else 0.0)
        w = col(1 - ts * gn.lam * gn.sigma) * w + col(ts * gn.lam * s1_sq) * z
        xu = np.vstack([x, u])
        rows = [self.E @ xu, u, jfl, w, omega_next, q_t, q_d, qd_d]
        if d:
            at = self.expm(self.Ac * r)[: 2 * n] if r else np.hstack([np.eye(2 * n), np.zeros((2 * n, n))])
            rows += [self.force @ (at @ xu)] + samples[:-1]
        return np.vstack(rows)

    def radius(self, delay: float, intention: bool = True) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(self.one_period_map(delay, intention)))))

    def largest_stable_delay(self, intention: bool = True) -> tuple[float, bool]:
        """(the largest stable delay of the head's input, whether the search found its end)."""
        ts = self.ts
        if not self.radius(0.0, intention) < 1.0:
            return 0.0, True
        lo, hi = 0.0, ts
        while hi <= MAX_DELAY_PERIODS * ts and self.radius(hi, intention) < 1.0:
            lo, hi = hi, 2 * hi
        if hi > MAX_DELAY_PERIODS * ts:
            return lo, False
        while hi - lo > RESOLUTION * max(lo, ts):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.radius(mid, intention) < 1.0 else (lo, mid)
        return lo, True


def latency_tolerance(chain: Chain, precision: str = "double", q=None) -> LatencyTolerance:
    """The largest bus.latency_s at which `chain`'s module loop on its [bus] is stable at posture
    `q` (default: simulation.initial_position), by the model of the module docstring."""
    from threadpoolctl import threadpool_limits

    loop = DelayedLoop(chain, q)
    budget = bus_budget(chain, precision)
    bus_t = sum(m.time_s for m in budget.messages if m.message == "target")
    with threadpool_limits(1):  # small matrices: threads only wait for each other
        at_zero = loop.radius(0.0)
        configured = loop.radius(chain.bus.latency_s + bus_t)
        full, bounded = loop.largest_stable_delay()
        frozen, _ = loop.largest_stable_delay(intention=False)
    return LatencyTolerance(
        max_latency_s=max(0.0, full - bus_t),
        bounded=bounded,
        max_latency_frozen_intention_s=max(0.0, frozen - bus_t),
        target_bus_time_s=bus_t,
        radius_at_configured=configured,
        radius_without_delay=at_zero,
        sample_period_s=loop.ts,
        posture=tuple(float(v) for v in loop.q),
    )
