"""Sampled-data stability of the generated controller in closed loop with the chain (docs/stability.md).

The loop is linearised about a rest posture q* (the reference q_d held, the intention estimate
frozen) and sampled exactly: the plant of MODEL.md 7 / 9 over one period with the controller's
torque held (zero-order hold, matrix exponential), the controller of MODEL.md 5-6 at the sample
instants, the torque sensor read at t_k from the acceleration of the period before (the plant's
sensor model). The state of the sampled loop, per joint:

    q, qd             the plant at t_k
    tau_prev          the torque held over the last period (it sets qdd(t_k^-), hence tau_s(t_k))
    tau_jfl           the filtered interaction torque, eq. (29)
    w                 the adaptive term's deviation (W2 - W2_0)^T S1(0), eq. (36) linearised

and the loop is stable at that posture when every eigenvalue of the one-period map lies inside
the unit circle. `spectral_radius` is the largest modulus over a set of postures (`postures`: the
workspace); `largest_stable_sample_period` bisects T_s on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain
from mrmgen.runtime.controller import fuzzy_basis, table_i_levels
from mrmgen.runtime.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.runtime.reference import ReferenceModel

# The slowest modes of a stable loop (the adaptation's sigma leak, the impedance's h) sit within
# T_s / (their time constant) of 1, so stability is |eigenvalue| < 1 up to rounding of the map.
STABILITY_TOLERANCE = 1e-12

#: (G_H, C_H) of the human the analysis assumes (MODEL.md 8): the controller cannot know the
#: person; [human] is the simulation's and changes no generated file
DESIGN_HUMAN = (200.0, 10.0)


@dataclass(frozen=True)
class Gains:
    """The controller's gains that enter the linearised loop (per joint, arrays of n)."""

    k_g1: np.ndarray
    g: np.ndarray  # eq. (28): the larger root of s^2 - K_b s + K_c
    h: np.ndarray
    k_a: np.ndarray  # 1 / M_d
    lam: np.ndarray
    sigma: np.ndarray
    fuzzy_e: np.ndarray  # d (W2_0^T S1) / d e at e = ed = 0
    fuzzy_ed: np.ndarray
    s1_sq: np.ndarray  # |S1(0, 0)|^2: the adaptive term's gain on z

    @classmethod
    def of(cls, chain: Chain) -> Gains:
        c = chain.controller
        n = chain.n
        md, cd, gd = (np.array(v, float) for v in (c.impedance_inertia, c.impedance_damping, c.impedance_stiffness))
        kb, kc = cd / md, gd / md
        g = kb / 2 + np.sqrt(np.maximum((kb / 2) ** 2 - kc, 0.0))
        centres = (np.array(c.error_centres), np.array(c.rate_centres))
        widths = (c.error_width, c.rate_width)
        levels = table_i_levels().ravel()
        s0 = fuzzy_basis(np.zeros(2), centres, widths)
        # central differences of the fuzzy PD map about zero, per unit of output_scale
        de, dd = 1e-6 * c.error_width, 1e-6 * c.rate_width

        def slope(d: np.ndarray) -> float:
            return float(levels @ (fuzzy_basis(d, centres, widths) - fuzzy_basis(-d, centres, widths))) / (
                2 * float(np.sum(d))
            )

        pe, pd = slope(np.array([de, 0.0])), slope(np.array([0.0, dd]))
        scale = np.array(c.output_scale, float)
        return cls(
            k_g1=np.array(c.k_g1, float),
            g=g,
            h=kb - g,
            k_a=1.0 / md,
            lam=np.array(c.adaptation_gain, float),
            sigma=np.array(c.sigma, float),
            fuzzy_e=scale * pe,
            fuzzy_ed=scale * pd,
            s1_sq=np.full(n, float(s0 @ s0)),
        )


