"""Can the arm hold itself? Before any gain (docs/design.md, "Feasibility"):

- torque: over the experiment's workspace (workspace.intended_path), each joint i must hold
  gravity and the design human's force and overcome its friction within what its motor gives
  through the gear, with room for the controller's own action:

      |g_i(q)| + |J_i(q)| F + beta_i (f_c,i + f_s,i)  <=  HEADROOM beta_i torque_limit_i

  F the design human's force: the most an accepted run leaves, ACCEPT_FORCE_RATIO (of the
  verdict's force criterion) times a frozen robot's, G_H times the motion's amplitude at the
  tool, bounded by the force sensor's plausibility range (a robot that cannot bear that much
  cannot pass, one that can is left to the prediction and the simulation); |J_i| the column's
  norm (the force in the worst direction); f_c + f_s the nominal Coulomb and static friction on
  the motor side. The same over the joint ranges is reported, not refused: a person may push
  the arm where the experiment does not go.
- speed: the intended motion's joint speed A 2 pi nu within the joint's velocity limit
  (controller.velocity_limit where set, and joint_speed_limit).
- motion: the intended motion must move the tool point (a chain whose tool point lies on its
  axes gives the criteria nothing to judge).

A failure names the joint, the posture, what is needed, the limit and the keys to change.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mrmgen.acceptance import ACCEPT_FORCE_RATIO
from mrmgen.config import Chain

#: share of beta torque_limit the arm's load may take: the rest is the controller's (tracking the
#: human's motion, rejecting what the model does not know)
HEADROOM = 0.8
#: the intended motion must move the tool point by at least this share of the chain's reach
MIN_MOTION_SHARE = 1e-3


@dataclass(frozen=True)
class JointLoad:
    """The largest need of one joint over a set of postures, where it occurs."""

    joint: str
    index: int
    needed: float  # N m, link side: |g| + |J_i| F + beta (f_c + f_s)
    limit: float  # N m, link side: beta torque_limit
    gravity: float  # its parts at that posture
    human: float
    friction: float
    posture: tuple[float, ...]

    @property
    def share(self) -> float:
        return self.needed / self.limit


@dataclass(frozen=True)
class Feasibility:
    """The result: `feasible`, and why not (`problems`, one sentence each); per joint the largest
    share of the limit on the experiment's path and over the joint ranges."""

    feasible: bool
    problems: tuple[str, ...]
    path: tuple[JointLoad, ...]
    ranges: tuple[JointLoad, ...]
    design_force_n: float
    motion_m: float
    notes: tuple[str, ...] = field(default=())

    def summary(self) -> str:
        if not self.feasible:
            return self.problems[0]
        worst = max(self.path, key=lambda j: j.share)
        return (
            f"feasible: joint {worst.joint} needs {100 * worst.share:.0f} % of gear_ratio x torque_limit on the "
            f"experiment's path (at most {100 * HEADROOM:.0f} %)"
        )

    def as_json(self) -> dict:
        def load(j: JointLoad) -> dict:
            return {
                "joint": j.joint,
                "needed_nm": j.needed,
                "limit_nm": j.limit,
                "share": j.share,
                "gravity_nm": j.gravity,
                "human_nm": j.human,
                "friction_nm": j.friction,
                "posture_rad": list(j.posture),
            }

        return {
            "feasible": self.feasible,
            "problems": list(self.problems),
            "notes": list(self.notes),
            "headroom": HEADROOM,
            "design_force_n": self.design_force_n,
            "motion_m": self.motion_m,
            "path": [load(j) for j in self.path],
            "joint_ranges": [load(j) for j in self.ranges],
        }


