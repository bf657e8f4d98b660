"""mrmgen campaign on small LocalClusters: rows and columns, resume without recomputation,
refusal of a foreign folder, a killed worker with nothing lost or duplicated, and a stored sample
reproduced by its printed `mrmgen simulate` command."""

from __future__ import annotations

import json
import os
import shlex
import shutil
import signal
import threading
import time

import pandas as pd
import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.cli import main
from mrmgen.runtime.campaign.runner import campaign
from mrmgen.runtime.campaign.spec import draw, parse_vary

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

VARY = [
    "plant.coulomb_error=-0.5:1.0",
    "human.stiffness=100:400",
    "controller.impedance_stiffness=10,15",
]
INTERFACE_KEYS = ("rms_intention_error_m", "rms_force_start_n", "rms_force_end_n", "max_abs_torque_nm")


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    """A finished 4-sample campaign (threads of this process: light on CPU)."""
    out = tmp_path_factory.mktemp("camp") / "c"
    summary = campaign(EXAMPLE, out, 4, seed=5, duration=0.3, vary=VARY, workers=2, processes=False, progress=False)
    return out, summary


def test_rows_and_columns(done):
    out, summary = done
    df = pd.read_parquet(out / "results.parquet")
    assert list(df["index"]) == [0, 1, 2, 3]
    varies = [parse_vary(v) for v in VARY]
    for _, row in df.iterrows():
        seed, values = draw(varies, 5, int(row["index"]))
        assert row["seed"] == seed
        for k, v in values.items():
            assert row[k] == v
    assert df["plant.coulomb_error"].between(-0.5, 1.0).all() and df["human.stiffness"].between(100, 400).all()
    for col in (*INTERFACE_KEYS, "accepted", "verdict.intention", "verdict.force", "status.OK", "wall_s", "diverged"):
        assert col in df.columns, col
    assert (df["status.OK"] == round(0.3 / 1e-3)).all()
    assert summary["samples_finished"] == 4 and summary["computed_this_run"] == 4
    assert summary["accepted"] == int(df["accepted"].sum())
    assert sorted(summary["by_key"]) == sorted(v.split("=")[0] for v in VARY)
    assert json.loads((out / "summary.json").read_text())["samples_finished"] == 4
    assert {p.name for p in (out / "figures").iterdir()} >= {"intention_vs_force.png"}
    # one compiled controller per distinct controller configuration, not per sample
    distinct = df["controller.impedance_stiffness"].nunique()
    assert len(list((out / "build").iterdir())) == distinct


def test_resume_computes_only_what_is_missing(done, tmp_path):
    out, _ = done
    before = pd.read_parquet(out / "results.parquet")
    stamps = {p.name: p.stat().st_mtime_ns for p in (out / "parts").iterdir()}
    summary = campaign(EXAMPLE, out, 6, seed=5, duration=0.3, vary=VARY, workers=1, processes=False, progress=False)
    assert summary["computed_this_run"] == 2 and summary["samples_finished"] == 6
    after = pd.read_parquet(out / "results.parquet")
    pd.testing.assert_frame_equal(after.iloc[:4].reset_index(drop=True), before, check_like=True)
    assert all((out / "parts" / k).stat().st_mtime_ns == v for k, v in stamps.items())
    again = campaign(EXAMPLE, out, 6, seed=5, duration=0.3, vary=VARY, workers=1, processes=False, progress=False)
    assert again["computed_this_run"] == 0


