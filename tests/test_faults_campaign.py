"""Campaigns under faults: a sample that warns, inputs edited during a run, the chain given to the
API, damaged parts and manifests, SIGTERM, bad --vary / --samples and unusable schedulers. Each
campaign is tiny (a few samples of 0.1 s of the two-joint example)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import EXAMPLE, ROOT, current_umask, run_cli
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mrmgen.config import from_dict, load, read_toml, with_overrides
from mrmgen.errors import SchedulerError
from mrmgen.runtime.campaign import runner
from mrmgen.runtime.campaign.runner import campaign
from mrmgen.runtime.campaign.spec import draw, parse_varies
from mrmgen.runtime.campaign.store import full_hash

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

VARY = ["plant.coulomb_error=-0.5:1.0"]
TIMING = ["wall_s", "cpu_s"]  # the only columns a recomputed row may change


def quick(config, out, samples, **kw):
    """A campaign on one thread of this process (light on CPU), faults reported into kw['say']."""
    kw.setdefault("vary", VARY)
    kw.setdefault("duration", 0.1)
    return campaign(config, out, samples, seed=3, workers=1, processes=False, progress=False, **kw)


def table(out: Path) -> pd.DataFrame:
    return pd.read_parquet(out / "results.parquet").drop(columns=TIMING)


@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    """An undamaged 3-sample campaign."""
    out = tmp_path_factory.mktemp("base") / "c"
    quick(EXAMPLE, out, 3)
    return out


# ----------------------------------------------------------------------------- a sample's warnings


def test_a_warning_goes_into_its_row(tmp_path):
    """A sample whose simulation warns (the interaction paths differ) is a row with the warning in
    its `warnings` column, not the end of the campaign."""
    out = tmp_path / "c"
    summary = quick(EXAMPLE, out, 2, vary=["plant.interaction_path=motor"])
    df = pd.read_parquet(out / "results.parquet")
    assert summary["samples_finished"] == 2 and list(df["index"]) == [0, 1]
    assert all("plant.interaction_path" in w and "motor" in w for w in df["warnings"])
    assert {oct((out / f).stat().st_mode & 0o777) for f in ("results.parquet", "campaign.json")} == {
        oct(0o666 & ~current_umask())
    }  # the mode of any file written, not mkstemp's 0600
    plain = quick(EXAMPLE, tmp_path / "plain", 1)
    assert (
        plain["samples_finished"] == 1 and pd.read_parquet(tmp_path / "plain" / "results.parquet")["warnings"][0] == ""
    )


# ----------------------------------------------------------------------------- the inputs


def test_the_inputs_are_snapshot_and_the_run_reads_only_them(tmp_path, monkeypatch):
    """A catalogue edited once the run started changes nothing: the samples run from
    DIR/configuration.toml, which loads as the chain the campaign started with."""
    shutil.copytree(ROOT / "examples" / "improv", tmp_path / "improv")
    config = tmp_path / "improv4.toml"
    shutil.copy(ROOT / "examples" / "improv4.toml", config)
    before = load(config)
    libs = runner._controller_libs

    def then_edit(*args):
        made = libs(*args)
        (tmp_path / "improv" / "modules.json").write_text("{ not json")  # edited during the run
        return made

    monkeypatch.setattr(runner, "_controller_libs", then_edit)
    out = tmp_path / "c"
    summary = quick(config, out, 2)
    assert summary["samples_finished"] == 2
    assert full_hash(load(out / "configuration.toml")) == full_hash(before)
    assert json.loads((out / "campaign.json").read_text())["configuration_hash"] == full_hash(before)


def test_the_same_file_by_another_path_is_the_same_campaign(baseline, tmp_path, monkeypatch):
    out = tmp_path / "c"
    shutil.copytree(baseline, out)
    snapshot = (out / "configuration.toml").read_bytes()
    monkeypatch.chdir(ROOT)
    again = quick(Path("examples") / EXAMPLE.name, out, 3)
    assert again["computed_this_run"] == 0
    assert (out / "configuration.toml").read_bytes() == snapshot  # the inputs as first run


# ----------------------------------------------------------------------------- the API's chain


def test_the_api_runs_the_chain_it_is_given(tmp_path):
    """with_overrides and from_dict chains are run as they are; samples must be >= 1."""
    import mrmgen

    chain = with_overrides(load(EXAMPLE), {"human": {"stiffness": 321.0}})
    out = tmp_path / "c"
    mrmgen.campaign(chain, out, 1, duration=0.1, vary=VARY, workers=1, processes=False, progress=False)
    assert load(out / "configuration.toml").human.stiffness == 321.0
    row = pd.read_parquet(out / "results.parquet").iloc[0]
    seed, values = draw(parse_varies(VARY), 0, 0)
    direct = mrmgen.simulate(
        with_overrides(chain, {"plant": {"coulomb_error": values[VARY[0].split("=")[0]]}}), duration=0.1, seed=seed
    )
    assert row["rms_intention_error_m"] == direct["rms_intention_error_m"]
    assert row["max_abs_torque_nm"] == direct["max_abs_torque_nm"]

    memory = from_dict(read_toml(EXAMPLE))
    s = mrmgen.campaign(memory, tmp_path / "m", 1, duration=0.1, workers=1, processes=False, progress=False)
    assert s["samples_finished"] == 1
    for bad in (0, -1):
        with pytest.raises(ValueError, match="samples"):
            mrmgen.campaign(chain, tmp_path / "bad", bad, duration=0.1)
    with pytest.raises(TypeError, match="samples"):
        mrmgen.campaign(chain, tmp_path / "bad", 1.5, duration=0.1)
    assert not (tmp_path / "bad").exists()


def test_the_api_runs_from_a_script_without_a_main_guard(tmp_path):
    """Spawned worker processes do not run the script again."""
    script = tmp_path / "camp.py"
    script.write_text(
        "import mrmgen\n"
        f"s = mrmgen.campaign({str(EXAMPLE)!r}, 'c', 2, duration=0.1, workers=1, progress=False)\n"
        "print('finished', s['samples_finished'])\n"
    )
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert r.stdout.count("finished") == 1 and "finished 2" in r.stdout


# ----------------------------------------------------------------------------- resume


def test_damaged_parts_are_recomputed_and_named(baseline, tmp_path):
    """0-byte, truncated, mis-indexed, misnamed parts, a leftover temporary part and a manifest
    holding []: each is named, the bad parts recomputed, the table is the undamaged one. The
    misnamed copy is not a part's name, so not the campaign's to remove: it is left as it is."""
    out = tmp_path / "c"
    shutil.copytree(baseline, out)
    parts = out / "parts"
    (parts / "sample-000000.parquet").write_bytes(b"")
    p1 = parts / "sample-000001.parquet"
    p1.write_bytes(p1.read_bytes()[: len(p1.read_bytes()) // 2])
    shutil.copy(parts / "sample-000000.parquet", parts / "sample-000007.parquet")
    shutil.copy(baseline / "parts" / "sample-000000.parquet", parts / "sample-000002.parquet")  # index 0 inside
    shutil.copy(baseline / "parts" / "sample-000000.parquet", parts / "sample-1.parquet")
    (parts / ".sample-000002.parquet.0123456789abcdef.tmp").write_bytes(b"half")  # a killed write_atomic
    (out / "campaign.json").write_text("[]")
    said: list[str] = []
    summary = quick(EXAMPLE, out, 3, say=said.append)
    assert summary["computed_this_run"] == 3
    text = "\n".join(said)
    for name in ("sample-000000", "sample-000001", "sample-000002", "sample-1.parquet", "campaign.json"):
        assert name in text, (name, text)
    assert "holds sample 0, not 2" in text and "sample-1.parquet: not a part of this campaign" in text
    pd.testing.assert_frame_equal(table(out), table(baseline))
    assert sorted(p.name for p in parts.iterdir()) == [f"sample-00000{i}.parquet" for i in range(3)] + [
        "sample-1.parquet"
    ]
    assert not list(out.rglob("*.tmp"))
    assert json.loads((out / "campaign.json").read_text()) == json.loads((baseline / "campaign.json").read_text())


def test_a_second_campaign_on_a_running_folder_is_refused(baseline, tmp_path):
    from mrmgen.errors import CampaignDirError
    from mrmgen.runtime.campaign.store import locked

    out = tmp_path / "c"
    shutil.copytree(baseline, out)
    with locked(out), pytest.raises(CampaignDirError, match="another campaign is running"):
        quick(EXAMPLE, out, 4)
    assert sorted(p.name for p in (out / "parts").iterdir()) == [f"sample-00000{i}.parquet" for i in range(3)]


def test_a_manifest_not_ours_in_a_folder_with_other_files_is_refused(tmp_path):
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "campaign.json").write_text("[]")
    (tmp_path / "c" / "notes.txt").write_text("mine")
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "1", "--duration", "0.1")
    assert r.returncode == 2 and "campaign.json" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert sorted(p.name for p in (tmp_path / "c").iterdir()) == ["campaign.json", "notes.txt"]


def _damage(out: Path, kind: str, i: int, j: int, frac: float, data: bytes) -> None:
    parts = out / "parts"
    pi, pj = parts / f"sample-{i:06d}.parquet", parts / f"sample-{j:06d}.parquet"
    if kind in ("truncate", "empty", "flip", "append") and not pi.exists():
        return
    if kind == "truncate":
        b = pi.read_bytes()
        pi.write_bytes(b[: int(len(b) * frac)])
    elif kind == "empty":
        pi.write_bytes(b"")
    elif kind == "flip":
        b = bytearray(pi.read_bytes())
        if b:
            k = min(int(len(b) * frac), len(b) - 1)
            b[k] ^= data[0] if data and data[0] else 0x55
            pi.write_bytes(bytes(b))
    elif kind == "append":
        pi.write_bytes(pi.read_bytes() + data)
    elif kind == "garbage":
        pi.write_bytes(data)
    elif kind == "delete":
        pi.unlink(missing_ok=True)
    elif kind == "copy" and pi.exists() and i != j:
        shutil.copy(pi, pj)
    elif kind == "swap" and pi.exists() and pj.exists():
        a, b = pi.read_bytes(), pj.read_bytes()
        pi.write_bytes(b)
        pj.write_bytes(a)
    elif kind == "misname" and pi.exists():
        shutil.copy(pi, parts / f"sample-{i}.parquet")
    elif kind == "tmp":
        (parts / f".sample-{i:06d}.parquet.{j:016x}.tmp").write_bytes(data)  # a killed write_atomic's
    elif kind == "manifest":
        (out / "campaign.json").write_bytes([b"[]", b"", b"{", data][j % 4])
    elif kind == "results":
        (out / "results.parquet").write_bytes(data)
    elif kind == "summary":
        (out / "summary.json").write_bytes(data)
    elif kind == "snapshot":
        (out / "configuration.toml").write_bytes(data)


DAMAGE = st.tuples(
    st.sampled_from(
        [
            "truncate",
            "empty",
            "flip",
            "append",
            "garbage",
            "delete",
            "copy",
            "swap",
            "misname",
            "tmp",
            "manifest",
            "results",
            "summary",
            "snapshot",
        ]
    ),
    st.integers(0, 2),
    st.integers(0, 2),
    st.floats(0.0, 1.0),
    st.binary(max_size=64),
)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damages=st.lists(DAMAGE, min_size=1, max_size=4))
def test_any_damage_then_resume_gives_the_undamaged_table(baseline, tmp_path_factory, damages):
    out = tmp_path_factory.mktemp("damaged") / "c"
    shutil.copytree(baseline, out)
    for d in damages:
        _damage(out, *d)
    quick(EXAMPLE, out, 3, say=lambda line: None)
    pd.testing.assert_frame_equal(table(out), table(baseline))
    assert not list(out.rglob("*.tmp"))
    misnamed = [f"sample-{i}.parquet" for i in range(3)]  # not a part's name: left as it is
    left = sorted(p.name for p in (out / "parts").iterdir() if p.name not in misnamed)
    assert left == [f"sample-00000{i}.parquet" for i in range(3)]


# ----------------------------------------------------------------------------- signals


@pytest.mark.slow
def test_sigterm_compacts_what_finished_and_resume_completes(tmp_path):
    out, tmp = tmp_path / "c", tmp_path / "tmp"
    tmp.mkdir()
    env = {**os.environ, "TMPDIR": str(tmp)}
    args = [str(EXAMPLE), "-o", str(out), "--samples", "30", "--duration", "0.3", "--seed", "3", "--quiet"]
    cmd = [sys.executable, "-m", "mrmgen.cli", "campaign", *args, "--vary", VARY[0]]
    proc = subprocess.Popen([*cmd, "--workers", "1"], stderr=subprocess.PIPE, stdout=subprocess.PIPE, env=env)
    deadline = time.time() + 300
    while time.time() < deadline and len(list((out / "parts").glob("sample-*.parquet"))) < 2:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, err.decode()[-2000:]
    df = pd.read_parquet(out / "results.parquet")
    parts = sorted(int(p.stem.split("-")[1]) for p in (out / "parts").glob("sample-*.parquet"))
    assert 2 <= len(df) < 30 and sorted(df["index"]) == parts
    assert not list(out.rglob("*.tmp"))
    leaked = [p.name for p in tmp.iterdir() if p.name.startswith("mrmgen-") and not p.name.startswith("mrmgen-cache-")]
    assert not leaked, leaked  # the compiled-plant cache stays; temporary folders do not
    r = subprocess.run([*cmd, "--workers", "1"], capture_output=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    ref = tmp_path / "ref"
    campaign(EXAMPLE, ref, 30, seed=3, duration=0.3, vary=VARY, workers=1, processes=False, progress=False)
    pd.testing.assert_frame_equal(table(out), table(ref))


# ----------------------------------------------------------------------------- --vary and --samples


@pytest.mark.parametrize(
    ("vary", "named"),
    [
        (["simulation.duration=1:2"], "simulation.duration"),
        (["simulation.seed=1,2"], "simulation.seed"),
        (["plant.coulomb_error=0:1", "plant.coulomb_error=0:2"], "given twice"),
        (["plant.interaction_path=link,,motor"], "empty value"),
    ],
)
def test_vary_options_are_checked_before_anything_is_written(tmp_path, vary, named):
    extra = [a for v in vary for a in ("--vary", v)]
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "2", "--duration", "0.1", *extra)
    assert r.returncode == 2 and named in r.stderr and "--vary" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "c").exists()


def test_a_combination_that_makes_a_sample_invalid_is_refused_first(tmp_path):
    """Each bound is valid alone; stiffness 20 with damping 1.5 is an under-damped impedance."""
    vary = ["controller.impedance_stiffness=10,20", "controller.impedance_damping=1.5,2.0"]
    draws = [draw(parse_varies(vary), 0, i)[1] for i in range(8)]
    assert any(d == {"controller.impedance_stiffness": 20, "controller.impedance_damping": 1.5} for d in draws)
    extra = [a for v in vary for a in ("--vary", v)]
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "8", "--duration", "0.1", *extra)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "--vary" in r.stderr and "controller.impedance_stiffness=10,20" in r.stderr and "sample" in r.stderr
    assert not (tmp_path / "c").exists()


def test_samples_are_bounded(tmp_path):
    r = run_cli("campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "100000000000000000000", "--duration", "0.1")
    assert r.returncode == 2 and "--samples" in r.stderr and "at most" in r.stderr, r.stderr
    assert not (tmp_path / "c").exists()


# ----------------------------------------------------------------------------- --scheduler


def _server(answer: bytes | None):
    """A local port that accepts and then says nothing (None) or `answer`."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held: list[socket.socket] = []

    def serve():
        while True:
            try:
                c, _ = srv.accept()
            except OSError:
                return
            held.append(c)
            if answer is not None:
                c.sendall(answer)

    threading.Thread(target=serve, daemon=True).start()
    return srv, f"tcp://127.0.0.1:{srv.getsockname()[1]}"


