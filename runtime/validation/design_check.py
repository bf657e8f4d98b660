"""The design's linearised loop (mrmgen.design.loop) against the loop it predicts: the generated C
controller, compiled, with the simulation's plant (runtime/simulation/plant.py), both started at
rest at the same posture. A small displacement of the plant's joints is applied to one of two
otherwise equal runs; their difference, period by period, is the loop's response to it, which
the one-period map must reproduce (docs/design.md, "Checked against the loop")."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain
from mrmgen.design import ensure_designed
from mrmgen.design.loop import Arm, Gains, linear_loop, posture, sampled_plant, slices
from mrmgen.dynamics.pinocchio_model import build_pinocchio


@dataclass(frozen=True)
class Response:
    """The joint angles' and the torque's deviations (periods x n) of the compiled loop and of the
    linearised one, for the same initial displacement."""

    q_loop: np.ndarray
    q_model: np.ndarray
    tau_loop: np.ndarray
    tau_model: np.ndarray

    def error(self) -> float:
        """The largest deviation between the two, over the largest of the loop's (q and tau)."""
        eq = np.max(np.abs(self.q_loop - self.q_model)) / np.max(np.abs(self.q_loop))
        et = np.max(np.abs(self.tau_loop - self.tau_model)) / np.max(np.abs(self.tau_loop))
        return float(max(eq, et))


def _compiled_run(chain: Chain, dq, steps: int, substeps: int) -> tuple[np.ndarray, np.ndarray]:
    from mrmgen.runtime.ccontroller import cached_c_controller
    from mrmgen.runtime.simulation.plant import Plant
    from mrmgen.runtime.simulation.plant_layout import sense_layout
    from mrmgen.runtime.simulation.start import hold_at_rest

    n = chain.n
    q0 = np.array(chain.simulation.initial_position, float)
    pl = Plant(chain, q0, seed=0, substeps=substeps)
    ctrl = cached_c_controller(chain, q0)
    hold_at_rest(pl)  # as a simulation starts: the torque that holds the arm at q0 (the map's rest)
    pl.set_state(q0 + dq, np.zeros(n))
    lay = sense_layout(n)
    qs, taus = [], []
    for k in range(steps):
        out = pl.sense(k * pl.ts)
        tau, status = ctrl.step(pl.y[:n].copy(), pl.y[n:].copy(), out[lay["tau_c"]].copy(), out[lay["f"]].copy())
        if status != 0:
            raise RuntimeError(f"the controller returned status {status} at period {k}")
        qs.append(pl.y[:n].copy())
        taus.append(tau)
        pl.advance(tau)
    return np.array(qs), np.array(taus)


def impulse_response(chain: Chain, dq, steps: int = 400, substeps: int = 8) -> Response:
    """The response of the compiled loop and of the design's map to displacing the joints by `dq`
    at rest at [simulation] initial_position. The chain should have no Coulomb or static friction
    (a relay the linearisation leaves out) and a plant without perturbations."""
    chain = ensure_designed(chain)
    dq = np.asarray(dq, float)
    base_q, base_tau = _compiled_run(chain, 0.0 * dq, steps, substeps)
    q, tau = _compiled_run(chain, dq, steps, substeps)
    q0 = np.array(chain.simulation.initial_position, float)
    sp = sampled_plant(Arm.of(chain), posture(build_pinocchio(chain), chain, q0), chain.controller.sample_period)
    lp = linear_loop(sp, Gains.of(chain))
    sl = slices(chain.n)
    X = np.zeros(len(lp.Phi))
    X[sl["q"]] = dq
    mq, mt = [], []
    for _ in range(steps):
        mq.append(X[sl["q"]].copy())
        X = lp.Phi @ X
        mt.append(X[sl["tau_prev"]].copy())  # the torque commanded in that period
    return Response(q - base_q, np.array(mq), tau - base_tau, np.array(mt))
