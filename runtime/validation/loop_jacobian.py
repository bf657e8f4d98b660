"""The real sampled loop linearised at the state a run reaches: the reference controller
(runtime/controller.py, the step the generated C reproduces) and the simulation's plant
(runtime/simulation/plant.py), one period mapped by central differences over every state the two
carry from one period to the next (docs/design.md, "Where the prediction and the loop part").

The design's map (mrmgen.design.loop) is taken at rest with the start's weights: W1 uniform,
W2 at Table I's W2_0 or at zero. A run learns both. This map is taken at the weights, the
velocities and the forces the run has at time t, so it tells whether the loop is stable *there*,
and, with the weights reset (`reset`), which learned part made the difference.

The state: the plant's (q, qd) and its held torque (which, with them, sets the joint torque
sensor's reading), and the controller's W1, W2, the inverse kinematics' warm start q_t, the
reference filter's (q_d, qd_d) and the filtered interaction torque tau_jfl. The torque and rate
limits and W's projections are inactive away from their bounds, where the map is smooth. At a
joint with qd near 0 the plant's friction relay (tanh(qd / sign_epsilon)) makes the map steep:
its radius there is the relay's, not the loop's (the module docstring of mrmgen.design.loop).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain
from mrmgen.design import ensure_designed

#: the controller's states carried from one period to the next (runtime/controller.py, reset)
CONTROLLER_STATES = ("W1", "W2", "q_t", "q_d", "qd_d", "tau_jfl")
#: what `reset` may put back to the start of a run before the map is taken
RESETS = ("w1", "w2")
#: the central differences' step, relative to each state's magnitude (at least 1)
REL_STEP = 1e-6


@dataclass(frozen=True)
class LocalLoop:
    """The one-period map's Jacobian at time t of a run, and its eigenvalues, largest first.

    :param t: the time of the state (s)
    :param jacobian: d state(t + T_s) / d state(t)
    :param eigenvalues: its eigenvalues by decreasing modulus
    :param names: the state each row and column is (q0.., qd0.., tau0.., W1_0.., ...)
    :param posture: the plant's joint angles at t (rad)
    :param velocity: the plant's joint rates at t (rad/s), to tell a relay's steep map from the loop's
    """

    t: float
    jacobian: np.ndarray
    eigenvalues: np.ndarray
    names: tuple[str, ...]
    posture: np.ndarray
    velocity: np.ndarray

    @property
    def radius(self) -> float:
        return float(np.abs(self.eigenvalues[0]))

    def mode(self, count: int = 6) -> list[tuple[str, float]]:
        """The states the largest eigenvalue's eigenvector lives on: (name, |component| / largest)."""
        ev, vec = np.linalg.eig(self.jacobian)
        v = np.abs(vec[:, int(np.argmax(np.abs(ev)))])
        v = v / v.max()
        return [(self.names[i], float(v[i])) for i in np.argsort(-v)[:count]]


