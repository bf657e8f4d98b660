"""The design's first guess: the controller's gains from the chain's dynamics by a rule, for every
key the configuration leaves out (docs/design.md gives the derivation and the measurements;
values the user writes win), and the plausibility bounds derived from the fuzzy labels. The
design stage (mrmgen.design) checks the rule's gains with the predicted loop and searches where
they fall short.

The rule, per joint i, with J_r = I_m beta (rotor side), a = max_q sum_j |M_ij(q)| / beta (the
link inertia reflected to the motor side, coupling included, over the robot's workspace,
workspace.robot_postures), C_h = C_H max_q (J^T J)_ii (the design human's damping,
loop.DESIGN_HUMAN, seen at the joint) and the paper's values as the base:

- inner loop, eq. (37) I_m beta zdot = -K_g1 z: rate K_g1 / J_r = INNER_RATE / T_s, i.e.
  K_g1 = INNER_RATE J_r / T_s (1 for the paper's motor at 1 ms), raised by g0 / g (the
  impedance's slow-down s below, or what a target the file writes gives; at most to the rate
  INNER_RATE_MAX / T_s) so that K_g1 g, the stiffness with which the joint holds its target
  against what the feed-forward leaves, stays the paper's;
- adaptation and the fuzzy term scale with K_g1 (Lambda = 5 K_g1, output_scale = 0.05 K_g1), so
  that their share of the torque stays the paper's;
- impedance, eq. (23): the paper's (M_d, C_d, G_d) = (0.05, 2, 10) slowed by s >= 1 to
  (0.05 s^2, 2 s, 10), which divides g and h by s and K_a by s^2 and keeps the target's damping
  ratio and its static stiffness G_d (how far a push moves the robot off the estimate of the
  human's intention). s is the smallest value that keeps the delay number
  Gamma = a T_s (g + K_a C_h) / J_r (the torque sensor's one-period lag against the loop's
  damping, docs/design.md) below DELAY_NUMBER and g + K_a C_h below OUTER_RATIO K_g1 / J_r;
- weight_bound = torque_limit, torque_rate_limit = 100/s x torque_limit (the paper's 2 N m and
  200 N m/s for its 2 N m);
- intention.rate: the configured default (the search scales it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from mrmgen.config import Chain, Joint
from mrmgen.options import DESIGNED_KEYS, Section
from mrmgen.sections import ControllerSection, IntentionSection

#: K_g1 T_s / (I_m beta): the inner loop's rate times the period (the paper's motor at 1 ms: 0.2)
INNER_RATE = 0.2
#: largest K_g1 T_s / (I_m beta) when K_g1 is raised with the impedance's slow-down s
INNER_RATE_MAX = 1.0
#: largest delay number Gamma = a T_s (g + K_a C_h) / J_r of a default design. One joint alone
#: loses stability near Gamma = 1 (docs/design.md); the coupling of a long chain's joints
#: through M(q) needs more room: 0.125 keeps every arm of tests/test_stability.py stable at
#: 1.5 T_s, 0.25 did not (7 joints, 5 kg m^2)
DELAY_NUMBER = 0.125
#: largest (g + K_a C_h) / (K_g1 / J_r): the impedance's rate against the inner loop's
OUTER_RATIO = 0.5

# the paper's values (docs/explanation/model.md, section 8), the base the rule scales
BASE_IMPEDANCE = (0.05, 2.0, 10.0)  # M_d, C_d, G_d
BASE_ADAPTATION = 5.0  # Lambda per unit of K_g1
BASE_OUTPUT_SCALE = 0.05  # output_scale per unit of K_g1 (rad/s)
RATE_PER_LIMIT = 100.0  # torque_rate_limit / torque_limit (1/s)

#: the impedance target (M_d, C_d, G_d): a file that writes any of them sets the target
IMPEDANCE_KEYS = frozenset({"impedance_inertia", "impedance_damping", "impedance_stiffness"})

#: the [controller] keys the rule sets when the configuration leaves them out
DERIVED_KEYS = DESIGNED_KEYS["controller"]


@dataclass(frozen=True)
class ArmData:
    """What the rule reads from the chain, per joint."""

    rotor: np.ndarray  # J_r = I_m beta
    reflected: np.ndarray  # a = max sum_j |M_ij| / beta
    human_damping: np.ndarray  # C_h = C_H max (J^T J)_ii


def arm_data(chain: Chain, pc, qs) -> ArmData:
    """What the rule reads from `chain` (Pinocchio model `pc`) over the postures `qs`."""
    from mrmgen.design.loop import DESIGN_HUMAN
    from mrmgen.dynamics.pinocchio_model import jacobian, mass_matrix

    im = np.array([j.rotor_inertia for j in chain.joints])
    beta = np.array([j.gear_ratio for j in chain.joints])
    m = np.max([np.abs(mass_matrix(pc, q)).sum(axis=1) for q in qs], axis=0)
    jj = np.max([np.sum(jacobian(pc, q) ** 2, axis=0) for q in qs], axis=0)
    return ArmData(im * beta, m / beta, DESIGN_HUMAN[1] * jj)


def rule(data: ArmData, controller) -> dict[str, tuple[tuple[float, ...], str]]:
    """key -> (per-joint values, why) for every key of DERIVED_KEYS, from the arm and the
    [controller] values the rule depends on (T_s, torque_limit, sigma and, where the
    configuration writes them, weight_bound)."""
    jr, a, ch = data.rotor, data.reflected, data.human_damping
    ts = controller.sample_period
    written = controller.written
    k_g1 = INNER_RATE * jr / ts
    md0, cd0, gd0 = BASE_IMPEDANCE
    kb, kc = cd0 / md0, gd0 / md0
    g0 = kb / 2 + np.sqrt(kb * kb / 4 - kc)
    # at scale s: g -> g / s, K_a -> K_a / s^2, so g + K_a C_h = g0 / s + (K_a0 C_h) / s^2
    ka_ch = ch / md0

    def smallest_scale(limit):  # the s >= 1 that brings g0 / s + ka_ch / s^2 down to `limit`
        with np.errstate(all="ignore"):
            s = (g0 + np.sqrt(g0 * g0 + 4.0 * limit * ka_ch)) / (2.0 * limit)
        return np.where(np.isfinite(limit), np.maximum(1.0, s), 1.0)  # no limit (a = 0): s = 1

    with np.errstate(divide="ignore"):
        s = np.maximum(
            smallest_scale(DELAY_NUMBER * jr / (a * ts)),  # Gamma <= DELAY_NUMBER
            smallest_scale(OUTER_RATIO * k_g1 / jr),
        )
    # the inner loop's stiffness against what the feed-forward leaves, K_g1 g, kept the paper's:
    # K_g1 raised by g0 / g (s, or what a target the file writes gives), its rate K_g1 T_s / J_r
    # at most INNER_RATE_MAX
    g = g0 / s
    if IMPEDANCE_KEYS & written:
        kb = np.asarray(controller.impedance_damping, float) / np.asarray(controller.impedance_inertia, float)
        kc = np.asarray(controller.impedance_stiffness, float) / np.asarray(controller.impedance_inertia, float)
        g = kb / 2 + np.sqrt(np.maximum(kb * kb / 4 - kc, 0.0))
    factor_max = INNER_RATE_MAX / INNER_RATE
    k_g1 = k_g1 * np.clip(g0 / g, 1.0, factor_max)
    tl = np.asarray(controller.torque_limit, float)
    bound = np.asarray(controller.weight_bound, float) if "weight_bound" in written else tl
    # the checks of soundness.py hold for the chosen values too: the initial W2 within its bound,
    # a W2 decay factor 1 - T_s Lambda delta in (0, 1)
    lam = np.minimum(BASE_ADAPTATION * k_g1, 0.5 / (ts * np.asarray(controller.sigma, float)))
    scale = np.minimum(BASE_OUTPUT_SCALE * k_g1, bound)

    def t(x) -> tuple[float, ...]:
        return tuple(float(f"{v:.6g}") for v in np.broadcast_to(x, jr.shape))

    why_s = (
        f"s >= 1 smallest with Gamma = a T_s (g + K_a C_h) / (I_m beta) <= {DELAY_NUMBER:g} and "
        f"g + K_a C_h <= {OUTER_RATIO:g} K_g1 / (I_m beta): s = " + ", ".join(f"{v:.3g}" for v in s)
    )
    return {
        "k_g1": (t(k_g1), f"{INNER_RATE:g} I_m beta / T_s times {g0:.4g} / g, within [1, {factor_max:g}]"),
        "adaptation_gain": (t(lam), f"{BASE_ADAPTATION:g} K_g1"),
        "output_scale": (t(scale), f"{BASE_OUTPUT_SCALE:g} K_g1, at most weight_bound"),
        "impedance_inertia": (t(md0 * s * s), f"{md0:g} s^2; " + why_s),
        "impedance_damping": (t(cd0 * s), f"{cd0:g} s (g, h divided by s)"),
        "impedance_stiffness": (t(np.full_like(jr, gd0)), f"{gd0:g} (the target's static stiffness kept)"),
        "weight_bound": (t(tl), "torque_limit"),
        "torque_rate_limit": (
            t(RATE_PER_LIMIT * tl),
            f"{RATE_PER_LIMIT:g}/s x torque_limit (the paper's 200 N m/s for 2 N m)",
        ),
    }


def rule_keys(controller: Section) -> list[str]:
    """The DERIVED_KEYS the rule sets for a [controller] section: those the file leaves out (a
    target written in part keeps the paper's values for the others)."""
    written = controller.written
    missing = [k for k in DERIVED_KEYS if k not in written]
    if IMPEDANCE_KEYS & written:
        missing = [k for k in missing if k not in IMPEDANCE_KEYS]
    return missing


def bounded(values) -> tuple[float, ...]:
    """A designed per-joint value within the bounds a configured one has (options)."""
    from mrmgen.options import MAX_MAGNITUDE, MIN_MAGNITUDE

    return tuple(min(max(float(x), MIN_MAGNITUDE), MAX_MAGNITUDE) for x in values)


def derived_bounds(c: ControllerSection, it: IntentionSection, joints: tuple[Joint, ...]) -> dict[str, Any]:
    """The plausibility bounds of the controller's inputs left at 0 (options.SECTIONS: force_limit,
    joint_speed_limit), derived from the fuzzy labels: far beyond the last label, where the
    memberships no longer change and no hand-guided motion goes; torque_sensor_limit from what
    the motor can hold through the gear (tau_c / beta against tau,
    docs/explanation/model.md, section 1), ten times over."""
    values: dict[str, Any] = {}
    if c.force_limit == 0.0:
        values["force_limit"] = 20.0 * (max(abs(x) for x in it.force_centres) + it.force_width)
    if c.joint_speed_limit == 0.0:
        values["joint_speed_limit"] = 10.0 * (max(abs(x) for x in c.rate_centres) + c.rate_width)
    values["torque_sensor_limit"] = [
        lim if lim > 0.0 else 10.0 * j.gear_ratio * tau
        for lim, j, tau in zip(c.torque_sensor_limit, joints, c.torque_limit)
    ]
    return values
