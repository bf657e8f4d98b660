"""The main job and the API tour work end to end, as the README promises."""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import EXAMPLE, ROOT, run_cli


def test_run_does_the_whole_job(tmp_path):
    out = tmp_path / "job"
    r = run_cli("run", EXAMPLE, "-o", out, "--duration", "3", "--quiet")
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip().splitlines()[-1] == "accepted"  # simulate's verdict ends the job
    for stage in ("[1/5] derive", "[2/5] generate", "[3/5] build", "[4/5] verify", "[5/5] simulate"):
        assert stage in r.stdout
    assert (out / "generated" / "libpaper_2dof.a").exists()
    m = json.loads((out / "simulation" / "metrics.json").read_text())
    for key in (
        "rms_intention_error_m",
        "rms_force_start_n",
        "rms_force_end_n",
        "max_abs_torque_nm",
        "rms_joint_error_rad",
    ):
        assert key in m
    assert len(list((out / "simulation").glob("*.png"))) >= 6


def test_keys_lists_every_optional_key():
    r = run_cli("keys")
    assert r.returncode == 0
    for key in (
        "controller.sample_period",
        "intention.rate",
        "human.stiffness",
        "plant.ripple_amplitude",
        "model.sign_epsilon",
    ):
        assert f"`{key}`" in r.stdout


def test_api_tour_runs():
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "api_tour.py")], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "5 s closed loop" in r.stdout and "MISMATCH" not in r.stdout
    assert "paper_2dof_idc" in r.stdout


def test_simulate_rejects_unusable_arguments_with_exit_2(tmp_path):
    for args, words in (
        (["--duration", "-1"], "positive"),
        (["--duration", "0.001"], "5 sample periods"),
        (["--seed", "-3"], ">= 0"),
    ):
        r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "sim", "--quiet", *args)
        assert r.returncode == 2, r.stderr
        assert words in r.stderr and "Traceback" not in r.stderr
        assert not (tmp_path / "sim").exists()


def test_build_refuses_a_folder_that_was_not_generated(tmp_path):
    r = run_cli("build", tmp_path)
    assert r.returncode == 2 and "not a generated folder" in r.stderr and "Traceback" not in r.stderr
