"""The design's prediction (docs/design.md, "The prediction"): the linearised sampled loop of
mrmgen.design.loop at the robot's postures, for a gain set.

- stable: every eigenvalue of the one-period map inside the unit circle at every posture, with
  the fuzzy term linearised at its start (W2_0) and where the sigma modification leaves it (0);
  eigenvalues on the circle to rounding (NEUTRAL) are the loop's neutral directions (the
  estimate along an axis the tool cannot move, the self-motion of a chain at a singularity) and
  do not count as unstable;
- margin: the largest stable T_s (the gains held, the controller's discretisation redone)
  over the configured T_s; `largest_stable_sample_period` bisects it (2 % resolution);
- of one run (`RunPoints`, `Analysis(plant_chain=...)`; docs/design.md, "Where the prediction
  and the loop part"): the same map at the point a run is at when it reaches each posture, W2_0's
  share the sigma modification leaves by then and the estimate's sets where the tool is, on the
  plant the simulation integrates; the design itself asks stability at the start's point at
  every posture of the robot, since a run may start at any;
- the experiment's metrics for a small motion: the steady-state intention error and force of the
  design human moving the tool along each direction the arm can move it (J's left singular
  vectors), at DESIGN_MOTION_HZ, as the ratios the verdict computes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain
from mrmgen.design.loop import DESIGN_HUMAN, Arm, Gains, LinearLoop, Posture, linear_loop, posture, sampled_plant

#: |eigenvalue| <= 1 + NEUTRAL counts as stable (a neutral direction to rounding)
NEUTRAL = 1e-9
#: the frequency of the design human's motion (Hz): the paper's experiment
DESIGN_MOTION_HZ = 0.1
#: a direction the arm moves the tool at less than this share of its fastest does not count
DIRECTION_SHARE = 1e-2
#: bisection bounds of the largest stable T_s, as multiples of the configured one
TS_RANGE = (1e-2, 100.0)


@dataclass(frozen=True)
class Prediction:
    """What the design predicts for a gain set."""

    spectral_radius: float  # largest |eigenvalue| over the postures (neutral ones included)
    stable: bool
    largest_stable_sample_period_s: float
    margin: float  # largest stable T_s / T_s
    worst_posture: tuple[float, ...]
    intention_ratio: float  # predicted intention error / motion (worst direction, mean over postures)
    force_ratio: float  # predicted force / a frozen robot's

    def as_json(self) -> dict:
        return {
            "spectral_radius": self.spectral_radius,
            "stable": self.stable,
            "largest_stable_sample_period_s": self.largest_stable_sample_period_s,
            "margin": self.margin,
            "worst_posture_rad": list(self.worst_posture),
            "predicted_intention_error_ratio": self.intention_ratio,
            "predicted_force_ratio": self.force_ratio,
        }


@dataclass(frozen=True)
class RunPoints:
    """Where one run is when it reaches each posture of an Analysis: the time (s), and per
    posture and Cartesian axis the (force, position offset from x0, velocity) the intention
    estimate's sets zeta1 are evaluated at (runtime/controller.py, step 2)."""

    t: np.ndarray
    intention_points: np.ndarray  # postures x 3 axes x (force, offset, velocity)


def radius(lp: LinearLoop) -> float:
    return float(np.max(np.abs(np.linalg.eigvals(lp.Phi))))


