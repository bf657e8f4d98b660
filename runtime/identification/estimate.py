"""Friction and rotor-inertia identification from a logged experiment (docs/how-to/identify-friction.md).

Per joint i, eq. (1) with the IDC L_i = I_m,i l_i (l_i = h_m,i . omegadot_{i-1}, the nominal
axes; docs/explanation/model.md, eq. (1)-(3)) is

    tau_i + tau_jf,i - tau_c,i / beta_i = I_m,i (beta_i qdd_i + l_i) + f_i(qd_i) + c_i

with c_i a constant the log may carry (a torque sensor's offset; estimated, never written). It
is linear in f_b, f_c, f_s, I_m, c and, through eq. (5)-(7), linear to first order in f_t: the
regressor Z of eq. (7) is the derivative of f in (f_b, f_c, f_s, f_t) at the point it is taken.
So the estimate is Gauss-Newton: least squares on [Z, beta qdd + l, 1] about the configured
values, Z taken again (derived again, `derive.symbolic.friction_programs`) about each new
estimate until the fit stops improving.

What enters, in this order (`_signals`):
- qdd: the central difference (qd_{k+1} - qd_{k-1}) / 2 T, and with it the command averaged over
  the same two periods, (tau_{k-1} + tau_k) / 2: the command of row k is held until row k+1, so
  the pair is exact for the motion between the two samples;
- the friction law is evaluated at the speed smoothed by a zero-phase low-pass (`velocity_cutoff`),
  which keeps the sensor noise out of sgn and exp, whose curvature would turn it into a bias;
- every term of the equation is then filtered by the same zero-phase low-pass H (`cutoff`), so
  that the filtered equation holds exactly where the unfiltered one does while the noise the
  difference amplifies is removed;
- rows whose filter window reaches a speed below the dead band are left out: near rest the joint
  sticks and eq. (4) (sgn(0) = 0) does not describe the torque that holds it; the noise would
  also flip the sign there.

Each parameter is reported with its standard error (from the residuals, corrected for their
correlation: Newey-West) and its excitation: the part of its column of the regressor that no
combination of the other columns explains (1: independent, 0: a combination of them). A
parameter whose excitation is below `min_excitation`, whose standard error exceeds
`max_relative_error` of its value, or whose estimate is negative is not identified: it keeps its
configured value, the others are estimated again without it, and the report says why.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import LogError
from mrmgen.options import FRICTION_KEYS
from mrmgen.runtime.identification.log import ExperimentLog

# f_b, f_c, f_s, f_t of eq. (4), the rotor inertia, and the offset c (a nuisance)
NAMES = ("f_b", "f_c", "f_s", "f_t", "I_m")
KEYS = tuple(f"friction.{k}" for k in FRICTION_KEYS) + ("rotor_inertia",)
OFFSET = 5  # index of c in the parameter vector
MIN_DEAD_BAND = 0.03  # rad/s: a few times a smooth sign's width, where stiction holds a real joint
MAX_ITERATIONS = 100
MAX_HALVINGS = 40
FILTER_ORDER = 4  # H, Butterworth, applied forwards and backwards
VELOCITY_FILTER_ORDER = 2
HAC_WINDOWS = 2  # Newey-West lags: this many filter windows


@dataclass(frozen=True)
class Settings:
    """How the log is read (the module docstring): cutoffs in Hz, dead band in rad/s (None: the
    larger of MIN_DEAD_BAND, 3 x the speed noise left after smoothing and 3 x model.sign_epsilon)."""

    cutoff: float = 5.0
    velocity_cutoff: float = 25.0
    dead_band: float | None = None
    max_relative_error: float = 0.1
    min_excitation: float = 0.02


@dataclass
class Estimate:
    """One parameter of one joint. `value` is the estimate when `identified`, else the configured
    value, kept; `se` its standard error (nan when not identified)."""

    name: str  # f_b, f_c, f_s, f_t, I_m
    key: str  # its configuration key in [[joints]]
    configured: float
    value: float
    se: float
    excitation: float  # 0..1, see the module docstring
    identified: bool
    reason: str = ""  # why not identified


@dataclass
class JointResult:
    name: str
    estimates: list[Estimate]
    offset: float  # c, N m (not written)
    offset_se: float
    rows: int  # rows the fit used
    dead_band: float  # rad/s
    residual_rms: float  # N m, of the filtered equation
    iterations: int
    converged: bool

    def identified(self) -> dict[str, float]:
        """The configuration keys to change and their new values."""
        return {e.key: e.value for e in self.estimates if e.identified}


@dataclass
class Identification:
    log: str
    config: str
    sample_period: float
    rows: int
    joints: list[JointResult]
    settings: Settings
    warnings: list[str] = field(default_factory=list)

    def table(self) -> str:
        """The report: per joint, each parameter's configured value, estimate, standard error,
        excitation and whether it was identified (and why not)."""
        out = [
            f"{self.log}: {self.rows} rows at {self.sample_period * 1e3:.4g} ms; {self.config}, "
            f"{len(self.joints)} joints"
        ]
        for j in self.joints:
            out.append("")
            state = f"{j.iterations} Gauss-Newton iterations" + ("" if j.converged else ", NOT converged")
            out.append(
                f"joint {j.name}: {j.rows} rows used (dead band {j.dead_band:.3g} rad/s), residual "
                f"{j.residual_rms:.3g} N m rms, {state}"
            )
            out.append(f"  {'parameter':<28}{'configured':>12}{'estimate':>13}{'std. error':>12}{'excitation':>12}")
            for e in j.estimates:
                est = f"{e.value:.5g}" if e.identified else "-"
                se = f"{e.se:.2g}" if e.identified else "-"
                label = f"{e.name} ({e.key.split('.')[-1]})"
                verdict = "identified" if e.identified else f"NOT identified: {e.reason}"
                out.append(f"  {label:<28}{e.configured:>12.5g}{est:>13}{se:>12}{e.excitation:>12.3f}  {verdict}")
            out.append(f"  {'offset c (not written)':<28}{'':>12}{j.offset:>13.3g}{j.offset_se:>12.2g}")
        out += [f"warning: {w}" for w in self.warnings]
        return "\n".join(out)


# ----------------------------------------------------------------------------- the derived functions


def _mapped(f, m: int):
    return f.map(m, "serial")


class _Friction:
    """f (eq. 4) and Z (eq. 7) of joint `joint` of `chain` at given parameters, from the
    derivation (the joint alone: its friction involves no other), evaluated at the speeds `v`."""

    def __init__(self, chain: Chain, joint: int, v: np.ndarray):
        self.chain, self.joint, self.v = chain, joint, v[None, :]

    def __call__(self, params) -> tuple[np.ndarray, np.ndarray]:
        """(f (m), Z (m x 4)) with the joint's friction (f_b, f_c, f_s, f_t) = `params`."""
        from mrmgen.config import Friction
        from mrmgen.derivation.symbolic import friction_programs
        from mrmgen.derivation.to_casadi import program_function

        j = self.chain.joints[self.joint]
        alone = replace(self.chain, joints=(replace(j, friction=Friction(*(float(x) for x in params))),))
        progs = friction_programs(alone)
        m = self.v.shape[1]
        f = _mapped(program_function(self.chain.name, progs["friction"]), m)
        z = _mapped(program_function(self.chain.name, progs["friction_regressor"]), m)
        fv = np.asarray(f(np.zeros_like(self.v), self.v))[0]
        zv = np.asarray(z(self.v)).reshape(m, 4)
        return fv, zv


