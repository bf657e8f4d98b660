"""The design stage (docs/design.md): Chain (what the configuration writes) -> ControllerDesign
(every gain with its source and reason, the feasibility, the predicted stability), before any
code is generated. The generators and the simulation take `ControllerDesign.designed`, the chain
with every designed key filled in.

    from mrmgen.design import design
    d = design(chain)
    d.feasibility.feasible, d.prediction.stable, d.prediction.margin, d.gains["controller.k_g1"]

The steps: the rule (rules.py) gives the keys the file leaves out a first value from the arm's
dynamics; feasibility (feasibility.py) checks that the arm can hold itself on the experiment's
path; the prediction (stability.py, on the loop of loop.py) checks the gains at the robot's
postures; where the rule's gains fall short, the search (search.py) looks for better ones with
the prediction alone. Imports one way: config <- design <- generators <- validation.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np

from mrmgen.config import Chain
from mrmgen.options import DESIGNED_KEYS, Section

if TYPE_CHECKING:
    from mrmgen.design.feasibility import Feasibility
    from mrmgen.design.stability import Prediction

#: where each gain's value comes from
SOURCES = ("given", "rule", "searched", "tuned")


@dataclass(frozen=True)
class Gain:
    """One designed key: its value (per joint, or one number), where it comes from and why."""

    key: str  # "controller.k_g1", "intention.rate"
    value: tuple[float, ...] | float
    source: str  # one of SOURCES
    reason: str

    def as_json(self) -> dict:
        v = list(self.value) if isinstance(self.value, tuple) else self.value
        return {"value": v, "source": self.source, "reason": self.reason}


@dataclass(frozen=True)
class ControllerDesign:
    """The design of one chain: `chain` as written, `designed` with every designed key filled."""

    chain: Chain
    designed: Chain
    gains: dict[str, Gain]
    feasibility: Feasibility
    prediction: Prediction
    rule_prediction: Prediction  # the rule's gains' prediction (the same as `prediction` unless searched)
    searched: bool
    warnings: tuple[str, ...] = field(default=())

    @property
    def feasible(self) -> bool:
        return bool(self.feasibility.feasible)

    @property
    def stable(self) -> bool:
        return bool(self.prediction.stable)

    def written_keys(self) -> list[str]:
        """The designed keys the configuration writes (source "given"), sorted."""
        return sorted(k for k, g in self.gains.items() if g.source == "given")

    def fix_keys(self) -> list[str]:
        """The keys that change gains predicted unstable, as the refusal names them: a shorter
        controller.sample_period where one holds them, and every gain the file writes."""
        shorter = ["controller.sample_period"] if self.prediction.largest_stable_sample_period_s > 0 else []
        return shorter + self.written_keys()

    def as_written(self) -> dict[str, dict]:
        """Every designed gain as a configuration would write it (config.with_overrides): the
        designed chain's gains, then given rather than chosen."""
        from mrmgen.overrides import as_overrides

        return as_overrides({k: g.as_json()["value"] for k, g in self.gains.items()})

    def refusal(self, allow_unstable: bool = False) -> str | None:
        """Why the design cannot be used, or None: an infeasible arm always, gains predicted
        unstable unless `allow_unstable`."""
        if not self.feasible:
            return "; ".join(self.feasibility.problems)
        if not self.stable and not allow_unstable:
            return unstable_message(self)
        return None

    def table(self) -> str:
        """The design as a user reads it (`mrmgen design CONFIG`)."""
        p, c = self.prediction, self.designed.controller
        ts = c.sample_period
        head = (
            f"{self.chain.name}: {'feasible' if self.feasible else 'NOT FEASIBLE'}, predicted "
            f"{'stable' if self.stable else 'UNSTABLE'} at T_s = {ts * 1e3:g} ms (spectral radius "
            f"{p.spectral_radius:.6g}, largest stable T_s {p.largest_stable_sample_period_s * 1e3:.3g} ms = "
            f"{p.margin:.3g} x T_s){'; gains searched with the prediction' if self.searched else ''}"
        )
        perf = (
            f"  predicted for a small motion of the design human: intention error {p.intention_ratio:.3g} of the "
            f"motion, force {p.force_ratio:.3g} of a frozen robot's"
        )
        rows = [head, perf, "", f"  {'key':<32} {'source':<9} value; reason"]
        for k, g in sorted(self.gains.items()):
            v = ", ".join(f"{x:.4g}" for x in g.value) if isinstance(g.value, tuple) else f"{g.value:.4g}"
            rows.append(f"  {k:<32} {g.source:<9} [{v}]; {g.reason}")
        rows += ["", "  " + self.feasibility.summary()]
        rows += [f"  {problem}" for problem in self.feasibility.problems[1:]]
        rows += [f"  note: {note}" for note in self.feasibility.notes]
        rows += [f"  warning: {w}" for w in self.warnings]
        return "\n".join(rows)

    def as_json(self) -> dict:
        p = self.prediction.as_json()
        return {
            "robot": self.chain.name,
            "feasible": self.feasible,
            "stable": self.stable,
            "spectral_radius": p["spectral_radius"],
            "largest_stable_sample_period_s": p["largest_stable_sample_period_s"],
            "sample_period_s": self.designed.controller.sample_period,
            "margin": p["margin"],
            "searched": self.searched,
            "gains": {k: g.as_json() for k, g in sorted(self.gains.items())},
            "reasons": {k: g.reason for k, g in sorted(self.gains.items())},
            "feasibility": self.feasibility.as_json(),
            "prediction": p,
            "rule_prediction": self.rule_prediction.as_json(),
            "warnings": list(self.warnings),
        }