class Analysis:
    """The chain's linearised postures, built once; predictions for any gain set and T_s."""

    def __init__(self, chain: Chain, qs, pc=None, human=DESIGN_HUMAN, plant_chain: Chain | None = None):
        """:param plant_chain: the arm the loop runs on where it is not the one the controller is
        for (a simulation's perturbed plant); by default `chain` itself."""
        from mrmgen.dynamics.pinocchio_model import build_pinocchio

        self.chain, self.human = chain, human
        self.pc = pc or build_pinocchio(chain)
        self.arm = Arm.of(chain)
        self.points: list[Posture] = [posture(self.pc, chain, q) for q in qs]
        if plant_chain is None:
            self._plant_arm, self._plant_points, self._model = self.arm, self.points, False
        else:
            ppc = build_pinocchio(plant_chain)
            self._plant_arm, self._model = Arm.of(plant_chain), True
            self._plant_points = [posture(ppc, plant_chain, q) for q in qs]
        # the plant the controller is for (docs/explanation/model.md, section 9)
        self.motor = chain.controller.interaction_path == "motor"
        self._plants: dict[tuple[int, float], object] = {}

    def plant(self, k: int, ts: float):
        key = (k, ts)
        if key not in self._plants:
            self._plants[key] = sampled_plant(self._plant_arm, self._plant_points[k], ts, self.human, self.motor)
        return self._plants[key]

    def loops(self, gains: Gains, postures=None, run: RunPoints | None = None):
        """(posture index, fuzzy slope, loop) for each posture and both ends of the fuzzy term:
        W2_0 (a run's start, at any posture) and 0; with `run`, W2_0's share left at the time the
        run reaches the posture instead of W2_0, and the estimate's sets where it is there."""
        for k in range(len(self.points)) if postures is None else postures:
            sp = self.plant(k, gains.ts)
            g, start = gains, 1.0
            if run is not None:
                g = gains.with_(intention_point=tuple(map(tuple, run.intention_points[k])))
                start = np.exp(-gains.lam * gains.sigma * run.t[k])  # eq. (36)'s sigma term
            model = (self.points[k], self.arm) if self._model else None
            for slope in (start, 0.0):
                yield k, slope, linear_loop(sp, g.with_(fuzzy_slope=slope), model)

    def radii(self, gains: Gains, postures=None, run: RunPoints | None = None) -> list[tuple[float, int]]:
        return [(radius(lp), k) for k, _, lp in self.loops(gains, postures, run)]

    def stable(self, gains: Gains, postures=None, run: RunPoints | None = None) -> bool:
        return max(r for r, _ in self.radii(gains, postures, run)) <= 1.0 + NEUTRAL

    def largest_stable_sample_period(
        self, gains: Gains, postures=None, resolution: float = 1.02, run: RunPoints | None = None
    ) -> float:
        """The largest T_s in TS_RANGE x gains.ts at which the loop is stable (to `resolution`,
        by bisection); 0 if unstable even at the smallest."""
        lo, hi = (f * gains.ts for f in TS_RANGE)
        if not self.stable(gains.with_(ts=lo), postures, run):
            return 0.0
        if self.stable(gains.with_(ts=hi), postures, run):
            return hi
        while hi / lo > resolution:
            mid = math.sqrt(lo * hi)
            lo, hi = (mid, hi) if self.stable(gains.with_(ts=mid), postures, run) else (lo, mid)
        return float(lo)

    def run_points(self, t, qd, q0) -> RunPoints:
        """The RunPoints of a run that reaches the Analysis's postures, in order, at the times `t`
        with the joint rates `qd`: the tool's offset from fk(q0) and its velocity J qd, no force."""
        from mrmgen.dynamics.pinocchio_model import fk

        x0 = fk(self.pc, np.asarray(q0, float))
        pts = []
        for p, v in zip(self.points, qd):
            offset, speed = fk(self.pc, p.q) - x0, p.J @ v
            pts.append(np.column_stack([np.zeros(3), offset, speed]))
        return RunPoints(t, np.array(pts))

    def performance(self, gains: Gains, postures=None) -> tuple[float, float]:
        """Predicted (intention error ratio, force ratio) for a small motion at DESIGN_MOTION_HZ:
        per posture the worst of the directions the arm can move the tool in, then the mean."""
        es, fs = [], []
        for k in range(len(self.points)) if postures is None else postures:
            model = (self.points[k], self.arm) if self._model else None
            lp = linear_loop(self.plant(k, gains.ts), gains, model)
            U, sv, _ = np.linalg.svd(self.points[k].J)
            worst = (0.0, 0.0)
            for d, s in zip(U.T, sv):
                if s >= DIRECTION_SHARE * sv[0]:
                    e, f = lp.response(DESIGN_MOTION_HZ, d)
                    worst = (max(worst[0], e), max(worst[1], f / self.human[0]))
            es.append(worst[0])
            fs.append(worst[1])
        return float(np.mean(es)), float(np.mean(fs))

    def predict(self, gains: Gains) -> Prediction:
        from threadpoolctl import threadpool_limits

        with threadpool_limits(1):  # small eigenproblems: a threaded BLAS only waits for its threads
            return self._predict(gains)

    def _predict(self, gains: Gains) -> Prediction:
        rs = self.radii(gains)
        rho, k = max(rs)
        ts_max = self.largest_stable_sample_period(gains)
        e, f = self.performance(gains)
        return Prediction(
            spectral_radius=rho,
            stable=rho <= 1.0 + NEUTRAL,
            largest_stable_sample_period_s=ts_max,
            margin=ts_max / gains.ts,
            worst_posture=tuple(float(x) for x in self.points[k].q),
            intention_ratio=e,
            force_ratio=f,
        )
