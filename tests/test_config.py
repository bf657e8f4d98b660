"""Configuration: defaults, normalisation, and one clear error (exit 2) per unusable value."""

from __future__ import annotations

import copy
import math
import os
import subprocess
import sys

import pytest
from conftest import EXAMPLE, ROOT, base_config, run_cli, to_toml

from mrmgen.config import ConfigError, from_dict, load


def test_example_loads_with_defaults():
    chain = load(EXAMPLE)
    assert chain.name == "paper_2dof" and chain.n == 2
    assert chain.joints[0].motor_axis == chain.joints[0].axis  # motor axis defaults to axis
    assert chain.controller.sample_period == 1e-3
    assert chain.controller.k_g1 == (1.0, 1.0)  # per-joint scalar broadcast


def test_axes_are_normalised_and_defaults_filled():
    data = base_config()
    data["joints"][0]["axis"] = [0.0, 3.0, 4.0]
    data["joints"][0]["motor_axis"] = [2.0, 0.0, 0.0]
    del data["joints"][1]["origin_xyz"]
    chain = from_dict(data)
    assert chain.joints[0].axis == pytest.approx((0.0, 0.6, 0.8))
    assert chain.joints[0].motor_axis == pytest.approx((1.0, 0.0, 0.0))
    assert chain.joints[1].origin_xyz == (0.0, 0.0, 0.0)
    assert chain.joints[1].origin_rpy == (0.0, 0.0, 0.0)
    assert chain.gravity == (0.0, 0.0, -9.81)


def test_only_the_required_keys_suffice():
    data = {
        "robot": {"name": "bare"},
        "joints": [{"name": "j", "axis": [1, 0, 0], "rotor_inertia": 1e-5, "gear_ratio": 50}],
        "tool": {"origin_xyz": [0.0, 0.2, 0.0]},
    }
    chain = from_dict(data)
    assert chain.joints[0].friction.as_tuple() == (0.0, 0.0, 0.0, 0.0)
    assert chain.tool_xyz == (0.0, 0.2, 0.0)


@pytest.mark.parametrize(
    "tool, key", [(None, "tool"), ({}, "tool.origin_xyz")], ids=["no [tool]", "[tool] without origin_xyz"]
)
def test_the_tool_point_is_required_not_defaulted(tool, key):
    """A tool point left out used to become the last joint's origin, on its axis, where the
    human's force hardly moves it; the run then ended in advice about the intention keys."""
    data = {
        "robot": {"name": "bare"},
        "joints": [{"name": "j", "axis": [1, 0, 0], "rotor_inertia": 1e-5, "gear_ratio": 50}],
    }
    if tool is not None:
        data["tool"] = tool
    with pytest.raises(ConfigError) as exc:
        from_dict(data, source="arm.toml")
    assert exc.value.key == key and str(exc.value).startswith(f"arm.toml: {key}: missing")


def _set(path, value):
    def mutate(d):
        *head, last = path
        for k in head:
            d = d[k]
        if value is _DELETE:
            del d[last]
        else:
            d[last] = value

    return mutate


_DELETE = object()

BAD = [
    # (mutation, key path in the message, words of the problem)
    (_set(["joints", 1, "gear_ratio"], 0.0), "joints[1].gear_ratio", "> 0"),
    (_set(["joints", 0, "gear_ratio"], -100.0), "joints[0].gear_ratio", "> 0"),
    (_set(["joints", 0, "rotor_inertia"], 0.0), "joints[0].rotor_inertia", "> 0"),
    (_set(["joints", 0, "axis"], [0.0, 0.0, 0.0]), "joints[0].axis", "zero vector"),
    (_set(["joints", 1, "motor_axis"], [0.0, 0.0, 0.0]), "joints[1].motor_axis", "zero vector"),
    (_set(["joints", 0, "axis"], [0.0, 1.0]), "joints[0].axis", "3 entries"),
    (_set(["joints", 1, "origin_xyz"], [0.0, 1.0, 2.0, 3.0]), "joints[1].origin_xyz", "3 entries"),
    (_set(["joints", 0, "friction", "viscous"], math.nan), "joints[0].friction.viscous", "finite"),
    (_set(["joints", 0, "origin_rpy"], [0.0, math.inf, 0.0]), "joints[0].origin_rpy[1]", "finite"),
    (_set(["joints", 1, "friction", "coulomb"], -0.1), "joints[1].friction.coulomb", ">= 0"),
    (_set(["joints", 1, "link", "mass"], -1.0), "joints[1].link.mass", ">= 0"),
    (_set(["joints", 0, "link", "inertia"], [-1e-3, 1e-3, 1e-3, 0, 0, 0]), "joints[0].link.inertia[0]", ">= 0"),
    (_set(["robot", "name"], "2dof-arm"), "robot.name", "C identifier"),
    (_set(["robot", "name"], "double"), "robot.name", "reserved"),
    (_set(["joints", 1, "name"], "j1"), "joints[1].name", "duplicate"),
    (_set(["joints", 0, "name"], "j 1"), "joints[0].name", "C identifier"),
    (_set(["joints"], _DELETE), "joints", "no joints"),
    (_set(["joints", 0, "gear"], 3.0), "joints[0].gear", "unknown key"),
    (_set(["joints", 0, "friction", "kinetic"], 3.0), "joints[0].friction.kinetic", "unknown key"),
    (_set(["controller"], {"sample_perod": 0.001}), "controller.sample_perod", "unknown key"),
    (_set(["controller"], {"sample_period": -0.001}), "controller.sample_period", "> 0"),
    (_set(["controller"], {"k_g1": [1.0, 2.0, 3.0]}), "controller.k_g1", "one per joint"),
    (_set(["whatever"], {"a": 1}), "whatever", "unknown key"),
    (_set(["joints", 0, "gear_ratio"], "100"), "joints[0].gear_ratio", "number"),
    (_set(["joints", 0, "rotor_inertia"], _DELETE), "joints[0].rotor_inertia", "missing"),
]


