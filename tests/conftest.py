"""Shared test helpers: a tiny TOML writer (the configurations under test are built as data),
the CLI in a subprocess, the robots of example-robot-data, the skip marks of missing tools."""

from __future__ import annotations

import importlib.metadata
import math
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "paper_2dof.toml"

# A suite started in the background by a shell without job control (`cmd &` in a script, nohup)
# inherits SIGINT ignored, and so would every mrmgen it starts: an ignored signal stays ignored
# across exec, and Python then installs no handler, so the Ctrl-C tests' signal would do nothing.
# They test mrmgen's handling of Ctrl-C, not the shell's: the children get the default.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


def site_config() -> dict:
    """The docs site's mkdocs.yml, as data."""
    import yaml

    return yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))


def nav_pages(entry) -> list[str]:
    """The page files under one entry of mkdocs.yml's nav (a page, a list or a titled section)."""
    if isinstance(entry, str):
        return [entry]
    if isinstance(entry, list):
        return [p for e in entry for p in nav_pages(e)]
    return [p for value in entry.values() for p in nav_pages(value)]


# the smallest C library the build and cache tests compile: answer() returns 42
ANSWER_SOURCE = "int answer(void);\nint answer(void) { return 42; }\n"


def answer(lib: Path) -> int:
    """What answer() of the shared library `lib` returns."""
    import ctypes

    from mrmgen.runtime.build import load_shared

    fn = load_shared(lib).answer
    fn.restype = ctypes.c_int
    return fn()


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        if isinstance(v, float) and math.isnan(v):
            return "nan"
        if isinstance(v, float) and math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(type(v))


def to_toml(data: dict) -> str:
    """Enough TOML for configurations: scalars, lists, tables, arrays of tables one level deep."""
    lines: list[str] = []

    def table(prefix: str, d: dict, header: str | None) -> None:
        if header:
            lines.append(header)
        subs = []
        for k, v in d.items():
            if isinstance(v, dict):
                subs.append((k, v))
            elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
                subs.append((k, v))
            else:
                lines.append(f"{k} = {_toml_value(v)}")
        for k, v in subs:
            name = f"{prefix}{k}"
            if isinstance(v, dict):
                table(f"{name}.", v, f"[{name}]")
            else:
                for item in v:
                    table(f"{name}.", item, f"[[{name}]]")

    table("", data, None)
    return "\n".join(lines) + "\n"


def base_config() -> dict:
    """A valid two-joint configuration as data, for tests to break one key at a time."""
    joint = lambda name, xyz: {  # noqa: E731
        "name": name,
        "axis": [0.0, 0.0, 1.0],
        "origin_xyz": xyz,
        "rotor_inertia": 5e-5,
        "gear_ratio": 100.0,
        "friction": {"viscous": 0.002, "coulomb": 0.01, "static": 0.005, "stribeck": 20.0},
        "link": {"mass": 1.0, "com": [0.15, 0.0, 0.0], "inertia": [1e-3, 1e-3, 1e-3, 0.0, 0.0, 0.0]},
    }
    return {
        "robot": {"name": "arm2"},
        "tool": {"origin_xyz": [0.25, 0.0, 0.0]},
        "joints": [joint("j1", [0.0, 0.0, 0.1]), joint("j2", [0.3, 0.0, 0.0])],
    }


def under_hash_seeds(code: str, seeds: tuple[str, ...] = ("1", "2")) -> list[str]:
    """What `code` prints in fresh interpreters with different PYTHONHASHSEED: equal outputs
    show that no set or dict ordering of strings leaks into the result."""
    import os

    outs = []
    for seed in seeds:
        r = subprocess.run(
            [sys.executable, "-c", code], env=dict(os.environ, PYTHONHASHSEED=seed), capture_output=True, text=True
        )
        assert r.returncode == 0, r.stdout + r.stderr
        outs.append(r.stdout)
    return outs


def strict_load(text: str):
    """`text` read as JSON that refuses NaN and Infinity, which json.loads would take."""
    import json

    def refuse(name):
        raise ValueError(f"not strict JSON: {name}")

    return json.loads(text, parse_constant=refuse)


def run_cli(
    *args: str, cwd: Path | None = None, env: dict[str, str] | None = None, timeout: float | None = None
) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "mrmgen.cli", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=timeout,
    )


def repo_env() -> dict[str, str]:
    """The environment with this repository first on PYTHONPATH, for a Python started elsewhere."""
    import os

    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


def build_site(dest: Path) -> subprocess.CompletedProcess:
    """`mkdocs build --strict` of the documentation site into `dest`, as .ci/run builds it."""
    return subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(dest)],
        cwd=ROOT,
        env={**repo_env(), "NO_MKDOCS_2_WARNING": "1"},
        capture_output=True,
        text=True,
        timeout=300,
    )


def current_umask() -> int:
    """The process's umask (reading it means setting it: set back at once)."""
    import os

    mask = os.umask(0)
    os.umask(mask)
    return mask


def without_tools() -> dict[str, str]:
    """The environment with PATH holding only the Python interpreter's folder: no compiler, no emulator."""
    import os

    return dict(os.environ, PATH=os.path.dirname(sys.executable))


