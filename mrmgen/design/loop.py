"""The closed loop of controller and arm, linearised about a rest posture and sampled exactly: the
model the design stage predicts stability and the experiment's metrics with
(docs/explanation/model.md, section 10; docs/design.md).

The state at the sample instant t_k, as the generated step and the simulated plant hold it:

    q, qd        the plant (joint angles and rates)
    tau_prev     the torque held over the last period: with (q, qd) it sets the acceleration
                 qdd(t_k^-) the joint torque sensor reads (the plant's sensor model)
    tau_jfl      the filtered interaction torque, eq. (29)
    w            the adaptive term's deviation (W2 - W2_0)^T S1(0, 0), eq. (36)
    s            the intention estimate's deviation dW1^T zeta1(b*) per Cartesian axis, eq. (21)
    q_t          the inverse kinematics' solution, eq. (24), warm start of the next step
    q_d, qd_d    the reference filter

and the human's intended point x_Hd(t) enters as an input (the human pulls the tool with
G_H (x_Hd - x) - C_H xd). One period maps the state through the step in the order of the
generated code (mrmgen/codegen, runtime/controller.py: force and torque sensors at t_k,
intention estimate, inverse kinematics, reference filter, tau_jfl, z, the law of eq. (35) with
the coupling feed-forward and the joint torque feedback, the adaptive laws) and then the plant
over the period with that torque held (zero-order hold, matrix exponential).

What linearising drops, each a choice for a moving arm at a posture of the workspace: the torque
and rate limits (inactive at the linearisation point), the Coulomb and Stribeck terms of eq. (4)
(a relay whose slope away from qd = 0 is zero; at qd = 0 the plant's steep smooth sign would add
a damping the moving arm does not have), the velocity products of the IDC and of c(q, qd)
(second order at rest), the human's motion through the fuzzy sets' shape (the bases are taken at
the rest point: W1 uniform, so only its component along zeta1(b*) moves the estimate). The
fuzzy term W2^T S1 is linearised about W2_0 (Table I, where a run starts) or W2 = 0 (where the
sigma modification pulls it): `Gains(fuzzy_slope=...)`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from mrmgen.config import Chain
from mrmgen.dynamics.fuzzy import fuzzy_basis, table_i_levels

#: (G_H, C_H) of the human the design assumes (docs/design.md): the controller cannot know the
#: person; [human] is the simulation's and changes no generated file
DESIGN_HUMAN = (200.0, 10.0)


@dataclass(frozen=True)
class Gains:
    """The controller's numbers that enter the linearised loop: per-joint arrays of n, and the
    scalars of the step. `fuzzy_slope`: W2 of the linearisation as a fraction of W2_0 (1: the
    start of a run, Table I; 0: where the sigma modification leaves it), one for all joints or
    one per joint. `intention_point`: per Cartesian axis, the (force, position offset from x0,
    velocity) where the estimate's sets zeta1 are taken; () for the rest point b* = 0."""

    ts: float
    k_g1: np.ndarray
    md: np.ndarray
    cd: np.ndarray
    gd: np.ndarray
    lam: np.ndarray
    sigma: np.ndarray
    output_scale: np.ndarray
    error_sets: tuple  # (centres, width) of e, of ed
    rate_sets: tuple
    intention_rate: float
    intention_sets: tuple  # ((force centres, width), (position offsets, width), (velocity centres, width))
    wn: float
    ik_iterations: int
    ik_damping: float
    ik_posture: float
    motor_path: bool
    fuzzy_slope: float | np.ndarray = 1.0
    intention_point: tuple = ()

    @classmethod
    def of(cls, chain: Chain) -> Gains:
        """The gains of a chain whose [controller] holds every value (a designed chain)."""
        c, it = chain.controller, chain.intention
        arr = lambda v: np.array(v, float)  # noqa: E731
        return cls(
            ts=float(c.sample_period),
            k_g1=arr(c.k_g1),
            md=arr(c.impedance_inertia),
            cd=arr(c.impedance_damping),
            gd=arr(c.impedance_stiffness),
            lam=arr(c.adaptation_gain),
            sigma=arr(c.sigma),
            output_scale=arr(c.output_scale),
            error_sets=(arr(c.error_centres), float(c.error_width)),
            rate_sets=(arr(c.rate_centres), float(c.rate_width)),
            intention_rate=float(it.rate),
            intention_sets=(
                (arr(it.force_centres), float(it.force_width)),
                (arr(it.position_offsets), float(it.position_width)),
                (arr(it.velocity_centres), float(it.velocity_width)),
            ),
            wn=float(c.reference_bandwidth),
            ik_iterations=int(c.ik_iterations),
            ik_damping=float(c.ik_damping),
            ik_posture=float(c.ik_posture_gain),
            motor_path=c.interaction_path == "motor",
        )

    def with_(self, **changes) -> Gains:
        return replace(self, **changes)

    # --------------------------------------------------------------- what the step derives
    def impedance(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K_a, g, h) of eq. (27)-(28): g, h the roots of s^2 - K_b s + K_c, g the larger."""
        kb, kc = self.cd / self.md, self.gd / self.md
        g = 0.5 * (kb + np.sqrt(np.maximum(kb * kb - 4.0 * kc, 0.0)))
        return 1.0 / self.md, g, kc / g

    def fuzzy_slopes(self) -> tuple[np.ndarray, np.ndarray, float]:
        """(d/de, d/ded) of W2^T S1 at e = ed = 0 per joint, and |S1(0, 0)|^2."""
        (ce, we), (cr, wr) = self.error_sets, self.rate_sets
        pe, pd, s1 = _table_i_slopes(tuple(ce), we, tuple(cr), wr)
        w = self.fuzzy_slope * self.output_scale
        return w * pe, w * pd, s1

    def intention_weight(self) -> float | np.ndarray:
        """|zeta1(b*)|^2 at the rest point b* = (0, 0, 0) (force, position offset, velocity), or
        per axis |zeta1(b_i)|^2 at `intention_point`."""
        if not self.intention_point:
            return _rest_weight(tuple((tuple(c), float(w)) for c, w in self.intention_sets))
        centres = tuple(np.asarray(c, float) for c, _ in self.intention_sets)
        widths = tuple(float(w) for _, w in self.intention_sets)
        z = np.array([fuzzy_basis(np.asarray(b, float), centres, widths) for b in self.intention_point])
        return np.sum(z * z, axis=1)


@lru_cache(maxsize=64)
def _table_i_slopes(ce: tuple, we: float, cr: tuple, wr: float) -> tuple[float, float, float]:
    """Table I's fuzzy map per unit of output_scale: its slopes in e and ed at zero (central
    differences) and |S1(0, 0)|^2, for the labels (centres, width) of e and ed."""
    levels = table_i_levels().ravel()

    def value(e: float, ed: float) -> float:
        return float(levels @ fuzzy_basis(np.array([e, ed]), (ce, cr), (we, wr)))

    de, dd = 1e-6 * we, 1e-6 * wr
    pe = (value(de, 0.0) - value(-de, 0.0)) / (2 * de)
    pd = (value(0.0, dd) - value(0.0, -dd)) / (2 * dd)
    s0 = fuzzy_basis(np.zeros(2), (ce, cr), (we, wr))
    return pe, pd, float(s0 @ s0)


@lru_cache(maxsize=64)
def _rest_weight(sets: tuple) -> float:
    z = fuzzy_basis(np.zeros(3), tuple(c for c, _ in sets), tuple(w for _, w in sets))
    return float(z @ z)


@dataclass(frozen=True)
class Posture:
    """The arm's linearised dynamics at one rest posture (n x n unless said)."""

    q: np.ndarray
    M: np.ndarray  # link-side mass matrix
    G: np.ndarray  # d g / d q, the gravity torque's gradient
    J: np.ndarray  # 3 x n, the tool point's Jacobian
    A: np.ndarray  # A_ik = h_m,i . h_q,k (k < i) of eq. (2): the IDC's acceleration coefficients