def test_a_foreign_folder_is_refused(done, tmp_path):
    out, _ = done
    before = sorted(p.name for p in out.rglob("*"))
    for extra in (
        ["--vary", "plant.coulomb_error=-0.4:1.0", "--vary", VARY[1], "--vary", VARY[2], "--seed", "5"],
        ["--vary", VARY[0], "--vary", VARY[1], "--vary", VARY[2], "--seed", "6"],
    ):
        r = run_cli("campaign", EXAMPLE, "-o", out, "--samples", "4", "--duration", "0.3", *extra)
        assert r.returncode == 2 and "another campaign" in r.stderr and "Traceback" not in r.stderr, r.stderr
    other = tmp_path / "other.toml"
    other.write_text(EXAMPLE.read_text().replace("initial_position = [0.3, 1.2]", "initial_position = [0.3, 1.1]"))
    args = ["--vary", VARY[0], "--vary", VARY[1], "--vary", VARY[2], "--seed", "5"]
    r = run_cli("campaign", other, "-o", out, "--samples", "4", "--duration", "0.3", *args)
    assert r.returncode == 2 and "configuration_hash" in r.stderr
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("mine")
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "busy", "--samples", "1", "--duration", "0.3")
    assert r.returncode == 2 and "not a campaign folder" in r.stderr
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "new", "--samples", "1", "--vary", "plant.nope=0:1")
    assert r.returncode == 2 and "plant.nope" in r.stderr and not (tmp_path / "new").exists()
    assert sorted(p.name for p in out.rglob("*")) == before
    r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "sim", "--set", "plant.nope=1")
    assert r.returncode == 2 and "plant.nope" in r.stderr and not (tmp_path / "sim").exists()
    r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "sim", "--set", "plant.coulomb_error=-2")
    assert r.returncode == 2 and "plant.coulomb_error" in r.stderr and "Traceback" not in r.stderr


def test_reproduce_a_stored_sample_by_its_command(done, tmp_path, monkeypatch):
    out, summary = done
    entry = summary["worst"]["intention_error_ratio"][0]
    argv = shlex.split(entry["command"])
    assert argv[:2] == ["mrmgen", "simulate"]
    argv = argv[1:]
    argv[argv.index("--out") + 1] = str(tmp_path / "again")
    row = pd.read_parquet(out / "results.parquet").set_index("index").loc[entry["index"]]
    assert main([*argv, "--quiet"]) == (0 if row["accepted"] else 1)  # simulate's verdict, as stored
    m = json.loads((tmp_path / "again" / "metrics.json").read_text())
    compared = 0
    for k, v in m.items():
        if isinstance(v, float):
            assert abs(v - row[k]) <= 1e-12 * max(1.0, abs(v)), k
            compared += 1
    assert compared > 15


def test_a_killed_worker_loses_nothing(tmp_path):
    """Two worker processes; one is killed (SIGKILL) while it runs a sample: the scheduler retries
    it elsewhere, every sample is stored exactly once."""
    from dask.distributed import Client, LocalCluster

    out = tmp_path / "c"
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    killed: list[int] = []
    try:
        with Client(cluster) as client:
            pids = client.run(os.getpid)

            def killer():
                deadline = time.time() + 240
                while time.time() < deadline and not killed:
                    busy = [w for w, tasks in client.processing().items() if tasks]
                    if busy and (out / "parts").exists():
                        os.kill(pids[busy[0]], signal.SIGKILL)
                        killed.append(pids[busy[0]])
                    time.sleep(0.05)

            thread = threading.Thread(target=killer, daemon=True)
            thread.start()
            summary = campaign(
                EXAMPLE,
                out,
                6,
                seed=1,
                duration=1.0,
                vary=VARY[:2],
                scheduler=cluster.scheduler_address,
                progress=False,
            )
            thread.join(timeout=5)
    finally:
        cluster.close()
    assert killed, "no worker was killed"
    df = pd.read_parquet(out / "results.parquet")
    assert list(df["index"]) == list(range(6)) and summary["samples_finished"] == 6
    assert len(list((out / "parts").glob("sample-*.parquet"))) == 6


def test_ctrl_c_keeps_what_finished(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "c"
    cmd = [sys.executable, "-m", "mrmgen.cli", "campaign", str(EXAMPLE), "-o", str(out), "--samples", "40"]
    proc = subprocess.Popen([*cmd, "--duration", "0.5", "--workers", "1", "--quiet"], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while time.time() < deadline and len(list((out / "parts").glob("sample-*.parquet"))) < 2:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    df = pd.read_parquet(out / "results.parquet")
    parts = sorted(int(p.stem.split("-")[1]) for p in (out / "parts").glob("sample-*.parquet"))
    assert 2 <= len(df) < 40 and sorted(df["index"]) == parts
