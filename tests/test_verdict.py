"""The verdict a user can act on (docs/verdicts.md): per criterion its value, threshold, margin and
first failure; the status counts; the kinematic-model floor; the likely cause and the keys to
change; short runs not judged; metrics.json strict JSON."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import EXAMPLE, run_cli, strict_load

from mrmgen.config import load, with_overrides
from mrmgen.overrides import as_overrides
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run, simulate
from mrmgen.runtime.simulation.verdict import (
    ACCEPT_FORCE_RATIO,
    ACCEPT_INTENTION_RATIO,
    ACCEPT_TORQUE_NEED_RATIO,
    FLOOR_KEY,
    OSCILLATION_FRACTION,
    acceptance,
    intention_summary,
)
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.status import STATUS


def _metrics(**given) -> dict:
    """The entries acceptance() reads, of a run that meets every criterion; `given` changes some."""
    m = {
        "intention_error_ratio": 0.05,
        "force_ratio_end": 0.1,
        "torque_saturation_fraction": 0.0,
        "torque_need_ratio": 1.2,
        "status_errors": 0,
        "rms_intention_motion_m": 0.1,
        "kinematic_floor_ratio": 0.02,
        "torque_rate_limited_fraction": 0.0,
        "status_counts": dict.fromkeys(STATUS, 0),
        "motion_ramp_s": 2.0,
        "duration_s": 30.0,
        "first_exceeded_s": {"intention": 11.0, "force": 25.0, "saturation": 0.5, "torque": 0.6, "status": 3.0},
    }
    m.update(given)
    return m


def test_a_run_within_the_criteria_is_accepted_with_its_margins():
    a = acceptance(_metrics())
    assert a["passed"] and a["judged"] and a["verdict"] == "accepted"
    i = a["criteria"]["intention"]
    assert i["margin"] == pytest.approx(ACCEPT_INTENTION_RATIO - 0.05)
    assert i["relative_margin"] == pytest.approx(0.5)
    assert a["criteria"]["force"]["relative_margin"] == pytest.approx(1 - 0.1 / ACCEPT_FORCE_RATIO)
    assert all(c["first_failed_s"] is None for c in a["criteria"].values())  # nothing failed
    assert a["causes"] == []


def test_saturation_without_oscillation_names_the_torque_limit():
    a = acceptance(_metrics(torque_saturation_fraction=0.2))
    assert not a["passed"] and not a["saturation"] and a["force"]
    assert a["criteria"]["saturation"]["first_failed_s"] == 0.5
    assert a["verdict"].startswith("not accepted: fraction of time at the torque limit 0.2, must be < 0.01")
    assert "from t = 0.5 s" in a["verdict"] and "controller.torque_limit" in a["verdict"]
    assert a["causes"][0]["criteria"] == ["saturation"]


def _saturated(share: dict, need: list, limit: list, first: dict, **given) -> dict:
    return _metrics(
        torque_saturation_fraction=max(share.values()),
        torque_saturation_by_joint=share,
        torque_saturation_first_s_by_joint=first,
        torque_need_nm=need,
        torque_limit_nm=limit,
        **given,
    )


def test_saturation_names_the_joint_and_whether_the_task_or_the_law_asks_too_much():
    share, first = {"shoulder": 0.0, "elbow": 0.2}, {"shoulder": None, "elbow": 1.5}
    short = acceptance(_saturated(share, [0.5, 0.9], [2.0, 1.0], first))
    cause = short["causes"][0]
    assert "joint elbow is at its torque limit 1 N m for 20 % of the run from t = 1.5 s" in cause["cause"]
    assert "the task needs 0.9 N m there" in cause["cause"]
    assert cause["keys"] == ["controller.torque_limit[1]", "joints[1].gear_ratio", "human.amplitude"]
    law = acceptance(_saturated(share, [0.5, 0.2], [2.0, 1.0], first))["causes"][0]
    assert "the law asks for more than the task does" in law["cause"]
    assert law["keys"][0] == "controller.impedance_stiffness" and "controller.torque_limit[1]" in law["keys"]


def test_a_joint_at_its_limit_before_the_loop_oscillated_is_short_of_torque():
    """The paper's arm with its elbow limited to 0.012 N m, which the design refuses (run() does
    not ask it): the elbow saturates from 0.28 s, the loop oscillates from 0.8 s; the verdict
    names the elbow's limit, not the sample period (measured: status errors, the intention 6 times
    the motion: all of it follows)."""
    chain = with_overrides(load(EXAMPLE), {"controller": {"torque_limit": [2.0, 0.012]}})
    m = metrics(run(chain, controller="c", duration=10.0, seed=0))
    a = m["acceptance"]
    assert not a["passed"] and m["torque_rate_limited_fraction"] > OSCILLATION_FRACTION
    assert a["criteria"]["saturation"]["first_failed_s"] < m["oscillation_onset_s"]
    assert len(a["causes"]) == 1 and set(a["causes"][0]["criteria"]) == {c for c in a["criteria"] if not a[c]}
    assert "joint elbow is at its torque limit 0.012 N m" in a["verdict"] and "short of torque" in a["verdict"]
    assert "controller.torque_limit[1]" in a["verdict"] and "controller.sample_period" not in a["verdict"]


TORQUE_KEYS = [
    "controller.k_g1",
    "controller.output_scale",
    "controller.torque_rate_limit",
    "controller.impedance_inertia",
]


def test_a_command_far_beyond_the_need_names_the_gains():
    a = acceptance(_metrics(torque_need_ratio=8.0))
    assert not a["passed"] and not a["torque"] and a["saturation"]
    assert a["criteria"]["torque"]["threshold"] == ACCEPT_TORQUE_NEED_RATIO
    assert a["criteria"]["torque"]["first_failed_s"] == 0.6
    assert a["verdict"].startswith("not accepted: peak torque / what the task needs 8, must be < 5, from t = 0.6 s")
    assert a["causes"] == [{"criteria": ["torque"], "cause": a["causes"][0]["cause"], "keys": TORQUE_KEYS}]
    assert acceptance(_metrics(torque_need_ratio=4.9))["passed"]


def test_the_torque_need_of_an_arm_holding_still_is_its_weight_through_the_gear():
    """With no human (G_H = C_H = 0, no intended motion) the need is gravity through the gear:
    for the two-link arm in a vertical plane, g_1 = g0 (m1 c1 cos q1 + m2 (l1 cos q1 + c2 cos q12)),
    g_2 = g0 m2 c2 cos q12, written out here (the nominal links: the payload is not in the model)."""
    chain = load(EXAMPLE.with_name("paper_2dof_uncertain.toml"))
    still = {"human": {"stiffness": 0.0, "damping": 0.0, "amplitude": 0.0}}
    chain = with_overrides(chain, still)
    tr = run(chain, controller="c", duration=2.0, seed=0)
    m = metrics(tr)
    j1, j2 = chain.joints
    g0, l1 = 9.81, j2.origin_xyz[0]
    q = tr.q[::10]
    c1, c12 = np.cos(q[:, 0]), np.cos(q[:, 0] + q[:, 1])
    g1 = g0 * (j1.link.mass * j1.link.com[0] * c1 + j2.link.mass * (l1 * c1 + j2.link.com[0] * c12))
    g2 = g0 * j2.link.mass * j2.link.com[0] * c12
    want = [np.max(np.abs(g1)) / j1.gear_ratio, np.max(np.abs(g2)) / j2.gear_ratio]
    assert np.allclose(m["torque_need_nm"], want, rtol=1e-6)
    assert m["torque_need_ratio"] == pytest.approx(max(np.array(m["max_abs_torque_per_joint_nm"]) / want))


def test_an_oscillating_loop_is_one_cause_with_the_sample_period_named():
    counts = {**dict.fromkeys(STATUS, 0), "IMPLAUSIBLE_INPUT": 40}
    m = _metrics(
        torque_saturation_fraction=0.2,
        force_ratio_end=2.0,
        status_errors=40,
        status_counts=counts,
        torque_rate_limited_fraction=2 * OSCILLATION_FRACTION,
    )
    a = acceptance(m)
    assert len(a["causes"]) == 1 and a["causes"][0]["criteria"] == ["force", "saturation", "status"]
    assert a["causes"][0]["keys"][0] == "controller.sample_period"
    assert "40 controller status errors (IMPLAUSIBLE_INPUT 40)" in a["verdict"]
    assert "the loop oscillates" in a["verdict"] and "\n" not in a["verdict"]


def test_implausible_readings_of_a_stable_loop_name_the_plausibility_bounds():
    counts = {**dict.fromkeys(STATUS, 0), "IMPLAUSIBLE_INPUT": 3}
    a = acceptance(_metrics(status_errors=3, status_counts=counts))
    assert a["causes"] == [
        {
            "criteria": ["status"],
            "cause": "force or joint-speed readings beyond the plausibility bounds",
            "keys": ["controller.force_limit", "controller.joint_speed_limit"],
        }
    ]


def test_an_intention_criterion_the_floor_makes_unreachable_is_measured_beyond_the_floor():
    # the floor alone, 0.14 of the motion, is above the 0.10 threshold: the error beyond it counts
    a = acceptance(_metrics(intention_error_ratio=0.156, kinematic_floor_ratio=0.143))
    i = a["criteria"]["intention"]
    assert i["measured_against"] == "kinematic_floor" and i["raw_value"] == 0.156 and i["floor"] == 0.143
    assert i["value"] == pytest.approx(0.013) and i["passed"] and a["passed"] and i["can_fail"]
    assert a["verdict"] == (
        "accepted (intention judged beyond the controller's kinematic-model floor: error 0.156 of the motion, "
        f"floor 0.143 (from {FLOOR_KEY}), judged 0.013)"
    )
    # and beyond the floor by more than the threshold: not accepted, said against the floor
    a = acceptance(_metrics(intention_error_ratio=0.3, kinematic_floor_ratio=0.143))
    assert not a["passed"] and "beyond the kinematic floor 0.157 of the motion" in a["verdict"]
    assert "(error 0.3, floor 0.143)" in a["verdict"] and a["criteria"]["intention"]["can_fail"]
    assert FLOOR_KEY in a["causes"][0]["keys"]


def test_a_floor_above_the_whole_error_is_reported_as_a_criterion_that_cannot_fail():
    """A Panda's numbers: the floor 0.1303 exceeds the measured 0.1299, so the judged excess is 0;
    the raw value, the floor and the judged value stay side by side, and the verdict says that the
    run does not test the estimate."""
    a = acceptance(_metrics(intention_error_ratio=0.1299, kinematic_floor_ratio=0.1303))
    i = a["criteria"]["intention"]
    assert (i["raw_value"], i["floor"], i["value"]) == (0.1299, 0.1303, 0.0)
    assert i["can_fail"] is False and i["passed"] and a["passed"]
    assert "error 0.1299 of the motion, floor 0.1303" in a["verdict"] and "judged 0" in a["verdict"]
    assert "could not fail in this run" in a["verdict"] and f"lower {FLOOR_KEY}" in a["verdict"]
    line = intention_summary(i)
    assert line == "raw 0.1299, kinematic floor 0.1303, judged 0 < 0.1 (against the floor); cannot fail in this run"
    # below the threshold the floor is reported and nothing is subtracted: the criterion can fail
    i = acceptance(_metrics(intention_error_ratio=0.05, kinematic_floor_ratio=0.06))["criteria"]["intention"]
    assert (i["raw_value"], i["floor"], i["value"], i["can_fail"]) == (0.05, 0.06, 0.05, True)
    assert intention_summary(i) == "raw 0.05, kinematic floor 0.06, judged 0.05 < 0.1 (against the motion)"


def test_a_reachable_intention_criterion_is_not_loosened_by_the_floor():
    a = acceptance(_metrics(intention_error_ratio=0.12, kinematic_floor_ratio=0.09))
    assert a["criteria"]["intention"]["measured_against"] == "motion" and not a["intention"]
    assert a["criteria"]["intention"]["value"] == 0.12 and not a["passed"]
    assert FLOOR_KEY in a["causes"][0]["keys"]  # the floor is most of it: named with the estimator's keys


def test_a_run_shorter_than_the_motion_ramp_is_not_judged():
    a = acceptance(_metrics(duration_s=1.5, torque_saturation_fraction=0.5))
    assert not a["judged"] and not a["passed"]
    assert a["verdict"] == (
        "not judged: the criteria need a run of at least the 2 s motion ramp (human.ramp_time), "
        "this run is 1.5 s; run longer (--duration)"
    )


# the paper's 2-joint gains, written out: on a heavy 7-joint arm at 1 ms they are unstable (docs/design.md)
PAPER_GAINS = {
    "controller.impedance_inertia": 0.05,
    "controller.impedance_damping": 2.0,
    "controller.impedance_stiffness": 10.0,
    "controller.k_g1": 1.0,
    "controller.adaptation_gain": 5.0,
    "controller.output_scale": 0.05,
    "controller.weight_bound": 2.0,
    "controller.torque_rate_limit": 200.0,
}


def test_an_unstable_seven_joint_arm_is_told_when_and_what_to_change(tmp_path):
    """A random 7-joint arm at 1 ms with the paper's gains written out, which the design predicts
    unstable, oscillates from about 4 s into the run (measured: at the torque limit 0.13 of the
    time, the command at its rate limit in 15 % of the periods); the verdict says so, and that the
    design predicted it."""
    out = tmp_path / "sim"
    chain = with_overrides(random_chain(7, 0), as_overrides(PAPER_GAINS))
    m = simulate(chain, out, controller="c", duration=10.0, progress=False, figures=False)
    data = strict_load((out / "metrics.json").read_text())
    a = data["acceptance"]
    assert a["verdict"] == m["acceptance"]["verdict"] and not a["passed"] and a["judged"]
    sat = a["criteria"]["saturation"]
    assert sat["value"] == data["torque_saturation_fraction"] > 0.1 and sat["margin"] < 0
    assert 1.0 < sat["first_failed_s"] < 8.0
    assert sum(data["status_counts"].values()) == 10000
    assert data["status_counts"]["IMPLAUSIBLE_INPUT"] == data["status_errors"] > 0
    assert data["torque_rate_limited_fraction"] > OSCILLATION_FRACTION
    assert data["kinematic_floor_ratio"] == pytest.approx(
        data["rms_kinematic_model_error_m"] / data["rms_intention_motion_m"]
    )
    assert data["oscillation_onset_s"] < sat["first_failed_s"]  # it oscillated first: not short of torque
    assert "the loop oscillates" in a["verdict"] and "controller.sample_period" in a["verdict"]
    assert "the design predicts it for these gains" in a["verdict"]
    assert data["predicted_unstable"]["spectral_radius"] > 1


def test_the_bundled_example_keeps_its_keys_and_is_accepted_with_margins(tmp_path):
    out = tmp_path / "sim"
    simulate(load(EXAMPLE), out, controller="c", duration=6.0, progress=False, figures=False)
    data = strict_load((out / "metrics.json").read_text())
    for key in ("rms_intention_error_m", "rms_force_start_n", "rms_force_end_n", "max_abs_torque_nm"):
        assert isinstance(data[key], float)
    assert data["acceptance"]["verdict"] == "accepted"
    assert data["torque_rate_limited_fraction"] == 0.0 and data["status_counts"]["OK"] == 6000
    assert all(c["relative_margin"] > 0.2 for n, c in data["acceptance"]["criteria"].items() if n != "status")
    i = data["acceptance"]["criteria"]["intention"]  # raw, floor and judged side by side
    assert i["raw_value"] == data["intention_error_ratio"] == i["value"] and i["can_fail"] is True
    assert i["floor"] == data["kinematic_floor_ratio"] < i["threshold"]


def test_cli_prints_the_raw_intention_ratio_beside_its_floor_and_judged_value(tmp_path):
    r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "sim", "--duration", "3", "--controller", "c")
    lines = r.stdout.splitlines()
    k = next(i for i, line in enumerate(lines) if line.split()[:1] == ["intention_error_ratio"])
    data = strict_load((tmp_path / "sim" / "metrics.json").read_text())
    assert lines[k + 1].strip() == intention_summary(data["acceptance"]["criteria"]["intention"])


def test_cli_a_short_run_says_it_needs_a_longer_one(tmp_path):
    out = tmp_path / "sim"
    r = run_cli("simulate", EXAMPLE, "--out", out, "--duration", "0.5", "--quiet", "--controller", "python")
    assert r.returncode == 1, r.stdout + r.stderr  # simulate exits 0 only when the criteria hold
    assert r.stdout.strip().splitlines()[-1].startswith("not judged: the criteria need a run of at least the 2 s")
    assert strict_load((out / "metrics.json").read_text())["acceptance"]["judged"] is False


def test_metrics_json_has_null_for_an_undefined_ratio(tmp_path):
    """No intended motion: the design refuses the experiment (exit 1, naming human.amplitude);
    simulated anyway (the runtime's simulate refuses nothing), the intention ratio is 0/0 and
    metrics.json says null, not NaN."""
    from mrmgen.runtime.simulation.simulate import simulate

    cfg = tmp_path / "still.toml"
    cfg.write_text(EXAMPLE.read_text() + "\n[human]\namplitude = 0.0\n")
    out = tmp_path / "sim"
    r = run_cli("simulate", cfg, "--out", out, "--duration", "2", "--quiet", "--controller", "c")
    assert r.returncode == 1 and "human.amplitude" in r.stderr and "Traceback" not in r.stderr, r.stderr
    simulate(cfg, out, controller="c", duration=2.0, progress=False, figures=False)
    data = strict_load((out / "metrics.json").read_text())
    assert data["intention_error_ratio"] is None and data["acceptance"]["criteria"]["intention"]["value"] is None
    assert "human.amplitude" in data["acceptance"]["verdict"]


def test_campaign_rows_carry_the_breakdown():
    from mrmgen.runtime.campaign.sample import metric_columns

    counts = {**dict.fromkeys(STATUS, 0), "OK": 10}
    m = _metrics(warnings=["paths differ", "near a singularity"], status_counts=counts)
    m["acceptance"] = acceptance(m)
    row = metric_columns(m)
    assert row["status.OK"] == 10 and row["status.IMPLAUSIBLE_INPUT"] == 0
    assert row["warnings"] == "paths differ\nnear a singularity"
    assert row["margin.intention"] == pytest.approx(0.5) and math.isnan(row["margin.status"])
    assert row["first_exceeded_s.force"] == 25.0
    assert row["verdict.intention"] is True and row["accepted"] is True
    assert "verdict.judged" not in row  # only the criteria are verdict columns
