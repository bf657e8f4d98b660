"""The compiled-library cache under hostile or damaged folders: only the user's own private,
intact libraries are ever loaded."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from conftest import ANSWER_SOURCE, EXAMPLE, answer, run_cli

from mrmgen.runtime.build import cached_shared_library
from mrmgen.runtime.cache import DIGEST_SUFFIX, cache_root


def test_the_cache_is_private_to_the_user_and_under_xdg_cache_home(cache_home):
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    assert cache_root() == cache_home / "mrmgen"
    assert lib.is_relative_to(cache_home / "mrmgen")
    assert (cache_home / "mrmgen").stat().st_mode & 0o777 == 0o700
    assert answer(lib) == 42
    digest = (lib.parent / (lib.name + DIGEST_SUFFIX)).read_text().strip()
    assert digest == hashlib.sha256(lib.read_bytes()).hexdigest()
    assert cached_shared_library("answer", ANSWER_SOURCE) == lib  # built once
    assert not [p for p in (cache_home / "mrmgen").iterdir() if p.name.startswith(".build-")]


def test_a_library_planted_in_the_shared_temporary_folder_is_not_loaded(cache_home, tmp_path, monkeypatch):
    """The cache used to live at the predictable $TMPDIR/mrmgen-cache-<uid>/<tag>/: anybody could
    plant a library there before the victim's first run."""
    shared_tmp = tmp_path / "tmp"
    shared_tmp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(shared_tmp))
    uid = os.getuid()
    tag = hashlib.sha256(f"-O2\n{ANSWER_SOURCE}".encode()).hexdigest()[:16]
    planted = shared_tmp / f"mrmgen-cache-{uid}" / tag / "libanswer.so"
    planted.parent.mkdir(parents=True)
    planted.write_bytes(b"")  # anything another user wrote
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    assert lib != planted
    assert answer(lib) == 42


@pytest.mark.parametrize("damage", ["empty", "truncated", "no digest", "digest of other"])
def test_a_damaged_library_is_rebuilt_not_loaded(cache_home, damage):
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    good = lib.read_bytes()
    digest = lib.parent / (lib.name + DIGEST_SUFFIX)
    if damage == "empty":
        lib.write_bytes(b"")
    elif damage == "truncated":
        lib.write_bytes(good[: len(good) // 2])
    elif damage == "no digest":
        lib.write_bytes(b"\0" * len(good))
        digest.unlink()
    else:
        digest.write_text(hashlib.sha256(b"something else").hexdigest())
    again = cached_shared_library("answer", ANSWER_SOURCE)
    assert again == lib
    assert hashlib.sha256(again.read_bytes()).hexdigest() == digest.read_text().strip()
    assert again.read_bytes()[:4] == b"\x7fELF"
    assert answer(again) == 42


def test_a_damaged_library_is_replaced_with_the_right_code(cache_home):
    """Code of another source in place of the library: its digest differs, so it is rebuilt; a
    fresh process (no dlopen cache) then runs the right function."""
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    other = cached_shared_library("answer7", ANSWER_SOURCE.replace("42", "7"))
    lib.write_bytes(other.read_bytes())
    cached_shared_library("answer", ANSWER_SOURCE)
    code = "import ctypes, sys; lib = ctypes.CDLL(sys.argv[1]); lib.answer.restype = ctypes.c_int; print(lib.answer())"
    out = subprocess.run([sys.executable, "-c", code, str(lib)], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "42"


def _hostile(root: Path, how: str, tmp_path: Path) -> None:
    if how == "world writable":
        root.mkdir(parents=True)
        root.chmod(0o777)
    elif how == "group writable":
        root.mkdir(parents=True)
        root.chmod(0o770)
    elif how == "symlink":
        elsewhere = tmp_path / "elsewhere"
        elsewhere.mkdir(mode=0o700)
        root.parent.mkdir(parents=True)
        root.symlink_to(elsewhere)
    elif how == "a file":
        root.parent.mkdir(parents=True)
        root.write_text("")
    else:
        if os.getuid() != 0:
            pytest.skip("making a folder another user's needs root")
        root.mkdir(parents=True, mode=0o700)
        os.chown(root, 65534, 65534)


HOSTILE = ["world writable", "group writable", "symlink", "a file", "another user's"]


def _listing(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root.parent)) for p in [root, *root.rglob("*")] if os.path.lexists(p))


@pytest.mark.parametrize("how", HOSTILE)
def test_a_cache_folder_others_can_write_is_not_used(cache_home, tmp_path, how, capsys):
    """Refused with one line naming the folder and why; the run then uses a private temporary
    folder (nothing cached), writes nothing into the refused one, and loads the right code."""
    root = cache_home / "mrmgen"
    _hostile(root, how, tmp_path)
    before = _listing(cache_home)
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    assert answer(lib) == 42
    assert not lib.is_relative_to(cache_home) and not lib.is_relative_to(tmp_path / "elsewhere")
    assert _listing(cache_home) == before
    assert not (tmp_path / "elsewhere").exists() or not any((tmp_path / "elsewhere").iterdir())
    err = capsys.readouterr().err
    assert f"refused as the mrmgen cache: {root}" in err and "private temporary folder" in err, err


@pytest.mark.parametrize("how", ["world writable", "another user's"])
def test_a_hostile_cache_entry_is_not_loaded(cache_home, tmp_path, how):
    """An entry folder inside the private root that is not private (made by hand, or by an old
    copy with another umask) is not trusted: it is replaced by a fresh build."""
    lib = cached_shared_library("answer", ANSWER_SOURCE)
    if how == "world writable":
        lib.parent.chmod(0o777)
    else:
        if os.getuid() != 0:
            pytest.skip("making a folder another user's needs root")
        os.chown(lib.parent, 65534, 65534)
    again = cached_shared_library("answer", ANSWER_SOURCE)
    st = again.parent.stat()
    assert st.st_uid == os.getuid() and st.st_mode & 0o022 == 0
    assert answer(again) == 42


def test_simulate_with_a_hostile_cache_says_so_once_and_caches_nothing(cache_home, tmp_path):
    root = cache_home / "mrmgen"
    root.mkdir(parents=True)
    root.chmod(0o777)
    r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "sim", "--duration", "0.5")
    assert r.returncode in (0, 1) and "Traceback" not in r.stderr, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if "mrmgen cache" in ln]
    assert len(lines) == 1 and str(root) in lines[0] and "writable by its group or by everyone" in lines[0]
    assert list(root.iterdir()) == []
    assert (tmp_path / "sim" / "metrics.json").is_file()