def test_a_scheduler_that_never_answers_times_out(tmp_path, monkeypatch):
    srv, address = _server(None)
    monkeypatch.setattr(runner, "CONNECT_TIMEOUT_S", 2.0)
    t0 = time.perf_counter()
    try:
        with pytest.raises(SchedulerError, match="no answer within 2 s"):
            campaign(EXAMPLE, tmp_path / "c", 1, duration=0.1, scheduler=address, progress=False)
    finally:
        srv.close()
    assert time.perf_counter() - t0 < 60


def test_a_scheduler_without_workers_is_named(tmp_path, monkeypatch):
    from dask.distributed import LocalCluster

    monkeypatch.setattr(runner, "WORKERS_TIMEOUT_S", 2.0)
    cluster = LocalCluster(n_workers=0, processes=False, dashboard_address=None)
    try:
        with pytest.raises(SchedulerError, match="no worker within 2 s"):
            campaign(EXAMPLE, tmp_path / "c", 1, duration=0.1, scheduler=cluster.scheduler_address, progress=False)
    finally:
        cluster.close()
    assert len(pd.read_parquet(tmp_path / "c" / "results.parquet")) == 0  # compacted: nothing ran


def test_a_cluster_that_stops_answering_is_named(tmp_path, monkeypatch):
    """No sample finishes within the stall time: the campaign stops, naming it, and compacts."""

    def stuck(task):
        time.sleep(6)

    monkeypatch.setattr(runner, "run_sample", stuck)
    monkeypatch.setattr(runner, "STALL_S", 0.5)
    with pytest.raises(SchedulerError, match="no sample finished within 2.5 s"):
        quick(EXAMPLE, tmp_path / "c", 1)
    assert len(pd.read_parquet(tmp_path / "c" / "results.parquet")) == 0


