"""Exit statuses and messages of faults in the environment (issue 29, item 8): a full, read-only
or noexec file system has its own status (4), naming the path; SIGTERM is 143 for every verb
and cleans up as Ctrl-C does (tune's work folder too); a campaign on a full disk leaves no
half-made folder; schedulers mrmgen cannot reach, a null in a module database and a target that
stops answering are one clear line each; verify CONFIG checks the controller too."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys
import time

import pytest
from conftest import EXAMPLE, ROOT, on_small_disk, repo_env, run_cli

EXIT_FILE_SYSTEM = 4


def one_error_line(r: subprocess.CompletedProcess, status: int, *words: str) -> str:
    assert r.returncode == status, (r.returncode, r.stdout[-2000:], r.stderr[-3000:])
    assert "Traceback" not in r.stderr, r.stderr
    errors = [ln for ln in r.stderr.splitlines() if ln.startswith("mrmgen: error:")]
    assert len(errors) == 1, r.stderr
    for w in words:
        assert w in errors[0], errors[0]
    return errors[0]


# ----------------------------------------------------------------------------- file systems


def test_a_full_disk_is_status_4_naming_the_file(tmp_path, tiny_config):
    r, left = on_small_disk(tmp_path, "full", "generate", tiny_config, "-o", "DISK/gen")
    one_error_line(r, EXIT_FILE_SYSTEM, str(tmp_path / "disk" / "gen") + "/", "No space left on device", "full")
    assert left == []  # nothing half-written, no temporary folder


def test_a_read_only_file_system_is_status_4_naming_the_folder(tmp_path, tiny_config):
    r, left = on_small_disk(tmp_path, "read-only", "generate", tiny_config, "-o", "DISK/gen")
    one_error_line(r, EXIT_FILE_SYSTEM, str(tmp_path / "disk"), "Read-only file system")
    assert left == []


def test_a_noexec_temporary_folder_is_status_4_naming_it(tmp_path, tiny_config):
    """verify loads the compiled model from TMPDIR: on a noexec mount it cannot."""
    env = {**repo_env(), "TMPDIR": "DISK"}
    r, _ = on_small_disk(tmp_path, "noexec", "verify", tiny_config, "--samples", "2", env=env)
    one_error_line(r, EXIT_FILE_SYSTEM, str(tmp_path / "disk"), "noexec", "TMPDIR")


def test_a_campaign_on_a_full_disk_leaves_no_half_made_folder(tmp_path):
    r, left = on_small_disk(tmp_path, "full", "campaign", EXAMPLE, "-o", "DISK/c", "--samples", "2", "--quiet")
    one_error_line(r, EXIT_FILE_SYSTEM, str(tmp_path / "disk" / "c"), "No space left on device")
    assert left == [], left


# ----------------------------------------------------------------------------- signals


def _started(argv: list[str], ready, env=None, timeout: float = 600) -> subprocess.Popen:
    """`mrmgen *argv` started; returns once `ready()` holds."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "mrmgen.cli", *map(str, argv)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env or repo_env(),
    )
    deadline = time.monotonic() + timeout
    while not ready():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.05)
    return proc


def test_sigterm_ends_tune_with_143_and_removes_its_work_folder(tmp_path):
    out = tmp_path / "t.toml"
    work = lambda: [p for p in tmp_path.iterdir() if p.name.startswith(".t.toml.tune-")]  # noqa: E731
    argv = ["tune", EXAMPLE, "-o", out, "--budget", "3", "--plants", "2", "--duration", "4", "--workers", "1"]
    proc = _started(argv, lambda: any((p / "build").exists() for p in work()))
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 128 + signal.SIGTERM and "Traceback" not in err, (proc.returncode, err[-3000:])
    assert work() == [] and not out.exists()


def test_sigterm_ends_generate_with_143(tmp_path, tiny_config):
    code = (
        "import sys, time\n"
        "import mrmgen.codegen.output_dir as o\n"
        "real = o._carry_over\n"
        "def slow(*a):\n"
        "    print('swapping', flush=True); time.sleep(60); real(*a)\n"
        "o._carry_over = slow\n"
        "from mrmgen.cli import main\n"
        f"sys.exit(main(['generate', {str(tiny_config)!r}, '-o', {str(tmp_path / 'out')!r}]))\n"
    )
    assert run_cli("generate", tiny_config, "-o", tmp_path / "out").returncode == 0
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stdout.readline() == "swapping\n"
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM and "Traceback" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "tiny.toml"]


# ----------------------------------------------------------------------------- clear errors


