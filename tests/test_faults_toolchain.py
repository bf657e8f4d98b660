"""A machine without a compiler's sanitizer runtime: the probe names the package to install."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import textwrap

import pytest

from mrmgen.runtime.build import sanitizer_problem


def _fake_clang(tmp_path):
    """A 'clang' that compiles but cannot link the sanitizer runtime, as on a machine without
    libclang-rt-dev."""
    exe = tmp_path / "clang"
    exe.write_text(
        "#!/bin/sh\necho '/usr/bin/ld: cannot find /usr/lib/clang/libclang_rt.asan_static-x86_64.a' >&2\nexit 1\n"
    )
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR)
    return exe


def test_missing_sanitizer_runtime_names_the_package(tmp_path):
    problem = sanitizer_problem(str(_fake_clang(tmp_path)))
    assert problem is not None and "libclang-rt-dev" in problem and "apt-get install libclang-rt-dev" in problem


def test_the_installed_compilers_have_their_sanitizer_runtime():
    assert sanitizer_problem("gcc") is None


@pytest.mark.parametrize("ci,outcome", [("", "skipped"), ("1", "failed")])
def test_sanitizer_test_skips_or_fails_under_ci(tmp_path, ci, outcome):
    """Outside CI a missing runtime skips with the package named; under CI it fails."""
    test = tmp_path / "test_probe.py"
    test.write_text(
        textwrap.dedent(f"""
        from conftest import require_sanitizers

        def test_it():
            require_sanitizers({str(_fake_clang(tmp_path))!r})
        """)
    )
    env = {**os.environ, "CI": ci}
    tests_dir = os.path.dirname(__file__)
    r = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", str(test), "--rootdir", str(tmp_path)],
        capture_output=True,
        text=True,
        env={**env, "PYTHONPATH": tests_dir + os.pathsep + env.get("PYTHONPATH", "")},
    )
    assert f"1 {outcome}" in r.stdout, r.stdout + r.stderr
    assert "libclang-rt-dev" in r.stdout and "cannot find" in r.stdout
