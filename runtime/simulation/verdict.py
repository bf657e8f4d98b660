"""The acceptance criteria of a closed loop and a verdict a user can act on (docs/verdicts.md).

Per criterion: its value, threshold, margin and the time it first failed; for the run: the counts
of each status code, the fraction of time at the torque limit and the controller's own
kinematic-model floor. The verdict line names each failing criterion, its likely cause and the
keys that change it. A run shorter than the human's motion ramp is not judged.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

# the thresholds live below every stage, where the design stage reads them too
from mrmgen.acceptance import (
    ACCEPT_FORCE_RATIO,
    ACCEPT_INTENTION_RATIO,
    ACCEPT_SATURATION_FRACTION,
    ACCEPT_TORQUE_NEED_RATIO,
    OSCILLATION_FRACTION,
)
from mrmgen.hazards import PATH_SINGULAR_VALUE_M
from mrmgen.status import NODE_STATUS, STATUS

if TYPE_CHECKING:
    from mrmgen.runtime.simulation.simulate import Trajectory


class Criterion(NamedTuple):
    name: str
    metric: str
    threshold: float
    doc: str


#: Each holds when the metric is below its threshold (status errors: at most 0).
CRITERIA = (
    Criterion("intention", "intention_error_ratio", ACCEPT_INTENTION_RATIO, "intention error / motion"),
    Criterion("force", "force_ratio_end", ACCEPT_FORCE_RATIO, "force at the end / a frozen robot's"),
    Criterion(
        "saturation", "torque_saturation_fraction", ACCEPT_SATURATION_FRACTION, "fraction of time at the torque limit"
    ),
    Criterion("torque", "torque_need_ratio", ACCEPT_TORQUE_NEED_RATIO, "peak torque / what the task needs"),
    Criterion("status", "status_errors", 0, "controller status errors"),
)

# ----------------------------------------------------------------------------- causes and keys

_UNSTABLE = (
    "the loop oscillates (the command changes at controller.torque_rate_limit for {:.3g} % of the periods)",
    (
        "controller.sample_period",
        "controller.impedance_inertia",
        "controller.impedance_damping",
        "controller.k_g1",
    ),
)
_CAUSES = {
    "saturation": (
        "the torque the law asks for exceeds controller.torque_limit",
        ("controller.torque_limit", "controller.impedance_stiffness", "human.amplitude"),
    ),
    "force": (
        "the robot yields to the human too little or too late",
        (
            "controller.impedance_damping",
            "controller.impedance_stiffness",
            "controller.impedance_inertia",
            "intention.rate",
        ),
    ),
    "torque": (
        "the command is far beyond what gravity, the human and friction need: the loop lurches or fights itself",
        ("controller.k_g1", "controller.output_scale", "controller.torque_rate_limit", "controller.impedance_inertia"),
    ),
    "intention": (
        "the intention estimate lags or misses the human's motion",
        ("intention.rate", "intention.velocity_width", "intention.force_width", "intention.position_width"),
    ),
}
_STATUS_CAUSES = {
    "IMPLAUSIBLE_INPUT": (
        "force or joint-speed readings beyond the plausibility bounds",
        ("controller.force_limit", "controller.joint_speed_limit"),
    ),
    "NONFINITE_INPUT": ("non-finite sensor readings", ("plant",)),
    "NONFINITE_INTERNAL": (
        "the controller's state became non-finite",
        ("controller.sample_period", "controller.adaptation_gain"),
    ),
    "BAD_INIT": ("the controller could not start from the initial position", ("simulation.initial_position",)),
    "BUS_TIMEOUT": (
        "a node's messages stopped arriving for longer than the bus timeout, and it stopped",
        ("bus.timeout_s", "bus.loss", "bus.latency_s"),
    ),
    "UPSTREAM_FAULT": ("a node stopped the modules that depend on it", ("bus.loss", "bus.timeout_s")),
}
#: The intention error of a path through a singularity is the arm's, not the estimator's: there
#: the inverse kinematics cannot follow the estimate (a tool point on the last joint's axis, the
#: usual one, makes that joint's column of J zero everywhere).
_SINGULAR = (
    "the human's intended path passes near a singularity (smallest singular value of J along it {:.3g} m): "
    "the arm cannot follow the estimate there",
    ("tool.origin_xyz", "simulation.initial_position", "human.amplitude"),
)
#: The plant key behind the controller's kinematic-model floor (the true axes differ from the model's).
FLOOR_KEY = "plant.axis_misalignment_deg"
_NO_MOTION = "human.amplitude"  # an intention ratio of no motion is undefined


# ----------------------------------------------------------------------------- from the trajectory


def _first(t: np.ndarray, hit: np.ndarray) -> float | None:
    idx = np.flatnonzero(hit)
    return float(t[idx[0]]) if len(idx) else None


#: the window over which the share of rate-limited periods marks the oscillation's onset (s)
ONSET_WINDOW_S = 0.5


def _onset(t: np.ndarray, rate_limited: np.ndarray, ts: float) -> float | None:
    """When the loop started to oscillate: the first window of ONSET_WINDOW_S in which more than
    OSCILLATION_FRACTION of the periods had the command at its rate limit (None: never)."""
    n = max(1, int(round(ONSET_WINDOW_S / ts)))
    if len(rate_limited) < n:
        return None
    share = np.convolve(rate_limited.astype(float), np.ones(n) / n, mode="valid")
    return _first(t[: len(share)], share > OSCILLATION_FRACTION)


def run_diagnostics(tr: Trajectory, m: dict) -> dict:
    """What the verdict needs from the trajectory besides the metrics: the status counts, the time
    at the torque rate limit, the kinematic floor, the motion ramp, and per criterion the first
    sample at which its instantaneous quantity exceeded what the criterion allows (within the
    window the criterion is measured over; docs/verdicts.md)."""
    t, T = tr.t, tr.settings["duration_s"]
    third, last5 = t >= T / 3, t >= 4 * T / 5
    limits = np.array(tr.chain.controller.torque_limit, float)
    motion, frozen = m["rms_intention_motion_m"], m["rms_frozen_force_end_n"]
    floor_m = m["rms_kinematic_model_error_m"]
    floor_ratio = floor_m / motion if motion > 0 else math.nan
    floored = math.isfinite(floor_ratio) and floor_ratio >= ACCEPT_INTENTION_RATIO
    e = np.linalg.norm(tr.x_hat - tr.x_hd, axis=1)
    allowed_e = ACCEPT_INTENTION_RATIO * motion + (floor_m if floored else 0.0)
    names = NODE_STATUS if tr.chain.controller.layout == "modules" else STATUS  # the nodes' two more
    codes = np.bincount(np.clip(tr.status, 0, None), minlength=max(names.values()) + 1)
    need = np.array(m["torque_need_nm"], float)
    step = np.array(tr.chain.controller.torque_rate_limit, float) * tr.settings["sample_period_s"]
    rate_limited = np.any(np.abs(np.diff(tr.tau, axis=0)) >= step * (1 - 1e-6), axis=1)
    at_limit = np.abs(tr.tau) >= limits * (1 - 1e-9)
    out = {"predicted_unstable": tr.settings["predicted_unstable"]} if "predicted_unstable" in tr.settings else {}
    return out | {
        "oscillation_onset_s": _onset(t, rate_limited, tr.settings["sample_period_s"]),
        # per joint (by name, in the chain's order): its share of the run at its limit, and when
        # it first was (None: never)
        "torque_saturation_by_joint": {j.name: float(np.mean(at_limit[:, i])) for i, j in enumerate(tr.chain.joints)},
        "torque_saturation_first_s_by_joint": {
            j.name: _first(t, at_limit[:, i]) for i, j in enumerate(tr.chain.joints)
        },
        "torque_limit_nm": limits.tolist(),
        "status_counts": {name: int(codes[c]) for name, c in names.items()},
        "torque_rate_limited_fraction": float(np.mean(rate_limited)) if len(rate_limited) else 0.0,
        "kinematic_floor_ratio": floor_ratio,
        "motion_ramp_s": float(tr.chain.human.ramp_time),
        "first_exceeded_s": {
            "intention": _first(t, third & (e > allowed_e)),
            "force": _first(t, last5 & (np.linalg.norm(tr.force, axis=1) > ACCEPT_FORCE_RATIO * frozen)),
            "saturation": _first(t, np.any(np.abs(tr.tau) >= limits * (1 - 1e-9), axis=1)),
            "torque": _first(t, np.any(np.abs(tr.tau) > ACCEPT_TORQUE_NEED_RATIO * need, axis=1)),
            "status": _first(t, tr.status != 0),
        },
    }


# ----------------------------------------------------------------------------- the verdict


def _fmt(value: float, digits: int = 3) -> str:
    return f"{value:.{digits}g}" if math.isfinite(value) else "undefined"


def _criterion(c: Criterion, m: dict) -> dict:
    value = float(m[c.metric])
    entry: dict = {"metric": c.metric, "threshold": c.threshold, "relation": "<=" if c.name == "status" else "<"}
    if c.name == "intention":
        entry.update(_intention_against_floor(value, m["kinematic_floor_ratio"], c.threshold))
        value = entry["value"]
    ok = bool(value <= c.threshold) if c.name == "status" else bool(value < c.threshold)
    entry["value"] = value
    entry["passed"] = ok
    entry["margin"] = c.threshold - value if math.isfinite(value) else None
    entry["relative_margin"] = (1.0 - value / c.threshold) if c.threshold > 0 and math.isfinite(value) else None
    entry["first_failed_s"] = None if ok else m["first_exceeded_s"][c.name]
    return entry


def _intention_against_floor(raw: float, floor: float, threshold: float) -> dict:
    """The intention ratio as measured (`raw_value`), the controller's kinematic-model floor
    (`floor`) and the value judged (`value`, docs/verdicts.md): the raw ratio, or, when the floor
    alone reaches the threshold (no controller could meet it), the excess beyond the floor.
    `can_fail` is false when that excess is 0 because the floor is at least the whole measured
    error: the run then does not test the estimate at all."""
    beyond = math.isfinite(floor) and floor >= threshold
    judged = max(0.0, raw - floor) if beyond else raw
    return {
        "raw_value": raw,
        "floor": floor,
        "value": judged,
        "measured_against": "kinematic_floor" if beyond else "motion",
        "can_fail": not (beyond and raw <= floor),
    }


def _failure_text(c: Criterion, e: dict, m: dict) -> str:
    if c.name == "status":
        counts = ", ".join(f"{k} {v}" for k, v in m["status_counts"].items() if k != "OK" and v)
        text = f"{int(e['value'])} controller status errors ({counts})"
    elif e.get("measured_against") == "kinematic_floor":
        text = (
            f"intention error beyond the kinematic floor {_fmt(e['value'])} of the motion, must be < {c.threshold:g} "
            f"(error {_fmt(e['raw_value'], 4)}, floor {_fmt(e['floor'], 4)})"
        )
    else:
        text = f"{c.doc} {_fmt(e['value'])}, must be < {c.threshold:g}"
    if e["first_failed_s"] is not None:
        text += f", from t = {e['first_failed_s']:.3g} s"
    return text


def floor_sentence(e: dict) -> str:
    """What the verdict adds about the intention criterion when the floor decides how it is
    judged (empty when it does not)."""
    if e.get("measured_against") != "kinematic_floor":
        return ""
    said = (
        f"intention judged beyond the controller's kinematic-model floor: error {_fmt(e['raw_value'], 4)} of the "
        f"motion, floor {_fmt(e['floor'], 4)} (from {FLOOR_KEY}), judged {_fmt(e['value'], 4)}"
    )
    if not e["can_fail"]:
        said += (
            "; the floor is at least the whole error, so the intention criterion could not fail in this run "
            f"and does not test the estimate (lower {FLOOR_KEY} to test it)"
        )
    return said


def intention_summary(e: dict) -> str:
    """The intention criterion's raw ratio, floor and judged value side by side, for the terminal
    (the line after `intention_error_ratio`)."""
    against = "floor" if e["measured_against"] == "kinematic_floor" else "motion"
    text = (
        f"raw {_fmt(e['raw_value'], 4)}, kinematic floor {_fmt(e['floor'], 4)}, judged {_fmt(e['value'], 4)} "
        f"{e['relation']} {e['threshold']:g} (against the {against})"
    )
    return text + ("; cannot fail in this run" if not e["can_fail"] else "")


def _causes(failed: list[str], m: dict, criteria: dict) -> list[dict]:
    """The likely cause of each failure and the keys to change (docs/verdicts.md)."""
    rate_limited = m["torque_rate_limited_fraction"]
    out: list[dict] = []
    pred = m.get("predicted_unstable")
    if failed and pred:  # gains run against the design's prediction: the run shows that instability
        where = [round(x, 3) for x in pred["worst_posture_rad"]]
        oscillating = rate_limited > OSCILLATION_FRACTION
        seen = _UNSTABLE[0].format(100 * rate_limited) if oscillating else "the loop is unstable"
        cause = (
            f"{seen}: the design predicts it for these gains (spectral radius "
            f"{pred['spectral_radius']:.6g} > 1 at the posture {where} rad; docs/design.md), and they were run anyway"
        )
        return [{"criteria": failed, "cause": cause, "keys": list(pred["keys"])}]
    if failed and rate_limited > OSCILLATION_FRACTION:  # one cause behind every failure then
        onset, sat = m.get("oscillation_onset_s"), criteria["saturation"]["first_failed_s"]
        if "saturation" in failed and sat is not None and onset is not None and sat < onset:
            # a joint at its limit before the loop oscillated: short of torque, the rest follows
            short = _saturation_cause(m, onset)
            short["criteria"] = failed
            return [short]
        out.append({"criteria": failed, "cause": _UNSTABLE[0].format(100 * rate_limited), "keys": list(_UNSTABLE[1])})
        return out
    for name in failed:
        if name == "status":
            for code, count in m["status_counts"].items():
                if code != "OK" and count and code in _STATUS_CAUSES:
                    cause, keys = _STATUS_CAUSES[code]
                    out.append({"criteria": [name], "cause": cause, "keys": list(keys)})
        elif name == "saturation" and any(m.get("torque_saturation_by_joint", {}).values()):
            out.append(_saturation_cause(m))
        elif name == "intention" and not m["rms_intention_motion_m"] > 0:
            out.append({"criteria": [name], "cause": "the human's intended motion is zero", "keys": [_NO_MOTION]})
        elif name == "intention" and m.get("intended_path_min_singular_value_m", math.inf) < PATH_SINGULAR_VALUE_M:
            sigma = m["intended_path_min_singular_value_m"]
            out.append({"criteria": [name], "cause": _SINGULAR[0].format(sigma), "keys": list(_SINGULAR[1])})
        else:
            cause, keys = _CAUSES[name]
            floor_ratio = criteria["intention"]["floor"]
            if name == "intention" and math.isfinite(floor_ratio) and floor_ratio >= ACCEPT_INTENTION_RATIO / 2:
                keys = (*keys, FLOOR_KEY)  # the floor is a large part of the error
            out.append({"criteria": [name], "cause": cause, "keys": list(keys)})
    return out


#: a joint whose task needs more than this share of its limit is short of torque, not the law excessive
NEED_SHARE = 0.8


def _saturation_cause(m: dict, onset: float | None = None) -> dict:
    """The joint longest at its torque limit, from when, and why: it hit the limit before the loop
    oscillated (`onset`: short of torque, the oscillation follows), the task itself needs that
    much there (the limit is short: raise it, or ask less of the arm), or the law asks for more
    than the task needs (it overshoots: soften the impedance or the gains)."""
    share = m["torque_saturation_by_joint"]
    names = list(share)
    i = max(range(len(names)), key=lambda k: share[names[k]])
    name, lim = names[i], float(m["torque_limit_nm"][i])
    need = float(m["torque_need_nm"][i]) if i < len(m["torque_need_nm"]) else math.nan
    first = m["torque_saturation_first_s_by_joint"][name]
    where = f"joint {name} is at its torque limit {lim:.3g} N m for {100 * share[name]:.3g} % of the run"
    if first is not None:
        where += f" from t = {first:.3g} s"
    others = [k for k in names if k != name and share[k] > 0]
    if others:
        where += f" (also at theirs: {', '.join(others)})"
    short = (f"controller.torque_limit[{i}]", f"joints[{i}].gear_ratio", "human.amplitude")
    if onset is not None:
        cause = f"{where}, before the loop oscillated (from t = {onset:.3g} s): the arm is short of torque"
        keys = short
    elif math.isfinite(need) and need >= NEED_SHARE * lim:
        cause = f"{where}, and the task needs {need:.3g} N m there (gravity, the human's force and friction)"
        keys = short
    else:
        cause = f"{where}, while the task needs {_fmt(need)} N m there: the law asks for more than the task does"
        keys = ("controller.impedance_stiffness", "controller.k_g1", f"controller.torque_limit[{i}]")
    return {"criteria": ["saturation"], "cause": cause, "keys": list(keys)}


def acceptance(m: dict) -> dict:
    """Each criterion (value, threshold, margin, first failure), `passed`, `judged` and the
    one-line `verdict`; `m` holds the metrics and `run_diagnostics`' entries."""
    out: dict = {"criteria": {}}
    failed, texts = [], []
    for c in CRITERIA:
        e = _criterion(c, m)
        out["criteria"][c.name] = e
        out[c.name] = e["passed"]
        if not e["passed"]:
            failed.append(c.name)
            texts.append(_failure_text(c, e, m))
    ramp, duration = m["motion_ramp_s"], m["duration_s"]
    out["judged"] = duration >= ramp
    out["causes"] = _causes(failed, m, out["criteria"])
    out["passed"] = out["judged"] and not failed
    if not out["judged"]:
        out["verdict"] = (
            f"not judged: the criteria need a run of at least the {ramp:g} s motion ramp (human.ramp_time), "
            f"this run is {duration:g} s; run longer (--duration)"
        )
    elif not failed:
        said = floor_sentence(out["criteria"]["intention"])
        out["verdict"] = "accepted" + (f" ({said})" if said else "")
    else:
        why = "; ".join(f"likely {c['cause']}: change {', '.join(c['keys'])}" for c in out["causes"])
        out["verdict"] = "not accepted: " + "; ".join(texts) + (f"; {why}" if why else "")
    if "bus" in m:  # the module layout: the verdict names the bus it ran over
        out["verdict"] += f" [{bus_summary(m['bus'])}]"
    return out


def bus_summary(bus: dict) -> str:
    """One line on the bus of a module-layout run: what it was, what it lost."""
    text = (
        f"modules over {bus['kind']}: latency {1e3 * bus['latency_s']:g} ms, jitter {1e3 * bus['jitter_s']:g} ms, "
        f"loss {100 * bus['loss']:g} %, drift {bus['drift_ppm']:g} ppm; {bus['messages_lost']} of "
        f"{bus['messages_sent']} messages lost, {bus['timeouts']} nodes timed out"
    )
    if bus["first_timeout_s"] is not None:
        text += f" (first at t = {bus['first_timeout_s']:.3g} s)"
    return text


def json_safe(x):
    """Strict JSON: NaN and infinities become null, numpy scalars Python numbers."""
    if isinstance(x, dict):
        return {str(k): json_safe(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [json_safe(v) for v in x]
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x