def _idc_per_inertia(chain: Chain, q, qd, qdd) -> np.ndarray:
    """l = L / I_m (m x n): the derived nominal IDC of eq. (2) divided by the configured I_m."""
    from mrmgen.derivation import derive_model
    from mrmgen.derivation.to_casadi import program_function

    f = _mapped(program_function(chain.name, derive_model(chain).programs["idc"]), len(q))
    L = np.asarray(f(q.T, qd.T, qdd.T)).T
    return L / np.array([j.rotor_inertia for j in chain.joints])


# ----------------------------------------------------------------------------- signals


@dataclass
class _Signals:
    y: np.ndarray  # H[tau + tau_jf - tau_c / beta]  (rows x n)
    a: np.ndarray  # H[beta qdd + l]
    v: np.ndarray  # the smoothed speed
    noise: np.ndarray  # the speed noise left in v, per joint (rad/s)
    H: Callable[[np.ndarray], np.ndarray]  # the zero-phase low-pass every term goes through
    window: int  # samples of H's impulse response, about


def min_rows(settings: Settings, sample_period: float) -> int:
    """The shortest log the filters leave rows of: 10 windows of H."""
    return 10 * _window(settings, sample_period)


def _window(settings: Settings, sample_period: float) -> int:
    return max(3, math.ceil(1.0 / (settings.cutoff * sample_period)))