class RealLoop:
    """The reference controller and the simulation's plant, started as a run starts (the arm held
    at rest at q0); `advance_to(t)` runs them, `linearise()` maps one period at the state reached.

    :param chain: the configuration (its design is applied, as simulate applies it)
    """

    def __init__(self, chain: Chain) -> None:
        from mrmgen.runtime.controller import ReferenceController
        from mrmgen.runtime.simulation.plant import Plant
        from mrmgen.runtime.simulation.plant_layout import sense_layout
        from mrmgen.runtime.simulation.start import hold_at_rest
        from mrmgen.runtime.simulation.stiffness import run_substeps

        chain = ensure_designed(chain)
        self.chain, self.n = chain, chain.n
        self.ts = float(chain.controller.sample_period)
        q0 = np.array(chain.simulation.initial_position, float)
        self.plant = Plant(chain, q0, seed=int(chain.simulation.seed), substeps=run_substeps(chain))
        hold_at_rest(self.plant)
        self.ctrl = ReferenceController(chain, q0)
        lay = sense_layout(chain.n)
        self._tau_c, self._f = lay["tau_c"], lay["f"]
        self.k = 0  # periods run

    def _period(self) -> int:
        pl, n = self.plant, self.n
        out = pl.sense(self.k * self.ts)
        tau, status = self.ctrl.step(pl.y[:n].copy(), pl.y[n:].copy(), out[self._tau_c].copy(), out[self._f].copy())
        pl.advance(tau)
        return int(status)

    def advance_to(self, t: float) -> None:
        """Run the loop up to the period that starts at t (never back)."""
        while self.k < int(round(t / self.ts)):
            status = self._period()
            if status:
                t = self.k * self.ts
                raise RuntimeError(f"{self.chain.source}: the controller returned status {status} at t = {t:.4f} s")
            self.k += 1

    def names(self) -> tuple[str, ...]:
        n = self.n
        out = [f"q{i}" for i in range(n)] + [f"qd{i}" for i in range(n)] + [f"tau{i}" for i in range(n)]
        for name in CONTROLLER_STATES:
            out += [f"{name}_{j}" for j in range(np.size(getattr(self.ctrl, name)))]
        return tuple(out)

    def state(self) -> np.ndarray:
        parts = [self.plant.y, self.plant.tau] + [np.ravel(getattr(self.ctrl, a)) for a in CONTROLLER_STATES]
        return np.concatenate(parts).astype(float)

    def set_state(self, s: np.ndarray) -> None:
        n, i = self.n, 3 * self.n
        self.plant.tau[:] = s[2 * n : 3 * n]
        self.plant.set_state(s[:n], s[n : 2 * n])
        for name in CONTROLLER_STATES:
            shape = np.shape(getattr(self.ctrl, name))
            m = int(np.prod(shape))
            setattr(self.ctrl, name, s[i : i + m].reshape(shape).copy())
            i += m
        self.ctrl.tau_prev = self.plant.tau.copy()  # the rate limit's memory: the torque held

    def reset(self, parts: tuple[str, ...]) -> None:
        """Put the named learned weights back to where a run starts ("w1": uniform, each axis at
        its mean; "w2": Table I's W2_0)."""
        for p in parts:
            if p not in RESETS:
                raise ValueError(f"reset: {p!r} is not one of {', '.join(RESETS)}")
        c = self.ctrl
        if "w1" in parts:
            c.W1 = np.repeat(c.W1.mean(axis=1, keepdims=True), c.W1.shape[1], axis=1)
        if "w2" in parts:
            c.W2 = c._w2_init.copy()

    def linearise(self, rel_step: float = REL_STEP) -> LocalLoop:
        """The one-period map's Jacobian at the current state, by central differences; the loop
        is left at the state it was in."""
        s0 = self.state()
        kept = (self.ctrl.tau_prev.copy(), self.ctrl.x_hd.copy(), self.ctrl.z.copy())
        cols = []
        for i in range(len(s0)):
            h = rel_step * max(1.0, abs(s0[i]))
            ends = []
            for sign in (1.0, -1.0):
                s = s0.copy()
                s[i] += sign * h
                self.set_state(s)
                self._period()
                ends.append(self.state())
            cols.append((ends[0] - ends[1]) / (2.0 * h))
        self.set_state(s0)
        self.ctrl.tau_prev, self.ctrl.x_hd, self.ctrl.z = kept
        jac = np.array(cols).T
        ev = np.linalg.eigvals(jac)
        ev = ev[np.argsort(-np.abs(ev))]
        n = self.n
        return LocalLoop(self.k * self.ts, jac, ev, self.names(), s0[:n].copy(), s0[n : 2 * n].copy())


def local_loops(chain: Chain, times, reset: tuple[str, ...] = ()) -> list[LocalLoop]:
    """The real loop linearised at each of `times` (s, increasing) of one run of `chain`, with
    the weights named in `reset` put back to the start's at each (the run goes on with its own)."""
    loop = RealLoop(chain)
    out = []
    for t in times:
        loop.advance_to(float(t))
        if reset:
            kept = loop.state()
            loop.reset(reset)
            out.append(loop.linearise())
            loop.set_state(kept)
        else:
            out.append(loop.linearise())
    return out
