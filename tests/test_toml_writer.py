"""The configuration files `assemble` and `import-urdf` write (mrmgen.toml_writer): comments a
user or a tool can keep, text that reads back as what was meant, byte-identical when repeated."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
import tomlkit
from conftest import ROOT, run_cli

from mrmgen import cli, toml_writer
from mrmgen.config import ConfigError, load
from mrmgen.expanded import expanded_toml
from mrmgen.urdf import import_urdf

_INERTIAL = (
    '<inertial><mass value="1"/><origin xyz="0.1 0 0"/>'
    '<inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial>'
)


def _arm(tmp_path: Path, tip: str = "l2") -> Path:
    """Two revolute joints, the first with URDF limits (motor data estimated), the second without."""
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(
        f"""<robot name="arm">
  <link name="base"/>
  <link name="l1">{_INERTIAL}</link>
  <link name="{tip}">{_INERTIAL}</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="{tip}"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/></joint>
</robot>
"""
    )
    return urdf


def _texts(tmp_path: Path) -> dict[str, str]:
    improv = ROOT / "examples" / "improv4.toml"
    return {
        "assemble": expanded_toml(improv),
        "assemble a per-joint file": expanded_toml(ROOT / "examples" / "paper_2dof.toml"),
        "a loaded chain": expanded_toml(load(improv)),
        "import-urdf": import_urdf(_arm(tmp_path), "base", "l2"),
    }


def test_the_files_round_trip_exactly_and_repeat_byte_for_byte(tmp_path):
    again = _texts(tmp_path)
    for what, text in _texts(tmp_path).items():
        assert text == again[what], what  # deterministic
        assert tomlkit.parse(text).as_string() == text, what  # tomlkit keeps every byte, comments included
        assert text.startswith("# "), what
    improv = ROOT / "examples" / "improv4.toml"
    assert run_cli("assemble", improv).stdout == again["assemble"]  # and in another process


def test_a_comment_survives_an_edit_through_tomlkit(tmp_path):
    text = import_urdf(_arm(tmp_path), "base", "l2")
    doc = tomlkit.parse(text)
    joint = doc["joints"][0]
    joint["gear_ratio"] = 50.0  # what a script setting the user's drive would do
    edited = tomlkit.dumps(doc)
    assert tomllib.loads(edited)["joints"][0]["gear_ratio"] == 50.0
    before = text.splitlines()
    after = edited.splitlines()
    assert len(before) == len(after)
    changed = [(b, a) for b, a in zip(before, after) if b != a]
    assert len(changed) == 1
    old, new = changed[0]
    assert new.startswith("gear_ratio = 50.0 ") and new.split("#", 1)[1] == old.split("#", 1)[1]
    assert "estimated from the URDF <limit velocity 5 rad/s>" in new
    edited_file = tmp_path / "edited.toml"
    edited_file.write_text(edited)
    assert [j.gear_ratio for j in load(edited_file).joints][0] == 50.0


def test_notes_line_up_at_the_note_column(tmp_path):
    text = import_urdf(_arm(tmp_path), "base", "l2")
    assert "name = \"j1\"                              # URDF revolute joint 'j1'" in text
    assert "[joints.link]                            # URDF link(s): l1" in text
    short = [line for line in text.splitlines() if " # " in line and not line.startswith("#")]
    assert short and all(line.index(" # ") >= toml_writer.NOTE_COLUMN for line in short)


def test_comment_text_escapes_what_would_end_a_comment():
    escaped = toml_writer.comment_text("a\nb\r\x00\x7f\u2028 é")
    assert escaped == "a\\nb\\r\\x00\\x7f\\u2028 é"
    doc = toml_writer.document([escaped])  # tomlkit refuses a control character in a comment
    assert tomllib.loads(doc.as_string()) == {}


def test_a_text_that_does_not_say_what_was_meant_is_refused():
    doc = toml_writer.document(["head"])
    doc.append("robot", toml_writer.table({"name": "bot"}))
    with pytest.raises(ConfigError, match="does not read back as the chain"):
        toml_writer.checked(doc, {"robot": {"name": "other"}}, "x.toml", "the chain")
    # it reads back, but the configuration loader refuses it: no joints
    with pytest.raises(ConfigError, match="joints"):
        toml_writer.checked(doc, {"robot": {"name": "bot"}}, "x.toml", "the chain")


def test_import_urdf_reads_its_text_back_before_writing(tmp_path, monkeypatch, capsys):
    urdf = _arm(tmp_path)
    out = tmp_path / "out.toml"
    out.write_text("# mine\n")
    argv = ["import-urdf", str(urdf), "--base", "base", "--tip", "l2", "-o", str(out), "--force"]
    value = toml_writer.value  # as if the writer wrote another number than the one it was given
    monkeypatch.setattr(toml_writer, "value", lambda x: value(x + 1.0 if isinstance(x, float) else x))
    status = cli.main(argv)
    err = capsys.readouterr().err
    assert status == 2 and "does not read back as the imported chain" in err and err.count("\n") == 1, err
    assert "arm.urdf" in err and out.read_text() == "# mine\n" and not list(tmp_path.glob(".out.toml.*"))
    monkeypatch.undo()
    assert cli.main(argv) == 0 and out.read_text() == import_urdf(urdf, "base", "l2")