@dataclass(frozen=True)
class Arm:
    """The chain's drive data, per joint: rotor inertia I_m, gear ratio beta, viscous friction f_b."""

    im: np.ndarray
    beta: np.ndarray
    fb: np.ndarray

    @classmethod
    def of(cls, chain: Chain) -> Arm:
        return cls(
            np.array([j.rotor_inertia for j in chain.joints]),
            np.array([j.gear_ratio for j in chain.joints]),
            np.array([j.friction.viscous for j in chain.joints]),
        )


def posture(pc, chain: Chain, q) -> Posture:
    """The linearised dynamics at `q` from the chain's Pinocchio model `pc`
    (mrmgen.dynamics.pinocchio_model.build_pinocchio)."""
    import pinocchio as pin

    from mrmgen.dynamics.pinocchio_model import jacobian, mass_matrix

    q = np.asarray(q, float)
    n = chain.n
    G = np.array(pin.computeGeneralizedGravityDerivatives(pc.model, pc.data, q)).reshape(n, n)
    pin.forwardKinematics(pc.model, pc.data, q)
    hq = np.zeros((3, n))
    hm = np.zeros((3, n))
    for k, (j, jid) in enumerate(zip(chain.joints, pc.joint_ids)):
        axis = np.asarray(j.axis, float)
        hq[:, k] = pc.data.oMi[jid].rotation @ (axis / np.linalg.norm(axis))
        par = pc.model.parents[jid]
        motor = np.asarray(j.motor_axis, float)
        hm[:, k] = pc.data.oMi[par].rotation @ pc.model.jointPlacements[jid].rotation @ (motor / np.linalg.norm(motor))
    A = np.tril(hm.T @ hq, -1)
    return Posture(q=q, M=mass_matrix(pc, q), G=G, J=jacobian(pc, q), A=A)


