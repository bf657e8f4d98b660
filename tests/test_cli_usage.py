"""The command line as a new user meets it: one spelling of the output option, quiet means
quiet, mistakes blamed on what caused them with a suggestion, interrupts without tracebacks."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time

import pytest
from conftest import EXAMPLE, ROOT, repo_env, run_cli, to_toml

from mrmgen.runtime.testdata.chains import random_config


def test_every_verb_that_writes_takes_out_and_output(tmp_path):
    for flag in ("--out", "--output", "-o"):
        target = tmp_path / f"improv6{flag}.toml"
        r = run_cli("assemble", ROOT / "examples" / "improv6.toml", flag, target)
        assert r.returncode == 0, r.stderr
        assert "[[joints]]" in target.read_text()
    r = run_cli("campaign", "--help")
    assert "-o DIR, --out DIR, --output DIR" in " ".join(r.stdout.split())


def test_a_urdf_given_as_configuration_points_to_import_urdf(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text('<?xml version="1.0"?>\n<robot name="arm"><link name="base"/></robot>\n')
    for verb in (("run", urdf, "-o", tmp_path / "out"), ("verify", urdf), ("derive", urdf)):
        r = run_cli(*verb)
        assert r.returncode == 2, r.stderr
        assert "mrmgen import-urdf" in r.stderr and "Traceback" not in r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_a_bad_set_value_is_blamed_on_the_option_not_the_file(tmp_path):
    out = tmp_path / "sim"
    r = run_cli("simulate", EXAMPLE, "-o", out, "--set", "plant.coulomb_error=-5", "--quiet")
    assert r.returncode == 2
    assert r.stderr.startswith("mrmgen: error: --set plant.coulomb_error: must be > -1")
    assert "paper_2dof.toml" not in r.stderr and not out.exists()
    r = run_cli("simulate", EXAMPLE, "-o", out, "--set", "plant.colomb_error=0.1", "--quiet")
    assert r.returncode == 2 and "--set: plant.colomb_error: did you mean plant.coulomb_error?" in r.stderr


def test_an_unknown_key_in_a_file_suggests_the_nearest(write_config):
    data = random_config(2, 0)
    data["controller"] = {"torque_limt": 1.0}
    r = run_cli("derive", write_config(to_toml(data)))
    assert r.returncode == 2
    assert "controller.torque_limt: unknown key (did you mean controller.torque_limit?" in r.stderr


def test_derive_latex_covers_every_program_in_the_papers_notation_beyond_three_joints(write_config):
    r = run_cli("derive", write_config(to_toml(random_config(7, 2))), "--latex")
    assert r.returncode == 0, r.stderr
    latex = r.stdout[r.stdout.index("LaTeX") :]
    for i in range(1, 8):
        for lhs in ("L", "f", "Z", "C", "T"):
            assert f"\n{lhs}_{{{i}}} = " in latex, (lhs, i)
        assert f"\n\\ddot q_{{{i}}} = " in latex
    assert "\\dot q_{7}" in latex and "\\tau_{c,7}" in latex
    for generated in ("qdd_", "qd_", "tau_c_", "F_tilde"):
        assert generated not in latex


@pytest.mark.slow
def test_run_quiet_prints_the_verdict_only(tmp_path):
    r = run_cli("run", EXAMPLE, "-o", tmp_path / "job", "--duration", "2", "--quiet")
    assert r.returncode == 0, r.stderr
    assert r.stdout == "accepted\n" and r.stderr == ""


def _start_campaign(out, samples: int, duration: str) -> subprocess.Popen:
    def own_group_with_default_sigint():  # as a shell's foreground job: Ctrl-C reaches the group
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        os.setpgrp()

    argv = ["campaign", str(EXAMPLE), "-o", str(out), "--samples", str(samples), "--duration", duration]
    return subprocess.Popen(
        [sys.executable, "-m", "mrmgen.cli", *argv, "--workers", "2"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=repo_env(),
        preexec_fn=own_group_with_default_sigint,
    )


@pytest.mark.slow
def test_ctrl_c_of_a_campaign_exits_130_without_dask_tracebacks(tmp_path):
    p = _start_campaign(tmp_path / "camp", 5000, "30")
    deadline = time.monotonic() + 120
    while not (tmp_path / "camp" / "parts").exists() and time.monotonic() < deadline:
        time.sleep(0.5)
    time.sleep(3)  # samples under way on both workers
    os.killpg(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err[-2000:]


@pytest.mark.slow
def test_a_busy_dashboard_port_gives_no_warning(tmp_path):
    with socket.socket() as busy:
        busy.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        busy.bind(("127.0.0.1", 8787))
        busy.listen()
        r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "camp", "--samples", "2", "--duration", "2", "--workers", "1")
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
