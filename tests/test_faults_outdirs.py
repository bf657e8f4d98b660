"""simulate's and generate's output folders under links, interruptions, a full disk and two
writers at once: the earlier run's files stay whole until the new ones replace them all."""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLE, run_cli, strict_load, to_toml

from mrmgen.codegen.output_dir import locked
from mrmgen.errors import OutputDirError
from mrmgen.runtime.simulation import figure_cache, plots
from mrmgen.runtime.simulation import simulate as simulate_module
from mrmgen.runtime.simulation.outdir import MARKER, strict_json
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.runtime.testdata.chains import random_config

SHORT = {"controller": "python", "duration": 0.05, "progress": False}


def files(root: Path) -> dict[str, bytes | str]:
    return {p.name: ("link:" + os.readlink(p)) if p.is_symlink() else p.read_bytes() for p in sorted(root.iterdir())}


@pytest.fixture(scope="module")
def earlier(tmp_path_factory) -> Path:
    """A folder an earlier simulation wrote (figures included)."""
    out = tmp_path_factory.mktemp("earlier") / "sim"
    simulate(EXAMPLE, out, **SHORT)
    return out


def copy_of(earlier: Path, dest: Path) -> Path:
    dest.mkdir()
    for p in earlier.iterdir():
        (dest / p.name).write_bytes(p.read_bytes())
    return dest


@pytest.mark.parametrize("name", ["metrics.json", "fig3_tracking_errors.png", MARKER])
def test_simulate_never_writes_through_a_link_in_its_folder(tmp_path, earlier, name):
    out = copy_of(earlier, tmp_path / "sim")
    marker = json.loads((out / MARKER).read_text())
    victim = tmp_path / "victim"
    victim.write_text("keep me")
    (out / name).unlink()
    (out / name).symlink_to("../victim")
    if name != MARKER:  # a link where the marker lists a file of ours is not ours to replace
        marker["files"].remove(name)
        (out / MARKER).write_text(json.dumps(marker))
    if name == MARKER:
        with pytest.raises(OutputDirError, match="not written by mrmgen simulate"):
            simulate(EXAMPLE, out, **SHORT)
    else:
        simulate(EXAMPLE, out, **SHORT)
        assert not (out / name).is_symlink()
        assert name in json.loads((out / MARKER).read_text())["files"]
    assert victim.read_text() == "keep me"


def test_a_link_to_a_missing_file_creates_nothing_outside(tmp_path, earlier):
    out = copy_of(earlier, tmp_path / "sim")
    marker = json.loads((out / MARKER).read_text())
    for name in marker["files"]:
        (out / name).unlink()
        (out / name).symlink_to(f"../outside_{name}")
    (out / MARKER).write_text(json.dumps({**marker, "files": []}))
    simulate(EXAMPLE, out, **SHORT)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sim"]
    assert not [p for p in out.iterdir() if p.is_symlink()]


def test_a_link_listed_as_ours_is_refused_not_followed(tmp_path, earlier):
    out = copy_of(earlier, tmp_path / "sim")
    victim = tmp_path / "victim"
    victim.write_text("keep me")
    (out / "metrics.json").unlink()
    (out / "metrics.json").symlink_to("../victim")
    with pytest.raises(OutputDirError, match="not a plain file"):
        simulate(EXAMPLE, out, **SHORT)
    assert victim.read_text() == "keep me"
    assert os.readlink(out / "metrics.json") == "../victim"