@dataclass(frozen=True)
class LinearLoop:
    """X_{k+1} = Phi X_k + Gamma x_Hd,k; intention error x_hd - x_Hd = Ce X + De x_Hd, the
    human's force f = Cf X + Df x_Hd (deviations from the rest posture)."""

    Phi: np.ndarray
    Gamma: np.ndarray
    Ce: np.ndarray
    De: np.ndarray
    Cf: np.ndarray
    Df: np.ndarray
    ts: float

    def spectral_radius(self) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(self.Phi))))

    def response(self, freq_hz: float, direction) -> tuple[float, float]:
        """Steady-state gains of the intention error and of the force (per unit of G_H) for the
        human's intended point moving as `direction` sin(2 pi freq t): |H_e d| / |d| and
        |H_f d| / |d| (the metrics' ratios for a small motion, before dividing the force by G_H)."""
        d = np.asarray(direction, float)
        zk = np.exp(1j * 2 * math.pi * freq_hz * self.ts)
        X = np.linalg.solve(zk * np.eye(len(self.Phi)) - self.Phi, self.Gamma @ d)
        e = self.Ce @ X + self.De @ d
        f = self.Cf @ X + self.Df @ d
        scale = float(np.linalg.norm(d))
        return float(np.linalg.norm(e)) / scale, float(np.linalg.norm(f)) / scale


def slices(n: int) -> dict[str, slice]:
    """Where each part of the state X (and the input x_Hd, last) sits in the loop's vectors."""
    names = ("q", "qd", "tau_prev", "tau_jfl", "w", "s", "q_t", "q_d", "qd_d", "x_hd")
    sizes = (n, n, n, n, n, 3, n, n, n, 3)
    out, start = {}, 0
    for name, m in zip(names, sizes):
        out[name] = slice(start, start + m)
        start += m
    return out


def state_size(n: int) -> int:
    """The dimension of the linearised loop's state X for n joints: 8 n + 3."""
    return 8 * n + 3


@dataclass(frozen=True)
class SampledPlant:
    """The plant of one posture, sampled at T_s: what the loop's map needs of it that does not
    depend on the gains (the matrix exponential is the costly part, computed once per T_s)."""

    p: Posture
    arm: Arm
    ts: float
    human: tuple[float, float]
    motor: bool  # the human's torque on the motor side (the paper's eq. 1) rather than the links
    Mi: np.ndarray  # inverse of the linear system's matrix, docs/explanation/model.md, sections 7 and 9
    H: tuple[np.ndarray, np.ndarray, np.ndarray]  # Mt qdd = tau + Hq q + Hqd qd + Hx x_Hd
    T: tuple[np.ndarray, np.ndarray, np.ndarray]  # tau_c = M qdd + Tq q + Tqd qd + Tx x_Hd
    E: np.ndarray  # (q, qd)_{k+1} from (q, qd, tau_k, x_Hd,k), torque and x_Hd held