@dataclass(frozen=True)
class Posture:
    """The chain's linearised dynamics at one rest posture (all n x n)."""

    M: np.ndarray  # link-side mass matrix
    G: np.ndarray  # d g / d q, the gravity torque's gradient
    K_h: np.ndarray  # J^T G_H J: the human's stiffness seen at the joints
    C_h: np.ndarray  # J^T C_H J


def postures(chain: Chain, count: int = 16, seed: int = 0) -> list[np.ndarray]:
    """The zero posture and `count` postures drawn uniformly from [-pi, pi]^n (fixed seed): the
    workspace, independent of the simulation's start and motion, so that the generated code
    depends on the robot and the controller only."""
    rng = np.random.default_rng(seed)
    return [np.zeros(chain.n)] + [rng.uniform(-np.pi, np.pi, chain.n) for _ in range(count)]


def linearise(chain: Chain, q, pc=None, ref: ReferenceModel | None = None, human=DESIGN_HUMAN) -> Posture:
    """M(q), the gravity gradient (central differences of Pinocchio's g(q)), the human's
    stiffness and damping (G_H, C_H) through J(q) (MODEL.md 8 limb model)."""
    pc = pc or build_pinocchio(chain)
    ref = ref or ReferenceModel(chain)
    q = np.asarray(q, float)
    n = chain.n
    zero = np.zeros(n)
    G = np.zeros((n, n))
    for k in range(n):
        d = np.zeros(n)
        d[k] = 1e-6
        G[:, k] = (nonlinear_effects(pc, q + d, zero) - nonlinear_effects(pc, q - d, zero)) / 2e-6
    gh, ch = human
    J = ref.jacobian(q)
    return Posture(M=mass_matrix(pc, q), G=G, K_h=gh * J.T @ J, C_h=ch * J.T @ J)


def one_period_map(chain: Chain, p: Posture, ts: float, gains: Gains, ref: ReferenceModel, q) -> np.ndarray:
    """The 5n x 5n matrix X_{k+1} = Phi X_k of the sampled loop, X = (q, qd, tau_prev, tau_jfl, w)."""
    n = chain.n
    link = chain.controller.interaction_path == "link"
    plant_link = link  # the robot the controller is configured for (a mismatch is a hazard of its own)
    im, beta = ref.im, ref.beta
    fb = ref.fr[:, 0]
    A_idc, _ = ref.idc_coefficients(np.asarray(q, float))
    Mt = np.diag(im * beta) + im[:, None] * A_idc + p.M / beta[:, None]  # MODEL.md 7 / 9
    Mt_inv = np.linalg.inv(Mt)
    Binv = np.diag(1.0 / beta)
    # link-side torques besides M qdd that the sensor reads, as S_q q + S_qd qd
    if plant_link:  # tau_s = M qdd + g - J^T f, J^T f = -K_h q - C_h qd
        S_q, S_qd = p.G + p.K_h, p.C_h
        E_q, E_qd = np.zeros((n, n)), np.zeros((n, n))  # motor-side human torque
    else:  # tau_s = M qdd + g; tau_jf on the motor side
        S_q, S_qd = p.G, np.zeros((n, n))
        E_q, E_qd = -p.K_h, -p.C_h
    # within a period: Mt qdd = tau - fb qd - B^-1 (S_q q + S_qd qd) + E_q q + E_qd qd
    F_q = Mt_inv @ (-Binv @ S_q + E_q)
    F_qd = Mt_inv @ (-np.diag(fb) - Binv @ S_qd + E_qd)
    Ac = np.zeros((3 * n, 3 * n))  # (q, qd, tau) with tau held
    Ac[:n, n : 2 * n] = np.eye(n)
    Ac[n : 2 * n, :n], Ac[n : 2 * n, n : 2 * n], Ac[n : 2 * n, 2 * n :] = F_q, F_qd, Mt_inv
    from scipy.linalg import expm  # here: loading a configuration imports this module, not SciPy

    E = expm(Ac * ts)[: 2 * n]  # (q, qd)_{k+1} from (q, qd, tau_k)
    lp0 = np.exp(-gains.h * ts)  # tau_jfl: exact ZOH of tau_jfl_dot = K_a tau_jf - h tau_jfl
    lp1 = np.where(gains.h > 0, gains.k_a * (1 - lp0) / np.where(gains.h > 0, gains.h, 1.0), gains.k_a * ts)

    col = lambda v: np.asarray(v, float)[:, None]  # noqa: E731  (a per-joint vector on every column)
    g, k_g1, fe, fed = col(gains.g), col(gains.k_g1), col(gains.fuzzy_e), col(gains.fuzzy_ed)
    X = np.eye(5 * n)  # the map is linear: its columns are the images of the unit states
    qk, qdk, tp, jfl, w = (X[i * n : (i + 1) * n] for i in range(5))
    tau_jf = -p.K_h @ qk - p.C_h @ qdk  # J^T f, linearised
    jfl = col(lp0) * jfl + col(lp1) * tau_jf
    e, ed = -qk, -qdk  # q_d held at the posture
    z = ed + g * e + jfl
    qdd_prev = F_q @ qk + F_qd @ qdk + Mt_inv @ tp  # qdd(t_k^-): the last period's torque
    tau_s = p.M @ qdd_prev + S_q @ qk + S_qd @ qdk  # what the torque sensor reads at t_k
    tau = fe * e + fed * ed + w + k_g1 * z + col(fb) * qdk + tau_s / col(beta)  # eq. (35)
    if not link:
        tau = tau - tau_jf
    y = E @ np.vstack([qk, qdk, tau])
    w = col(1 - ts * gains.lam * gains.sigma) * w + col(ts * gains.lam * gains.s1_sq) * z
    return np.vstack([y, tau, jfl, w])