@pytest.mark.parametrize(
    ("scheduler", "said"),
    [
        ("tls://127.0.0.1:8786", "TLS"),
        ("wss://127.0.0.1:8786", "TLS"),
        ("inproc://127.0.0.1/1/1", "same process"),
        ("ucx://127.0.0.1:8786", "UCX"),
    ],
)
def test_a_scheduler_scheme_mrmgen_cannot_use_is_one_line(tmp_path, scheduler, said):
    argv = ["campaign", EXAMPLE, "-o", tmp_path / "c", "--samples", "1", "--duration", "0.1", "--scheduler", scheduler]
    r = run_cli(*argv)
    one_error_line(r, 2, f"--scheduler {scheduler!r}", said, "tcp://")
    assert not (tmp_path / "c").exists()


def test_a_null_in_a_module_database_is_one_line(tmp_path):
    """Every value of a module of the assembly replaced by null in turn ("connectors": null gave a
    TypeError traceback): a clear error naming the file, never a traceback nor a robot without
    the value."""
    import shutil

    shutil.copytree(ROOT / "examples" / "improv", tmp_path / "improv")
    db = tmp_path / "improv" / "modules.json"
    data = json.loads(db.read_text())
    config = tmp_path / "improv4.toml"
    config.write_text((ROOT / "examples" / "improv4.toml").read_text())
    targets = []  # the base module and an actuator of the assembly: every key of a body, a joint, a module
    for k, m in enumerate(data["modules"]):
        if m["header"]["ID"] in ("1", "21"):
            targets += [(k, "bodies", 0, key) for key in m["bodies"][0]] + [(k, key) for key in m if key != "header"]
            targets += [(k, "joints", 0, key) for key in (m["joints"] or [{}])[0]]
            targets += [(k, "bodies", 0, "connectors", 0, key) for key in m["bodies"][0]["connectors"][0]]
    assert len(targets) > 20
    unread = {"visual", "collision"}  # the meshes: mrmgen reads no geometry
    for path in targets:
        broken = json.loads(json.dumps(data))
        node = broken["modules"]
        for p in path[:-1]:
            node = node[p]
        node[path[-1]] = None
        db.write_text(json.dumps(broken))
        r = run_cli("assemble", config)
        if path[-1] in unread:
            assert r.returncode == 0, (path, r.stderr)
            continue
        one_error_line(r, 2, str(db))
        assert "TypeError" not in r.stderr, (path, r.stderr)


def test_a_target_that_does_not_answer_is_named_with_its_timeout(tmp_path, monkeypatch):
    """The reply's timeout is named as such, not as the exit -9 of the kill that ends it."""
    from dataclasses import replace

    from mrmgen.config import load
    from mrmgen.errors import BuildError
    from mrmgen.runtime import pil
    from mrmgen.targets import TARGETS

    silent = tmp_path / "silent"
    silent.write_text("#!/bin/sh\nexec sleep 600\n")
    silent.chmod(0o755)
    host = replace(TARGETS["aarch64-linux"], name="host-gcc", cc="gcc", arch=(), run=(str(silent),), unit_per_tick=1.0)
    monkeypatch.setattr(pil, "REPLY_TIMEOUT_S", 1.0)
    chain = load(EXAMPLE)
    ctrl = pil.TargetController(chain, [0.3, 1.2], host, "double", work_dir=tmp_path / "pil")
    try:
        with pytest.raises(BuildError) as e:
            ctrl.step([0.3, 1.2], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0, 0.0])
    finally:
        ctrl.close()
    assert "did not answer within 1 s" in str(e.value) and "-9" not in str(e.value), e.value


def test_verify_config_checks_the_controller_too(tmp_path, monkeypatch):
    """As verify DIR does: the controller's steps against the reference, so a controller that
    the generator gets wrong is a mismatch even where every model function agrees."""
    from mrmgen import api
    from mrmgen.codegen import controller_c

    report = api.verify(EXAMPLE, samples=5)
    assert report.ok and any(r.function == "ctrl_step tau" for r in report.rows), report.table()
    real = controller_c.controller_sources

    def wrong(chain, precision="double"):
        files = real(chain, precision)
        name = f"{chain.name}_controller.c"
        files[name], k = re.subn(r"(TAU_LIM\[NJ\] = \{)2\.0,", r"\g<1>2000.0,", files[name])
        assert k == 1
        return files

    monkeypatch.setattr(controller_c, "controller_sources", wrong)
    report = api.verify(EXAMPLE, samples=5, out_dir=tmp_path / "v")
    assert not report.ok and re.search(r"ctrl_step tau .* MISMATCH at step", report.table()), report.table()
