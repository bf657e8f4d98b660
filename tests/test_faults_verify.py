"""`verify FOLDER --config` against a tampered folder: every file is checked against the SHA-256
its manifest records, and the compiled controller against the Python reference step by step, so
a changed limit is found even when the manifest was changed to match."""

from __future__ import annotations

import hashlib
import json
import re
import shutil
from pathlib import Path

import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.runtime.validation.verify import changed_files


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("gen") / "paper_2dof"
    generate_folder(load(EXAMPLE), out)
    return out


def copy_of(src: Path, dest: Path) -> Path:
    return Path(shutil.copytree(src, dest))


def verify(folder: Path):
    return run_cli("verify", folder, "--config", EXAMPLE, "--samples", "20")


def raise_torque_limit(folder: Path) -> None:
    src = folder / "paper_2dof_controller.c"
    text, k = re.subn(r"(TAU_LIM\[NJ\] = \{)2\.0,", r"\g<1>2000.0,", src.read_text())
    assert k == 1
    src.write_text(text)


def test_the_manifest_records_every_files_sha256(generated):
    manifest = json.loads((generated / "manifest.json").read_text())
    assert sorted(manifest["sha256"]) == sorted(f for f in manifest["files"] if f != "manifest.json")
    for rel, digest in manifest["sha256"].items():
        assert hashlib.sha256((generated / rel).read_bytes()).hexdigest() == digest
    assert changed_files(generated, manifest) == []


def test_an_untouched_folder_passes_with_the_controller_checked(generated):
    r = verify(generated)
    assert r.returncode == 0, r.stdout + r.stderr
    for signal in ("tau", "q_d", "x_hd", "status"):
        assert re.search(rf"paper_2dof_ctrl_step {signal} +300 .* ok$", r.stdout, re.M), r.stdout


def test_every_file_is_checked(generated, tmp_path):
    folder = copy_of(generated, tmp_path / "g")
    manifest = json.loads((folder / "manifest.json").read_text())
    for rel in manifest["sha256"]:
        before = (folder / rel).read_bytes()
        (folder / rel).write_bytes(before + b" ")
        assert [w.split(":")[0] for w in changed_files(folder, manifest)] == [rel]
        (folder / rel).unlink()
        assert [w.split(":")[0] for w in changed_files(folder, manifest)] == [rel]
        (folder / rel).write_bytes(before)


def test_a_raised_torque_limit_is_a_mismatch(generated, tmp_path):
    folder = copy_of(generated, tmp_path / "g")
    raise_torque_limit(folder)
    r = verify(folder)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "MISMATCH: paper_2dof_controller.c: SHA-256" in r.stdout
    assert r.stdout.strip().endswith("paper_2dof: MISMATCH")


def test_a_raised_torque_limit_is_found_with_a_matching_manifest(generated, tmp_path):
    folder = copy_of(generated, tmp_path / "g")
    raise_torque_limit(folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    src = (folder / "paper_2dof_controller.c").read_bytes()
    manifest["sha256"]["paper_2dof_controller.c"] = hashlib.sha256(src).hexdigest()
    (folder / "manifest.json").write_text(json.dumps(manifest))
    r = verify(folder)
    assert r.returncode == 1, r.stdout + r.stderr
    assert re.search(r"paper_2dof_ctrl_step tau .* MISMATCH at step", r.stdout), r.stdout
    assert "SHA-256" not in r.stdout


def test_a_manifest_without_digests_is_refused(generated, tmp_path):
    folder = copy_of(generated, tmp_path / "g")
    manifest = json.loads((folder / "manifest.json").read_text())
    del manifest["sha256"]
    (folder / "manifest.json").write_text(json.dumps(manifest))
    r = verify(folder)
    assert r.returncode == 2 and "records no SHA-256" in r.stderr and "Traceback" not in r.stderr, r.stderr