def _loads(chain: Chain, pc, qs, force: float) -> tuple[JointLoad, ...]:
    from mrmgen.dynamics.pinocchio_model import jacobian, nonlinear_effects

    n = chain.n
    beta = np.array([j.gear_ratio for j in chain.joints])
    lim = beta * np.array(chain.controller.torque_limit, float)
    fric = beta * np.array([j.friction.coulomb + j.friction.static for j in chain.joints])
    g = np.array([np.abs(nonlinear_effects(pc, q, np.zeros(n))) for q in qs])
    hum = np.array([np.linalg.norm(jacobian(pc, q), axis=0) * force for q in qs])
    need = g + hum + fric
    out = []
    for i, j in enumerate(chain.joints):
        k = int(np.argmax(need[:, i]))
        out.append(
            JointLoad(j.name, i, float(need[k, i]), float(lim[i]), float(g[k, i]), float(hum[k, i]), float(fric[i]),
                      tuple(float(x) for x in qs[k]))
        )  # fmt: skip
    return tuple(out)


def check(chain: Chain, pc) -> Feasibility:
    """The feasibility of `chain` (a designed chain: its plausibility bounds derived) with its
    Pinocchio model `pc`."""
    from mrmgen.design.workspace import intended_path, intended_speed, robot_postures
    from mrmgen.dynamics.pinocchio_model import fk

    c, h = chain.controller, chain.human
    _, path = intended_path(chain)
    x = np.array([fk(pc, q) for q in path])
    motion = float(np.max(np.linalg.norm(x - x[0], axis=1)))
    force = min(ACCEPT_FORCE_RATIO * h.stiffness * motion, float(np.sqrt(3.0)) * c.force_limit)
    loads = _loads(chain, pc, path, force)
    ranges = _loads(chain, pc, robot_postures(chain), force)
    problems, notes = [], []
    for j in loads:
        if j.share > HEADROOM:
            least = j.needed / HEADROOM * c.torque_limit[j.index] / j.limit  # the motor side limit that fits
            problems.append(
                f"joint {j.joint} cannot hold the arm: at the posture {_posture(j.posture)} rad of the experiment "
                f"(simulation.initial_position and human.amplitude) it needs {j.needed:.3g} N m "
                f"(gravity {j.gravity:.3g}, "
                f"the human's {force:.3g} N, {ACCEPT_FORCE_RATIO:g} of a frozen robot's, {j.human:.3g}, "
                f"friction {j.friction:.3g}), {100 * j.share:.0f} % of "
                f"gear_ratio x torque_limit = {j.limit:.3g} N m, above the {100 * HEADROOM:.0f} % the controller "
                f"leaves itself; change controller.torque_limit[{j.index}] (to at least {least:.3g} N m), "
                f"joints[{j.index}].gear_ratio, simulation.initial_position or human.amplitude"
            )
    for j in ranges:
        if j.share > HEADROOM:
            notes.append(
                f"joint {j.joint} needs {100 * j.share:.0f} % of gear_ratio x torque_limit at "
                f"{_posture(j.posture)} rad of its range (not on the experiment's path)"
            )
    speed = intended_speed(chain)
    for i, jt in enumerate(chain.joints):
        bound = min(v for v in (c.velocity_limit[i], c.joint_speed_limit) if v > 0)
        if speed[i] > bound:
            problems.append(
                f"joint {jt.name} cannot follow the intended motion: it needs {speed[i]:.3g} rad/s "
                f"(human.amplitude x 2 pi human.frequency), above its velocity limit {bound:.3g} rad/s "
                f"(motor {speed[i] * jt.gear_ratio:.3g} rad/s through the gear); change human.amplitude, "
                f"human.frequency or controller.velocity_limit[{i}]"
            )
    reach = sum(float(np.linalg.norm(j.origin_xyz)) for j in chain.joints) + float(np.linalg.norm(chain.tool_xyz))
    if motion <= MIN_MOTION_SHARE * max(reach, 1e-9):
        problems.append(
            f"the intended motion moves the tool point by {motion:.3g} m only (the chain reaches {reach:.3g} m): "
            "the tool lies on the joints' axes or the motion is zero; change tool.origin_xyz or human.amplitude"
        )
    return Feasibility(not problems, tuple(problems), loads, ranges, force, motion, tuple(notes))


def _posture(q) -> str:
    return "[" + ", ".join(f"{x:.3g}" for x in q) + "]"
