"""How many RK4 steps per period the plant needs (docs/explanation/model.md, section 7): classical
RK4 is stable for h |lambda| below about 2.8 on both axes; the plant's fastest mode lambda (a light
link on a stiff joint torque feedback, the human's damper on it, the true friction's smooth sign)
at the start posture and along the intended motion sets the step, with a margin (RK4_REACH).

The friction's sign is tanh(qd / plant.sign_epsilon) (perturb.py): at qd = 0 a damping of slope
(f_c + f_s) / eps, the true values at their largest drift. On a light link that is the stiffest
term: the hextilt flying arm's last joint (a 1e-5 kg m^2 link, f_c + f_s = 3.4 mN m, eps = 0.01)
has a mode of 1.2e6 / s there, and at the 5 steps the other terms ask for, RK4 gave that joint a
drift of 2 rad/s it does not have."""

from __future__ import annotations

import math

import numpy as np

from mrmgen.config import Chain

#: h |lambda| the plant's step keeps to: inside RK4's stability region (about 2.8) with a margin
RK4_REACH = 2.0
#: the postures of the intended path the fastest mode is looked for at
RATE_POSTURES = 8


#: fastest modes already known, by the designed chain's design key (computed, or read from the design cache)
_KNOWN: dict[str, float] = {}


def remember_fastest_mode(chain: Chain, rate: float) -> None:
    from mrmgen.design import design_key

    _KNOWN[design_key(chain)] = rate


def fastest_mode(chain: Chain) -> float:
    """The plant's fastest linearised mode (1/s) at the postures the experiment visits, with the
    simulation's human."""
    from mrmgen.design import design_key

    key = design_key(chain)
    if key not in _KNOWN:  # once per designed chain: the design cache's entry and the run both ask
        _KNOWN[key] = _fastest_mode(chain)
    return _KNOWN[key]


def _fastest_mode(chain: Chain) -> float:
    from mrmgen.design.loop import Arm, plant_rate, posture
    from mrmgen.design.workspace import intended_path
    from mrmgen.dynamics.pinocchio_model import build_pinocchio

    pc = build_pinocchio(chain)
    _, path = intended_path(chain)
    picks = path[:: max(1, len(path) // RATE_POSTURES)]
    human = (float(chain.human.stiffness), float(chain.human.damping))
    motor = chain.plant.interaction_path == "motor"
    nominal = Arm.of(chain)
    arm = Arm(nominal.im, nominal.beta, friction_slope(chain))
    return max(plant_rate(arm, posture(pc, chain, q), human, motor) for q in np.vstack([path[:1], picks]))


def friction_slope(chain: Chain) -> np.ndarray:
    """The true friction's steepest slope per joint (N m s / rad, motor side): f_b + (f_c + f_s) /
    eps at qd = 0, the true values (nominal x (1 + plant.*_error)) at their largest drift; with eps
    = 0 (an exact sign, a relay) the viscous part only."""
    p = chain.plant
    eps = float(p.sign_epsilon)
    out = []
    for k, j in enumerate(chain.joints):
        fr, scale = j.friction, 1.0 + max(0.0, float(p.friction_drift[k]))
        slope = fr.viscous * (1.0 + p.viscous_error[k])
        if eps > 0:
            slope += (fr.coulomb * (1.0 + p.coulomb_error[k]) + fr.static * (1.0 + p.static_error[k])) / eps
        out.append(scale * slope)
    return np.array(out)


def substeps_needed(chain: Chain) -> int:
    """The fewest RK4 steps per controller period that keep h |lambda| <= RK4_REACH."""
    ts = float(chain.controller.sample_period)
    return max(1, math.ceil(ts * fastest_mode(chain) / RK4_REACH))


def run_substeps(chain: Chain) -> int:
    """The RK4 steps per period a run takes unless asked for others: simulation.substeps where the
    file writes it (a value below the need is kept, and the run warns), else its default raised
    to what the plant's fastest mode needs."""
    sim = chain.simulation
    if "substeps" in sim.written:
        return int(sim.substeps)
    return max(int(sim.substeps), substeps_needed(chain))
