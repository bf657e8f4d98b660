"""The verdict a user can act on (docs/verdicts.md): per criterion its value, threshold, margin and
first failure; the status counts; the kinematic-model floor; the likely cause and the keys to
change; short runs not judged; metrics.json strict JSON."""

from __future__ import annotations

import math

import pytest
from conftest import EXAMPLE, run_cli, strict_load

from mrmgen.config import load, with_overrides
from mrmgen.overrides import as_overrides
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.runtime.simulation.verdict import (
    ACCEPT_FORCE_RATIO,
    ACCEPT_INTENTION_RATIO,
    FLOOR_KEY,
    OSCILLATION_FRACTION,
    acceptance,
)
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.status import STATUS


def _metrics(**given) -> dict:
    """The entries acceptance() reads, of a run that meets every criterion; `given` changes some."""
    m = {
        "intention_error_ratio": 0.05,
        "force_ratio_end": 0.1,
        "torque_saturation_fraction": 0.0,
        "status_errors": 0,
        "rms_intention_motion_m": 0.1,
        "kinematic_floor_ratio": 0.02,
        "torque_rate_limited_fraction": 0.0,
        "status_counts": dict.fromkeys(STATUS, 0),
        "motion_ramp_s": 2.0,
        "duration_s": 30.0,
        "first_exceeded_s": {"intention": 11.0, "force": 25.0, "saturation": 0.5, "status": 3.0},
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
    assert i["measured_against"] == "kinematic_floor" and i["unmeasured_value"] == 0.156
    assert i["value"] == pytest.approx(0.013) and i["passed"] and a["passed"]
    assert a["verdict"].startswith("accepted (intention measured beyond the controller's kinematic-model floor")
    assert FLOOR_KEY in a["verdict"]
    # and beyond the floor by more than the threshold: not accepted, said against the floor
    a = acceptance(_metrics(intention_error_ratio=0.3, kinematic_floor_ratio=0.143))
    assert not a["passed"] and "beyond the kinematic floor 0.157 of the motion" in a["verdict"]
    assert FLOOR_KEY in a["causes"][0]["keys"]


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


# the paper's 2-joint gains, written out: on a heavy 7-joint arm at 1 ms they are unstable (docs/stability.md)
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
    """A random 7-joint arm at 1 ms with the paper's gains written out oscillates from about 4 s
    into the run (measured: at the torque limit 0.18 of the time, the command at its rate limit in
    25 % of the periods)."""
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
    assert "the loop oscillates" in a["verdict"] and "controller.sample_period" in a["verdict"]


def test_the_bundled_example_keeps_its_keys_and_is_accepted_with_margins(tmp_path):
    out = tmp_path / "sim"
    simulate(load(EXAMPLE), out, controller="c", duration=6.0, progress=False, figures=False)
    data = strict_load((out / "metrics.json").read_text())
    for key in ("rms_intention_error_m", "rms_force_start_n", "rms_force_end_n", "max_abs_torque_nm"):
        assert isinstance(data[key], float)
    assert data["acceptance"]["verdict"] == "accepted"
    assert data["torque_rate_limited_fraction"] == 0.0 and data["status_counts"]["OK"] == 6000
    assert all(c["relative_margin"] > 0.2 for n, c in data["acceptance"]["criteria"].items() if n != "status")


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