@pytest.fixture
def write_config(tmp_path):
    def write(data: dict | str, name: str = "robot.toml") -> Path:
        p = tmp_path / name
        p.write_text(data if isinstance(data, str) else to_toml(data))
        return p

    return write


@pytest.fixture
def tiny_config(tmp_path) -> Path:
    """A valid one-joint configuration, tmp_path/tiny.toml: the quickest to generate."""
    from mrmgen.runtime.testdata.chains import random_config

    p = tmp_path / "tiny.toml"
    p.write_text(to_toml(random_config(1, 3, name="tiny")))
    return p


@pytest.fixture
def cache_home(tmp_path, monkeypatch) -> Path:
    """XDG_CACHE_HOME in the test's own folder: mrmgen's user cache starts empty and stays there."""
    home = tmp_path / "xdg"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    return home


def robot_file(rel: str) -> Path:
    """The file `rel` under robots/ of the installed example-robot-data (a test dependency)."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.fail("the test dependency example-robot-data is not installed (pip install example-robot-data)")
    for f in dist.files or []:
        if f.as_posix().endswith("robots/" + rel):
            return Path(dist.locate_file(f))
    pytest.skip(f"{rel} is not in the installed example-robot-data {dist.version}")


def needs_target(name: str) -> pytest.MarkDecorator:
    """Skip where the target's compiler or emulator is missing (.ci/install installs them all)."""
    from mrmgen.targets import TARGETS

    t = TARGETS[name]
    return pytest.mark.skipif(
        not (shutil.which(t.cc) and shutil.which(t.run[0])),
        reason=f"needs {t.packages} and {t.emulator_package} (.ci/install)",
    )


def require_sanitizers(cc: str | None = None) -> None:
    """Skip a sanitizer test where `cc` cannot link ASan/UBSan programs, with a message naming the
    package to install; under CI (the `CI` environment variable set) fail instead: CI must have it."""
    import os

    from mrmgen.runtime.build import sanitizer_problem

    problem = sanitizer_problem(cc)
    if problem is None:
        return
    if os.environ.get("CI"):
        pytest.fail(problem, pytrace=False)
    pytest.skip(problem)


# What runs inside a private mount namespace (`unshare -m`): DISK mounted as a small tmpfs with
# the given options, the command run with DISK in its arguments and environment replaced, then
# what DISK holds listed; all printed as one JSON line.
_IN_MOUNT = r"""
import json, os, subprocess, sys
disk, options, ro = sys.argv[1], sys.argv[2], sys.argv[3] == "ro"
argv, env = json.loads(sys.argv[4]), json.loads(sys.argv[5])
subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", disk], check=True)
if ro:
    subprocess.run(["mount", "-o", "remount,ro", disk], check=True)
r = subprocess.run(argv, capture_output=True, text=True, env=env)
left = sorted(os.path.relpath(os.path.join(d, n), disk) for d, ds, fs in os.walk(disk) for n in ds + fs)
print(json.dumps({"returncode": r.returncode, "stdout": r.stdout, "stderr": r.stderr, "left": left}))
"""


def on_small_disk(
    tmp_path: Path, how: str, *args: str, env: dict[str, str] | None = None
) -> tuple[subprocess.CompletedProcess, list[str]]:
    """`mrmgen *args` where the folder DISK (the placeholder in `args` and in `env`'s values) is a
    file system that refuses: "full" (a 64 KiB tmpfs), "read-only" or "noexec"; in a mount
    namespace of its own (`unshare -m`), so nothing stays mounted. The result, and the paths left
    on DISK after it. Skipped where a mount namespace cannot be made (not root, no unshare)."""
    import json
    import os

    disk = tmp_path / "disk"
    disk.mkdir(exist_ok=True)
    options = {"full": "size=64k", "read-only": "size=1m", "noexec": "size=64m,noexec"}[how]
    probe = subprocess.run(["unshare", "-m", "--propagation", "private", "true"], capture_output=True)
    if shutil.which("unshare") is None or probe.returncode != 0:
        pytest.skip(f"a mount namespace cannot be made here (unshare -m: {probe.stderr.decode().strip()})")
    env = {k: v.replace("DISK", str(disk)) for k, v in (env or repo_env()).items()}
    argv = [sys.executable, "-m", "mrmgen.cli", *(str(a).replace("DISK", str(disk)) for a in args)]
    script = [sys.executable, "-c", _IN_MOUNT, str(disk), options, "ro" if how == "read-only" else "rw"]
    r = subprocess.run(
        ["unshare", "-m", "--propagation", "private", *script, json.dumps(argv), json.dumps(env)],
        capture_output=True,
        text=True,
        timeout=900,
        env=os.environ,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    done = subprocess.CompletedProcess(argv, out["returncode"], out["stdout"], out["stderr"])
    return done, out["left"]


def pytest_terminal_summary(terminalreporter) -> None:
    """How many of the documentation's command blocks ran (tests/test_docs_commands.py)."""
    docs = sys.modules.get("test_docs_commands")
    if docs is not None and docs.RAN:
        terminalreporter.write_line(docs.summary())
