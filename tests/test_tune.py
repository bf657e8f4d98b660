"""`mrmgen tune` (docs/tuning.md): the file it writes loads, keeps the rest of the configuration,
holds the gains found with their margins, and is accepted by `simulate`; bad input exits 2 with
nothing written."""

from __future__ import annotations

import tomllib

import pytest
from conftest import EXAMPLE, run_cli

from mrmgen import api
from mrmgen.config import ConfigError, load
from mrmgen.runtime.tuning.plants import perturbations
from mrmgen.runtime.tuning.search import TuneOptions, score, tune
from mrmgen.runtime.tuning.space import candidates
from mrmgen.runtime.tuning.write import tuned_config, without_controller


def test_a_small_tune_of_the_example_is_accepted_by_simulate(tmp_path):
    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text() + "\n[controller]\ntorque_limit = 2.5  # the motors' peak\nk_g1 = 2.0\n")
    out = tmp_path / "tuned.toml"
    r = tune(load(cfg), out, 3, TuneOptions(plants=2, duration=4.0, workers=1, processes=False))
    # of the 3 sets drawn, one the design's prediction calls unstable is not simulated
    assert r.predicted_unstable == 1
    assert [(g.gain_sets, g.plants) for g in r.rungs] == [(2, 1), (1, 2)]
    assert r.accepted and r.score > 0 and r.margins["status"] == 0
    data = tomllib.loads(out.read_text())
    assert data["controller"]["torque_limit"] == 2.5  # the user's other key kept
    assert {k: data["controller"][k] for k in r.gains} == r.gains
    assert {k: v for k, v in data.items() if k != "controller"} == {
        k: v for k, v in tomllib.loads(cfg.read_text()).items() if k != "controller"
    }
    text = out.read_text()
    assert "written by `mrmgen tune`" in text and f"intention {r.margins['intention']:.3g}" in text
    assert "# Elbow bent" in text  # the input's comments kept
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.toml", "tuned.toml"]  # no leftovers
    sim = run_cli("simulate", out, "--out", tmp_path / "sim", "--duration", "4", "--quiet")
    assert sim.returncode == 0, sim.stdout + sim.stderr
    assert sim.stdout.strip().splitlines()[-1] == "accepted"


def test_the_same_tune_writes_the_same_bytes_through_the_api_too(tmp_path):
    a, b, lines = tmp_path / "a.toml", tmp_path / "b.toml", []
    tune(load(EXAMPLE), a, 2, TuneOptions(plants=1, duration=2.5, margin=0.3, workers=1, processes=False))
    r = api.tune(EXAMPLE, b, 2, plants=1, duration=2.5, margin=0.3, workers=1, processes=False, log=lines.append)
    assert a.read_bytes() == b.read_bytes()
    assert r.target_margin == 0.3 and lines and lines[0].startswith("rung 0: 2 gain sets on 1 plant")


def test_candidates_start_from_the_configuration_and_keep_the_damping_real():
    chain = load(EXAMPLE)
    sets = candidates(chain, 20, seed=1)
    c = chain.controller
    assert sets[0]["impedance_inertia"] == c.impedance_inertia[0] and sets[0]["k_g1"] == c.k_g1[0]
    assert len({repr(s) for s in sets}) == 20
    for s in sets[1:]:
        m, d, g = s["impedance_inertia"], s["impedance_damping"], s["impedance_stiffness"]
        assert d * d >= 4 * m * g  # C_d^2 >= 4 M_d G_d (eq. 28), after rounding
        assert s["k_g1"] > 0.5 and float(f"{m:.3g}") == m  # three digits: what is written is what ran
    assert candidates(chain, 20, seed=1) == sets  # reproducible


def test_the_first_plant_is_the_configured_one_and_the_others_stay_within_its_errors():
    chain = load(EXAMPLE)
    plants = perturbations(chain, 5, seed=0)
    assert plants[0] == (chain.simulation.seed, {})
    errors = ("viscous_error", "coulomb_error", "static_error", "stribeck_error", "rotor_inertia_error")
    for _, values in plants[1:]:
        assert set(values) == {f"plant.{k}" for k in errors}
        assert abs(values["plant.coulomb_error"]) <= 0.3 and abs(values["plant.rotor_inertia_error"]) <= 0.1
    assert len({s for s, _ in plants}) == 5


def test_score_is_the_worst_margin_and_a_status_error_fails():
    row = {"margin.intention": 0.4, "margin.force": 0.9, "margin.saturation": 1.0, "margin.torque": 0.7}
    row["status_errors"] = 0
    assert score(row) == 0.4
    assert score({**row, "margin.torque": 0.1}) == 0.1  # the torque criterion's margin counts too
    assert score({**row, "status_errors": 2}) == -3.0
    assert score({**row, "margin.force": float("nan")}) == -float("inf")
    assert score({"diverged": True}) == -float("inf")


def test_the_controller_table_is_replaced_wherever_it_is():
    text = '[robot]\nname = "r"\n\n[controller]  # gains\nk_g1 = 2.0\n  [joints.link] # not this\n'
    assert without_controller(text) == '[robot]\nname = "r"\n\n  [joints.link] # not this\n'


def test_a_controller_written_as_dotted_keys_is_refused_before_the_search(tmp_path):
    cfg = tmp_path / "robot.toml"
    base = EXAMPLE.read_text()
    cfg.write_text(base.replace("[robot]\n", "controller.k_g1 = 2.0\n\n[robot]\n", 1))
    chain = load(cfg)
    with pytest.raises(ConfigError, match="controller"):
        tuned_config(chain, cfg.read_text(), tmp_path / "out.toml", candidates(chain, 1, 0)[0], [])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.toml"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (("--budget", "0"), "--budget: must be >= 1"),
        (("--duration", "1"), "the criteria need at least the 2 s motion ramp"),
        (("--margin", "1.5"), "--margin: must be in [0, 1), got 1.5"),
        (("--margin", "-0.1"), "--margin: must be >= 0"),
    ],
)
def test_cli_tune_refuses_bad_arguments(tmp_path, extra, message):
    out = tmp_path / "tuned.toml"
    r = run_cli("tune", EXAMPLE, "-o", out, *extra)
    assert r.returncode == 2, r.stdout + r.stderr
    lines = r.stderr.strip().splitlines()  # argparse's usage lines, then the one error line
    assert message in lines[-1] and lines[-1].startswith("mrmgen") and "Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_cli_tune_never_overwrites_without_force_nor_its_input(tmp_path):
    out = tmp_path / "tuned.toml"
    out.write_text("# mine\n")
    r = run_cli("tune", EXAMPLE, "-o", out)
    assert r.returncode == 2 and "exists; refusing to overwrite it without --force" in r.stderr
    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text())
    r = run_cli("tune", cfg, "-o", cfg, "--force")
    assert r.returncode == 2 and "is the configuration being tuned" in r.stderr
    assert out.read_text() == "# mine\n" and cfg.read_text() == EXAMPLE.read_text()


def test_cli_tune_names_the_key_of_a_bad_configuration(tmp_path):
    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text() + "\n[controller]\nk_g1 = 0.0\n")
    r = run_cli("tune", cfg, "-o", tmp_path / "tuned.toml")
    assert r.returncode == 2 and "controller.k_g1" in r.stderr and "Traceback" not in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.toml"]
