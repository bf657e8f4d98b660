"""The gain search by the prediction alone (docs/design.md, "The search"): where the rule's gains
are predicted unstable, their margin is thin or their predicted intention error misses its
target, search the gains the configuration leaves out, in seconds, with no simulation.

The family is the rule's, scaled: the impedance's slow-down s by `slow` (M_d = 0.05 s^2,
C_d = 2 s, G_d kept: the target's damping ratio and static stiffness kept), K_g1 by `gain` (the
adaptation gain and the fuzzy output scale follow it, as in the rule), intention.rate by `rate`.
Each factor is searched on a grid, one at a time (coordinate search, two rounds), on the
postures where the rule's gains were closest to instability at T_s and at MIN_MARGIN x T_s; the
result is checked on every posture. A set's robustness is the longest of the periods
ROBUSTNESS x T_s at which it stays stable (the controller re-discretised, the gains held). The
choice: stable first; among stable sets that meet the performance targets (INTENTION_TARGET,
FORCE_TARGET) and the margin MIN_MARGIN, the one closest to the rule (`Candidate.departure`), and
of equally close ones the one predicted to follow the human best; else the stable set with the
smallest predicted intention error. Closest, not most robust: the linear model cannot see
friction, and the most robust sets (slowed eight times) failed small arms it predicted to follow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.design.loop import Gains
from mrmgen.design.stability import NEUTRAL, Analysis

#: the margin (largest stable T_s / T_s) below which the rule's gains are searched
MIN_MARGIN = 1.5
#: the longer periods, as multiples of T_s, a candidate's robustness is measured at
ROBUSTNESS = (1.5, 2.0, 3.0, 4.0)
#: predicted intention error / motion and force / a frozen robot's a design aims at: half the
#: acceptance thresholds (runtime/simulation/verdict.py), for what the linear model cannot see
INTENTION_TARGET = 0.05
FORCE_TARGET = 0.15

SLOW = (0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
GAIN = (0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
RATE = (0.0625, 0.125, 0.25, 0.5, 1.0, 1.5, 2.0)
#: postures the search evaluates: the workspace's first (the zero posture) and, at T_s and at
#: MIN_MARGIN x T_s, this many closest to instability; all are checked at the end
SEARCH_POSTURES = 2


@dataclass(frozen=True)
class Candidate:
    slow: float
    gain: float
    rate: float
    stable: bool
    robustness: float  # the longest ROBUSTNESS x T_s still stable (1: T_s only)
    intention: float
    force: float

    def departure(self) -> float:
        """How far from the rule's gains: the factors' logarithms, summed."""
        return float(sum(abs(np.log(f)) for f in (self.slow, self.gain, self.rate)))

    def score(self) -> tuple:
        ok = self.intention <= INTENTION_TARGET and self.force <= FORCE_TARGET
        enough = ok and self.robustness >= MIN_MARGIN
        return (self.stable, ok, enough, -self.departure() if enough else 0.0, -self.intention)


class Family:
    """The rule's gains scaled by (slow, gain, rate), for the keys `free` the file leaves out."""

    def __init__(self, base: Gains, s: np.ndarray, free: set[str], k_g1_cap: np.ndarray):
        self.base, self.s, self.free, self.cap = base, s, free, k_g1_cap

    def gains(self, slow: float, gain: float, rate: float) -> Gains:
        b = self.base
        changes: dict[str, object] = {}
        if {"impedance_inertia", "impedance_damping"} <= self.free:
            s = np.maximum(self.s * slow, 1.0)
            changes.update(md=b.md * (s / self.s) ** 2, cd=b.cd * (s / self.s))
        if "k_g1" in self.free:
            k = np.minimum(b.k_g1 * gain, self.cap)
            f = k / b.k_g1
            changes["k_g1"] = k
            if "adaptation_gain" in self.free:
                changes["lam"] = b.lam * f
            if "output_scale" in self.free:
                changes["output_scale"] = b.output_scale * f
        if "rate" in self.free:
            changes["intention_rate"] = b.intention_rate * rate
        return b.with_(**changes)


def evaluate(a: Analysis, fam: Family, slow: float, gain: float, rate: float, postures) -> Candidate:
    g = fam.gains(slow, gain, rate)
    stable = max(r for r, _ in a.radii(g, postures)) <= 1.0 + NEUTRAL
    e, f = a.performance(g, postures) if stable else (np.inf, np.inf)
    robust = 1.0
    if stable and e <= INTENTION_TARGET and f <= FORCE_TARGET:  # only where the score reads it
        for factor in ROBUSTNESS:
            if not a.stable(g.with_(ts=factor * g.ts), postures):
                break
            robust = factor
    return Candidate(slow, gain, rate, stable, robust, e, f)


def search(a: Analysis, fam: Family, postures) -> Candidate:
    """The best of the family by `Candidate.score`, coordinate-wise from (1, 1, 1)."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):  # small eigenproblems: a threaded BLAS only waits for its threads
        return _search(a, fam, postures)


def _search(a: Analysis, fam: Family, postures) -> Candidate:
    best = evaluate(a, fam, 1.0, 1.0, 1.0, postures)
    grids: list[tuple[str, tuple[float, ...]]] = []
    if {"impedance_inertia", "impedance_damping"} <= fam.free:
        grids.append(("slow", SLOW))
    if "k_g1" in fam.free:
        grids.append(("gain", GAIN))
    if "rate" in fam.free:
        grids.append(("rate", RATE))
    for _ in range(2):
        for name, grid in grids:
            for v in grid:
                point = {"slow": best.slow, "gain": best.gain, "rate": best.rate, name: v}
                if point == {"slow": best.slow, "gain": best.gain, "rate": best.rate}:
                    continue
                c = evaluate(a, fam, point["slow"], point["gain"], point["rate"], postures)
                if c.score() > best.score():
                    best = c
    return best
