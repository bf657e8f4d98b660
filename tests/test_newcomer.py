"""What a newcomer met in the first hour: a configuration without a tool point, the names its
warnings and advice use, and import-urdf's note on a value given on its command line."""

from __future__ import annotations

import math
from dataclasses import replace

from conftest import EXAMPLE, robot_file, run_cli

from mrmgen.config import load
from mrmgen.hazards import PATH_SINGULAR_VALUE_M, tool_warnings
from mrmgen.runtime.simulation.verdict import _causes


def test_a_file_without_tool_is_refused_naming_the_file_and_key(tmp_path):
    text = EXAMPLE.read_text()
    start = text.index("[tool]")
    cfg = tmp_path / "notool.toml"
    cfg.write_text(text[:start] + text[text.index("\n\n", start) :])
    r = run_cli("simulate", cfg, "-o", tmp_path / "sim")
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert r.stderr.startswith(f"mrmgen: error: {cfg}: tool: missing section [tool]"), r.stderr
    assert not (tmp_path / "sim").exists()  # refused before anything was written


def test_the_tool_warning_names_the_key_as_the_file_writes_it():
    [said] = tool_warnings(replace(load(EXAMPLE), tool_xyz=(0.0, 0.0, 0.0)))
    assert said.startswith("tool.origin_xyz: the tool point lies 0 mm from the axis") and "tool_xyz" not in said


def _intention_failed(sigma: float) -> list[dict]:
    m = {
        "torque_rate_limited_fraction": 0.0,
        "rms_intention_motion_m": 0.1,
        "intended_path_min_singular_value_m": sigma,
        "status_counts": {},
    }
    return _causes(["intention"], m, {"intention": {"floor": math.nan}})


def test_an_intention_failure_near_a_singularity_names_the_geometry_not_the_estimator():
    """A tool point on the last joint's axis (smallest singular value 0 along the path) failed
    the intention criterion with advice to change the estimator's keys, which cannot help."""
    [near] = _intention_failed(0.0)
    assert near["keys"][0] == "tool.origin_xyz" and "singularity" in near["cause"]
    assert not any(k.startswith("intention.") for k in near["keys"])
    [away] = _intention_failed(10 * PATH_SINGULAR_VALUE_M)
    assert away["keys"][0] == "intention.rate"


def test_a_gear_ratio_given_is_not_marked_default(tmp_path):
    """`--gear-ratio 100` equals the placeholder value, but the user chose it: the file says so."""
    urdf = robot_file("panda_description/urdf/panda.urdf")
    out = tmp_path / "panda.toml"
    args = ("--base", "panda_link0", "--tip", "panda_hand", "--tool", "0", "0", "0.1034", "--rotor-inertia", "1e-4")
    r = run_cli("import-urdf", urdf, *args, "--gear-ratio", "100", "-o", out)
    assert r.returncode == 0, r.stderr
    ratios = [line for line in out.read_text().splitlines() if line.startswith("gear_ratio")]
    assert len(ratios) == 7 and all(line.endswith("# not in a URDF: given") for line in ratios), ratios
    r = run_cli("import-urdf", urdf, *args)  # left out: estimated from the URDF's limits, and said so
    assert r.returncode == 0 and "# estimated from the URDF <limit velocity" in r.stdout, r.stderr


def test_a_campaign_shorter_than_the_motion_ramp_says_not_judged(tmp_path):
    """The README's campaign ran 1 s against the 2 s ramp: "0 of 4 accepted" beside every
    criterion at 100 %. Now it warns before the run and counts the samples apart."""
    from mrmgen import campaign
    from mrmgen.runtime.campaign.report import table

    said: list[str] = []
    kw = {"workers": 1, "processes": False, "progress": False, "say": said.append}
    vary = ["human.ramp_time=0.2,5"]  # one sample judged over the 1 s, the others not
    s = campaign(EXAMPLE, tmp_path / "c", 4, seed=2, duration=1.0, vary=vary, **kw)
    ramps = [b["value"] for b in s["by_key"]["human.ramp_time"] for _ in range(b["samples"])]
    assert s["samples_finished"] == 4 and s["samples_judged"] == len(ramps) and ramps == [0.2] * len(ramps)
    assert 0 < s["not_judged"] < 4 and s["not_judged"] == 4 - len(ramps)
    assert said == [
        f"warning: --duration 1 s is shorter than the motion ramp (human.ramp_time, 5 s) the criteria need: "
        f"{s['not_judged']} of 4 samples are not judged"
    ]
    first = table(s).splitlines()[0]
    assert f"{s['not_judged']} not judged" in first and f"{s['accepted']} accepted" in first

    said.clear()
    s = campaign(EXAMPLE, tmp_path / "none", 2, duration=1.0, **kw)  # the ramp of the example: 2 s
    assert s["not_judged"] == 2 and s["accepted"] == 0 and s["acceptance_rate"] is None
    assert all(rate is None for rate in s["criteria"].values()) and s["criteria"]  # not "100 %" each
    assert said and "no sample is judged" in said[0]
    assert "| intention | - |" in table(s)


def test_run_takes_seed_and_set_as_simulate_does_and_both_quiet_print_the_verdict_only(tmp_path):
    """run had neither --seed nor --set, and simulate --quiet printed every metric."""
    import json

    same = ("--duration", "2.5", "--seed", "7", "--set", "human.stiffness=300", "--quiet")
    ran = run_cli("run", EXAMPLE, "-o", tmp_path / "job", *same)
    sim = run_cli("simulate", EXAMPLE, "-o", tmp_path / "sim", *same)
    for r in (ran, sim):
        assert r.returncode == 0 and r.stdout.splitlines() == ["accepted"], r.stdout + r.stderr
    a = json.loads((tmp_path / "job" / "simulation" / "metrics.json").read_text())
    b = json.loads((tmp_path / "sim" / "metrics.json").read_text())
    assert a["seed"] == 7 and a == b  # the same plant draw, the same human, the same controller
    default = run_cli("simulate", EXAMPLE, "-o", tmp_path / "default", "--duration", "2.5", "--quiet")
    assert default.returncode == 0, default.stderr
    c = json.loads((tmp_path / "default" / "metrics.json").read_text())
    assert c["seed"] == 0 and c["force_ratio_end"] != a["force_ratio_end"]  # the options changed the run


def test_run_refuses_a_set_value_naming_the_option(tmp_path):
    r = run_cli("run", EXAMPLE, "-o", tmp_path / "job", "--set", "human.stiffness=-1")
    assert r.returncode == 2 and r.stderr.startswith("mrmgen: error: --set human.stiffness:"), r.stderr
    assert not (tmp_path / "job").exists()
