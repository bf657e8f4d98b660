"""A generated folder read and written by several stages at once, and generated again over its
build (issue 29, items 3 and 4): every stage that reads a generated folder holds its lock (shared
for readers, exclusive for writers) and checks that the folder holds its own configuration; a new
generation drops the build products of the earlier one that mrmgen build recorded, and verify
names a library there that is not this generation's."""

from __future__ import annotations

import json
import shutil

import pytest
from conftest import run_cli, to_toml

from mrmgen.codegen.output_dir import locked
from mrmgen.config import load
from mrmgen.errors import NotGeneratedError, OutputDirError
from mrmgen.runtime.testdata.chains import random_config

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")


def configs(tmp_path, b_name: str):
    """a.toml and b.toml: b is a (named `b_name`) with the torque limited to 0.1 N m, which the arm
    can bear (the design refuses a limit it cannot) and a's run exceeds (0.126 N m in 0.1 s)."""
    a = random_config(1, 3, name="a")
    b = random_config(1, 3, name=b_name)
    b.setdefault("controller", {})["torque_limit"] = 0.1
    pa, pb = tmp_path / "a.toml", tmp_path / "b.toml"
    pa.write_text(to_toml(a))
    pb.write_text(to_toml(b))
    return pa, pb


@pytest.fixture
def two(tmp_path):
    return configs(tmp_path, "b")


def test_a_generate_into_the_folder_a_run_reads_is_refused(tmp_path):
    """`run a.toml -o mix`, and at its [3/5] `generate b.toml -o mix/generated` (b: the same
    robot, its torque limited to 0.1 N m): the generate is refused, and the run simulates a's
    controller (it simulated b's before, and reported max_abs_torque_nm 0.1)."""
    from mrmgen import api

    a, b = configs(tmp_path, "a")
    out = tmp_path / "mix"
    meanwhile = {}

    def log(line: str) -> None:
        if line.startswith("[3/5]"):
            meanwhile["generate"] = run_cli("generate", b, "-o", out / "generated")

    result = api.run(a, out, duration=0.1, log=log)
    r = meanwhile["generate"]
    assert r.returncode == 2 and "another mrmgen is" in r.stderr and "Traceback" not in r.stderr, r.stderr
    manifest = json.loads((out / "generated" / "manifest.json").read_text())
    assert manifest["robot"] == "a" and manifest["config_sha256"] == load(a).config_hash()
    assert result.metrics is not None and result.metrics["max_abs_torque_nm"] > 0.1


def test_readers_check_the_folder_holds_their_configuration(tmp_path, two):
    from mrmgen.runtime.ccontroller import folder_controller

    a, b = two
    out = tmp_path / "S"
    assert run_cli("generate", b, "-o", out).returncode == 0
    chain = load(a)
    with pytest.raises(NotGeneratedError, match="generated from another configuration"):
        folder_controller(out, chain, chain.simulation.initial_position)


def test_a_writer_waits_for_no_reader_and_a_reader_for_no_writer(tmp_path, two):
    """A folder a reader holds (shared) refuses generate and build; one a writer holds refuses
    verify and the readers."""
    from mrmgen.runtime.ccontroller import folder_controller

    a, _ = two
    out = tmp_path / "S"
    assert run_cli("generate", a, "-o", out).returncode == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    with locked(out, exclusive=False):
        for argv in (("generate", a, "-o", out), ("build", out)):
            r = run_cli(*argv)
            assert r.returncode == 2 and "another mrmgen is" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    chain = load(a)
    with locked(out):
        r = run_cli("verify", out, "--config", a, "--samples", "2")
        assert r.returncode == 2 and "another mrmgen is writing this folder" in r.stderr, r.stderr
    with locked(out, exclusive=False):  # two readers at once are fine
        folder_controller(out, chain, chain.simulation.initial_position)


def test_a_new_generation_drops_the_library_built_from_the_earlier_one(tmp_path, two):
    """generate a, build, generate b, verify --config b: liba.a (built for a, saturating at a's
    limit) is gone, the user's own file stays, and verify passes on b's own files."""
    a, b = two
    out = tmp_path / "S"
    assert run_cli("generate", a, "-o", out).returncode == 0
    assert run_cli("build", out).returncode == 0
    assert (out / "liba.a").is_file()
    (out / "notes.txt").write_text("mine")
    r = run_cli("generate", b, "-o", out)
    assert r.returncode == 0, r.stderr
    assert not (out / "liba.a").exists() and not list(out.glob("a_*.o"))
    assert (out / "notes.txt").read_text() == "mine"
    r = run_cli("verify", out, "--config", b, "--samples", "5")
    assert r.returncode == 0, r.stdout + r.stderr
    assert run_cli("build", out).returncode == 0 and (out / "libb.a").is_file()


@pytest.mark.parametrize("how", ["built with make", "changed after the build"])
def test_a_library_not_of_this_generation_is_kept_named_and_fails_verify(tmp_path, two, how):
    """A library mrmgen build did not record (the user's own make), or one changed since: not
    mrmgen's to remove, so generate keeps it and says so, and verify is a MISMATCH naming it."""
    import subprocess

    a, b = two
    out = tmp_path / "S"
    assert run_cli("generate", a, "-o", out).returncode == 0
    if how == "built with make":
        subprocess.run(["make", "-s"], cwd=out, check=True, capture_output=True)
    else:
        assert run_cli("build", out).returncode == 0
        (out / "liba.a").write_bytes((out / "liba.a").read_bytes() + b"\n")
    r = run_cli("generate", b, "-o", out)
    assert r.returncode == 0 and (out / "liba.a").is_file()
    assert f"{out / 'liba.a'}: " in r.stderr and "earlier generation" in r.stderr, r.stderr
    r = run_cli("verify", out, "--config", b, "--samples", "5")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "MISMATCH: liba.a: " in r.stdout and "not built from this generation" in r.stdout, r.stdout


def test_build_refuses_a_link_at_a_product_name(tmp_path, two):
    a, _ = two
    out = tmp_path / "S"
    assert run_cli("generate", a, "-o", out).returncode == 0
    victim = tmp_path / "victim"
    victim.write_text("keep me")
    (out / "liba.a").symlink_to(victim)
    r = run_cli("build", out)
    assert r.returncode == 2 and f"{out / 'liba.a'}: " in r.stderr and "link" in r.stderr, r.stderr
    assert victim.read_text() == "keep me" and (out / "liba.a").is_symlink()


def test_run_refuses_an_output_that_is_a_file_before_deriving(tmp_path, two, monkeypatch):
    """`run -o FILE` (issue 29, item 8): refused at once, nothing derived."""
    from mrmgen import api, derivation

    a, _ = two
    out = tmp_path / "file"
    out.write_text("mine")

    def refuse(*args, **kw):
        raise AssertionError("derived before the output was checked")

    monkeypatch.setattr(derivation, "derive_model", refuse)
    with pytest.raises(OutputDirError, match="is not a folder"):
        api.run(a, out)
    assert out.read_text() == "mine"
    r = run_cli("run", a, "-o", out)
    assert r.returncode == 2 and f"{out}: " in r.stderr and "Traceback" not in r.stderr, r.stderr