def expm(a: np.ndarray) -> np.ndarray:
    """exp(a) by scaling and squaring a Taylor series (Moler and Van Loan's method 3): a halved
    until its norm is below 1/2, 14 terms (a remainder below 1e-17 of the sum), squared back.
    NumPy only: the design stage imports no SciPy."""
    norm = float(np.linalg.norm(a, 1))
    squarings = max(0, int(math.ceil(math.log2(norm / 0.5)))) if norm > 0.5 else 0
    x = a / 2.0**squarings
    term, out = np.eye(len(a)), np.eye(len(a))
    for k in range(1, 15):
        term = term @ x / k
        out = out + term
    for _ in range(squarings):
        out = out @ out
    return out


def plant_rate(arm: Arm, p: Posture, human=DESIGN_HUMAN, motor: bool = False) -> float:
    """The plant's fastest mode at posture `p` (1/s): the largest |eigenvalue| of its linearised
    continuous (q, qd) dynamics with the torque held (what bounds an explicit integrator's step)."""
    sp = sampled_plant(arm, p, 0.0, human, motor)
    n = len(arm.im)
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n], a[n:, n:] = sp.Mi @ sp.H[0], sp.Mi @ sp.H[1]
    return float(np.max(np.abs(np.linalg.eigvals(a))))


def sampled_plant(arm: Arm, p: Posture, ts: float, human=DESIGN_HUMAN, motor: bool = False) -> SampledPlant:
    """The plant of docs/explanation/model.md, section 7 (`motor`) or 9 at posture `p`, linearised,
    over one period `ts`."""
    n = len(arm.im)
    gh, ch = human
    J, M, beta, im = p.J, p.M, arm.beta, arm.im
    Kh, Ch = gh * J.T @ J, ch * J.T @ J
    Mt = np.diag(im * beta) + im[:, None] * p.A + M / beta[:, None]
    if motor:  # tau_jf = J^T f on the motor side, the sensor reads M qdd + g
        H = (-p.G / beta[:, None] - Kh, -np.diag(arm.fb) - Ch, gh * J.T)
        T = (p.G, np.zeros((n, n)), np.zeros((n, 3)))
    else:  # the links take J^T f: the sensor reads M qdd + g - J^T f
        H = (-(p.G + Kh) / beta[:, None], -np.diag(arm.fb) - Ch / beta[:, None], gh * J.T / beta[:, None])
        T = (p.G + Kh, Ch, -gh * J.T)
    Mi = np.linalg.inv(Mt)
    big = np.zeros((3 * n + 3, 3 * n + 3))  # d/dt (q, qd) in (q, qd, tau, x_Hd), the inputs held
    big[:n, n : 2 * n] = np.eye(n)
    big[n : 2 * n, :n], big[n : 2 * n, n : 2 * n] = Mi @ H[0], Mi @ H[1]
    big[n : 2 * n, 2 * n : 3 * n], big[n : 2 * n, 3 * n :] = Mi, Mi @ H[2]
    E = expm(big * ts)[: 2 * n]
    return SampledPlant(p, arm, ts, (float(gh), float(ch)), motor, Mi, H, T, E)


