"""The gains `mrmgen tune` searches and the candidate gain sets (docs/tuning.md).

Five numbers per candidate, each in a log-uniform range, relative to the configured values so
that per-joint differences the user wrote are kept:
  a     M_d = a M_d0                         impedance inertia, eq. (23)
  b     G_d = b G_d0                         impedance stiffness, eq. (23)
  zeta  C_d = 2 zeta sqrt(M_d G_d)           damping ratio of (23); >= 1 keeps g, h of (28) real
  k     K_g1 = k K_g1_0                      eq. (35): any K_g1 > 0 (docs/design.md, "K_g1")
  lam   Lambda = lam Lambda_0                adaptation gain, eq. (36)
Candidate 0 is the configuration's own gains (its design's where it leaves them out); the others
are a Latin hypercube (scipy.stats.qmc) of the ranges. Values are rounded to three significant
digits before they are simulated, so that the file written holds exactly what was evaluated.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.stats import qmc

from mrmgen.config import Chain


class Range(NamedTuple):
    name: str
    low: float
    high: float


RANGES = (
    Range("a", 0.1, 10.0),
    Range("b", 0.1, 10.0),
    Range("zeta", 1.0, 4.0),
    Range("k", 0.5, 10.0),
    Range("lam", 0.1, 10.0),
)
DIGITS = 3


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


def _one_or_list(values) -> float | list[float]:
    """One number when every joint has it (as a user would write it), else the list."""
    v = [float(x) for x in values]
    return v[0] if all(x == v[0] for x in v) else v


def _per_joint(values) -> float | list[float]:
    """`_one_or_list` of the values rounded to DIGITS."""
    return _one_or_list(_round(x) for x in values)


def gains(chain: Chain, factors: dict[str, float]) -> dict[str, float | list[float]]:
    """The [controller] keys of one candidate (`factors`: a, b, zeta, k, lam)."""
    c = chain.controller
    m_d = [factors["a"] * x for x in c.impedance_inertia]
    g_d = [factors["b"] * x for x in c.impedance_stiffness]
    m_d, g_d = [_round(x) for x in m_d], [_round(x) for x in g_d]
    # rounded up, so that C_d^2 >= 4 M_d G_d survives the rounding
    c_d = [_round_up(2.0 * factors["zeta"] * math.sqrt(m * g)) for m, g in zip(m_d, g_d)]
    return {
        "impedance_inertia": _per_joint(m_d),
        "impedance_damping": _per_joint(c_d),
        "impedance_stiffness": _per_joint(g_d),
        "k_g1": _per_joint(factors["k"] * x for x in c.k_g1),
        "adaptation_gain": _per_joint(factors["lam"] * x for x in c.adaptation_gain),
    }


def _round_up(x: float) -> float:
    r = _round(x)
    if r >= x:
        return r
    exp = math.floor(math.log10(x)) - (DIGITS - 1)
    return _round(r + 10.0**exp)


def candidates(chain: Chain, count: int, seed: int) -> list[dict[str, float | list[float]]]:
    """`count` gain sets: the configured one first, then a Latin hypercube over RANGES."""
    out = [_configured_gains(chain)]
    if count > 1:
        unit = qmc.LatinHypercube(d=len(RANGES), seed=np.random.default_rng(seed)).random(count - 1)
        lo = np.log([r.low for r in RANGES])
        hi = np.log([r.high for r in RANGES])
        for u in unit:
            f = np.exp(lo + u * (hi - lo))
            out.append(gains(chain, {r.name: float(x) for r, x in zip(RANGES, f)}))
    return out


def _configured_gains(chain: Chain) -> dict[str, float | list[float]]:
    """Candidate 0: the configured values as they are (not rounded, not re-derived)."""
    keys = ("impedance_inertia", "impedance_damping", "impedance_stiffness", "k_g1", "adaptation_gain")
    return {k: _one_or_list(getattr(chain.controller, k)) for k in keys}
