"""The cache and the library loader against another user (issue 29, item 2): a cache below a
folder another user can write is not used, and a library is loaded from the bytes of one file
descriptor, checked (owner, mode, recorded SHA-256), so a folder swapped between the check and the
load runs nobody else's code. The other user is uid 65534 (nobody), taken on by a forked child
with os.setuid, which needs root: the tests skip elsewhere."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ANSWER_SOURCE, answer, repo_env

from mrmgen.runtime.build import compile_shared

NOBODY = 65534
pytestmark = pytest.mark.skipif(os.geteuid() != 0, reason="taking on another uid needs root")

# a library whose constructor leaves a mark: code that must never run in mrmgen's process
EVIL_SOURCE = r"""
#include <stdio.h>
__attribute__((constructor)) static void planted(void) {
    FILE *f = fopen("MARKER", "a");
    if (f) { fputs("ran\n", f); fclose(f); }
}
int answer(void);
int answer(void) { return 666; }
"""

# Forks a child that becomes uid 65534 in `root` (its cwd: no need to reach it through folders
# only root may enter) and swaps two of its entries there in a loop with renameat2
# RENAME_EXCHANGE, while this process runs the body the test gives; prints the body's results.
SWAPPER = r"""
import ctypes, json, os, signal, sys
root, a, b = sys.argv[1], sys.argv[2].encode(), sys.argv[3].encode()
libc = ctypes.CDLL(None, use_errno=True)
exchange = libc.renameat2
exchange.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
pid = os.fork()
if pid == 0:
    os.chdir(root)
    os.setgid(NOBODY)
    os.setuid(NOBODY)
    while True:
        exchange(-100, a, -100, b, 2)
results = []
try:
    BODY
finally:
    os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)
