"""Can the arm hold itself? Before any gain (docs/design.md, "Feasibility"):

- torque: along the experiment's intended motion (workspace.intended_path: q_H(t) and its
  derivatives), each joint i must hold and move the arm as the human intends, and overcome its
  friction, within what its motor gives through the gear, with room for the controller's own
  action:

      |RNEA_i(q_H, qd_H, qdd_H) + I_m,i beta_i^2 qdd_H,i| + beta_i (f_c,i + f_s,i)
          <=  HEADROOM beta_i torque_limit_i

  RNEA the links' M qdd + c + g (Pinocchio), the rotor's inertia through the gear, f_c + f_s the
  nominal Coulomb and static friction on the motor side. The human's own force is not counted: the
  human leads and the robot follows, so what the human pushes only helps; counting a share of a
  frozen robot's force refused 5 of 14 real arms the simulation then accepted (docs/design.md). An
  arm refused here cannot pass; one that passes is the prediction's and the simulation's to judge.
  The same at rest over the joint ranges (gravity and friction) is reported, not refused: a person
  may move the arm where the experiment does not go.
- speed: the intended motion's joint speed A 2 pi nu within the joint's velocity limit
  (controller.velocity_limit where set, and joint_speed_limit).
- motion: the intended motion must move the tool point (a chain whose tool point lies on its
  axes gives the criteria nothing to judge).

A failure names the joint, the posture, what is needed, the limit and the keys to change.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mrmgen.config import Chain

#: share of beta torque_limit the arm's load may take: the rest is the controller's (tracking the
#: human's motion, rejecting what the model does not know)
HEADROOM = 0.8
#: samples of the intended path the torque is checked at (its derivatives by finite differences)
FEASIBILITY_SAMPLES = 200
#: the intended motion must move the tool point by at least this share of the chain's reach
MIN_MOTION_SHARE = 1e-3


@dataclass(frozen=True)
class JointLoad:
    """The largest need of one joint over a set of postures, where it occurs."""

    joint: str
    index: int
    needed: float  # N m, link side: |g + M qdd + c + I_m beta^2 qdd| + beta (f_c + f_s)
    limit: float  # N m, link side: beta torque_limit
    gravity: float  # its parts at that posture: g, the motion's M qdd + c + I_m beta^2 qdd, friction
    motion: float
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
                "motion_nm": j.motion,
                "friction_nm": j.friction,
                "posture_rad": list(j.posture),
            }

        return {
            "feasible": self.feasible,
            "problems": list(self.problems),
            "notes": list(self.notes),
            "headroom": HEADROOM,
            "motion_m": self.motion_m,
            "path": [load(j) for j in self.path],
            "joint_ranges": [load(j) for j in self.ranges],
        }


def _loads(chain: Chain, pc, qs, qds=None, qdds=None) -> tuple[JointLoad, ...]:
    """Each joint's largest need over the postures `qs` (moving at `qds`, `qdds`; at rest if None)."""
    from mrmgen.dynamics.pinocchio_model import nonlinear_effects, rnea

    n = chain.n
    qs = np.asarray(qs, float)
    qds = np.zeros_like(qs) if qds is None else np.asarray(qds, float)
    qdds = np.zeros_like(qs) if qdds is None else np.asarray(qdds, float)
    beta = np.array([j.gear_ratio for j in chain.joints])
    rotor = np.array([j.rotor_inertia for j in chain.joints]) * beta * beta  # joint side
    lim = beta * np.array(chain.controller.torque_limit, float)
    fric = beta * np.array([j.friction.coulomb + j.friction.static for j in chain.joints])
    g = np.array([nonlinear_effects(pc, q, np.zeros(n)) for q in qs])
    total = np.array([rnea(pc, q, qd, qdd) for q, qd, qdd in zip(qs, qds, qdds)]) + rotor * qdds
    need = np.abs(total) + fric
    out = []
    for i, j in enumerate(chain.joints):
        k = int(np.argmax(need[:, i]))
        out.append(
            JointLoad(j.name, i, float(need[k, i]), float(lim[i]), float(abs(g[k, i])),
                      float(abs(total[k, i] - g[k, i])), float(fric[i]), tuple(float(x) for x in qs[k]))
        )  # fmt: skip
    return tuple(out)


def check(chain: Chain, pc) -> Feasibility:
    """The feasibility of `chain` (a designed chain: its plausibility bounds derived) with its
    Pinocchio model `pc`."""
    from mrmgen.design.workspace import intended_path, intended_speed, robot_postures
    from mrmgen.dynamics.pinocchio_model import fk

    c = chain.controller
    t, path = intended_path(chain, samples=FEASIBILITY_SAMPLES)
    x = np.array([fk(pc, q) for q in path])
    motion = float(np.max(np.linalg.norm(x - x[0], axis=1)))
    qd = np.gradient(path, t, axis=0)
    loads = _loads(chain, pc, path, qd, np.gradient(qd, t, axis=0))
    ranges = _loads(chain, pc, robot_postures(chain))
    problems, notes = [], []
    for j in loads:
        if j.share > HEADROOM:
            least = j.needed / HEADROOM * c.torque_limit[j.index] / j.limit  # the motor side limit that fits
            problems.append(
                f"joint {j.joint} cannot hold the arm: at the posture {_posture(j.posture)} rad of the experiment "
                f"(simulation.initial_position and human.amplitude) it needs {j.needed:.3g} N m "
                f"(gravity {j.gravity:.3g}, the motion {j.motion:.3g}, friction {j.friction:.3g}), "
                f"{100 * j.share:.0f} % of "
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
    return Feasibility(not problems, tuple(problems), loads, ranges, motion, tuple(notes))


def _posture(q) -> str:
    return "[" + ", ".join(f"{x:.3g}" for x in q) + "]"
