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
    """JSON: its parser's recursion, named; TOML: refused before its parser sees it."""
    (tmp_path / name).write_text(text)
    cfg = _with_catalogue(tmp_path, name)
    with pytest.raises(ConfigError, match="nested too deeply|nested 200000 deep") as e:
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


# ----------------------------------------------------------------------------- bounded before parsing
# (issue 29, item 7: a 100 KB TOML with one 50,000-part dotted key ran for more than 120 s)


def _key_of(parts: int) -> str:
    return "a" + ".a" * (parts - 1)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        (_key_of(50_000) + " = 1\n", ("dotted key of 50000 parts", "line 1")),
        ('[robot]\nname = "r"\nx = { ' + _key_of(40_000) + " = 1 }\n", ("dotted key of 40000 parts", "line 3")),
        ("x = " + "[" * 5000 + "]" * 5000 + "\n", ("nested 5000 deep",)),
        ("x = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n", ("nested 3000 deep",)),
    ],
    ids=["dotted key", "dotted key in an inline table", "arrays", "inline tables"],
)
def test_a_toml_too_deep_or_too_dotted_is_refused_before_it_is_parsed(tmp_path, text, words):
    cfg = tmp_path / "robot.toml"
    cfg.write_text(text)
    refused(cli("generate", cfg, "-o", tmp_path / "out", timeout=60), str(cfg), *words)
    assert not (tmp_path / "out").exists()


def test_a_toml_over_its_size_bound_is_refused(tmp_path):
    from mrmgen.inputs import MAX_TOML_BYTES

    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text() + "#" * MAX_TOML_BYTES + "\n")
    with pytest.raises(ConfigError, match="larger than 1 MiB"):
        load(cfg)


def test_strings_and_comments_are_not_keys(tmp_path):
    """Dots and brackets inside strings, multi-line strings and comments count for nothing: only
    keys and nesting are bounded."""
    from mrmgen.inputs import parse_toml

    many = "." * 100 + "[" * 100
    text = f"a = \"{many}\"\nb = '{many}'\nc = \"\"\"\n{many}\n\"\"\"\nd = '''{many}'''\n# {many}\ne.f.g = 1.5e3\n"
    assert parse_toml(text, "t.toml")["e"] == {"f": {"g": 1500.0}}


# the numeric options: each bounded, the error naming the option (exit status 2)
@pytest.mark.parametrize(
    "argv",
    [
        ("tune", EXAMPLE, "-o", "OUT/t.toml", "--budget", "1000000000"),
        ("tune", EXAMPLE, "-o", "OUT/t.toml", "--plants", "100000000"),
        ("tune", EXAMPLE, "-o", "OUT/t.toml", "--workers", "100000000"),
        ("campaign", EXAMPLE, "-o", "OUT/c", "--samples", "2", "--workers", "100000000"),
        ("verify", EXAMPLE, "--samples", "1000000000"),
        ("simulate", EXAMPLE, "-o", "OUT/s", "--seed", str(2**64)),
        ("campaign", EXAMPLE, "-o", "OUT/c", "--samples", "2", "--seed", str(2**64)),
    ],
    ids=["budget", "plants", "tune workers", "campaign workers", "verify samples", "simulate seed", "campaign seed"],
)
def test_every_numeric_option_is_bounded(tmp_path, argv):
    argv = [str(a).replace("OUT", str(tmp_path)) for a in argv]
    option = next(a for a in argv if a.startswith("--") and a not in ("--samples",) or a == argv[-2])
    r = cli(*argv, timeout=60)
    assert r.returncode == 2, r.stdout + r.stderr
    last = r.stderr.strip().splitlines()[-1]
    assert argv[-2] in last and "at most" in last and "Traceback" not in r.stderr, (option, r.stderr)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("call", "arg"),
    [
        (lambda api, out: api.tune(EXAMPLE, out / "t.toml", 10**9), "budget"),
        (lambda api, out: api.tune(EXAMPLE, out / "t.toml", plants=10**8), "plants"),
        (lambda api, out: api.verify(EXAMPLE, samples=10**9), "samples"),
        (lambda api, out: api.campaign(EXAMPLE, out / "c", 2, workers=10**8), "workers"),
        (lambda api, out: api.simulate(EXAMPLE, seed=2**64), "seed"),
    ],
)
def test_every_numeric_api_argument_is_bounded(tmp_path, call, arg):
    from mrmgen import api

    with pytest.raises(ValueError, match=f"^{arg}: must be at most"):
        call(api, tmp_path)
    assert list(tmp_path.iterdir()) == []
