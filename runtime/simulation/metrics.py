"""The closed loop's metrics and acceptance criteria (INTERFACE.md keys and the ratios behind them)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mrmgen.runtime.reference import ReferenceModel

if TYPE_CHECKING:
    from mrmgen.runtime.simulation.simulate import Trajectory

#: Acceptance of the bundled example; not loosened per run.
ACCEPT_INTENTION_RATIO = 0.10  # rms |x_hd_hat - x_Hd| / rms |x_Hd - x_Hd(0)|, after the first third
ACCEPT_FORCE_RATIO = 0.30  # rms |f| / rms |G_H (x_Hd - x(0))|, over the last fifth


def _rms(v) -> float:
    """rms over time of the Euclidean norm of each row (of the value, for 1-d)."""
    v = np.asarray(v, float)
    v = v.reshape(len(v), -1)
    return float(math.sqrt(np.mean(np.sum(v * v, axis=1)))) if len(v) else float("nan")


def metrics(tr: Trajectory) -> dict:
    """INTERFACE.md keys plus the reference quantities behind the acceptance ratios."""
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
    bad = np.flatnonzero(tr.status != 0)
    err = tr.q_d - tr.q
    nominal = ReferenceModel(chain)
    m = {
        # INTERFACE.md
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
        "rms_joint_error_per_joint_rad": np.sqrt(np.mean(err**2, axis=0)).tolist(),
        "rms_tool_error_m": _rms((tr.x_hd - tr.x)[third]),
        "status_errors": int(len(bad)),
        "first_status_error_s": float(t[bad[0]]) if len(bad) else None,
        "rms_torque_nm": _rms(tr.tau),
        "rms_impedance_error_z": _rms(tr.z) if tr.z is not None else None,
        # |fk_nominal(q) - x|: the floor of the intention error from the controller's kinematics
        "rms_kinematic_model_error_m": _rms(np.array([nominal.fk(q) for q in tr.q[third][::10]]) - tr.x[third][::10]),
    }
    m["acceptance"] = {
        "intention_error_ratio_below": ACCEPT_INTENTION_RATIO,
        "force_ratio_end_below": ACCEPT_FORCE_RATIO,
        "intention": bool(m["intention_error_ratio"] < ACCEPT_INTENTION_RATIO),
        "force": bool(m["force_ratio_end"] < ACCEPT_FORCE_RATIO),
        "torque": bool(np.all(max_tau <= limits * (1 + 1e-12))),
        "status": m["status_errors"] == 0,
    }
    m["acceptance"]["passed"] = all(m["acceptance"][k] for k in ("intention", "force", "torque", "status"))
    m.update(tr.settings)  # no wall time: the same run writes the same metrics.json
    return m