def unstable_message(d: ControllerDesign) -> str:
    from mrmgen.design.stability import TS_RANGE

    p = d.prediction
    c = d.designed.controller
    # every gain the file writes, the intention's rate too (eight times the design's is unstable
    # at any T_s: naming only the period and the motors sent users to the wrong key)
    given = d.written_keys()
    fixes = []
    if p.largest_stable_sample_period_s > 0:
        fixes.append(f"controller.sample_period <= {p.largest_stable_sample_period_s:.3g}")
    if given:
        fixes.append("leaving " + ", ".join(given) + " out (then designed)")
    fixes.append("larger joints[].rotor_inertia or gear_ratio (the motors' reflected inertia)")
    # not even T_s / 100 holds the gains: then a shorter period is no fix
    shortest = TS_RANGE[0] * c.sample_period
    everywhere = f", and at every sample period down to {shortest:g} s" if p.largest_stable_sample_period_s <= 0 else ""
    return (
        f"controller.sample_period = {c.sample_period:g} s: the predicted sampled loop of controller and arm is "
        f"unstable (spectral radius {p.spectral_radius:.6g} > 1 at the posture "
        f"{[round(x, 3) for x in p.worst_posture]} rad{everywhere}, docs/design.md); fix: "
        + "; ".join(fixes)
        + " (or --allow-unstable to run them anyway)"
    )


@dataclass(frozen=True)
class _GainDesign:
    """What the gains need of a chain: its robot and controller (not the simulation's sections)."""

    controller: Section  # the designed [controller] and [intention] sections
    intention: Section
    reasons: dict
    prediction: Prediction
    rule_prediction: Prediction
    searched: bool


_GAIN_MEMO: dict[tuple, _GainDesign] = {}


def design(chain: Chain, *, search: bool = True, tuned: frozenset[str] = frozenset()) -> ControllerDesign:
    """The design of `chain` (module docstring). `search`: search where the rule's gains fall
    short; `tuned`: keys whose written values `mrmgen tune` found (source "tuned"). The gains
    depend on the robot and the controller only, and are made once per process for them; the
    feasibility reads the experiment too."""
    from mrmgen.design import feasibility
    from mrmgen.dynamics.pinocchio_model import build_pinocchio
    from mrmgen.hazards import tool_warnings

    pc = build_pinocchio(chain)
    key = (chain.config_hash(), bool(search))
    if key not in _GAIN_MEMO:
        _GAIN_MEMO[key] = _gain_design(chain, pc, search)
    g = _GAIN_MEMO[key]
    sections = {**chain.sections, "controller": g.controller, "intention": g.intention}
    designed = replace(chain, sections=sections, design=_PENDING)
    gains = _gains(chain, designed, g.reasons, tuned)
    fz = feasibility.check(designed, pc)
    out = ControllerDesign(
        chain, designed, gains, fz, g.prediction, g.rule_prediction, g.searched, tuple(tool_warnings(chain))
    )
    object.__setattr__(designed, "design", out)  # the designed chain knows the design it came from
    return out