def linear_loop(sp: SampledPlant, gains: Gains, model: tuple[Posture, Arm] | None = None) -> LinearLoop:
    """The one-period map of the loop (module docstring) with the plant `sp`, sampled at
    gains.ts (which must be sp.ts). `model`: the posture and drive data the controller computes
    with (its kinematics, its coupling feed-forward, its friction and rotor compensation), where
    they are not the plant's (a perturbed plant); by default the plant's own."""
    if abs(sp.ts - gains.ts) > 1e-15 * sp.ts:
        raise ValueError(f"the plant is sampled at {sp.ts} s, the gains at {gains.ts} s")
    p, arm = sp.p, sp.arm
    pm, am = model if model is not None else (p, arm)
    n, ts = len(arm.im), gains.ts
    sl = slices(n)
    eye = np.eye(sl["x_hd"].stop)
    Q, QD, TP, JFL, W, S, QT, QDV, QDDV, XH = (eye[v] for v in sl.values())  # linear forms in (X, x_Hd)
    gh, ch = sp.human
    J, M = p.J, p.M  # the plant's: where the human pulls, what the torque sensor reads
    Jm, beta, im = pm.J, am.beta, am.im  # the controller's
    col = lambda v: np.asarray(v, float)[:, None]  # noqa: E731  (a per-joint gain on every column)
    Hq, Hqd, Hx = sp.H
    Tq, Tqd, Tx = sp.T

    # sensors at t_k: the human's force, and the torque sensor with the last period's acceleration
    F = gh * (XH - J @ Q) - ch * (J @ QD)
    qdd_prev = sp.Mi @ (TP + Hq @ Q + Hqd @ QD + Hx @ XH)
    TAUC = M @ qdd_prev + Tq @ Q + Tqd @ QD + Tx @ XH
    TJF = Jm.T @ F
    # 2.-3. the estimate (s: its deviation along zeta1(b*)) and the inverse kinematics, eq. (24):
    # each damped least-squares step dq <- (I - P - k N) dq + J^T A^-1 dx_hd at zero residual
    Ainv = np.linalg.inv(Jm @ Jm.T + gains.ik_damping * np.eye(3))
    P = Jm.T @ Ainv @ Jm
    T = np.eye(n) - P - (gains.ik_posture * (np.eye(n) - P) if n > 3 else 0.0)
    QT_new = QT
    for _ in range(gains.ik_iterations):
        QT_new = T @ QT_new + Jm.T @ Ainv @ S
    # 4. the reference filter (exact ZOH, critically damped at wn), in error coordinates
    x = gains.wn * ts
    ex = math.exp(-x)
    a11, a12, a21, a22 = ex * (1 + x), ex * ts, -ex * gains.wn**2 * ts, ex * (1 - x)
    dev = QDV - QT_new
    QDV_new = QT_new + a11 * dev + a12 * QDDV
    QDDV_new = a21 * dev + a22 * QDDV
    QDDD = gains.wn**2 * (QT_new - QDV_new) - 2 * gains.wn * QDDV_new
    # 5.-6. tau_jfl (exact ZOH) and z (eq. 29-30)
    ka, g, h = gains.impedance()
    lp0 = np.exp(-h * ts)
    lp1 = ka * -np.expm1(-h * ts) / h
    JFL_new = col(lp0) * JFL + col(lp1) * TJF
    E_ = QDV_new - Q
    ED = QDDV_new - QD
    Z = ED + col(g) * E_ + JFL_new
    # 7. the law (35): fuzzy PD about zero, adaptive deviation, K_g1 z, the coupling feed-forward at
    # qdd_d, and - I_m beta C: viscous friction and the joint torque feedback tau_c / beta
    fe, fed, s1 = gains.fuzzy_slopes()
    TAU = col(fe) * E_ + col(fed) * ED + W + col(gains.k_g1) * Z + col(im) * (pm.A @ QDDD)
    TAU = TAU + col(am.fb) * QD + TAUC / col(beta)
    if gains.motor_path:
        TAU = TAU - TJF
    # 10. adaptive laws (forward Euler)
    W_new = col(1 - ts * gains.lam * gains.sigma) * W + col(ts * gains.lam * s1) * Z
    w1 = gains.intention_weight()
    S_new = S + ts * gains.intention_rate * (col(w1) if np.ndim(w1) else w1) * F
    # the plant over the period
    Y = sp.E @ np.vstack([Q, QD, TAU, XH])
    new = np.vstack([Y, TAU, JFL_new, W_new, S_new, QT_new, QDV_new, QDDV_new])
    m = sl["x_hd"].start
    return LinearLoop(
        Phi=new[:, :m],
        Gamma=new[:, m:],
        Ce=(S - XH)[:, :m],
        De=(S - XH)[:, m:],
        Cf=F[:, :m],
        Df=F[:, m:],
        ts=ts,
    )