@pytest.mark.parametrize("fault", [KeyboardInterrupt, OSError(errno.ENOSPC, "No space left on device")])
def test_a_rerun_that_fails_while_writing_leaves_the_earlier_files(tmp_path, earlier, monkeypatch, fault):
    """The earlier run's metrics and figures stay, all of them, until the new ones are complete."""
    out = copy_of(earlier, tmp_path / "sim")
    (out / "notes.txt").write_text("mine")
    before = files(out)
    real, count = plots._save, iter(range(100))

    def save(*a, **k):
        if next(count) == 2:
            raise fault
        real(*a, **k)

    monkeypatch.setattr(plots, "_save", save)
    monkeypatch.setattr(figure_cache, "figures_key", lambda tr, m: os.urandom(16).hex())  # drawn, not read back
    with pytest.raises(fault if isinstance(fault, type) else OSError):
        simulate(EXAMPLE, out, **SHORT)
    assert files(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sim"]


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM, signal.SIGINT])
def test_simulate_killed_while_writing_leaves_the_earlier_files(tmp_path, earlier, sig):
    out = copy_of(earlier, tmp_path / "sim")
    before = files(out)
    child = (
        "import sys, time\n"
        "from mrmgen.runtime.simulation import plots\n"
        "real = plots._save\n"
        "def slow(fig, out, name, written):\n"
        "    real(fig, out, name, written)\n"
        "    if len(written) == 2:\n"
        "        print('writing', flush=True); time.sleep(60)\n"
        "plots._save = slow\n"
        "from mrmgen.runtime.simulation import figure_cache\n"
        "import os; figure_cache.figures_key = lambda tr, m: os.urandom(16).hex()  # drawn, not read back\n"
        "from mrmgen.cli import main\n"
        f"sys.exit(main(['simulate', {str(EXAMPLE)!r}, '-o', {str(out)!r}, '--duration', '0.05', "
        "'--controller', 'python', '--quiet']))\n"
    )
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    proc = subprocess.Popen(
        [sys.executable, "-c", child],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=dict(os.environ, TMPDIR=str(tmp)),
    )
    assert proc.stdout is not None
    for line in proc.stdout:  # the verdict comes first, printed before the figures are drawn
        if line == "writing\n":
            break
    else:
        raise AssertionError(proc.communicate()[1])
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert files(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sim", "tmp"]
    if sig != signal.SIGKILL:  # handled: exit 128 + the signal, no traceback, the temporary figures removed
        assert proc.returncode == 128 + sig and "Traceback" not in err, err
        assert list(tmp.iterdir()) == []


def test_metrics_json_is_strict_json(tmp_path, monkeypatch):
    """A ratio of 0/0 is NaN in the metrics; the file holds null there (bare NaN is not JSON)."""
    real = simulate_module.metrics
    monkeypatch.setattr(
        simulate_module, "metrics", lambda tr: {**real(tr), "intention_error_ratio": float("nan"), "x": [float("inf")]}
    )
    out = tmp_path / "sim"
    simulate(EXAMPLE, out, **SHORT, figures=False)
    data = strict_load((out / "metrics.json").read_text())
    assert data["intention_error_ratio"] is None and data["x"] == [None]
    assert strict_load(strict_json({"a": {"b": [float("-inf"), 1.5]}})) == {"a": {"b": [None, 1.5]}}


# ----------------------------------------------------------------------------- two writers


def test_a_second_generate_into_a_busy_folder_is_refused(tmp_path, tiny_config):
    out = tmp_path / "out"
    assert run_cli("generate", tiny_config, "-o", out).returncode == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    other = tmp_path / "other.toml"
    other.write_text(to_toml(random_config(2, 2, name="other")))
    with locked(out):  # another generate, midway
        r = run_cli("generate", other, "-o", out)
    assert r.returncode == 2 and "another mrmgen is writing this folder" in r.stderr
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before


def test_a_second_simulate_into_a_busy_folder_is_refused(tmp_path):
    out = tmp_path / "sim"
    with locked(out):
        r = run_cli("simulate", EXAMPLE, "-o", out, "--duration", "0.05", "--controller", "python", "--quiet")
    assert r.returncode == 2 and "another mrmgen is writing this folder" in r.stderr, r.stderr
    assert not out.exists()  # made only to hold the lock, and removed with it


def test_the_lock_follows_the_swapped_folder(tmp_path, tiny_config):
    """A writer that waited for the lock on the folder a swap replaced takes it again on the
    new folder: it is never left holding the lock of a folder that is no longer DIR."""
    from mrmgen.codegen import output_dir

    out = tmp_path / "out"
    assert run_cli("generate", tiny_config, "-o", out).returncode == 0
    first = os.stat(out).st_ino
    assert run_cli("generate", tiny_config, "-o", out).returncode == 0
    assert os.stat(out).st_ino != first  # generate swaps the folder
    with output_dir.locked(out):
        fd = os.open(out, os.O_RDONLY)
        try:
            import fcntl

            with pytest.raises(BlockingIOError):
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        finally:
            os.close(fd)


def test_a_failed_generate_into_a_new_folder_leaves_no_folder(tmp_path, tiny_config, monkeypatch):
    from mrmgen.codegen import folder
    from mrmgen.config import load

    def fail(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(folder, "generated_files", fail)
    with pytest.raises(KeyboardInterrupt):
        folder.generate_folder(load(tiny_config), tmp_path / "new")
    assert not (tmp_path / "new").exists()


# ----------------------------------------------------------------------------- a full disk


@pytest.fixture
def full_disk(tmp_path):
    """A 64 KiB tmpfs (needs root to mount; skipped elsewhere)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(disk)]).returncode:
        pytest.skip("mounting a small tmpfs needs root")
    yield disk
    subprocess.run(["umount", str(disk)], check=True)


EXIT_FILE_SYSTEM = 4  # the file system refused a write (docs/reference/exit-codes.md)


def test_a_full_disk_names_the_file_simulate(full_disk):
    out = full_disk / "sim"
    r = run_cli("simulate", EXAMPLE, "-o", out, "--duration", "0.05", "--controller", "python", "--quiet")
    assert r.returncode == EXIT_FILE_SYSTEM and "Traceback" not in r.stderr, r.stderr
    err = r.stderr.strip().splitlines()[-1]
    assert "No space left on device" in err and f"{out}/" in err, err
    assert list(full_disk.iterdir()) == []  # nothing half-written, no temporary folder left


def test_a_full_disk_names_the_file_generate(full_disk, tiny_config):
    out = full_disk / "gen"
    r = run_cli("generate", tiny_config, "-o", out)
    assert r.returncode == EXIT_FILE_SYSTEM and "Traceback" not in r.stderr, r.stderr
    err = r.stderr.strip().splitlines()[-1]
    assert "No space left on device" in err and f"{out}/" in err, err
    assert list(full_disk.iterdir()) == []


@pytest.fixture
def filled_disk(full_disk):
    """The small tmpfs, filled to the last block."""
    with open(full_disk / "fill", "wb", buffering=0) as f:
        try:
            while True:
                f.write(b"\0" * 4096)
        except OSError as exc:
            assert exc.errno == errno.ENOSPC
    return full_disk


def test_a_full_disk_names_the_file_assemble(filled_disk):
    out = filled_disk / "improv4_joints.toml"
    r = run_cli("assemble", EXAMPLE.parent / "improv4.toml", "-o", out)
    assert r.returncode == EXIT_FILE_SYSTEM and "Traceback" not in r.stderr, r.stderr
    assert f"{out}: No space left on device (the file system is full)" in r.stderr, r.stderr
    assert sorted(p.name for p in filled_disk.iterdir()) == ["fill"]  # no temporary file left


def test_a_full_disk_names_the_file_campaign(filled_disk):
    out = filled_disk / "camp"
    r = run_cli("campaign", EXAMPLE, "-o", out, "--samples", "2", "--duration", "0.1", "--quiet")
    assert r.returncode == EXIT_FILE_SYSTEM and "Traceback" not in r.stderr, r.stderr
    assert f"{out}/" in r.stderr and "No space left on device" in r.stderr, r.stderr
    assert sorted(p.name for p in filled_disk.iterdir()) == ["fill"]  # no half-made campaign folder


def test_two_generates_at_once_leave_one_robot(tmp_path, tiny_config):
    """Started together: each either writes the whole folder or is refused; the folder then
    holds one robot, every file as its manifest records it."""
    from mrmgen.runtime.validation.verify import changed_files

    out = tmp_path / "out"
    other = tmp_path / "other.toml"
    other.write_text(to_toml(random_config(2, 2, name="other")))
    assert run_cli("generate", tiny_config, "-o", out).returncode == 0  # an earlier generation
    argv = [sys.executable, "-m", "mrmgen.cli", "generate"]
    procs = [subprocess.Popen([*argv, str(c), "-o", str(out)], stderr=subprocess.PIPE) for c in (tiny_config, other)]
    results = [(p.wait(timeout=300), p.stderr.read().decode() if p.stderr else "") for p in procs]
    for rc, err in results:
        assert rc == 0 or (rc == 2 and "another mrmgen is writing this folder" in err), err
    manifest = json.loads((out / "manifest.json").read_text())
    assert changed_files(out, manifest) == []
    names = {p.name.split("_")[0] for p in out.glob("*_model.c")}
    assert names == {manifest["robot"]}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["other.toml", "out", "tiny.toml"]