def test_parallel_builders_publish_one_intact_library(cache_home):
    from concurrent.futures import ThreadPoolExecutor

    source = ANSWER_SOURCE.replace("42", "43")
    with ThreadPoolExecutor(4) as pool:
        libs = set(pool.map(lambda _: cached_shared_library("race", source), range(4)))
    (lib,) = libs
    assert answer(lib) == 43
    assert not [p for p in (cache_home / "mrmgen").iterdir() if p.name.startswith(".build-")]


def test_a_killed_builds_leftovers_are_swept_once_stale(cache_home, monkeypatch):
    from mrmgen.runtime import cache

    root = cache_root()
    old, fresh = root / ".build-killed", root / ".build-running"
    for d in (old, fresh, root / ".prune-old"):
        (d / "entry").mkdir(parents=True)
    stale = time.time() - cache.STALE_S - 60
    os.utime(old, (stale, stale))
    os.utime(root / ".prune-old", (stale, stale))
    monkeypatch.setattr(cache, "_swept", set())
    cached_shared_library("answer", ANSWER_SOURCE)
    assert not old.exists() and not (root / ".prune-old").exists()
    assert fresh.exists()  # another process's build in progress stays


def test_the_cache_key_holds_the_flags_and_the_compilers_version(cache_home, tmp_path, monkeypatch):
    """The same source compiled with other flags, or by another version of the same compiler,
    is another library (issue 29, item 8: the plant kernel's key named only the compiler)."""
    from mrmgen import toolchain
    from mrmgen.runtime import build

    def forget_compilers():  # the identity is read once per process
        if hasattr(build, "compiler_identity"):
            build.compiler_identity.cache_clear()

    cc = tmp_path / "cc"
    version = tmp_path / "version"
    cc.write_text(f'#!/bin/sh\nif [ "$1" = --version ]; then cat {version}; exit 0; fi\nexec gcc "$@"\n')
    cc.chmod(0o755)
    monkeypatch.setenv("CC", str(cc))
    version.write_text("cc (mrmgen test) 1.0\n")
    forget_compilers()
    first = cached_shared_library("answer", ANSWER_SOURCE)
    assert cached_shared_library("answer", ANSWER_SOURCE) == first
    version.write_text("cc (mrmgen test) 2.0\n")  # the compiler upgraded
    forget_compilers()
    upgraded = cached_shared_library("answer", ANSWER_SOURCE)
    assert upgraded != first
    strict = toolchain.strict
    monkeypatch.setattr(toolchain, "strict", lambda p: [*strict(p), "-fno-inline"])
    assert cached_shared_library("answer", ANSWER_SOURCE) not in (first, upgraded)
    forget_compilers()
