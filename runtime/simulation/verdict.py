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

from mrmgen.status import NODE_STATUS, STATUS

if TYPE_CHECKING:
    from mrmgen.runtime.simulation.simulate import Trajectory

#: Acceptance of the bundled example; not loosened per run.
ACCEPT_INTENTION_RATIO = 0.10  # rms |x_hd_hat - x_Hd| / rms |x_Hd - x_Hd(0)|, after the first third
ACCEPT_FORCE_RATIO = 0.30  # rms |f| / rms |G_H (x_Hd - x(0))|, over the last fifth
#: Fraction of the samples with some joint's command at its torque limit: a controller that leans
#: on the limit has no authority left (the paper's torques stay within about a fifth of it).
ACCEPT_SATURATION_FRACTION = 0.01
#: Fraction of the periods in which some joint's command changes by its full torque_rate_limit
#: step: a loop that oscillates rides the rate limit (a random 7-joint arm unstable at 1 ms: 0.25,
#: at 2.8 Hz), a stable one hardly touches it (the bundled example 0, stable 3-7 joint arms 0.001).
OSCILLATION_FRACTION = 0.05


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
#: The plant key behind the controller's kinematic-model floor (the true axes differ from the model's).
FLOOR_KEY = "plant.axis_misalignment_deg"
_NO_MOTION = "human.amplitude"  # an intention ratio of no motion is undefined


# ----------------------------------------------------------------------------- from the trajectory


def _first(t: np.ndarray, hit: np.ndarray) -> float | None:
    idx = np.flatnonzero(hit)
    return float(t[idx[0]]) if len(idx) else None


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
    step = np.array(tr.chain.controller.torque_rate_limit, float) * tr.settings["sample_period_s"]
    rate_limited = np.any(np.abs(np.diff(tr.tau, axis=0)) >= step * (1 - 1e-6), axis=1)
    return {
        "status_counts": {name: int(codes[c]) for name, c in names.items()},
        "torque_rate_limited_fraction": float(np.mean(rate_limited)) if len(rate_limited) else 0.0,
        "kinematic_floor_ratio": floor_ratio,
        "motion_ramp_s": float(tr.chain.human.ramp_time),
        "first_exceeded_s": {
            "intention": _first(t, third & (e > allowed_e)),
            "force": _first(t, last5 & (np.linalg.norm(tr.force, axis=1) > ACCEPT_FORCE_RATIO * frozen)),
            "saturation": _first(t, np.any(np.abs(tr.tau) >= limits * (1 - 1e-9), axis=1)),
            "status": _first(t, tr.status != 0),
        },
    }


# ----------------------------------------------------------------------------- the verdict


def _fmt(value: float) -> str:
    return f"{value:.3g}" if math.isfinite(value) else "undefined"


def _criterion(c: Criterion, m: dict) -> dict:
    value = float(m[c.metric])
    entry: dict = {"metric": c.metric, "threshold": c.threshold, "relation": "<=" if c.name == "status" else "<"}
    if c.name == "intention":
        floor_ratio = m["kinematic_floor_ratio"]
        entry["kinematic_floor_ratio"] = floor_ratio
        if math.isfinite(floor_ratio) and floor_ratio >= c.threshold:  # unreachable for any controller
            entry["measured_against"] = "kinematic_floor"
            entry["unmeasured_value"] = value
            value = max(0.0, value - floor_ratio)  # the error the floor does not explain
        else:
            entry["measured_against"] = "motion"
    ok = bool(value <= c.threshold) if c.name == "status" else bool(value < c.threshold)
    entry["value"] = value
    entry["passed"] = ok
    entry["margin"] = c.threshold - value if math.isfinite(value) else None
    entry["relative_margin"] = (1.0 - value / c.threshold) if c.threshold > 0 and math.isfinite(value) else None
    entry["first_failed_s"] = None if ok else m["first_exceeded_s"][c.name]
    return entry


def _failure_text(c: Criterion, e: dict, m: dict) -> str:
    if c.name == "status":
        counts = ", ".join(f"{k} {v}" for k, v in m["status_counts"].items() if k != "OK" and v)
        text = f"{int(e['value'])} controller status errors ({counts})"
    elif e.get("measured_against") == "kinematic_floor":
        text = (
            f"intention error beyond the kinematic floor {_fmt(e['value'])} of the motion, must be < {c.threshold:g} "
            f"(error {_fmt(e['unmeasured_value'])}, floor {_fmt(e['kinematic_floor_ratio'])})"
        )
    else:
        text = f"{c.doc} {_fmt(e['value'])}, must be < {c.threshold:g}"
    if e["first_failed_s"] is not None:
        text += f", from t = {e['first_failed_s']:.3g} s"
    return text


def _causes(failed: list[str], m: dict, criteria: dict) -> list[dict]:
    """The likely cause of each failure and the keys to change (docs/verdicts.md)."""
    rate_limited = m["torque_rate_limited_fraction"]
    out: list[dict] = []
    if failed and rate_limited > OSCILLATION_FRACTION:  # one cause behind every failure then
        out.append({"criteria": failed, "cause": _UNSTABLE[0].format(100 * rate_limited), "keys": list(_UNSTABLE[1])})
        return out
    for name in failed:
        if name == "status":
            for code, count in m["status_counts"].items():
                if code != "OK" and count and code in _STATUS_CAUSES:
                    cause, keys = _STATUS_CAUSES[code]
                    out.append({"criteria": [name], "cause": cause, "keys": list(keys)})
        elif name == "intention" and not m["rms_intention_motion_m"] > 0:
            out.append({"criteria": [name], "cause": "the human's intended motion is zero", "keys": [_NO_MOTION]})
        else:
            cause, keys = _CAUSES[name]
            floor_ratio = criteria["intention"]["kinematic_floor_ratio"]
            if name == "intention" and math.isfinite(floor_ratio) and floor_ratio >= ACCEPT_INTENTION_RATIO / 2:
                keys = (*keys, FLOOR_KEY)  # the floor is a large part of the error
            out.append({"criteria": [name], "cause": cause, "keys": list(keys)})
    return out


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
        floor = out["criteria"]["intention"]
        out["verdict"] = "accepted"
        if floor["measured_against"] == "kinematic_floor":
            out["verdict"] += (
                f" (intention measured beyond the controller's kinematic-model floor, "
                f"{_fmt(floor['kinematic_floor_ratio'])} of the motion, from {FLOOR_KEY})"
            )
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
