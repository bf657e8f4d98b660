"""Chain -> `<name>_controller.c/.h` and `example_main.c` (rendered from templates/).

Every constant of the discrete-time controller (docs/explanation/model.md, sections 2-6) is computed here once, in
double precision, and baked into the C as a round-tripping literal: the impedance factorisation g, h
(eq. 28), the exact zero-order-hold discretisations of the reference filter and of the filtered
interaction torque, the Table I initial weights, the limits per period. The C then only runs
the per-period arithmetic. The Python reference (runtime/controller.py) derives the same
constants on its own, from docs/explanation/model.md, so that the two can check each other.
"""

from __future__ import annotations

import math

from mrmgen.codegen.render import c_array, c_real, in_range, render
from mrmgen.config import Chain, ConfigError
from mrmgen.options import MAX_MAGNITUDE
from mrmgen.status import ALL_FLAGS, FLAGS, STATUS

# Table I: rows e = P, Pm, Z, Nm, N; columns ed = P, Pm, Z, Nm, N (as printed in the paper).
TABLE_I = ("P P Pm Pm Z", "P Pm Pm Z Nm", "Pm Pm Z Nm Nm", "Pm Z Nm Nm N", "Z Nm Nm N N")
LABEL_VALUE = {"N": -1.0, "Nm": -0.5, "Z": 0.0, "Pm": 0.5, "P": 1.0}


# disc = K_b^2 - 4 K_c below -tol * K_b^2 is complex; above it (rounding of a configured
# critically damped target) it is taken as 0: a double root g = h = K_b / 2.
_DISC_TOL = 1e-12


def table_i() -> list[list[float]]:
    """Table I as label values [a][b], a = e label, b = ed label, both in order N, Nm, Z, Pm, P."""
    rows = [r.split() for r in TABLE_I]
    return [[LABEL_VALUE[rows[4 - a][4 - b]] for b in range(5)] for a in range(5)]


def impedance_factors(chain: Chain) -> tuple[list[float], list[float], list[float]]:
    """(K_a, g, h) per joint: g + h = K_b, g h = K_c (eq. 28), g the larger root.

    Refuses a target whose roots are complex (K_b^2 < 4 K_c, an under-damped impedance)."""
    c = chain.controller
    ka, gs, hs, bad = [], [], [], []
    for i, (md, cd, gd) in enumerate(zip(c.impedance_inertia, c.impedance_damping, c.impedance_stiffness)):
        kb, kc = cd / md, gd / md
        disc = kb * kb - 4.0 * kc
        if disc < -_DISC_TOL * kb * kb:
            bad.append((i, md, cd, gd))
            continue
        root = math.sqrt(max(disc, 0.0))
        g = 0.5 * (kb + root)
        ka.append(1.0 / md)
        gs.append(g)
        hs.append(kc / g)  # the smaller root without cancellation
    if bad:
        i, md, cd, gd = bad[0]
        key = (
            "controller.impedance_stiffness"
            if len(bad) == chain.n or chain.n == 1
            else f"controller.impedance_stiffness[{i}]"
        )
        raise ConfigError(
            chain.source,
            key,
            f"the impedance target is under-damped: g, h of eq. (28) are the roots of "
            f"s^2 - K_b s + K_c and are complex when impedance_damping^2 < 4 * "
            f"impedance_inertia * impedance_stiffness (joint {i}: {cd:g}^2 < 4 * {md:g} "
            f"* {gd:g}); lower impedance_stiffness to at most "
            f"{cd * cd / (4.0 * md):g} or raise impedance_damping to at least "
            f"{2.0 * math.sqrt(md * gd):g}",
        )
    return ka, gs, hs


def reference_filter(wn: float, ts: float) -> dict[str, float]:
    """Exact ZOH discretisation of qdd_d = wn^2 (q_t - q_d) - 2 wn qd_d over one period.

    In error coordinates (q_d - q_t, qd_d) the step is the 2x2 matrix exponential
    exp(A ts), A = [[0, 1], [-wn^2, -2 wn]] = e^{-wn ts} [[1 + wn ts, ts], [-wn^2 ts, 1 - wn ts]]
    (critically damped: a double pole at -wn)."""
    x = wn * ts
    e = math.exp(-x)
    return {
        "a11": e * (1.0 + x),
        "a12": e * ts,
        "a21": -e * wn * wn * ts,
        "a22": e * (1.0 - x),
        "wn2": wn * wn,
        "two_wn": 2.0 * wn,
    }


