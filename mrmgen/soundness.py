"""Checks across keys at load: configurations whose every value is in range but whose combination
is unsound (an unstable discrete adaptive law, an initial weight outside its projection bound, an
inertia no body has, a simulation too long to hold in memory). Dependency-free, like config.py.
"""

from __future__ import annotations

import math
from typing import Any

from mrmgen.buses import check_sections
from mrmgen.options import MAX_INTENTION_RULES, MAX_SIMULATION_STEPS, MAX_SIMULATION_VALUES

# Labels further apart than this many widths leave every input between them in one label only,
# and their squared distances in widths would leave float's range (docs/limits.md).
MAX_SPAN_WIDTHS = 1e4


def check_chain(ck, joints, sections: dict[str, Any]) -> None:
    """Raise (through `ck.fail`) for the first unsound combination of keys."""
    check_joints(ck, joints)
    c, it = sections["controller"], sections["intention"]
    n = len(joints)
    ts = c.sample_period

    def bad_joints(test) -> tuple[int, str] | None:
        """The first joint failing `test` and the key naming it: the per-joint key with an index,
        without when every joint fails (a scalar in the file, most likely)."""
        bad = [i for i in range(n) if test(i)]
        if not bad:
            return None
        return bad[0], "" if len(bad) == n else f"[{bad[0]}]"

    def underdamped(i: int) -> bool:
        kb, kc = c.impedance_damping[i] / c.impedance_inertia[i], c.impedance_stiffness[i] / c.impedance_inertia[i]
        return kb * kb - 4.0 * kc < -1e-12 * kb * kb  # as codegen.controller_c.impedance_factors

    hit = bad_joints(underdamped)
    if hit:
        i, idx = hit
        md, cd, gd = c.impedance_inertia[i], c.impedance_damping[i], c.impedance_stiffness[i]
        ck.fail(
            f"controller.impedance_stiffness{idx}",
            f"the impedance target is under-damped: g, h of eq. (28) are the roots of s^2 - K_b s + K_c and "
            f"are complex when impedance_damping^2 < 4 * impedance_inertia * impedance_stiffness "
            f"(joint {i}: {cd:g}^2 < 4 * {md:g} * {gd:g}); lower impedance_stiffness to at most "
            f"{cd * cd / (4.0 * md):g} or raise impedance_damping to at least {2.0 * math.sqrt(md * gd):g}",
        )
    # W2 <- (1 - T_s Lambda delta) W2 + ...: the Euler step of W2dot = -Lambda delta W2 (eq. 36) is
    # monotone and stable only for a decay factor in (0, 1)
    hit = bad_joints(lambda i: not ts * c.adaptation_gain[i] * c.sigma[i] < 1.0)
    if hit:
        i, idx = hit
        ck.fail(
            f"controller.adaptation_gain{idx}",
            f"with sigma = {c.sigma[i]:g} and sample_period = {ts:g} the W2 decay factor "
            f"1 - T_s Lambda delta = {1.0 - ts * c.adaptation_gain[i] * c.sigma[i]:g} is not > 0 (the forward-Euler "
            f"step of the sigma modification, eq. (36), is unstable): need adaptation_gain * sigma * sample_period "
            f"< 1, i.e. adaptation_gain < {1.0 / (ts * c.sigma[i]):g}",
        )
    hit = bad_joints(lambda i: c.output_scale[i] > c.weight_bound[i])
    if hit:
        i, idx = hit
        ck.fail(
            f"controller.output_scale{idx}",
            f"{c.output_scale[i]:g} is above weight_bound = {c.weight_bound[i]:g}: the initial W2 "
            "(Table I times output_scale, up to 1 x output_scale) would start outside its projection bound",
        )
    for key, centres, width in (
        ("controller.error_centres", c.error_centres, c.error_width),
        ("controller.rate_centres", c.rate_centres, c.rate_width),
        ("intention.force_centres", it.force_centres, it.force_width),
        ("intention.position_offsets", it.position_offsets, it.position_width),
        ("intention.velocity_centres", it.velocity_centres, it.velocity_width),
    ):
        span = (centres[-1] - centres[0]) / width
        if span > MAX_SPAN_WIDTHS:
            ck.fail(
                key,
                f"the labels span {span:g} widths (width {width:g}); at most {MAX_SPAN_WIDTHS:g} (docs/limits.md)",
            )
    rules = len(it.force_centres) * len(it.position_offsets) * len(it.velocity_centres)
    if rules > MAX_INTENTION_RULES:
        ck.fail(
            "intention",
            f"{len(it.force_centres)} x {len(it.position_offsets)} x {len(it.velocity_centres)} = {rules} rules "
            f"per axis (force_centres x position_offsets x velocity_centres); at most {MAX_INTENTION_RULES} "
            "(docs/limits.md)",
        )
    problem = simulation_steps_problem(sections["simulation"].duration, ts, n)
    if problem:
        ck.fail("simulation.duration", problem)
    check_sections(ck, n, sections)  # the module layout's node numbers and bus timeout


def check_joints(ck, joints) -> None:
    """The joints' own data: each link inertia that of a rigid body (what the dynamics of the
    chain, and the gains chosen from it, need)."""
    for i, j in enumerate(joints):
        rigid_inertia(ck, j.link.inertia, f"joints[{i}].link.inertia")


def simulation_steps_problem(duration: float, ts: float, n: int) -> str | None:
    """Why `duration` seconds at period `ts` are too many steps to simulate, or None."""
    if not math.isfinite(duration):
        return f"must be a finite number of seconds, got {duration}"
    steps = duration / ts
    if steps > MAX_SIMULATION_STEPS or steps * n > MAX_SIMULATION_VALUES:
        return (
            f"{duration:g} s at controller.sample_period {ts:g} s are {steps:.3g} periods of {n} joints; at most "
            f"{MAX_SIMULATION_STEPS:g} periods and {MAX_SIMULATION_VALUES:g} periods x joints (docs/limits.md)"
        )
    return None


def rigid_inertia(ck, inertia, key: str) -> None:
    """A rigid body's inertia about its com: I = tr(S) E - S with S the second-moment matrix of the
    mass, which must be positive semidefinite. S = tr(I)/2 E - I has the eigenvalues
    (l_a + l_b - l_c) / 2 of the principal moments l: S >= 0 is the triangle inequality, and with it
    I >= 0. Checked by S's principal minors, with a tolerance for rounded (imported) values."""
    ixx, iyy, izz, ixy, ixz, iyz = inertia
    half = 0.5 * (ixx + iyy + izz)
    s = ((half - ixx, -ixy, -ixz), (-ixy, half - iyy, -iyz), (-ixz, -iyz, half - izz))
    tol = 1e-9 * half  # relative: the minors of order k are compared with -tol^k
    minors1 = [s[k][k] for k in range(3)]
    minors2 = [s[a][a] * s[b][b] - s[a][b] * s[a][b] for a, b in ((0, 1), (0, 2), (1, 2))]
    det = (
        s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1])
        - s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0])
        + s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0])
    )
    if min(minors1) < -tol or min(minors2) < -tol * half or det < -tol * half * half:
        ck.fail(
            key,
            f"{list(inertia)} is not the inertia of a rigid body: it must be positive semidefinite and its "
            "principal moments must obey the triangle inequality l_a + l_b >= l_c",
        )