print(json.dumps(results))
""".replace("NOBODY", str(NOBODY))


def swapping(root: Path, a: str, b: str, body: str, env: dict | None = None) -> tuple[list, str]:
    """What `body` appends to `results` while another user swaps `root/a` and `root/b`; stderr."""
    code = SWAPPER.replace("BODY", body.strip().replace("\n", "\n    "))
    argv = [sys.executable, "-c", code, str(root), a, b]
    r = subprocess.run(argv, capture_output=True, text=True, env=env or repo_env(), timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1]), r.stderr


def evil_library(tmp_path: Path, out: Path, marker: Path) -> Path:
    src = tmp_path / "evil.c"
    src.write_text(EVIL_SOURCE.replace("MARKER", str(marker)))
    return compile_shared(tmp_path, out, sources=[src])


def chown_tree(path: Path, uid: int) -> None:
    for p in [path, *path.rglob("*")]:
        os.chown(p, uid, uid, follow_symlinks=False)


ATTEMPTS = 40


def variant(i: int) -> str:
    """Distinct sources of the same library: distinct files, each loaded afresh."""
    return ANSWER_SOURCE + f"/* variant {i} */\n"


def test_a_cache_below_another_users_folder_runs_none_of_their_code(tmp_path):
    """XDG_CACHE_HOME owned by another user, mode 0777: they swap mrmgen/ for a folder of their own,
    laid out as the cache is, in a loop. Each of the libraries is loaded once while they do; their
    constructor never runs, every load answers 42, and the one line says why the cache is refused."""
    marker = tmp_path / "marker"
    xdg = tmp_path / "xdg"
    xdg.mkdir(mode=0o755)
    build = (
        "from mrmgen.runtime.build import cached_shared_library\n"
        "from conftest import ANSWER_SOURCE\n"
        f"for i in range({ATTEMPTS}):\n"
        "    cached_shared_library('answer', ANSWER_SOURCE + f'/* variant {i} */\\n')\n"
    )
    env = {**repo_env(), "XDG_CACHE_HOME": str(xdg)}
    env["PYTHONPATH"] += os.pathsep + str(Path(__file__).parent)  # conftest's ANSWER_SOURCE
    subprocess.run([sys.executable, "-c", build], check=True, env=env)  # the user's own cache, before
    entries = sorted(p for p in (xdg / "mrmgen").iterdir() if not p.name.startswith("."))
    assert len(entries) == ATTEMPTS
    evil = xdg / "evil"
    for e in entries:  # the same layout, their libraries
        lib = next(e.glob("*.so"))
        evil_library(tmp_path, evil / e.name / lib.name, marker)
    chown_tree(evil, NOBODY)
    os.chown(xdg, NOBODY, NOBODY)
    xdg.chmod(0o777)
    body = (
        "import ctypes\n"
        "from conftest import ANSWER_SOURCE\n"
        "from mrmgen.runtime.build import cached_shared_library, load_shared\n"
        f"for i in range({ATTEMPTS}):\n"
        "    try:\n"
        "        f = load_shared(cached_shared_library('answer', ANSWER_SOURCE + f'/* variant {i} */\\n')).answer\n"
        "        f.restype = ctypes.c_int\n"
        "        results.append(f())\n"
        "    except Exception as exc:\n"
        "        results.append(type(exc).__name__ + ': ' + str(exc))\n"
    )
    results, err = swapping(xdg, "mrmgen", "evil", body, env)
    assert not marker.exists(), results
    assert results == [42] * ATTEMPTS, results
    said = [ln for ln in err.splitlines() if "mrmgen cache" in ln]
    assert len(said) == 1 and f"{xdg} is owned by uid {NOBODY}" in said[0], err


def test_a_library_swapped_between_the_check_and_the_load_is_never_run(tmp_path):
    """load_shared on a library in a folder another user can write, who swaps it for theirs (with
    a SHA-256 beside that matches theirs) in a loop: it loads ours or refuses theirs, naming the
    owner; their constructor never runs."""
    marker = tmp_path / "marker"
    shared = tmp_path / "shared"
    shared.mkdir()
    for i in range(ATTEMPTS):
        src = tmp_path / f"answer{i}.c"
        src.write_text(variant(i))
        compile_shared(tmp_path, shared / f"ours{i}" / "libanswer.so", sources=[src])
        evil_library(tmp_path, shared / f"theirs{i}" / "libanswer.so", marker)
        chown_tree(shared / f"theirs{i}", NOBODY)
    os.chown(shared, NOBODY, NOBODY)
    shared.chmod(0o777)
    # one swapper per pair would be ATTEMPTS processes: swap the pair of attempt i as it comes
    body = (
        "import ctypes\n"
        "from mrmgen.runtime.build import load_shared\n"
        f"for i in range({ATTEMPTS}):\n"
        "    os.kill(pid, signal.SIGSTOP)\n"
        f"    os.rename({str(shared)!r} + f'/ours{{i}}', {str(shared)!r} + '/a')\n"
        f"    os.rename({str(shared)!r} + f'/theirs{{i}}', {str(shared)!r} + '/b')\n"
        "    os.kill(pid, signal.SIGCONT)\n"
        f"    first = os.stat({str(shared)!r} + '/a').st_ino\n"
        f"    while os.stat({str(shared)!r} + '/a').st_ino == first:  # until the swapper runs again\n"
        "        pass\n"
        "    try:\n"
        f"        f = load_shared({str(shared)!r} + '/a/libanswer.so').answer\n"
        "        f.restype = ctypes.c_int\n"
        "        results.append(f())\n"
        "    except Exception as exc:\n"
        "        results.append(type(exc).__name__ + ': ' + str(exc))\n"
        "    os.kill(pid, signal.SIGSTOP)\n"
        f"    for name in ('a', 'b'):\n"
        f"        os.rename({str(shared)!r} + '/' + name, {str(shared)!r} + f'/done-{{name}}{{i}}')\n"
        "    os.kill(pid, signal.SIGCONT)\n"
    )
    results, _ = swapping(shared, "a", "b", body)
    assert not marker.exists(), results
    for r in results:
        assert r == 42 or (isinstance(r, str) and "owned by uid 65534" in r), results
    ours = [p for p in shared.glob("done-*/libanswer.so") if p.stat().st_uid == 0]
    assert ours and answer(ours[0]) == 42  # the same loader, nobody swapping: ours loads