class Analysis:
    """The chain's linearised postures, built once; spectral radii for any T_s and gains."""

    def __init__(self, chain: Chain, qs=None, human=DESIGN_HUMAN):
        self.chain = chain
        self.ref = ReferenceModel(chain)
        pc = build_pinocchio(chain)
        self.qs = postures(chain) if qs is None else [np.asarray(q, float) for q in qs]
        self.points = [linearise(chain, q, pc, self.ref, human) for q in self.qs]

    def spectral_radius(self, ts: float | None = None, gains: Gains | None = None) -> float:
        ts = self.chain.controller.sample_period if ts is None else ts
        gains = gains or Gains.of(self.chain)
        # matrices of 5n: a threaded BLAS only waits for its threads (50 times slower on a busy
        # machine at 24 joints)
        from threadpoolctl import threadpool_limits

        with threadpool_limits(1):
            return self._radius(ts, gains)

    def _radius(self, ts: float, gains: Gains) -> float:
        return max(
            float(np.max(np.abs(np.linalg.eigvals(one_period_map(self.chain, p, ts, gains, self.ref, q)))))
            for p, q in zip(self.points, self.qs)
        )

    def stable(self, ts: float | None = None, gains: Gains | None = None) -> bool:
        return self.spectral_radius(ts, gains) < 1.0 - STABILITY_TOLERANCE

    def largest_stable_sample_period(self, gains: Gains | None = None, lo: float = 1e-5, hi: float = 0.1) -> float:
        """The largest T_s in [lo, hi] at which the loop is stable (bisection, 2 % resolution);
        0 if it is unstable even at `lo`."""
        if not self.stable(lo, gains):
            return 0.0
        if self.stable(hi, gains):
            return hi
        while hi / lo > 1.02:
            mid = np.sqrt(lo * hi)
            lo, hi = (mid, hi) if self.stable(mid, gains) else (lo, mid)
        return float(lo)


def spectral_radius(chain: Chain, ts: float | None = None) -> float:
    """Largest |eigenvalue| of the sampled loop over the chain's postures (< 1: stable)."""
    return Analysis(chain).spectral_radius(ts)


def largest_stable_sample_period(chain: Chain) -> float:
    """The largest T_s (s) at which the chain's configured controller is stable."""
    return Analysis(chain).largest_stable_sample_period()