def lowpass(ka: float, h: float, ts: float) -> tuple[float, float]:
    """Exact ZOH discretisation of tau_jfl_dot = K_a tau_jf - h tau_jfl: (e^{-h ts}, K_a (1 - e^{-h ts}) / h)."""
    return math.exp(-h * ts), -math.expm1(-h * ts) / h * ka


def chain_reach(chain: Chain) -> float:
    """An upper bound of the tool's distance from the first joint's parent: the sum of the offsets (m)."""
    return sum(math.hypot(*j.origin_xyz) for j in chain.joints) + math.hypot(*chain.tool_xyz)


def controller_constants(chain: Chain) -> dict:
    """Every number the generated controller needs, in double precision (plain data)."""
    c, it, n = chain.controller, chain.intention, chain.n
    ts = c.sample_period
    ka, g, h = impedance_factors(chain)
    filt = [lowpass(ka[i], h[i], ts) for i in range(n)]
    table = table_i()
    return {
        "ts": ts,
        "g": g,
        "lp_decay": [f[0] for f in filt],
        "lp_gain": [f[1] for f in filt],
        "ref": reference_filter(c.reference_bandwidth, ts),
        "k_g1": list(c.k_g1),
        "im_beta": [j.rotor_inertia * j.gear_ratio for j in chain.joints],
        "ts_lambda": [ts * lam for lam in c.adaptation_gain],
        "w2_decay": [1.0 - ts * lam * d for lam, d in zip(c.adaptation_gain, c.sigma)],
        "w2_init": [[c.output_scale[i] * table[a][b] for a in range(5) for b in range(5)] for i in range(n)],
        "weight_bound": list(c.weight_bound),
        "torque_limit": list(c.torque_limit),
        "torque_step": [r * ts for r in c.torque_rate_limit],
        "ik_iterations": c.ik_iterations,
        "ik_damping": c.ik_damping,
        "ik_residual_gain": c.ik_residual_damping * chain_reach(chain),
        "ik_posture_gain": c.ik_posture_gain,
        "ts_rate": ts * it.rate,
        "max_offset": it.max_offset,
        "force_limit": c.force_limit,
        "joint_speed_limit": c.joint_speed_limit,
        "torque_sensor_limit": list(c.torque_sensor_limit),
        "joint_angle_limit": c.joint_angle_limit,
        **joint_ranges(chain),
    }


def joint_ranges(chain: Chain) -> dict:
    """The per-joint plausibility bounds (controller.position_lower, position_upper,
    velocity_limit): each joint's speed bound is the smaller of velocity_limit (0: none) and
    joint_speed_limit. `position_bounds`, `velocity_bounds`: whether any is set, so that a chain
    without them gets no extra check."""
    c = chain.controller
    speed = [min(v, c.joint_speed_limit) if v > 0 else c.joint_speed_limit for v in c.velocity_limit]
    return {
        "position_lower": list(c.position_lower),
        "position_upper": list(c.position_upper),
        "velocity_limit": speed,
        "position_bounds": any(lo > -MAX_MAGNITUDE for lo in c.position_lower)
        or any(hi < MAX_MAGNITUDE for hi in c.position_upper),
        "velocity_bounds": any(v < c.joint_speed_limit for v in speed),
    }


# Smallest normal number and the relative membership below which a label counts as 0, per precision.
MIN_NORMAL = {"double": 2.2250738585072014e-308, "float": 1.1754943508222875e-38}
TINY = {"double": 1e-100, "float": 1e-10}