def _signals(chain: Chain, log: ExperimentLog, settings: Settings) -> _Signals:
    from scipy.signal import butter, sosfiltfilt

    T = log.sample_period
    nyquist = 0.5 / T
    for name, hz in (("cutoff", settings.cutoff), ("velocity_cutoff", settings.velocity_cutoff)):
        if not 0 < hz < 0.8 * nyquist:
            raise LogError(
                f"{log.path}: column t: sampled at {1 / T:.4g} Hz, too slowly for the {hz:g} Hz {name} "
                f"(it must stay below {0.8 * nyquist:.4g} Hz)"
            )
    h = butter(FILTER_ORDER, settings.cutoff, fs=1 / T, output="sos")
    s = butter(VELOCITY_FILTER_ORDER, settings.velocity_cutoff, fs=1 / T, output="sos")

    def H(x):
        return sosfiltfilt(h, x, axis=0)

    beta = np.array([j.gear_ratio for j in chain.joints])
    smooth = sosfiltfilt(s, log.qd, axis=0)
    # white noise keeps the fraction 2 f_v T of its variance below the cutoff
    keep = 2 * settings.velocity_cutoff * T
    noise = np.std(log.qd - smooth, axis=0) * math.sqrt(keep / max(1 - keep, 1e-12))
    qdd = (log.qd[2:] - log.qd[:-2]) / (2 * T)
    tau = 0.5 * (log.tau[:-2] + log.tau[1:-1])
    # the torque sensor's reading at row k+1 is taken at the end of the period of command k (the
    # acceleration it sees jumps at each command): readings k and k+1 go with commands k-1 and k
    tau_c = 0.5 * (log.tau_c[1:-1] + log.tau_c[2:])
    y = tau - tau_c / beta + (0.0 if log.tau_jf is None else log.tau_jf[1:-1])
    v = smooth[1:-1]
    ell = _idc_per_inertia(chain, log.q[1:-1], v, qdd)
    return _Signals(H(y), H(beta * qdd + ell), v, noise, H, _window(settings, T))


# ----------------------------------------------------------------------------- one joint


def _orthogonality(J: np.ndarray) -> np.ndarray:
    """Per column of J: the norm of its part outside the span of the others, over its norm."""
    norms = np.linalg.norm(J, axis=0)
    out = np.zeros(J.shape[1])
    ok = norms > 0
    Jn = J[:, ok] / norms[ok]
    idx = np.flatnonzero(ok)
    for c, col in enumerate(idx):
        others = np.delete(Jn, c, axis=1)
        coef, *_ = np.linalg.lstsq(others, Jn[:, c], rcond=None)
        out[col] = float(np.linalg.norm(Jn[:, c] - others @ coef))
    return out


def _partners(J: np.ndarray, col: int, names: list[str]) -> str:
    """The columns that explain most of column `col` (for the report)."""
    norms = np.linalg.norm(J, axis=0)
    if norms[col] == 0:
        return ""
    ok = [c for c in range(J.shape[1]) if c != col and norms[c] > 0]
    coef, *_ = np.linalg.lstsq(J[:, ok] / norms[ok], J[:, col] / norms[col], rcond=None)
    best = [names[ok[k]] for k in np.argsort(-np.abs(coef))[:2] if abs(coef[k]) > 0.1]
    return ", ".join(best)


def _newey_west(J: np.ndarray, r: np.ndarray, rows: np.ndarray, total: int, lags: int) -> np.ndarray:
    """Covariance of the least-squares estimate with residuals `r` correlated over `lags` samples
    (Bartlett weights); `rows` are the kept rows' indices in a series of `total`."""
    u = np.zeros((total, J.shape[1]))
    u[rows] = J * r[:, None]
    size = 1 << (2 * total - 1).bit_length()
    U = np.fft.rfft(u, size, axis=0)
    p = J.shape[1]
    # cross-covariances G[l, a, b] = sum_k u_k[a] u_{k+l}[b], l = 0..lags, one pair at a time
    G = np.empty((lags + 1, p, p))
    for a in range(p):
        for b in range(p):
            G[:, a, b] = np.fft.irfft(np.conj(U[:, a]) * U[:, b], size)[: lags + 1]
    S = G[0].copy()
    for lag in range(1, lags + 1):
        w = 1.0 - lag / (lags + 1.0)
        S += w * (G[lag] + G[lag].T)
    # in units of the columns' norms: the columns differ by orders of magnitude (beta qdd against
    # the f_t column), which would let the pseudo-inverse drop a well-determined direction
    norms = np.linalg.norm(J, axis=0)
    norms[norms == 0] = 1.0
    Jn = J / norms
    B = np.linalg.pinv(Jn.T @ Jn) / np.outer(norms, norms)  # (J^T J)^-1
    return B @ S @ B


