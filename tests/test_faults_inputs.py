"""Input files that are not what they claim: a FIFO, a device, a file too large, nesting too deep
for the parsers, a URDF deeper than Pinocchio's parser can take. Each is one error line naming the
file (and the key that named it), exit status 2, no hang, no traceback, nothing written."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.config import MAX_INPUT_BYTES, ConfigError, load
from mrmgen.urdf.sanity import MAX_URDF_DEPTH, check_urdf

IMPROV = EXAMPLE.parent / "improv4.toml"


def cli(*args, timeout: float = 60) -> subprocess.CompletedProcess:
    return run_cli(*args, timeout=timeout)


def refused(r: subprocess.CompletedProcess, *words: str) -> None:
    assert r.returncode == 2, r.stdout + r.stderr
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr


@pytest.fixture
def fifo(tmp_path) -> Path:
    p = tmp_path / "robot.toml"
    os.mkfifo(p)
    return p


def test_a_fifo_as_configuration_is_refused_not_waited_on(fifo, tmp_path):
    refused(cli("generate", fifo, "-o", tmp_path / "out", timeout=30), str(fifo), "not a regular file")
    assert not (tmp_path / "out").exists()


def test_a_device_as_configuration_is_refused(tmp_path):
    refused(cli("generate", "/dev/zero", "-o", tmp_path / "out", timeout=30), "/dev/zero", "not a regular file")


def test_a_configuration_over_the_size_bound_is_refused(tmp_path):
    big = tmp_path / "big.toml"
    with open(big, "wb") as f:
        f.truncate(MAX_INPUT_BYTES + 1)  # sparse: no disk used
    with pytest.raises(ConfigError, match="larger than 64 MiB"):
        load(big)


def _with_catalogue(tmp_path: Path, catalogue: str) -> Path:
    text = IMPROV.read_text().replace('"improv/modules.json"', f'"{catalogue}"')
    cfg = tmp_path / "improv4.toml"
    cfg.write_text(text)
    return cfg


@pytest.mark.parametrize("kind", ["fifo.json", "fifo.toml", "/dev/zero"])
def test_a_fifo_or_device_as_catalogue_is_refused(tmp_path, kind):
    if kind.startswith("fifo"):
        os.mkfifo(tmp_path / kind)
    cfg = _with_catalogue(tmp_path, kind)
    refused(cli("generate", cfg, "-o", tmp_path / "out", timeout=30), str(cfg), "robot.catalogue", "not a regular file")


@pytest.mark.parametrize(
    "name, text", [("deep.json", "[" * 200_000), ("deep.toml", "modules = " + "[" * 200_000)], ids=["json", "toml"]
)
def test_a_deeply_nested_catalogue_is_a_syntax_error(tmp_path, name, text):
    (tmp_path / name).write_text(text)
    cfg = _with_catalogue(tmp_path, name)
    with pytest.raises(ConfigError, match="nested too deeply") as e:
        load(cfg)
    assert name in e.value.file


def urdf(depth: int) -> str:
    parts = ['<robot name="r">', '<link name="l0"/>']
    for i in range(1, depth + 1):
        parts.append(f'<link name="l{i}"/>')
        parts.append(f'<joint name="j{i}" type="fixed"><parent link="l{i - 1}"/><child link="l{i}"/></joint>')
    return "\n".join([*parts, "</robot>"])


def test_a_urdf_deeper_than_the_parser_takes_is_refused_before_it_crashes(tmp_path):
    """4,000 fixed links in a row crashed Pinocchio's parser (exit 139)."""
    deep = tmp_path / "deep.urdf"
    deep.write_text(urdf(4000))
    refused(cli("import-urdf", deep, "--list"), str(deep), f"more than {MAX_URDF_DEPTH} are refused")


def test_a_urdf_at_the_depth_bound_passes_the_check(tmp_path):
    ok = tmp_path / "ok.urdf"
    ok.write_text(urdf(MAX_URDF_DEPTH))
    check_urdf(ok)
    over = tmp_path / "over.urdf"
    over.write_text(urdf(MAX_URDF_DEPTH + 1))
    with pytest.raises(ConfigError, match=f"is {MAX_URDF_DEPTH + 1} links below the root"):
        check_urdf(over)


def test_a_fifo_as_urdf_is_refused(tmp_path):
    p = tmp_path / "robot.urdf"
    os.mkfifo(p)
    refused(cli("import-urdf", p, "--list", timeout=30), str(p), "not a regular file")