@pytest.mark.parametrize(
    ("scheduler", "said"),
    [
        ("foo://bar", "unknown scheme 'foo'"),
        ("garbage", "not a Dask scheduler"),
    ],
)
def test_a_scheduler_that_is_not_one_is_named(tmp_path, scheduler, said):
    srv = None
    if scheduler == "garbage":
        srv, scheduler = _server(b"\xff" * 64 + bytes(range(256)) * 4)
    try:
        r = run_cli(
            "campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "1", "--duration", "2", "--scheduler", scheduler
        )
    finally:
        if srv is not None:
            srv.close()
    assert r.returncode == 2 and said in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_relative_paths_work_for_workers_started_elsewhere(tmp_path):
    """A scheduler and a worker started in another folder; the campaign's -o is relative."""
    elsewhere, here = tmp_path / "elsewhere", tmp_path / "here"
    elsewhere.mkdir()
    here.mkdir()
    port = _free_port()
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    sched = subprocess.Popen(
        [*dask, "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        cwd=elsewhere,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    worker = subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_worker", f"tcp://127.0.0.1:{port}", "--nthreads", "1"]
        + ["--no-dashboard"],
        cwd=elsewhere,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        r = run_cli(
            "campaign",
            EXAMPLE,
            "-o",
            "c",
            "--samples",
            "2",
            "--duration",
            "0.1",
            "--scheduler",
            f"tcp://127.0.0.1:{port}",
            cwd=here,
        )
    finally:
        for p in (worker, sched):
            p.terminate()
            p.wait(timeout=60)
    assert r.returncode == 0, r.stderr[-3000:]
    assert len(pd.read_parquet(here / "c" / "results.parquet")) == 2
    assert not (elsewhere / "c").exists()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])