@pytest.mark.parametrize("mutate,key,words", BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_bad_value_names_key(mutate, key, words):
    data = copy.deepcopy(base_config())
    mutate(data)
    with pytest.raises(ConfigError) as exc:
        from_dict(data, source="robot.toml")
    assert exc.value.key == key
    assert words in str(exc.value)
    assert str(exc.value).startswith(f"robot.toml: {key}: ")


@pytest.mark.parametrize("mutate,key,words", BAD[:4] + BAD[-3:], ids=[b[1] for b in BAD[:4] + BAD[-3:]])
def test_cli_exit_2_no_traceback_nothing_written(tmp_path, write_config, mutate, key, words):
    data = copy.deepcopy(base_config())
    mutate(data)
    cfg = write_config(data)
    out = tmp_path / "out"
    r = run_cli("generate", cfg, "-o", out)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert str(cfg) in r.stderr and key in r.stderr and words in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_toml_syntax_error(tmp_path, write_config):
    cfg = write_config(to_toml(base_config()) + "\n[robot\nname = 1\n")
    r = run_cli("generate", cfg, "-o", tmp_path / "out")
    assert r.returncode == 2 and "TOML syntax error" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_missing_file(tmp_path):
    r = run_cli("derive", tmp_path / "nope.toml")
    assert r.returncode == 2 and "no such file" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.slow
def test_bad_config_leaves_existing_generated_folder_untouched(tmp_path, write_config):
    out = tmp_path / "out"
    good = write_config(base_config(), "good.toml")
    assert run_cli("generate", good, "-o", out).returncode == 0
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    data = base_config()
    data["joints"][0]["gear_ratio"] = 0.0
    bad = write_config(data, "bad.toml")
    r = run_cli("generate", bad, "-o", out)
    assert r.returncode == 2
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test_refuses_foreign_nonempty_folder(tmp_path, write_config):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    r = run_cli("generate", write_config(base_config()), "-o", out)
    assert r.returncode == 2 and "refusing" in r.stderr and "Traceback" not in r.stderr
    assert [p.name for p in out.iterdir()] == ["notes.txt"]


def test_committed_sections_module_is_what_the_options_table_writes():
    # mrmgen/sections.py is written by `python -m mrmgen.options --write-sections`
    from mrmgen.options import sections_source

    assert (ROOT / "mrmgen" / "sections.py").read_text() == sections_source()


def test_each_section_is_a_typed_property_of_the_chain_reading_the_same_object():
    from mrmgen.options import SECTIONS

    chain = load(EXAMPLE)
    for name in SECTIONS:
        assert getattr(chain, name) is chain.sections[name]
    with pytest.raises(AttributeError, match="has no key 'torque_limt'"):
        chain.controller.torque_limt  # noqa: B018 - the attribute access is the test
    with pytest.raises(AttributeError):
        chain.controllr  # noqa: B018


def test_mypy_reports_a_misspelt_section_key(tmp_path):
    snippet = tmp_path / "typo.py"
    snippet.write_text(
        "from mrmgen.config import load\n"
        "chain = load('robot.toml')\n"
        "limit: tuple[float, ...] = chain.controller.torque_limit\n"
        "chain.controller.torque_limt\n"
        "chain.plant.axis_misalignment_degs\n"
    )
    out = subprocess.run(
        [sys.executable, "-m", "mypy", "--follow-imports=silent", "--ignore-missing-imports", str(snippet)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    errors = [line for line in out.stdout.splitlines() if ": error:" in line]
    assert [line.split(":")[1] for line in errors] == ["4", "5"], out.stdout
    assert '"ControllerSection" has no attribute "torque_limt"' in errors[0]
    assert '"PlantSection" has no attribute "axis_misalignment_degs"' in errors[1]


def test_a_chain_survives_pickle_and_deepcopy():
    # Dask ships chains to its workers by pickle; campaigns copy them
    import pickle

    chain = load(EXAMPLE)
    for copied in (pickle.loads(pickle.dumps(chain)), copy.deepcopy(chain)):
        assert copied == chain and copied.config_hash() == chain.config_hash()
        assert all(copied.sections[k].as_dict() == v.as_dict() for k, v in chain.sections.items())
        assert copied.controller.derived == chain.controller.derived
