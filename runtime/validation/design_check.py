"""The design's linearised loop (mrmgen.design.loop) against the loop it predicts: the generated C
controller, compiled, with the simulation's plant (runtime/simulation/plant.py), both started at
rest at the same posture. A small displacement of the plant's joints is applied to one of two
otherwise equal runs; their difference, period by period, is the loop's response to it, which
the one-period map must reproduce (docs/design.md, "Checked against the loop").

And the postures to predict the experiment's loop at (`arm_path`): those the controller's inverse
kinematics (eq. 24) takes to follow the intended tool point fk(q_H(t)). On a chain of at most three
joints they are q_H itself; on a redundant one the posture pull back to q0 keeps the self-motion
near the start, so the arm reaches the human's points in postures of its own (the Panda's intended
path has every joint at 0.25 rad at its turn, where the arm's own has them between 0.41 and 0.59)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mrmgen.config import Chain
from mrmgen.design import ensure_designed
from mrmgen.design.loop import Arm, Gains, linear_loop, posture, sampled_plant, slices
from mrmgen.design.workspace import PATH_SAMPLES, intended_path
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


#: inverse-kinematics steps per path sample at most, and the step at which they stop (rad)
IK_STEPS, IK_TOLERANCE = 200, 1e-10


def arm_path(chain: Chain, samples: int = PATH_SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """(t, q(t)): the postures the controller's inverse kinematics (the reference controller's
    step of eq. 24) converges to for the intended tool point fk(q_H(t)) of `intended_path`, each
    warm-started from the last (module docstring)."""
    from mrmgen.runtime.controller import ReferenceController

    chain = ensure_designed(chain)
    t, path = intended_path(chain, samples)
    if chain.n <= 3:  # no self-motion: the solution the controller converges to is q_H
        return t, path
    q0 = np.array(chain.simulation.initial_position, float)
    ctrl = ReferenceController(chain, q0)  # its posture pull goes back to q0
    q, out = q0.copy(), []
    for qh in path:
        x = ctrl.model.fk(qh)
        for _ in range(IK_STEPS):
            q, last = ctrl.ik_step(x, q), q
            if np.max(np.abs(q - last)) < IK_TOLERANCE:
                break
        out.append(q)
    return t, np.array(out)
