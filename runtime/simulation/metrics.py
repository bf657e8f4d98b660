"""The closed loop's metrics (the keys of docs/verdicts.md and the ratios behind them); the acceptance
criteria and the verdict are in `verdict.py`."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mrmgen.hazards import path_mismatch_warning, singularity_warning, substeps_warning
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.simulation.verdict import (  # noqa: F401 (the thresholds, read from here too)
    ACCEPT_FORCE_RATIO,
    ACCEPT_INTENTION_RATIO,
    ACCEPT_SATURATION_FRACTION,
    ACCEPT_TORQUE_NEED_RATIO,
    CRITERIA,
    acceptance,
    run_diagnostics,
)

if TYPE_CHECKING:
    from mrmgen.runtime.simulation.simulate import Trajectory


def _rms(v) -> float:
    """rms over time of the Euclidean norm of each row (of the value, for 1-d)."""
    v = np.asarray(v, float)
    v = v.reshape(len(v), -1)
    return float(math.sqrt(np.mean(np.sum(v * v, axis=1)))) if len(v) else float("nan")


def metrics(tr: Trajectory) -> dict:
    """The metrics.json keys of docs/verdicts.md plus the reference quantities behind the acceptance ratios."""
    chain, t = tr.chain, tr.t
    T = tr.settings["duration_s"]
    third, first5, last5 = t >= T / 3, t < T / 5, t >= 4 * T / 5
    gh = chain.human.stiffness
    limits = np.array(chain.controller.torque_limit, float)
    motion = _rms((tr.x_hd - tr.x0)[third])
    e_int = _rms((tr.x_hat - tr.x_hd)[third])
    frozen = _rms((gh * (tr.x_hd - tr.x0))[last5])
    f_end = _rms(tr.force[last5])
    max_tau = np.max(np.abs(tr.tau), axis=0)
    at_limit = np.abs(tr.tau) >= limits * (1 - 1e-9)  # the clamp of step 9 puts it exactly there
    bad = np.flatnonzero(tr.status != 0)
    err = tr.q_d - tr.q
    nominal = ReferenceModel(chain)
    need = torque_need(tr, nominal)
    with np.errstate(divide="ignore", invalid="ignore"):
        need_ratio = np.where(need > 0, max_tau / need, np.where(max_tau > 0, np.inf, 0.0))
    m = {
        # the keys docs/verdicts.md lists first
        "rms_intention_error_m": e_int,
        "rms_force_start_n": _rms(tr.force[first5]),
        "rms_force_end_n": f_end,
        "max_abs_torque_nm": float(np.max(max_tau)),
        "rms_joint_error_rad": _rms(err),
        # references and ratios of the acceptance
        "rms_intention_motion_m": motion,
        "intention_error_ratio": e_int / motion if motion > 0 else float("nan"),
        "rms_frozen_force_end_n": frozen,
        "force_ratio_end": f_end / frozen if frozen > 0 else float("nan"),
        "max_abs_torque_per_joint_nm": max_tau.tolist(),
        "torque_limit_nm": limits.tolist(),
        "torque_saturation_fraction": float(np.mean(np.any(at_limit, axis=1))) if len(t) else 0.0,
        "torque_saturation_fraction_per_joint": np.mean(at_limit, axis=0).tolist(),
        "rms_joint_error_per_joint_rad": np.sqrt(np.mean(err**2, axis=0)).tolist(),
        "rms_tool_error_m": _rms((tr.x_hd - tr.x)[third]),
        "status_errors": int(len(bad)),
        "first_status_error_s": float(t[bad[0]]) if len(bad) else None,
        "rms_torque_nm": _rms(tr.tau),
        "torque_need_nm": need.tolist(),
        "torque_need_ratio": float(np.max(need_ratio)),
        "torque_need_ratio_per_joint": need_ratio.tolist(),
        "rms_impedance_error_z": _rms(tr.z) if tr.z is not None else None,
        # |fk_nominal(q) - x|: the floor of the intention error from the controller's kinematics
        "rms_kinematic_model_error_m": _rms(nominal.fk_many(tr.q[third][::10]) - tr.x[third][::10]),
    }
    m.update(tr.settings)  # no wall time: the same run writes the same metrics.json
    m.update(run_diagnostics(tr, m))
    m["acceptance"] = acceptance(m)
    m["warnings"] = run_warnings(m)
    return m


def warm_up() -> None:
    """Imports what the metrics need and the loop does not (Pinocchio, 0.08 s): called in a thread
    while the compiled loop runs, which holds no GIL, so a rerun does not wait for it after."""
    import mrmgen.dynamics.pinocchio_model  # noqa: F401


def torque_need(tr: Trajectory, nominal: ReferenceModel, every: int = 10) -> np.ndarray:
    """Per joint, the peak over the run of the motor-side torque the task needs, from the nominal
    model (docs/verdicts.md): the links' load of the human's intended motion q_H at the logged q,
    M(q) qdd_H + c(q, qd_H) + g(q) (Pinocchio), and the human's torque J^T f, both through the gear
    (J^T f on the motor side itself on the "motor" path, docs/safety.md), plus the rotor's
    I_m beta |qdd_H| and the nominal friction |f(qd_H)| of eq. (4); every `every`-th sample."""
    chain, ts = tr.chain, tr.settings["sample_period_s"]
    if len(tr.t) < 3:
        return np.zeros(chain.n)
    qd_h = np.gradient(tr.q_h, ts, axis=0)
    qdd_h = np.gradient(qd_h, ts, axis=0)
    k = slice(None, None, every)
    q, f, qd_h, qdd_h = tr.q[k], tr.force[k], qd_h[k], qdd_h[k]
    from mrmgen.dynamics.pinocchio_model import build_pinocchio, rnea  # imported during the loop: warm_up()

    pc = build_pinocchio(chain)
    links = np.abs([rnea(pc, *row) for row in zip(q, qd_h, qdd_h)]) / nominal.beta
    human = np.abs(np.einsum("mjn,mj->mn", nominal.jacobian_many(q), f))  # J^T f, every sample at once
    if chain.plant.interaction_path == "link":  # the links take it: the motor feels it through the gear
        human = human / nominal.beta
    rotor = nominal.im * nominal.beta * np.abs(qdd_h)
    return np.max(links + human + rotor + np.abs(nominal.friction(None, qd_h)), axis=0)


def run_warnings(m: dict) -> list[str]:
    """The hazards a run shows (docs/safety.md): the interaction paths differ; the intended path
    passes near a singularity; the plant's RK4 step is too long for it."""
    found = [
        path_mismatch_warning(m["controller_interaction_path"], m["plant_interaction_path"]),
        singularity_warning(m["intended_path_min_singular_value_m"]),
        substeps_warning(m["substeps"], m.get("substeps_needed", 0)),
    ]
    return [w for w in found if w]