def _gain_design(chain: Chain, pc, search: bool) -> _GainDesign:
    """The rule, its prediction and, where it falls short, the search."""
    from mrmgen.checker import Checker
    from mrmgen.design import rules
    from mrmgen.design import search as gain_search
    from mrmgen.design.loop import Gains
    from mrmgen.design.stability import Analysis
    from mrmgen.design.workspace import robot_postures
    from mrmgen.soundness import check_chain

    c, it = chain.controller, chain.intention
    qs = robot_postures(chain)
    keys = rules.rule_keys(c)
    chosen = rules.rule(rules.arm_data(chain, pc, qs), c) if keys else {}
    values = {k: rules.bounded(chosen[k][0]) for k in keys}
    reasons = {f"controller.{k}": chosen[k][1] for k in keys}
    values.update(rules.derived_bounds(c, it, chain.joints))
    designed = _with(chain, values, {}, reasons)
    check_chain(Checker(chain.source), chain.joints, designed.sections)  # the chosen values as written ones
    a = Analysis(designed, qs, pc)
    rule_prediction = a.predict(Gains.of(designed))
    prediction, searched = rule_prediction, False
    free = set(keys) | ({"rate"} if "rate" not in it.written else set())
    if search and free and _short(rule_prediction):
        base = Gains.of(designed)
        s = np.sqrt(np.asarray(designed.controller.impedance_inertia, float) / rules.BASE_IMPEDANCE[0])
        im_beta = np.array([j.rotor_inertia * j.gear_ratio for j in chain.joints])
        fam = gain_search.Family(base, np.maximum(s, 1.0), free, rules.INNER_RATE_MAX * im_beta / c.sample_period)
        # the postures closest to instability at T_s and at the margin asked (not always the same)
        at_ts = [k for _, k in sorted(a.radii(base), reverse=True)]
        at_margin = [k for _, k in sorted(a.radii(base.with_(ts=gain_search.MIN_MARGIN * base.ts)), reverse=True)]
        n = gain_search.SEARCH_POSTURES
        worst = list(dict.fromkeys([0] + at_ts[:n] + at_margin[:n]))
        best = gain_search.search(a, fam, worst)
        if (best.slow, best.gain, best.rate) != (1.0, 1.0, 1.0):
            candidate = _searched(designed, fam.gains(best.slow, best.gain, best.rate), free, best)
            p = Analysis(candidate, qs, pc).predict(Gains.of(candidate))
            if (p.stable, p.margin) >= (prediction.stable, min(prediction.margin, gain_search.MIN_MARGIN)):
                designed, prediction, searched = candidate, p, True
                reasons = {f"controller.{k}": v for k, v in designed.controller.derived.items()}
                reasons.update({f"intention.{k}": v for k, v in designed.intention.derived.items()})
    return _GainDesign(designed.controller, designed.intention, reasons, prediction, rule_prediction, searched)


def _short(p) -> bool:
    """The rule's prediction falls short: unstable, a thin margin or a missed performance target."""
    from mrmgen.design.search import FORCE_TARGET, INTENTION_TARGET, MIN_MARGIN

    return not p.stable or p.margin < MIN_MARGIN or p.intention_ratio > INTENTION_TARGET or p.force_ratio > FORCE_TARGET


def _with(chain: Chain, values: dict, intention: dict, reasons: dict) -> Chain:
    """`chain` with its [controller] (and [intention]) designed values, marked designed."""
    derived = {k.split(".", 1)[1]: v for k, v in reasons.items() if k.startswith("controller.")}
    sections = dict(chain.sections)
    sections["controller"] = chain.controller.replaced(values, derived)
    if intention:
        sections["intention"] = chain.intention.replaced(intention, {"rate": reasons["intention.rate"]})
    elif chain.intention.derived:  # kept from an earlier design of the same chain
        sections["intention"] = chain.intention
    return replace(chain, sections=sections, design=_PENDING)