class _Fit:
    """Gauss-Newton on one joint's filtered equation over the kept rows."""

    def __init__(self, sig: _Signals, chain: Chain, i: int, rows: np.ndarray):
        self.rows, self.i = rows, i
        self.y = sig.y[rows, i]
        self.a = sig.a[rows, i]
        self.H = sig.H
        self.friction = _Friction(chain, i, sig.v[:, i])

    def evaluate(self, theta) -> tuple[np.ndarray, np.ndarray]:
        """(model, Jacobian [H Z, a, 1]) at theta = (f_b, f_c, f_s, f_t, I_m, c)."""
        f, Z = self.friction(theta[:4])
        Hf, HZ = self.H(f)[self.rows], self.H(Z)[self.rows]
        model = Hf + theta[4] * self.a + theta[5]
        return model, np.column_stack([HZ, self.a, np.ones_like(self.a)])

    def solve(self, theta0: np.ndarray, free: list[int]) -> tuple[np.ndarray, int, bool]:
        theta = theta0.copy()
        model, J = self.evaluate(theta)
        cost = float(np.sum((self.y - model) ** 2))
        for it in range(1, MAX_ITERATIONS + 1):
            step = np.zeros_like(theta)
            norms = np.linalg.norm(J[:, free], axis=0)
            norms[norms == 0] = 1.0
            scaled, *_ = np.linalg.lstsq(J[:, free] / norms, self.y - model, rcond=None)
            step[free] = scaled / norms
            scale, accepted = 1.0, False
            for _ in range(MAX_HALVINGS):
                trial = theta + scale * step
                if trial[3] >= 0:  # f_t < 0 would make exp(-f_t qd^2) grow without bound
                    m2, J2 = self.evaluate(trial)
                    c2 = float(np.sum((self.y - m2) ** 2))
                    if c2 <= cost:
                        accepted = True
                        break
                scale /= 2
            if not accepted:
                return theta, it, True  # no step along the Gauss-Newton direction improves: a minimum
            done = cost - c2 <= 1e-12 * cost or np.all(
                np.abs(scale * step) <= 1e-10 * np.maximum(np.abs(trial), 1e-300)
            )
            theta, model, J, cost = trial, m2, J2, c2
            if done:
                return theta, it, True
        return theta, MAX_ITERATIONS, False


def _hint(name: str, theta: np.ndarray, v: np.ndarray, a: np.ndarray) -> str:
    """A physical reason a parameter may not be excited by the log (for the report), at the
    configured parameters `theta`."""
    if name == "f_t" and theta[3] > 0:
        stribeck = 1 / math.sqrt(theta[3])
        faster = float(np.mean(np.abs(v) > stribeck))
        if faster < 0.05:
            return (
                f"; {100 * faster:.2g} % of the rows move faster than the Stribeck velocity 1/sqrt(f_t) = "
                f"{stribeck:.3g} rad/s (the fastest {np.max(np.abs(v)):.3g} rad/s)"
            )
    if name == "f_t" and theta[2] == 0:
        return "; f_s = 0 leaves f_t without effect"
    if name in ("f_c", "f_s") and (np.all(v > 0) or np.all(v < 0)):
        return "; no velocity reversal in the log: Coulomb friction and a constant offset look alike"
    if name == "I_m" and np.sqrt(np.mean((theta[4] * a) ** 2)) < 1e-3 * (theta[1] + theta[2]):
        return "; hardly any acceleration in the log (its torque under a thousandth of the friction's)"
    return ""


