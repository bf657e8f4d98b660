"""The main job works end to end, as the README promises (the API tour: test_docs.py)."""

from __future__ import annotations

import json

import pytest
from conftest import EXAMPLE, run_cli

import mrmgen


@pytest.mark.slow
def test_run_does_the_whole_job(tmp_path):
    out = tmp_path / "job"
    r = run_cli("run", EXAMPLE, "-o", out, "--duration", "3")  # not --quiet: that prints the verdict only
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip().splitlines()[-1] == "accepted"  # simulate's verdict ends the job
    for stage in ("[1/5] derive", "[2/5] generate", "[3/5] build", "[4/5] verify", "[5/5] simulate"):
        assert stage in r.stdout
    assert (out / "generated" / "libpaper_2dof.a").exists()
    m = json.loads((out / "simulation" / "metrics.json").read_text())
    # the closed loop of [5/5] is the scenario's: the Python reference controller in the same
    # scenario gives the same numbers (the two controllers agree to ~1e-10)
    want = mrmgen.simulate(EXAMPLE, controller="python", duration=3)
    for key in (
        "rms_intention_error_m",
        "rms_force_start_n",
        "rms_force_end_n",
        "max_abs_torque_nm",
        "rms_joint_error_rad",
    ):
        assert m[key] > 0 and m[key] == pytest.approx(want[key], rel=1e-6), key
        assert f"{key:<26} {m[key]:.4g}" in r.stdout
    assert m["status_errors"] == 0 and m["duration_s"] == pytest.approx(3.0)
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


@pytest.mark.slow
def test_api_run_returns_each_stage(tmp_path):
    log: list[str] = []
    result = mrmgen.run(EXAMPLE, tmp_path / "job", duration=0.05, log=log.append)
    assert [line[:5] for line in log if line.startswith("[")] == ["[1/5]", "[2/5]", "[3/5]", "[4/5]", "[5/5]"]
    assert result.ok and result.library.is_file() and result.folder.path == tmp_path / "job" / "generated"
    assert result.metrics is not None and result.metrics["duration_s"] == pytest.approx(0.05)
    assert json.loads((tmp_path / "job" / "simulation" / "metrics.json").read_text()) == result.metrics


@pytest.mark.slow
def test_verify_takes_a_generated_folder(tmp_path, write_config):
    from conftest import base_config

    folder = tmp_path / "gen"
    assert run_cli("generate", EXAMPLE, "-o", folder).returncode == 0
    r = run_cli("verify", folder, "--config", EXAMPLE, "--samples", "3")
    assert r.returncode == 0, r.stderr
    assert "paper_2dof_idc" in r.stdout and "all functions agree" in r.stdout
    report = mrmgen.verify(folder, config=EXAMPLE, samples=3)
    model = [row for row in report.rows if not row.function.startswith("ctrl_step")]
    assert report.ok and len(model) == 8 and all(row.samples == 3 for row in model)
    assert len(report.rows) == 12  # and the controller's tau, q_d, x_hd and status, step by step

    other = write_config(base_config())  # a folder is checked against its own configuration only
    for args, words in (
        ([folder], "needs --config"),
        ([folder, "--config", other], "another configuration"),
        ([tmp_path, "--config", EXAMPLE], "not a generated folder"),
    ):
        r = run_cli("verify", *args)
        assert r.returncode == 2 and words in r.stderr and "Traceback" not in r.stderr, r.stderr


@pytest.mark.parametrize(
    "verb, positional",
    [
        ("derive", "config"),
        ("generate", "config"),
        ("build", "folder"),
        ("verify", "CONFIG|FOLDER"),
        ("target-test", "config"),
        ("import-urdf", "urdf"),
        ("simulate", "config"),
        ("run", "config"),
    ],
)
def test_every_help_names_its_arguments_and_defaults(verb, positional, capsys):
    from mrmgen.cli import main

    with pytest.raises(SystemExit) as exc:
        main([verb, "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    section = text.split("positional arguments:\n")[1].split("\noptions:")[0]
    name, _, description = section.strip().partition(" ")
    assert name == positional and description.strip(), text  # named, with a description
    if verb != "derive":  # every verb but derive has an option with a default
        assert "(default:" in text
    assert "-o" not in text or "-o DIR, --out DIR, --output DIR" in text or "--out CONFIG.toml" in text