def membership_set(key: str, centres, width: float, doc: str, precision: str) -> dict:
    """One fuzzy input's Gaussian labels. Equally spaced centres (to 1e-12) get the one-exp,
    one-division evaluation of the template (uniform_terms), unless the labels are so far apart
    (in widths) that it would need numbers below TINY or subnormal ones: its powers e^p, p < m,
    are at least kappa^(m - 1) at an inner label, and its coefficients at least kappa^cmax,
    cmax = (m - 1)(m - 2) / 2, which times TINY / m must stay normal."""
    centres = [float(c) for c in centres]
    m, iw = len(centres), 1.0 / width
    steps = [b - a for a, b in zip(centres, centres[1:])]
    dd = (centres[-1] - centres[0]) / (m - 1) * iw if m > 1 else 0.0
    tiny = TINY[precision]
    uniform = (
        m > 1
        and max(abs(d - steps[0]) for d in steps) <= 1e-12 * abs(steps[0])
        and in_range(1.0 / dd, precision)  # the template divides by the spacing (labels 1e-300 apart)
        and dd * dd * (m - 1) <= math.log(1.0 / tiny)
        and dd * dd * ((m - 1) * (m - 2) // 2) <= math.log(tiny / (m * MIN_NORMAL[precision]))
    )
    terms = uniform_terms(m, dd) if uniform else None
    return {
        "key": key,
        "doc": doc,
        "m": m,
        "centres": centres,
        "width": width,
        "inv_width": iw,
        "uniform": uniform,
        "c0": centres[0],
        "offsets": [(c - centres[0]) * iw for c in centres],
        "d": dd,
        "half_d2": 0.5 * dd * dd,
        "terms": terms,
        "sums": membership_sums(terms, precision) if terms is not None else None,
    }


def membership_sums(terms: dict, precision: str) -> list[str]:
    """The C expression of each label's s_l of `uniform_terms`: its terms coefficient * e^power,
    the coefficient a constant or k[index + 2] (the top's row of the template's ROW table)."""
    sums = []
    for label in terms["labels"]:
        parts = []
        for tm in label:
            if tm["index"] is not None:
                c = f"k[{tm['index'] + 2}]"
            else:
                c = c_real(tm["const"], precision) if tm["const"] != 1.0 else ""
            if tm["power"] == 0:
                parts.append(c or "ONE")
            else:
                parts.append(f"{c} * e{tm['power']}" if c else f"e{tm['power']}")
        sums.append(" + ".join(parts))
    return sums


def uniform_terms(m: int, dd: float) -> dict:
    """The memberships of equally spaced labels, scaled, as polynomials in one exponential.

    With u the input in widths from c_0 and top the nearest label, label l's membership relative
    to top's is E^k kappa^(k (k - 1) / 2), k = l - top, E = exp(D (u - top D) - D^2 / 2) (the
    ratio of label top + 1's to top's), kappa = exp(-D^2). Times E^top that is
    s_l = kappa^(k (k - 1) / 2) E^l: no division, and E <= 1 for every top but the last. At the
    last label E is taken the other way (label top - 1's over top's, again <= 1), which mirrors
    the labels: s_l = kappa^(j (j - 1) / 2) E^j, j = m - 1 - l. So s_l is a sum of at most two
    powers of E. Returns per label its terms {"power", "const"} (a coefficient the same for
    every top) or {"power", "index"} (column `index` of "table", whose rows are the tops)."""
    labels: list[list[dict]] = []
    columns: list[list[float]] = []
    for lab in range(m):
        by_power: dict[int, list[float]] = {}
        for top in range(m):
            k = lab - top if top < m - 1 else m - 1 - lab
            power = lab if top < m - 1 else m - 1 - lab
            by_power.setdefault(power, [0.0] * m)[top] = math.exp(-dd * dd * (k * (k - 1) // 2))
        terms = []
        for power, coef in sorted(by_power.items()):
            if len(set(coef)) == 1:
                terms.append({"power": power, "const": coef[0], "index": None})
            else:
                terms.append({"power": power, "const": None, "index": len(columns)})
                columns.append(coef)
        labels.append(terms)
    return {"labels": labels, "table": [list(row) for row in zip(*columns)]}


# The keys each constant of controller_constants (and each fuzzy set) is computed from.
CONSTANT_KEYS = {
    "ts": "controller.sample_period",
    "g": "controller.impedance_inertia, impedance_damping, impedance_stiffness",
    "lp_decay": "controller.impedance_inertia, impedance_damping, impedance_stiffness, sample_period",
    "lp_gain": "controller.impedance_inertia, impedance_damping, impedance_stiffness, sample_period",
    "ref": "controller.reference_bandwidth, sample_period",
    "k_g1": "controller.k_g1",
    "im_beta": "joints[].rotor_inertia, gear_ratio",
    "ts_lambda": "controller.adaptation_gain, sample_period",
    "w2_decay": "controller.adaptation_gain, sigma, sample_period",
    "w2_init": "controller.output_scale",
    "weight_bound": "controller.weight_bound",
    "torque_limit": "controller.torque_limit",
    "torque_step": "controller.torque_rate_limit, sample_period",
    "ik_iterations": "controller.ik_iterations",
    "ik_damping": "controller.ik_damping",
    "ik_residual_gain": "controller.ik_residual_damping, joints[].origin_xyz, tool.origin_xyz",
    "ik_posture_gain": "controller.ik_posture_gain",
    "ts_rate": "intention.rate, controller.sample_period",
    "max_offset": "intention.max_offset",
    "force_limit": "controller.force_limit",
    "joint_speed_limit": "controller.joint_speed_limit",
    "position_lower": "controller.position_lower",
    "position_upper": "controller.position_upper",
    "velocity_limit": "controller.velocity_limit, joint_speed_limit",
    "position_bounds": "controller.position_lower, position_upper",
    "velocity_bounds": "controller.velocity_limit, joint_speed_limit",
    "torque_sensor_limit": "controller.torque_sensor_limit, torque_limit, joints[].gear_ratio",
    "joint_angle_limit": "controller.joint_angle_limit",
    "force": "intention.force_centres, force_width",
    "position": "intention.position_offsets, position_width",
    "velocity": "intention.velocity_centres, velocity_width",
    "error": "controller.error_centres, error_width",
    "rate": "controller.rate_centres, rate_width",
}


def _numbers(value) -> list[float]:
    """Every number in a constant (a number, or nested lists and dicts of them)."""
    if isinstance(value, dict):
        return [x for v in value.values() for x in _numbers(v)]
    if isinstance(value, (list, tuple)):
        return [x for v in value for x in _numbers(v)]
    return [float(value)] if isinstance(value, (int, float)) and not isinstance(value, bool) else []


def check_constants(chain: Chain, k: dict, sets: list[dict], precision: str) -> None:
    """Every constant the C gets must have a finite `precision` literal; else a ConfigError naming
    the keys it comes from (the load's bounds keep the configured values themselves in range)."""
    named = list(k.items()) + [
        (
            st["key"],
            [st[f] for f in ("centres", "inv_width", "offsets", "d", "half_d2")]
            + ([st["terms"]["table"]] if st["terms"] else []),
        )
        for st in sets
    ]
    for name, value in named:
        bad = [x for x in _numbers(value) if not in_range(x, precision)]
        if bad:
            raise ConfigError(
                chain.source,
                CONSTANT_KEYS[name],
                f"give the controller constant {name} = {bad[0]:g}, beyond the range of {precision}",
            )


def design_lines(chain: Chain) -> list[str]:
    """One line per designed key the configuration left out: its values and why (the generated
    header; `mrmgen design` prints the whole design)."""
    out = []
    for sec in ("controller", "intention"):
        section = chain.sections[sec]
        for key, why in section.derived.items():
            v = getattr(section, key)
            vals = ", ".join(f"{x:.6g}" for x in v) if isinstance(v, tuple) else f"{v:.6g}"
            out.append(f"{sec}.{key} = [{vals}]: {why}" if isinstance(v, tuple) else f"{sec}.{key} = {vals}: {why}")
    return out


def controller_sources(chain: Chain, precision: str) -> dict[str, str]:
    """The controller's C of `chain`'s design (mrmgen.design: every gain chosen)."""
    from mrmgen.design import ensure_designed

    chain = ensure_designed(chain)
    k = controller_constants(chain)
    c, it = chain.controller, chain.intention
    sets = [
        membership_set("force", it.force_centres, it.force_width, "f_i (N)", precision),
        membership_set("position", it.position_offsets, it.position_width, "x_i - x0_i (m)", precision),
        membership_set("velocity", it.velocity_centres, it.velocity_width, "xd_i (m/s)", precision),
        membership_set("error", c.error_centres, c.error_width, "e (rad)", precision),
        membership_set("rate", c.rate_centres, c.rate_width, "ed (rad/s)", precision),
    ]
    check_constants(chain, k, sets, precision)
    lit = lambda x: c_real(x, precision)  # noqa: E731
    arr = lambda xs: c_array(xs, precision)  # noqa: E731
    ctx = {
        "name": chain.name,
        "NAME": chain.name.upper(),
        "R": f"{chain.name}_real",
        "precision": precision,
        "fs": "f" if precision == "float" else "",
        "lit": lit,
        "arr": arr,
        "k": k,
        "n": chain.n,
        "sets": sets,
        "nf": sets[0]["m"],
        "nx": sets[1]["m"],
        "nv": sets[2]["m"],
        "status": STATUS,
        "flags": FLAGS,
        "all_flags": ALL_FLAGS,
        "tiny": TINY[precision],
        "need_half": any(st["m"] > 1 and not st["uniform"] for st in sets),
        "dls_dim": min(chain.n, 3),
        "q0_example": [0.3 * (1 + (i % 3)) for i in range(chain.n)],
        # docs/explanation/model.md, section 9: "motor" keeps the - tau_jf of eq. (35)
        "interaction_path": c.interaction_path,
        "derived_gains": design_lines(chain),  # the gains the configuration left out, designed
        "state": f"{chain.name}_ctrl_state",  # controller_law.j2's names for the state and the macros
        "P": f"{chain.name.upper()}_CTRL",
    }
    return {
        f"{chain.name}_controller.h": render("controller.h.j2", **ctx),
        f"{chain.name}_controller.c": render("controller.c.j2", **ctx),
        "example_main.c": render("example_main.c.j2", **ctx),
    }