def _searched(designed: Chain, g, free: set[str], best) -> Chain:
    """The designed chain with the search's gains `g` for the keys in `free`."""
    from mrmgen.design import rules

    c = designed.controller
    why = (
        f"searched with the predicted loop: impedance slow-down x{best.slow:g}, K_g1 x{best.gain:g}, "
        f"intention rate x{best.rate:g} (stable to {best.robustness:g} x T_s, predicted intention error "
        f"{best.intention:.3g})"
    )
    values: dict = {}
    reasons = {f"controller.{k}": c.derived.get(k, "") for k in c.derived}
    if {"impedance_inertia", "impedance_damping"} <= free:
        values["impedance_inertia"], values["impedance_damping"] = rules.bounded(g.md), rules.bounded(g.cd)
    if "k_g1" in free:
        values["k_g1"] = rules.bounded(g.k_g1)
    if "adaptation_gain" in free:
        values["adaptation_gain"] = rules.bounded(g.lam)
    if "output_scale" in free:
        values["output_scale"] = rules.bounded(np.minimum(g.output_scale, c.weight_bound))
    for k in values:
        reasons[f"controller.{k}"] = why
    intention = {}
    if "rate" in free:
        intention["rate"] = float(f"{g.intention_rate:.6g}")
        reasons["intention.rate"] = why
    return _with(designed, values, intention, reasons)


def _gains(chain: Chain, designed: Chain, rule_reasons: dict, tuned: frozenset[str]) -> dict[str, Gain]:
    out = {}
    for section, keys in DESIGNED_KEYS.items():
        written, after = chain.sections[section], designed.sections[section]
        for k in keys:
            key = f"{section}.{k}"
            v = getattr(after, k)
            value = tuple(float(x) for x in v) if isinstance(v, tuple) else float(v)
            if k in written.written:
                src = "tuned" if key in tuned or k in tuned else "given"
                out[key] = Gain(key, value, src, "written in the configuration")
            elif k in after.derived and after.derived[k].startswith("searched"):
                out[key] = Gain(key, value, "searched", after.derived[k])
            elif key in rule_reasons:
                out[key] = Gain(key, value, "rule", rule_reasons[key])
            else:
                out[key] = Gain(key, value, "rule", "the documented default (docs/reference/configuration-keys.md)")
    return out


# ----------------------------------------------------------------------------- memo

#: marks a chain designed while its design is being made (design() sets the design itself)
_PENDING = "pending"

_MEMO: dict[str, ControllerDesign] = {}


def design_key(chain: Chain) -> str:
    """What decides a design: every section (the simulation's too: feasibility reads the
    experiment), which of its keys the file wrote (a value left out is the design's to choose,
    the same value written is the user's), and the geometry."""
    text = json.dumps(
        {
            **chain.canonical(),
            "all": {k: v.as_dict() for k, v in sorted(chain.sections.items())},
            "written": {k: sorted(v.written) for k, v in sorted(chain.sections.items())},
        },
        sort_keys=True,
        separators=(",", ":"),
    )
    return hashlib.sha256(text.encode()).hexdigest()


def remember(chain: Chain, d: ControllerDesign) -> None:
    """Keep `d` as the design of `chain` for this process (a design read back from a cache)."""
    _MEMO[design_key(chain)] = d


#: the marker of a chain whose design is being made or read (design() and a cache set it)
PENDING = _PENDING


def designed_once(chain: Chain) -> ControllerDesign:
    """`design(chain)`, computed once per process for the same chain."""
    key = design_key(chain)
    if key not in _MEMO:
        _MEMO[key] = design(chain)
    return _MEMO[key]


def ensure_designed(chain: Chain) -> Chain:
    """`chain` itself when designed, else its design's designed chain (no refusal: the callers that
    refuse an infeasible or unstable design call `design` themselves)."""
    return chain if chain.designed else designed_once(chain).designed
