"""The controller build under interruption: a build killed at any point never leaves a library
that a rerun trusts (a 0-byte or torn DIR/build/<hash>/lib*.so)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import ANSWER_SOURCE, EXAMPLE, answer

from mrmgen.config import load
from mrmgen.runtime.build import compile_shared, intact_library, load_shared


@pytest.fixture
def source(tmp_path) -> Path:
    src = tmp_path / "answer.c"
    src.write_text(ANSWER_SOURCE)
    return src


def fake_compiler(tmp_path: Path, body: str) -> Path:
    """A `cc` that writes part of its output (`-o FILE`), then does `body`."""
    cc = tmp_path / "fakecc"
    cc.write_text(
        "#!/bin/sh\n"
        'while [ $# -gt 0 ]; do if [ "$1" = -o ]; then out=$2; fi; shift; done\n'
        'printf "\\177ELF" > "$out"\n' + body + "\n"
    )
    cc.chmod(0o755)
    return cc


def test_a_library_compile_shared_finished_is_intact(tmp_path, source):
    lib = compile_shared(tmp_path, tmp_path / "lib" / "libanswer.so", sources=[source])
    assert intact_library(lib)
    assert answer(lib) == 42
    assert sorted(p.name for p in lib.parent.iterdir()) == ["libanswer.so", "libanswer.so.sha256"]
    # torn by a rename over it, not in place: this process has the library mapped, and cutting a
    # mapped file short is a SIGBUS when its destructors run at exit
    torn = lib.with_name("torn.so")
    torn.write_bytes(lib.read_bytes()[:100])
    os.replace(torn, lib)
    assert not intact_library(lib)
    lib.unlink()
    assert not intact_library(lib)


def test_a_failed_build_leaves_no_library_at_the_name(tmp_path, source):
    out = tmp_path / "lib" / "libanswer.so"
    with pytest.raises(Exception, match="command failed"):
        compile_shared(tmp_path, out, cc=str(fake_compiler(tmp_path, "exit 1")), sources=[source])
    assert list(out.parent.iterdir()) == []


def test_a_build_killed_midway_leaves_no_library_a_rerun_trusts(tmp_path, source):
    """SIGKILL while the linker is writing: at most a temporary folder beside is left, never a
    partial file at the library's name; the rerun builds it again."""
    out = tmp_path / "lib" / "libanswer.so"
    compile_shared(tmp_path, out, sources=[source])  # an earlier, finished build
    cc = fake_compiler(tmp_path, "sleep 60")
    code = (
        "import sys\nfrom mrmgen.runtime.build import compile_shared\n"
        f"compile_shared({str(tmp_path)!r}, {str(out)!r}, cc={str(cc)!r}, sources=[{str(source)!r}])\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True)
    deadline = time.monotonic() + 60
    while not [p for p in out.parent.rglob("libanswer.so") if p != out]:  # the fake linker's output
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not intact_library(out)  # being replaced: not trusted any more
    assert not out.exists() or out.stat().st_size > 4  # never the torn one at the name
    lib = compile_shared(tmp_path, out, sources=[source])
    assert intact_library(lib)


def test_the_campaign_rebuilds_a_torn_controller(tmp_path):
    """A DIR/build/<hash>/lib*.so of 0 bytes (what a killed build used to leave) is rebuilt, not
    loaded."""
    from mrmgen.runtime.campaign.runner import _controller_libs

    chain = load(EXAMPLE)
    h = chain.config_hash()
    lib = tmp_path / "build" / h[:16] / f"lib{chain.name}_ctrl.so"
    lib.parent.mkdir(parents=True)
    lib.write_bytes(b"")
    libs = _controller_libs({h: chain}, tmp_path)
    assert libs[h] == str(lib) and intact_library(lib)
    load_shared(lib)