def _joint(sig: _Signals, chain: Chain, i: int, settings: Settings, eps: float) -> JointResult:
    j = chain.joints[i]
    configured = np.array([*j.friction.as_tuple(), j.rotor_inertia, 0.0])
    dead = settings.dead_band
    if dead is None:
        dead = max(MIN_DEAD_BAND, 3.0 * float(sig.noise[i]), 3.0 * eps)
    total = len(sig.y)
    slow = np.abs(sig.v[:, i]) < dead
    near_slow = np.convolve(slow.astype(float), np.ones(sig.window + 1), "same") > 0
    usable = ~near_slow
    usable[: sig.window] = usable[-sig.window :] = False  # the filters' edge transients
    rows = np.flatnonzero(usable)
    names = list(NAMES) + ["c"]
    reasons: dict[int, str] = {}
    if len(rows) < 2 * (OFFSET + 1):
        raise LogError(
            f"joint {j.name}: only {len(rows)} rows move faster than the dead band {dead:.3g} rad/s; "
            "the log does not move this joint enough to identify anything"
        )
    fit = _Fit(sig, chain, i, rows)
    free = [0, 1, 2, 3, 4, OFFSET]
    theta = configured.copy()
    while True:
        theta, iterations, converged = fit.solve(configured.copy() if not reasons else theta, free)
        model, J = fit.evaluate(theta)
        r = fit.y - model
        cov = np.zeros((OFFSET + 1, OFFSET + 1))
        cov[np.ix_(free, free)] = _newey_west(J[:, free], r, rows, total, HAC_WINDOWS * sig.window)
        se = np.sqrt(np.maximum(np.diag(cov), 0.0))
        excitation = _orthogonality(J)
        bad: list[tuple[float, int, str]] = []
        for p in free[:-1]:
            scale = max(abs(theta[p]), abs(configured[p]))
            if excitation[p] < settings.min_excitation:
                why = f"not excited (its column is {100 * (1 - excitation[p]):.1f} % a combination of the others"
                partners = _partners(J, p, names)
                why += f": {partners})" if partners else ")"
                bad.append((settings.min_excitation / max(excitation[p], 1e-300), p, why))
            elif not se[p] <= settings.max_relative_error * scale:
                rel = se[p] / scale if scale > 0 else math.inf
                why = (
                    f"not determined (standard error {se[p]:.2g}, {100 * rel:.3g} % of its value, "
                    f"above {100 * settings.max_relative_error:g} %)"
                )
                bad.append((rel / settings.max_relative_error, p, why))
            elif theta[p] < 0:
                bad.append((1.0, p, f"estimate {theta[p]:.3g} < 0 is not a physical value"))
        if not bad:
            break
        _, worst, why = max(bad)
        reasons[worst] = why + _hint(NAMES[worst], configured, sig.v[rows, i], fit.a)
        free.remove(worst)
        theta[worst] = configured[worst]
    estimates = [
        Estimate(
            NAMES[p],
            KEYS[p],
            float(configured[p]),
            float(theta[p]) if p in free else float(configured[p]),
            float(se[p]) if p in free else math.nan,
            float(excitation[p]),
            p in free and converged,
            reasons.get(p, "" if converged else "Gauss-Newton did not converge"),
        )
        for p in range(OFFSET)
    ]
    return JointResult(
        j.name,
        estimates,
        float(theta[OFFSET]),
        float(se[OFFSET]),
        len(rows),
        float(dead),
        float(np.sqrt(np.mean(r**2))),
        iterations,
        converged,
    )


def identify(chain: Chain, log: ExperimentLog, settings: Settings | None = None) -> Identification:
    """Estimate every joint's friction (eq. 4) and rotor inertia from `log` (module docstring)."""
    settings = settings or Settings()
    if len(log.t) < min_rows(settings, log.sample_period):
        need = min_rows(settings, log.sample_period)
        raise LogError(
            f"{log.path}: {len(log.t)} rows ({len(log.t) * log.sample_period:.3g} s); identification needs at least "
            f"{need} ({need * log.sample_period:.3g} s at the log's sample period, 10 windows of the "
            f"{settings.cutoff:g} Hz filter)"
        )
    sig = _signals(chain, log, settings)
    eps = float(chain.model.sign_epsilon)
    joints = [_joint(sig, chain, i, settings, eps) for i in range(chain.n)]
    warnings = []
    if log.tau_jf is None and chain.controller.interaction_path == "motor":
        warnings.append(
            "the configuration's interaction path is motor (the paper's eq. (1)) and the log has no tau_jf "
            "columns: the human's torque is taken as zero, as in an experiment without interaction"
        )
    return Identification(log.path, chain.source, log.sample_period, len(log.t), joints, settings, warnings)
